#include "muscle/musculotendon.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "muscle/families/built_in_curves.h"

namespace myospace {

bool invertsForceVelocity(const MuscleParameters& p) {
  if (p.tendon != TendonModel::Elastic) return false;  // a stiff tendon gives v from l(q)
  return muscleFamilyDefinition(p.family).invertsForceVelocity(p);
}

MillardFormulation Musculotendon::selectMillardFormulation(const MuscleParameters& p) {
  if (p.tendon == TendonModel::Elastic && p.millard.fiber_damping < kMillardMinimumDamping)
    return MillardFormulation::ClassicHill;
  return MillardFormulation::Damped;
}

Musculotendon::Musculotendon(const MuscleParameters& p, std::string name,
                             std::shared_ptr<const MuscleCurves> shared_curves)
    : m_p(p),
      m_name(std::move(name)),
      m_family(&muscleFamilyDefinition(p.family)),
      m_activation(p),
      m_pennation(p.optimal_fiber_length, p.pennation_angle_at_optimal, p.max_pennation_angle,
                  m_family->minimumFiberLengthFloor(p)),
      m_curves(shared_curves ? std::move(shared_curves) : m_family->makeCurves(p)),
      m_damping(m_family->fiberDamping(p)),
      m_max_fiber_velocity(m_family->maxFiberVelocity(p)) {
  MYO_DEMAND(m_curves != nullptr, "a muscle family made no curves");
  MYO_DEMAND(!invertsForceVelocity(p) || p.minimum_activation >= kMinimumActivationWithoutDamping,
             "minimum activation below the fibre-velocity inversion's need, not checked by the Model");
}

const Thelen2003Curves& Musculotendon::getThelenCurves() const { return thelen2003CurvesOf(*m_curves); }
const DeGrooteFregly2016Curves& Musculotendon::getDeGrooteCurves() const { return deGrooteFregly2016CurvesOf(*m_curves); }
const Millard2012Curves& Musculotendon::getMillardCurves() const { return millard2012CurvesOf(*m_curves); }

MillardFormulation Musculotendon::getMillardFormulation() const {
  return m_p.family == MuscleFamily::Millard2012 ? selectMillardFormulation(m_p) : MillardFormulation::Damped;
}

}  // namespace myospace
