#include "sim/plant.h"

#include <chrono>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "muscle/contraction_dynamics.h"
#include "muscle/stiff_tendon.h"
#include "skeleton/muscle_torques.h"

namespace myospace {
namespace {

std::vector<MuscleParameters> muscleParameters(const Model& model) {
  std::vector<MuscleParameters> p;
  for (const Muscle& m : model.muscles()) p.push_back(m.parameters);
  return p;
}

std::vector<std::string> muscleNames(const Model& model) {
  std::vector<std::string> names;
  for (const Muscle& m : model.muscles()) names.push_back(m.name);
  return names;
}

// forward-difference increment for a state of typical size `scale`
double increment(double value, double scale) {
  static const double kSqrtEps = std::sqrt(std::numeric_limits<double>::epsilon());
  return kSqrtEps * std::max(std::abs(value), scale);
}

// each family's own tendon strain at F_iso (its tendon force-length curve's parameter)
double tendonStrainAtMaxIsometricForce(const MuscleParameters& p) {
  switch (p.family) {
    case MuscleFamily::Thelen2003:
      return p.thelen.tendon_strain_at_max_force;
    case MuscleFamily::Millard2012:
      return p.millard.tendon_strain_at_one_norm_force;
    case MuscleFamily::DeGrooteFregly2016:
      return p.degroote.tendon_strain_at_one_norm_force;
    case MuscleFamily::Schutte1993: {
      // the tabulated curve's strain at f_T = 1 (OpenSim's default curve: 0.033), by bisection
      // on the rising part of the curve, [0, 1]
      double lo = 0.0, hi = 1.0;
      if (!(p.schutte.tendon_force_length.calcValue(hi) >= 1.0)) return p.thelen.tendon_strain_at_max_force;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (p.schutte.tendon_force_length.calcValue(mid) < 1.0 ? lo : hi) = mid;
      }
      return hi;
    }
  }
  return p.thelen.tendon_strain_at_max_force;
}

// a sampled signal must have samples: calcValue() demands them in the right-hand side
void requireSamples(const ExternalForce& f, const Signal& s, const char* component) {
  const bool sampled = s.kind == Signal::Kind::PiecewiseLinear || s.kind == Signal::Kind::Table;
  if (sampled && (s.times.empty() || s.times.size() != s.values.size()))
    throw InputError(f.source, "<force name=\"" + f.name + "\">",
                     std::string(component) + " is a sampled signal with " + std::to_string(s.times.size()) +
                         " times and " + std::to_string(s.values.size()) + " values");
}

std::string singularMassMatrixMessage(double t, const MassMatrixSingularity& s) {
  return "at t = " + detail::formatNumber(t) + " s the mass matrix is not positive definite " +
         "(smallest unit-diagonal-scaled eigenvalue " + detail::formatNumber(s.smallest_scaled_eigenvalue) +
         "): " + s.description;
}

}  // namespace

MusculoskeletalPlant::MusculoskeletalPlant(const Model& model,
                                           const std::vector<CoordinatePrescription>& prescriptions)
    : m_model(model),
      m_skeleton(std::make_unique<Skeleton>(m_model, prescriptions)),
      m_paths(std::make_unique<MusclePaths>(*m_skeleton)),
      m_muscles(std::make_unique<MuscleSet>(muscleParameters(m_model), muscleNames(m_model))) {
  m_actuators = std::make_unique<ActuatorForces>(m_model, *m_skeleton);
  m_applies_force = VectorX::Ones(static_cast<Eigen::Index>(m_model.muscles().size()));
  for (size_t i = 0; i < m_model.muscles().size(); ++i)
    if (!m_model.muscles()[i].applies_force) {
      m_applies_force[static_cast<Eigen::Index>(i)] = 0;
      m_all_apply_force = false;
    }
  m_applied_tendon_force = VectorX::Zero(m_applies_force.size());
  m_layout.nq = m_skeleton->nq();
  m_layout.nu = m_skeleton->nu();
  m_layout.num_muscles = m_muscles->size();
  m_layout.num_elastic = static_cast<int>(m_muscles->getElasticMuscleIndices().size());
  const int r = m_layout.num_muscles, nu = m_layout.nu;
  // projection: constraints, or quaternions to keep normalised
  m_needs_projection = m_skeleton->numConstraintEquations() > 0 || m_layout.nq != nu;

  m_atol_scale.resize(m_layout.size());
  m_atol_scale.segment(m_layout.q_begin(), m_layout.nq).setOnes();
  m_atol_scale.segment(m_layout.u_begin(), nu).setOnes();
  m_atol_scale.segment(m_layout.a_begin(), r).setOnes();
  // fibre length: what matters is the force it sets through the tendon, so its scale is
  // the tendon stretch at F_iso (strain at F_iso times slack length), not l_opt
  for (int k = 0; k < m_layout.num_elastic; ++k) {
    const MuscleParameters& p = m_model.muscles()[elasticMuscles()[k]].parameters;
    m_atol_scale[m_layout.lm_begin() + k] =
        std::min(p.optimal_fiber_length, tendonStrainAtMaxIsometricForce(p) * p.tendon_slack_length);
  }

  m_held_excitation = VectorX::Zero(r);
  m_applied_torque = VectorX::Zero(nu);
  m_q.resize(m_layout.nq);
  m_u.resize(nu);
  m_excitation = VectorX::Zero(r);
  m_fiber_length = VectorX::Zero(r);
  m_tau = VectorX::Zero(nu);
  m_extra_torque = VectorX::Zero(nu);
  m_udot = VectorX::Zero(nu);
  m_qdot = VectorX::Zero(m_layout.nq);
  m_out = m_muscles->makeOutputs();
  m_y_perturbed.resize(m_layout.size());
  m_f_perturbed.resize(m_layout.size());
  m_unit_torque = VectorX::Zero(nu);
  m_udot0.resize(nu);
  m_column.resize(nu);
  m_accel_gain.resize(nu, nu);
  // which muscles a q or u entry moves: those crossing its coordinate (quaternion q: all)
  std::vector<int> all(r);
  for (int i = 0; i < r; ++i) all[i] = i;
  m_muscles_of_q.assign(m_layout.nq, all);
  m_muscles_of_u.assign(nu, all);
  for (int c = 0; c < m_model.numCoordinates(); ++c) {
    const std::vector<int> crossing = m_paths->findMusclesCrossing(c);
    const int qi = m_skeleton->coordinateQIndex(c), ui = m_skeleton->coordinateUIndex(c);
    if (qi >= 0) m_muscles_of_q[qi] = crossing;
    if (ui >= 0 && qi >= 0) m_muscles_of_u[ui] = crossing;
  }
  m_out_base = m_muscles->makeOutputs();
}

void MusculoskeletalPlant::setHeldExcitations(const VectorX& excitation) {
  MYO_DEMAND(excitation.size() == m_layout.num_muscles, "excitation size");
  m_held_excitation = excitation;
  m_excitation_function = nullptr;
}

void MusculoskeletalPlant::setExternalForces(const std::vector<ExternalForce>& forces) {
  m_external.clear();
  for (const ExternalForce& f : forces) {
    ActiveForce a;
    Vec3 point = f.point;
    std::string body = f.body;
    if (!f.station.empty()) {
      const int s = m_model.findStationIndex(f.station);
      if (s < 0) throw InputError(f.source, "<force name=\"" + f.name + "\">",
                                  "station = \"" + f.station + "\" is not a station of the model");
      body = m_model.stations()[s].body;
      point = m_model.stations()[s].location;
    }
    a.body = m_model.findBodyIndex(body);
    if (a.body < 0)
      throw InputError(f.source, "<force name=\"" + f.name + "\">",
                       "body = \"" + body + "\" is not a body of the model");
    a.point = point;
    requireSamples(f, f.fx, "fx");
    requireSamples(f, f.fy, "fy");
    requireSamples(f, f.fz, "fz");
    a.fx = f.fx;
    a.fy = f.fy;
    a.fz = f.fz;
    a.start = f.start;
    a.end = f.end;
    m_external.push_back(a);
  }
  m_point_forces.reserve(m_external.size());
}

VectorX MusculoskeletalPlant::makeInitialState(double t, const VectorX& q, const VectorX& u, const VectorX& a) {
  const PlantLayout& L = m_layout;
  MYO_DEMAND(q.size() == L.nq && u.size() == L.nu && a.size() == L.num_muscles, "state sizes");
  m_skeleton->setTime(t);
  m_skeleton->setState(q, u);
  if (m_needs_projection) m_skeleton->project(1e-12);
  m_paths->update();
  VectorX y(L.size());
  y.segment(L.q_begin(), L.nq) = m_skeleton->q();
  y.segment(L.u_begin(), L.nu) = m_skeleton->u();
  // activations below a_min start at a_min: there da/dt is the rate at a_min (zero for an
  // excitation at or below a_min), so the state would never rise to where the force is
  VectorX activation(L.num_muscles);
  for (int i = 0; i < L.num_muscles; ++i)
    activation[i] = m_muscles->getMuscle(i).getActivationDynamics().clampActivation(a[i]);
  y.segment(L.a_begin(), L.num_muscles) = activation;
  VectorX fiber_length(L.num_muscles);
  m_muscles->calcEquilibriumFiberLengths(activation, m_paths->getLengths(), m_paths->getLengtheningSpeeds(),
                                         fiber_length);
  for (int k = 0; k < L.num_elastic; ++k) y[L.lm_begin() + k] = fiber_length[elasticMuscles()[k]];
  return y;
}

void MusculoskeletalPlant::computeExcitations(double t) {
  if (m_excitation_function)
    m_excitation_function(t, m_excitation);
  else
    m_excitation = m_held_excitation;
}

class MusculoskeletalPlant::StageTimer {
 public:
  StageTimer(const MusculoskeletalPlant& plant, double& stage)
      : m_stage(plant.m_in_jacobian ? nullptr : &stage), m_start(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    if (m_stage) *m_stage += std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }

 private:
  double* m_stage;
  std::chrono::steady_clock::time_point m_start;
};

void MusculoskeletalPlant::evaluate(double t, const ConstVectorRef& y) {
  const PlantLayout& L = m_layout;
  // skeleton state and muscle paths: l(q), l_dot, L(q) (Eq 2)
  m_q = y.segment(L.q_begin(), L.nq);
  m_u = y.segment(L.u_begin(), L.nu);
  {
    const StageTimer timer(*this, m_profile.skeleton);
    m_skeleton->setTime(t);
    m_skeleton->setState(m_q, m_u);
  }
  {
    const StageTimer timer(*this, m_profile.paths);
    m_paths->update();
  }
  // neural inputs and muscle dynamics (Eq 4-10)
  computeExcitations(t);
  for (int k = 0; k < L.num_elastic; ++k) m_fiber_length[elasticMuscles()[k]] = y[L.lm_begin() + k];
  {
    const StageTimer timer(*this, m_profile.muscles);
    m_muscles->calcDynamics(y.segment(L.a_begin(), L.num_muscles), m_excitation, m_paths->getLengths(),
                            m_paths->getLengtheningSpeeds(), m_fiber_length, m_out);
  }
  const StageTimer timer(*this, m_profile.skeleton);
  computeTorques(t);
  // external forces active in [start, end), their signals at this t
  m_point_forces.clear();
  for (const ActiveForce& f : m_external)
    if (t >= f.start && t < f.end)
      m_point_forces.push_back({f.body, f.point, Vec3(f.fx.calcValue(t), f.fy.calcValue(t), f.fz.calcValue(t))});
}

void MusculoskeletalPlant::computeTorques(double t, bool positions_changed) {
  // joint torques Gamma = -L^T f_T (Eq 3) plus actuators, applied and controller torques
  if (m_muscle_forces && m_all_apply_force) {
    calcMuscleTorques(m_paths->getMuscleJacobian(), m_out.tendon_force, m_tau);
  } else if (m_muscle_forces) {  // muscles with applies_force = false apply nothing
    m_applied_tendon_force = m_out.tendon_force.cwiseProduct(m_applies_force);
    calcMuscleTorques(m_paths->getMuscleJacobian(), m_applied_tendon_force, m_tau);
  } else {
    m_tau.setZero();
  }
  m_tau += m_applied_torque;
  m_actuators->addGeneralizedForces(t, positions_changed, m_tau);
  if (m_torque_function) {
    m_torque_function(t, *m_skeleton, m_extra_torque);
    m_tau += m_extra_torque;
  }
}

void MusculoskeletalPlant::computeDerivative(double t, const ConstVectorRef& y, VectorRef ydot) {
  evaluate(t, y);
  finishDerivative(ydot);
}

void MusculoskeletalPlant::computeColumnDerivative(double t, const ConstVectorRef& y, bool speeds_only,
                                                   const std::vector<int>& muscles, VectorRef ydot) {
  const PlantLayout& L = m_layout;
  m_u = y.segment(L.u_begin(), L.nu);
  if (speeds_only) {
    m_skeleton->setSpeeds(m_u);
    m_paths->updateSpeeds();
  } else {
    m_q = y.segment(L.q_begin(), L.nq);
    m_skeleton->setTime(t);
    m_skeleton->setState(m_q, m_u);
    m_paths->update();
  }
  // only the muscles whose path moved; the others keep their base state
  m_out = m_out_base;
  const VectorX& lengths = m_paths->getLengths();
  const VectorX& speeds = m_paths->getLengtheningSpeeds();
  for (int i : muscles) {
    const Musculotendon& muscle = m_muscles->getMuscle(i);
    const double a = y[L.a_begin() + i];
    m_out.store(i, muscle.getTendonModel() == TendonModel::Elastic
                       ? calcElasticTendonContraction(muscle, a, lengths[i], speeds[i], m_fiber_length[i])
                       : calcStiffTendonContraction(muscle, a, lengths[i], speeds[i]));
  }
  computeTorques(t, !speeds_only);
  finishDerivative(ydot);
}

void MusculoskeletalPlant::finishDerivative(VectorRef ydot) {
  const PlantLayout& L = m_layout;
  // skeletal dynamics (Eq 1/18) with constraint forces
  {
    const StageTimer timer(*this, m_profile.skeleton);
    m_skeleton->calcAccelerations(m_tau, m_point_forces, m_udot);
    m_skeleton->calcQDot(m_qdot);
  }
  ydot.segment(L.q_begin(), L.nq) = m_qdot;
  ydot.segment(L.u_begin(), L.nu) = m_udot;
  ydot.segment(L.a_begin(), L.num_muscles) = m_out.activation_rate;
  for (int k = 0; k < L.num_elastic; ++k)
    ydot[L.lm_begin() + k] = m_out.fiber_velocity[elasticMuscles()[k]];
}

OdeStatus MusculoskeletalPlant::calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) {
  if (!y.allFinite()) {  // a Newton iterate gone non-finite: Simbody would throw on it
    if (m_nonfinite_cause.empty())
      for (int i = 0; i < y.size(); ++i)
        if (!std::isfinite(y[i])) {
          m_nonfinite_cause = "at t = " + detail::formatNumber(t) + " s the state " + getComponentName(i) + " = " +
                              detail::formatNumber(y[i]) + " (a Newton iterate gone non-finite)";
          break;
        }
    ydot.setZero();
    return OdeStatus::Recoverable;
  }
  computeDerivative(t, y, ydot);
  for (int i = 0; i < ydot.size(); ++i)
    if (!std::isfinite(ydot[i])) {
      // a singular mass matrix (massless bodies) gives non-finite accelerations: keep why,
      // once, for the failure message (CVODE may still recover with a smaller step);
      // otherwise the first non-finite value on the way to ydot
      if (m_singular_mass_matrix.empty()) {
        if (const std::optional<MassMatrixSingularity> s = m_skeleton->findMassMatrixSingularity())
          m_singular_mass_matrix = singularMassMatrixMessage(t, *s);
        else if (m_nonfinite_cause.empty())
          m_nonfinite_cause = describeNonFinite(t, y, ydot);
      }
      return OdeStatus::Recoverable;
    }
  return OdeStatus::Ok;
}

std::string MusculoskeletalPlant::describeNonFinite(double t, const ConstVectorRef& y,
                                                    const ConstVectorRef& ydot) const {
  const std::string at = "at t = " + detail::formatNumber(t) + " s ";
  auto value = [](double v) { return detail::formatNumber(v); };
  const PlantLayout& L = m_layout;
  for (int i = 0; i < L.num_muscles; ++i) {
    const std::string& name = m_model.muscles()[i].name;
    const std::string who = at + "muscle \"" + name + "\": ";
    if (!std::isfinite(m_paths->getLengths()[i])) return who + "path length = " + value(m_paths->getLengths()[i]) + " m";
    if (!std::isfinite(m_paths->getLengtheningSpeeds()[i]))
      return who + "lengthening speed = " + value(m_paths->getLengtheningSpeeds()[i]) + " m/s";
    if (!std::isfinite(m_excitation[i])) return who + "excitation = " + value(m_excitation[i]);
    if (!std::isfinite(m_out.tendon_force[i]))
      return who + "tendon force = " + value(m_out.tendon_force[i]) + " N (activation " + value(y[L.a_begin() + i]) +
             ", path length " + value(m_paths->getLengths()[i]) + " m)";
    if (!std::isfinite(m_out.activation_rate[i])) return who + "activation rate = " + value(m_out.activation_rate[i]) + " 1/s";
    if (!std::isfinite(m_out.fiber_velocity[i])) return who + "fibre velocity = " + value(m_out.fiber_velocity[i]) + " m/s";
  }
  const std::string actuator = m_actuators->describeNonFinite();
  if (!actuator.empty()) return at + actuator;
  for (int k = 0; k < L.nu; ++k)
    if (!std::isfinite(m_tau[k]))
      return at + "the generalized force on " + getComponentName(L.u_begin() + k) + " = " + value(m_tau[k]) +
             " (applied or controller torque)";
  for (int i = 0; i < ydot.size(); ++i)
    if (!std::isfinite(ydot[i]))
      return at + "the derivative of " + getComponentName(i) + " = " + value(ydot[i]) +
             " with finite forces (the skeleton's forward dynamics)";
  return std::string();
}

std::string MusculoskeletalPlant::diagnoseFailure(double t, const ConstVectorRef& y) {
  if (!m_singular_mass_matrix.empty()) return m_singular_mass_matrix;
  if (!m_nonfinite_cause.empty()) return m_nonfinite_cause;
  const PlantLayout& L = m_layout;
  m_q = y.segment(L.q_begin(), L.nq);
  m_u = y.segment(L.u_begin(), L.nu);
  if (!m_q.allFinite() || !m_u.allFinite()) return std::string();
  m_skeleton->setTime(t);
  m_skeleton->setState(m_q, m_u);
  if (const std::optional<MassMatrixSingularity> s = m_skeleton->findMassMatrixSingularity())
    return singularMassMatrixMessage(t, *s);
  return std::string();
}

std::string MusculoskeletalPlant::getComponentName(int i) const {
  const PlantLayout& L = m_layout;
  auto coordinateAt = [&](bool speed, int index) -> std::string {
    for (int c = 0; c < m_model.numCoordinates(); ++c) {
      const int k = speed ? m_skeleton->coordinateUIndex(c) : m_skeleton->coordinateQIndex(c);
      if (k == index) return m_model.coordinateNames()[c] + (speed ? ".u" : ".q");
    }
    return std::string(speed ? "u[" : "q[") + std::to_string(index) + "]";
  };
  if (i < L.u_begin()) return coordinateAt(false, i - L.q_begin());
  if (i < L.a_begin()) return coordinateAt(true, i - L.u_begin());
  if (i < L.lm_begin()) return m_model.muscles()[i - L.a_begin()].name + ".activation";
  return m_model.muscles()[elasticMuscles()[i - L.lm_begin()]].name + ".fiber_length";
}

OdeStatus MusculoskeletalPlant::project(double t, const ConstVectorRef& y, VectorRef correction,
                                        double tolerance, VectorRef /*error*/) {
  const PlantLayout& L = m_layout;
  m_q = y.segment(L.q_begin(), L.nq);
  m_u = y.segment(L.u_begin(), L.nu);
  m_skeleton->setTime(t);
  m_skeleton->setState(m_q, m_u);
  try {
    m_skeleton->project(std::max(tolerance * m_projection_unit, 1e-14));
  } catch (const SimulationError& error) {
    if (m_nonfinite_cause.empty())
      m_nonfinite_cause = "at t = " + detail::formatNumber(t) + " s projecting onto the constraints failed: " + error.what();
    return OdeStatus::Recoverable;
  }
  correction.setZero();
  correction.segment(L.q_begin(), L.nq) = m_skeleton->q() - m_q;
  correction.segment(L.u_begin(), L.nu) = m_skeleton->u() - m_u;
  return OdeStatus::Ok;
}

JacobianPattern MusculoskeletalPlant::getJacobianPattern() const {
  const PlantLayout& L = m_layout;
  const int nqu = L.nq + L.nu;
  JacobianPattern pattern(L.size());
  // q' = N(q) u: on q (quaternions) and u
  pattern.addBlock(L.q_begin(), L.nq, 0, nqu);
  // u': forward dynamics sees every state through the muscle forces
  pattern.addBlock(L.u_begin(), L.nu, 0, L.size());
  // a_i' = f(a_i, u_i): activations do not depend on q
  for (int i = 0; i < L.num_muscles; ++i) pattern.add(L.a_begin() + i, L.a_begin() + i);
  // l_M' of muscle i: its path (q, u), its activation and its own fibre length
  for (int k = 0; k < L.num_elastic; ++k) {
    const int row = L.lm_begin() + k;
    pattern.addBlock(row, 1, 0, nqu);
    pattern.add(row, L.a_begin() + elasticMuscles()[k]);
    pattern.add(row, row);
  }
  return pattern;
}

OdeStatus MusculoskeletalPlant::calcJacobian(double t, const ConstVectorRef& y, const ConstVectorRef& fy,
                                             MatrixRef jacobian) {
  const PlantLayout& L = m_layout;
  const StageTimer timer(*this, m_profile.jacobian);
  m_in_jacobian = true;  // the stages inside count as the Jacobian's
  struct Leave {
    bool& flag;
    ~Leave() { flag = false; }
  } leave{m_in_jacobian};
  // skeleton columns: forward differences of the right-hand side; a column re-evaluates
  // only the muscles crossing its coordinate, and u columns only the speeds
  computeDerivative(t, y, m_f_perturbed);  // the base state
  m_out_base = m_out;
  m_y_perturbed = y;
  for (int k = 0; k < L.nu; ++k) {  // u columns first: positions stay at the base
    const int j = L.u_begin() + k;
    const double h = increment(y[j], m_atol_scale[j]);
    m_y_perturbed[j] = y[j] + h;
    computeColumnDerivative(t, m_y_perturbed, true, m_muscles_of_u[k], m_f_perturbed);
    ++m_jacobian_rhs_evaluations;
    jacobian.col(j) = (m_f_perturbed - fy) / h;
    m_y_perturbed[j] = y[j];
  }
  for (int k = 0; k < L.nq; ++k) {
    const int j = L.q_begin() + k;
    const double h = increment(y[j], m_atol_scale[j]);
    m_y_perturbed[j] = y[j] + h;
    computeColumnDerivative(t, m_y_perturbed, false, m_muscles_of_q[k], m_f_perturbed);
    ++m_jacobian_rhs_evaluations;
    jacobian.col(j) = (m_f_perturbed - fy) / h;
    m_y_perturbed[j] = y[j];
  }
  // back at y: G = du'/dGamma, by unit torques (u' is affine in Gamma)
  computeDerivative(t, y, m_f_perturbed);
  m_udot0 = m_udot;
  for (int k = 0; k < L.nu; ++k) {
    m_unit_torque = m_tau;
    m_unit_torque[k] += 1.0;
    m_skeleton->calcAccelerations(m_unit_torque, m_point_forces, m_column);
    m_accel_gain.col(k) = m_column - m_udot0;
  }
  // muscle columns: each muscle's own states, from that muscle alone
  const MatrixX& muscle_jacobian = m_paths->getMuscleJacobian();
  const VectorX& lengths = m_paths->getLengths();
  const VectorX& speeds = m_paths->getLengtheningSpeeds();
  int elastic_k = 0;
  for (int i = 0; i < L.num_muscles; ++i) {
    const Musculotendon& muscle = m_muscles->getMuscle(i);
    const bool elastic = muscle.getTendonModel() == TendonModel::Elastic;
    const double a = y[L.a_begin() + i];
    const double lm = elastic ? y[L.lm_begin() + elastic_k] : 0.0;
    auto contraction = [&](double activation, double fiber_length) {
      return elastic ? calcElasticTendonContraction(muscle, activation, lengths[i], speeds[i], fiber_length)
                     : calcStiffTendonContraction(muscle, activation, lengths[i], speeds[i]);
    };
    // du'/df_T,i = G (-L_i^T)  (Eq 3)
    if (m_muscle_forces && m_applies_force[i] != 0)
      m_column.noalias() = -(m_accel_gain * muscle_jacobian.row(i).transpose());
    else
      m_column.setZero();
    // activation column
    const int ca = L.a_begin() + i;
    const double ha = increment(a, 1.0);
    const ActivationDynamics& activation = muscle.getActivationDynamics();
    jacobian(ca, ca) = (activation.calcActivationRate(a + ha, m_excitation[i]) -
                        activation.calcActivationRate(a, m_excitation[i])) / ha;
    const ContractionInfo base = contraction(a, lm);
    const ContractionInfo da = contraction(a + ha, lm);
    jacobian.block(L.u_begin(), ca, L.nu, 1) = m_column * ((da.tendon_force - base.tendon_force) / ha);
    if (elastic) {
      const int row = L.lm_begin() + elastic_k;
      jacobian(row, ca) = (da.fiber_velocity - base.fiber_velocity) / ha;
      // fibre-length column
      const double hl = increment(lm, muscle.getParameters().optimal_fiber_length);
      const ContractionInfo dl = contraction(a, lm + hl);
      jacobian.block(L.u_begin(), row, L.nu, 1) = m_column * ((dl.tendon_force - base.tendon_force) / hl);
      jacobian(row, row) = (dl.fiber_velocity - base.fiber_velocity) / hl;
      ++elastic_k;
    }
  }
  // a column through a singular mass matrix (massless bodies) is not finite: let CVODE
  // retry with a smaller step rather than solve with it
  if (!jacobian.allFinite()) {
    if (m_nonfinite_cause.empty() && m_singular_mass_matrix.empty())
      for (int j = 0; j < jacobian.cols() && m_nonfinite_cause.empty(); ++j)
        for (int i = 0; i < jacobian.rows(); ++i)
          if (!std::isfinite(jacobian(i, j))) {
            m_nonfinite_cause = "at t = " + detail::formatNumber(t) + " s the Jacobian entry d(" + getComponentName(i) +
                                ")'/d(" + getComponentName(j) + ") = " + detail::formatNumber(jacobian(i, j));
            break;
          }
    return OdeStatus::Recoverable;
  }
  return OdeStatus::Ok;
}

}  // namespace myospace
