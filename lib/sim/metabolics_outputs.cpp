#include "sim/metabolics_outputs.h"

namespace myospace {

MetabolicsOutputs::MetabolicsOutputs(const Model& model) : m_model(model) {
  for (const Body& b : m_model.bodies()) m_body_mass += b.mass;
  for (const MetabolicsProbe& mp : m_model.probes()) {
    Probe p;
    p.probe = &mp;
    for (const MetabolicMuscleParameters& m : mp.muscles) {
      const int i = m_model.findMuscleIndex(m.muscle);
      MYO_DEMAND(i >= 0, "probe muscle missing from the model (the Model checks this)");
      const MuscleParameters& q = m_model.muscles()[static_cast<size_t>(i)].parameters;
      p.muscle.push_back(i);
      p.mass.push_back(calcMetabolicMuscleMass(m, q.max_isometric_force, q.optimal_fiber_length));
    }
    m_columns.push_back(mp.name + ".total_rate");
    if (!mp.report_total_metabolics_only) {
      m_columns.push_back(mp.name + ".basal_rate");
      for (const MetabolicMuscleParameters& m : mp.muscles) m_columns.push_back(mp.name + "." + m.muscle + ".rate");
    }
    m_probes.push_back(std::move(p));
  }
}

MetabolicMuscleRate MetabolicsOutputs::calcMuscle(const Probe& p, size_t k, const MuscleSetOutputs& o,
                                                  const VectorX& excitation) const {
  const int i = p.muscle[k];
  const MuscleParameters& q = m_model.muscles()[static_cast<size_t>(i)].parameters;
  MetabolicMuscleInput in;
  in.excitation = excitation[i];
  in.activation = o.activation[i];
  in.norm_fiber_length = o.norm_fiber_length[i];
  in.fiber_velocity = o.fiber_velocity[i];
  in.active_force_length = o.active_force_length[i];
  in.active_fiber_force = o.active_fiber_force[i];
  // OpenSim's passive fibre force: the elastic element plus fibre damping
  in.passive_fiber_force = o.fiber_force[i] - o.active_fiber_force[i];
  in.max_isometric_force = q.max_isometric_force;
  in.optimal_fiber_length = q.optimal_fiber_length;
  in.max_contraction_velocity = q.max_contraction_velocity;
  return calcMuscleMetabolicRate(*p.probe, p.probe->muscles[k], p.mass[k], in);
}

std::vector<MetabolicsProbeValues> MetabolicsOutputs::calc(const MuscleSetOutputs& muscles,
                                                           const VectorX& excitation) const {
  std::vector<MetabolicsProbeValues> out;
  for (const Probe& p : m_probes) {
    MetabolicsProbeValues v;
    v.basal = calcBasalMetabolicRate(*p.probe, m_body_mass);
    v.total = v.basal;
    for (size_t k = 0; k < p.muscle.size(); ++k) {
      v.muscles.push_back(calcMuscle(p, k, muscles, excitation));
      v.total += v.muscles.back().total;
    }
    out.push_back(std::move(v));
  }
  return out;
}

void MetabolicsOutputs::append(const MuscleSetOutputs& muscles, const VectorX& excitation,
                               std::vector<double>& row) const {
  for (const Probe& p : m_probes) {
    const double gain = p.probe->gain;
    const double basal = calcBasalMetabolicRate(*p.probe, m_body_mass);
    const size_t total_at = row.size();
    row.push_back(0.0);
    if (!p.probe->report_total_metabolics_only) row.push_back(gain * basal);
    double total = basal;
    for (size_t k = 0; k < p.muscle.size(); ++k) {
      const double rate = calcMuscle(p, k, muscles, excitation).total;
      total += rate;
      if (!p.probe->report_total_metabolics_only) row.push_back(gain * rate);
    }
    row[total_at] = gain * total;
  }
}

}  // namespace myospace
