#include "muscle/muscle_set.h"

#include <cstring>

#include "common/error.h"
#include "muscle/stiff_tendon.h"

namespace myospace {

void MuscleSetOutputs::resize(int n) {
  for (VectorX* v : {&activation_rate, &activation, &fiber_length, &norm_fiber_length,
                     &fiber_velocity, &norm_fiber_velocity, &pennation_angle, &cos_pennation,
                     &tendon_length, &tendon_strain, &tendon_velocity, &active_force_length, &passive_force_length,
                     &force_velocity, &active_fiber_force, &passive_fiber_force, &damping_force,
                     &fiber_force, &fiber_force_along_tendon, &tendon_force, &norm_tendon_force,
                     &saturation_force, &force_activation_gain, &passive_force_along_tendon})
    v->setZero(n);
  fiber_clamped.setZero(n);
}

void MuscleSetOutputs::store(int i, const ContractionInfo& c) {
  activation[i] = c.activation;
  fiber_length[i] = c.fiber_length;
  norm_fiber_length[i] = c.norm_fiber_length;
  fiber_velocity[i] = c.fiber_velocity;
  norm_fiber_velocity[i] = c.norm_fiber_velocity;
  pennation_angle[i] = c.pennation_angle;
  cos_pennation[i] = c.cos_pennation;
  tendon_length[i] = c.tendon_length;
  tendon_strain[i] = c.tendon_strain;
  tendon_velocity[i] = c.tendon_velocity;
  active_force_length[i] = c.active_force_length;
  passive_force_length[i] = c.passive_force_length;
  force_velocity[i] = c.force_velocity;
  active_fiber_force[i] = c.active_fiber_force;
  passive_fiber_force[i] = c.passive_fiber_force;
  damping_force[i] = c.damping_force;
  fiber_force[i] = c.fiber_force;
  fiber_force_along_tendon[i] = c.fiber_force_along_tendon;
  tendon_force[i] = c.tendon_force;
  norm_tendon_force[i] = c.norm_tendon_force;
  saturation_force[i] = c.saturation_force;
  force_activation_gain[i] = c.force_activation_gain;
  passive_force_along_tendon[i] = c.passive_force_along_tendon;
  fiber_clamped[i] = c.fiber_clamped ? 1 : 0;
}

MuscleSet::MuscleSet(const std::vector<MuscleParameters>& parameters,
                     const std::vector<std::string>& names) {
  MYO_DEMAND(names.empty() || names.size() == parameters.size(),
             "MuscleSet needs one name per muscle (or none)");
  // curve sets shared between muscles whose family says their curves are the same
  // (MuscleFamilyDefinition::sameCurves: Millard's Bezier curves with equal parameters)
  std::vector<const Musculotendon*> pool;
  m_muscles.reserve(parameters.size());
  for (size_t i = 0; i < parameters.size(); ++i) {
    const MuscleParameters& p = parameters[i];
    const MuscleFamilyDefinition& family = muscleFamilyDefinition(p.family);
    std::shared_ptr<const MuscleCurves> curves;
    for (const Musculotendon* m : pool)
      if (m->getFamily() == p.family && family.sameCurves(m->getParameters(), p)) curves = m->getSharedCurves();
    m_muscles.emplace_back(p, names.empty() ? "muscle " + std::to_string(i) : names[i], curves);
    if (!curves) pool.push_back(&m_muscles.back());  // reserved: the pointer stays valid
    if (p.tendon == TendonModel::Elastic) m_elastic.push_back(static_cast<int>(i));
  }
}

void MuscleSet::calcDynamics(const Eigen::Ref<const VectorX>& activation,
                             const Eigen::Ref<const VectorX>& excitation,
                             const Eigen::Ref<const VectorX>& length,
                             const Eigen::Ref<const VectorX>& speed,
                             const Eigen::Ref<const VectorX>& fiber_length,
                             MuscleSetOutputs& out) const {
  const int n = size();
  MYO_DEMAND(activation.size() == n && excitation.size() == n && length.size() == n &&
                 speed.size() == n && fiber_length.size() == n && out.size() == n,
             "MuscleSet::calcDynamics: array sizes must equal the number of muscles");
  for (int i = 0; i < n; ++i) {
    const Musculotendon& m = m_muscles[i];
    out.activation_rate[i] = m.getActivationDynamics().calcActivationRate(activation[i], excitation[i]);
    if (m.getTendonModel() == TendonModel::Elastic)
      out.store(i, calcElasticTendonContraction(m, activation[i], length[i], speed[i], fiber_length[i]));
    else
      out.store(i, calcStiffTendonContraction(m, activation[i], length[i], speed[i]));
  }
}

void MuscleSet::calcActivationRates(const Eigen::Ref<const VectorX>& activation,
                                    const Eigen::Ref<const VectorX>& excitation,
                                    Eigen::Ref<VectorX> rate) const {
  const int n = size();
  MYO_DEMAND(activation.size() == n && excitation.size() == n && rate.size() == n,
             "MuscleSet::calcActivationRates: array sizes must equal the number of muscles");
  for (int i = 0; i < n; ++i)
    rate[i] = m_muscles[i].getActivationDynamics().calcActivationRate(activation[i], excitation[i]);
}

void MuscleSet::calcStiffTendon(const Eigen::Ref<const VectorX>& activation,
                                const Eigen::Ref<const VectorX>& length,
                                const Eigen::Ref<const VectorX>& speed, MuscleSetOutputs& out) const {
  const int n = size();
  MYO_DEMAND(activation.size() == n && length.size() == n && speed.size() == n && out.size() == n,
             "MuscleSet::calcStiffTendon: array sizes must equal the number of muscles");
  for (int i = 0; i < n; ++i) {
    out.activation_rate[i] = 0;
    out.store(i, calcStiffTendonContraction(m_muscles[i], activation[i], length[i], speed[i]));
  }
}

void MuscleSet::calcEquilibriumFiberLengths(const Eigen::Ref<const VectorX>& activation,
                                            const Eigen::Ref<const VectorX>& length,
                                            const Eigen::Ref<const VectorX>& speed,
                                            Eigen::Ref<VectorX> fiber_length,
                                            EquilibriumVelocity velocity) const {
  const int n = size();
  MYO_DEMAND(activation.size() == n && length.size() == n && speed.size() == n &&
                 fiber_length.size() == n,
             "MuscleSet::calcEquilibriumFiberLengths: array sizes must equal the number of muscles");
  for (int i = 0; i < n; ++i)
    fiber_length[i] =
        calcEquilibriumFiberLength(m_muscles[i], activation[i], length[i], speed[i], velocity).fiber_length;
}

}  // namespace myospace
