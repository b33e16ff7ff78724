#pragma once
/// @file metabolics_outputs.h
/// The model's metabolics probes (muscle/metabolics.h) evaluated on the plant's muscle
/// outputs: the trajectory columns they add and their values at one instant. Columns per
/// probe P, W (times the probe's gain), as OpenSim's getProbeOutputs() orders them:
///   P.total_rate                 always (OpenSim's P_TOTAL: basal + every muscle)
///   P.basal_rate                 unless report_total_metabolics_only (P_BASAL)
///   P.<muscle>.rate              per probe muscle, unless report_total_metabolics_only
/// The body mass of the basal rate is the model's total mass (OpenSim calcSystemMass()).

#include <string>
#include <vector>

#include "model/model.h"
#include "muscle/muscle_set.h"

namespace myospace {

/// One probe's values at one instant, W, before the gain.
struct MetabolicsProbeValues {
  double total = 0;
  double basal = 0;
  std::vector<MetabolicMuscleRate> muscles;  ///< in the probe's muscle order
};

class MetabolicsOutputs {
 public:
  explicit MetabolicsOutputs(const Model& model);

  /// Column names of every probe (see file doc); empty for a model without probes.
  const std::vector<std::string>& columns() const { return m_columns; }
  /// The total mass of the model's bodies, kg.
  double bodyMass() const { return m_body_mass; }
  /// The muscle mass probe p uses for its k-th muscle, kg.
  double muscleMass(size_t probe, size_t k) const { return m_probes[probe].mass[k]; }

  /// Every probe's values from the muscle outputs and excitations (model order).
  std::vector<MetabolicsProbeValues> calc(const MuscleSetOutputs& muscles, const VectorX& excitation) const;
  /// Appends the columns' values (gain applied). Allocates only through `row`'s growth.
  void append(const MuscleSetOutputs& muscles, const VectorX& excitation, std::vector<double>& row) const;

 private:
  struct Probe {
    const MetabolicsProbe* probe = nullptr;
    std::vector<int> muscle;    // model muscle index per probe muscle
    std::vector<double> mass;   // kg per probe muscle
  };
  // probe p's muscle k at one instant
  MetabolicMuscleRate calcMuscle(const Probe& p, size_t k, const MuscleSetOutputs& muscles,
                                 const VectorX& excitation) const;

  Model m_model;
  double m_body_mass = 0;
  std::vector<Probe> m_probes;
  std::vector<std::string> m_columns;
};

}  // namespace myospace
