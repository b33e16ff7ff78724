#include "sim/scenario_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "control/excitation_synthesis.h"
#include "control/muscle_actuation.h"
#include "control/posture.h"
#include "control/task.h"
#include "control/task_kinds.h"
#include "control/task_servo.h"

namespace myospace {
namespace {

std::string taskElement(const TaskSpec& t) { return "<task name=\"" + t.name + "\">"; }

// x_d(t) along a scenario's goals: hold x0 until the first goal starts; each goal is a
// minimum-jerk move (a step when its duration is 0) from where the previous one ended,
// held at its end until the next one starts.
class GoalSequence : public TaskTrajectory {
 public:
  GoalSequence(const std::shared_ptr<const Task>& task, const VectorX& x0, const std::vector<TaskSpec::Goal>& goals) {
    m_segments.push_back({-std::numeric_limits<double>::infinity(), std::make_shared<FixedTarget>(x0)});
    VectorX from = x0;
    for (const TaskSpec::Goal& goal : goals) {
      const VectorX to = Eigen::Map<const VectorX>(goal.value.data(), static_cast<Eigen::Index>(goal.value.size()));
      if (goal.duration > 0)
        m_segments.push_back({goal.start, std::make_shared<MinimumJerkMove>(task, from, to, goal.start,
                                                                             goal.start + goal.duration)});
      else
        m_segments.push_back({goal.start, std::make_shared<FixedTarget>(to)});
      from = to;
    }
  }
  /// A new goal from time `start` on: a minimum-jerk move (a step when duration is 0)
  /// from the target at `start` to `to`; the goals that started after `start` are
  /// dropped, the earlier ones stand (so x_d before `start` is unchanged).
  void replaceFrom(const std::shared_ptr<const Task>& task, double start, const VectorX& to, double duration) {
    VectorX from, v, a;
    evaluate(start, from, v, a);
    while (m_segments.size() > 1 && m_segments.back().start >= start) m_segments.pop_back();
    if (duration > 0)
      m_segments.push_back({start, std::make_shared<MinimumJerkMove>(task, from, to, start, start + duration)});
    else
      m_segments.push_back({start, std::make_shared<FixedTarget>(to)});
  }
  void evaluate(double t, VectorX& x, VectorX& xdot, VectorX& xddot) const override {
    size_t k = 0;
    while (k + 1 < m_segments.size() && m_segments[k + 1].start <= t) ++k;
    m_segments[k].trajectory->evaluate(t, x, xdot, xddot);
  }

 private:
  struct Segment {
    double start;
    std::shared_ptr<const TaskTrajectory> trajectory;
  };
  std::vector<Segment> m_segments;
};

// where a posture weight was given (the <posture> when built in code without one)
const SourceLocation& weightSource(const PostureSpec& posture, const std::string& name) {
  const auto it = posture.weight_sources.find(name);
  return it != posture.weight_sources.end() ? it->second : posture.source;
}

// the model coordinate a posture <weight> names
int weightedCoordinate(const Model& model, const PostureSpec& posture, const std::string& name) {
  const int c = model.findCoordinateIndex(name);
  if (c < 0)
    throw InputError(weightSource(posture, name), "<weight coordinate=\"" + name + "\">",
                     "coordinate = \"" + name + "\" is not a coordinate of the model");
  return c;
}

// Eq 32's w_i by generalized speed: 1 on each dof the muscles act on, unless given
VectorX jointStrengthWeights(const PostureSpec& posture, Skeleton& skeleton, MuscleActuation& muscles) {
  VectorX w = VectorX::Zero(skeleton.nu());
  const std::vector<int> actuated = findActuatedDofs(skeleton, muscles);
  for (int i : actuated) w(i) = 1.0;
  for (const auto& [name, value] : posture.weights) {
    const int c = weightedCoordinate(skeleton.model(), posture, name);
    const int u = skeleton.coordinateUIndex(c);
    if (u < 0 || std::find(actuated.begin(), actuated.end(), u) == actuated.end())
      throw InputError(weightSource(posture, name), "<weight coordinate=\"" + name + "\">",
                       "no muscle acts on coordinate \"" + name + "\", so Eq 32 has no torque bound to weigh there");
    w(u) = value;
  }
  return w;
}

// joint centering's w_i by model coordinate: 1 unless given
std::vector<double> centeringWeights(const PostureSpec& posture, const Skeleton& skeleton) {
  std::vector<double> w(static_cast<size_t>(skeleton.model().numCoordinates()), 1.0);
  for (const auto& [name, value] : posture.weights) {
    const int c = weightedCoordinate(skeleton.model(), posture, name);
    if (!JointCenteringPotential::centers(skeleton, c))
      throw InputError(weightSource(posture, name), "<weight coordinate=\"" + name + "\">",
                       "coordinate \"" + name + "\" has no centering term (it is locked, a ball, ellipsoid or free rotation, " +
                           "or has no finite range)");
    w[static_cast<size_t>(c)] = value;
  }
  return w;
}

ServoGains makeGains(const TaskSpec& t, int dimension) {
  auto matrix = [&](const std::vector<double>& g) {
    MatrixX m = MatrixX::Zero(dimension, dimension);
    for (int i = 0; i < dimension; ++i) m(i, i) = g.size() == 1 ? g[0] : g[static_cast<size_t>(i)];
    return m;
  };
  ServoGains gains;
  gains.stiffness = matrix(t.kx);
  gains.damping = matrix(t.kv);
  return gains;
}


// The muscles as the controller realises torques with them: an incremental model
// around the plant's actual muscle torque,
//   Gamma(a') = Gamma_actual + K_Gamma (a' - a),
// with K_Gamma = -L^T K_f of the stiff-tendon model (Eq 15) and Gamma_actual = -L^T f_T
// the torque of the elastic-tendon plant at its current activation a (Eq 3). The
// stiff-tendon model alone (Eq 16) misses the tendon's stretch and the fibre state, a
// torque error the task servo sees as a steady disturbance; anchoring the affine model at
// the measured torque removes that bias while keeping the paper's gains. Reads the
// plant's last evaluate().
class IncrementalActuation : public MuscleActuation {
 public:
  IncrementalActuation(MusculoskeletalPlant& plant, StiffTendonActuation& stiff) : m_plant(plant), m_stiff(stiff) {}
  int getNumMuscles() const override { return m_stiff.getNumMuscles(); }
  const VectorX& getMinimumActivations() const override { return m_stiff.getMinimumActivations(); }
  void calcActivationGains(const Skeleton& skeleton, MatrixX& gain, VectorX& passive) override {
    // the plant's paths are at this very state right after its evaluate() (paths are a
    // function of q and u alone): no second path update
    if (m_plant_paths_current)
      m_stiff.calcActivationGainsFromPaths(m_plant.paths(), gain, passive);
    else
      m_stiff.calcActivationGains(skeleton, gain, passive);
    const MatrixX& L = m_plant.paths().getMuscleJacobian();
    const MuscleSetOutputs& out = m_plant.muscleOutputs();
    passive.noalias() = -(L.transpose() * out.tendon_force);  // Eq 3 at the plant's state
    passive.noalias() -= gain * out.activation;                 // out.activation: clamp(a, a_min, 1)
  }
  /// Whether the plant was just evaluated at the controller's state (set by the caller
  /// around TaskController::compute()).
  void setPlantPathsCurrent(bool current) { m_plant_paths_current = current; }

 private:
  MusculoskeletalPlant& m_plant;
  StiffTendonActuation& m_stiff;
  bool m_plant_paths_current = false;
};

// Marks the plant's paths as those of the controller's state for one compute().
class PlantPathsCurrent {
 public:
  explicit PlantPathsCurrent(IncrementalActuation* actuation) : m_actuation(actuation) {
    if (m_actuation) m_actuation->setPlantPathsCurrent(true);
  }
  ~PlantPathsCurrent() {
    if (m_actuation) m_actuation->setPlantPathsCurrent(false);
  }
  PlantPathsCurrent(const PlantPathsCurrent&) = delete;
  PlantPathsCurrent& operator=(const PlantPathsCurrent&) = delete;

 private:
  IncrementalActuation* m_actuation;
};

// The scenario's reserve actuators (<reserve>): the plant's actuators, their gains at the
// skeleton's working state (ActuatorForces::calcControlGains), their bounds and weights.
class PlantReserves : public ReserveActuation {
 public:
  PlantReserves(MusculoskeletalPlant& plant, const std::vector<ReserveSpec>& reserves) : m_plant(plant) {
    const Model& model = plant.model();
    const int m = static_cast<int>(reserves.size());
    m_lower.resize(m);
    m_upper.resize(m);
    m_weights.resize(m);
    for (int j = 0; j < m; ++j) {
      const ReserveSpec& r = reserves[j];
      const std::string element = "<reserve actuator=\"" + r.actuator + "\">";
      int index = -1;
      for (size_t i = 0; i < model.actuators().size(); ++i)
        if (model.actuators()[i].name == r.actuator) index = static_cast<int>(i);
      if (index < 0) throw InputError(r.source, element, "actuator = \"" + r.actuator + "\" is not an actuator of the model");
      const Actuator& a = model.actuators()[index];
      if (!actuatorHasControl(a.kind))
        throw InputError(r.source, element, "actuator \"" + r.actuator + "\" is a path spring: it takes no control");
      if (!a.applies_force)
        throw InputError(r.source, element, "actuator \"" + r.actuator + "\" has applies_force = false: it produces no force");
      if (!std::isfinite(a.min_control) || !std::isfinite(a.max_control))
        throw InputError(r.source, element,
                         "actuator \"" + r.actuator + "\" has control bounds [" + detail::formatNumber(a.min_control) + ", " +
                             detail::formatNumber(a.max_control) +
                             "]; a reserve needs finite min_control and max_control in the model (its largest effort)");
      m_index.push_back(index);
      m_lower[j] = a.min_control;
      m_upper[j] = a.max_control;
      m_weights[j] = r.weight;
    }
  }
  int getNumActuators() const override { return static_cast<int>(m_index.size()); }
  const VectorX& getMinimumControls() const override { return m_lower; }
  const VectorX& getMaximumControls() const override { return m_upper; }
  const VectorX& getWeights() const override { return m_weights; }
  void calcControlGains(const Skeleton&, MatrixX& gains) override { m_plant.actuators().calcControlGains(m_index, gains); }
  const std::vector<int>& indices() const { return m_index; }

 private:
  MusculoskeletalPlant& m_plant;
  std::vector<int> m_index;
  VectorX m_lower, m_upper, m_weights;
};

}  // namespace

struct ScenarioController::Impl {
  MusculoskeletalPlant& plant;
  /// The controller's own working state on the plant's skeleton system (Skeleton::newWorkspace):
  /// everything the controller computes (tasks, opspace terms, the posture potential and its
  /// gradient by perturbed states) happens here, never in the plant's working state.
  std::unique_ptr<Skeleton> workspace;
  ControllerSpec spec;
  std::unique_ptr<StiffTendonActuation> actuation;  // posture potentials (the paper's model)
  std::unique_ptr<IncrementalActuation> realisation; // torques to activations
  std::unique_ptr<PlantReserves> reserves;           // actuators beside the muscles (may be null)
  std::unique_ptr<TaskController> controller;
  std::vector<std::shared_ptr<const Task>> tasks;
  std::vector<std::shared_ptr<GoalSequence>> trajectories;
  std::vector<TaskKinematics> kinematics;
  std::vector<ActivationModel> activation_models;
  PosturePotential potential;
  PostureGradient potential_gradient;  // its fast gradient, where it has one
  VectorX q, u, activation, excitation, x_desired, xdot_desired, xddot_desired, error;
  double period = 0;
  double excitation_seconds = 0;  // excitation synthesis

  Impl(const ControllerSpec& s, MusculoskeletalPlant& p) : plant(p), workspace(p.skeleton().newWorkspace()), spec(s) {}

  void setState(double t, const VectorX& y) {
    const PlantLayout& L = plant.layout();
    q = y.segment(L.q_begin(), L.nq);
    u = y.segment(L.u_begin(), L.nu);
    workspace->setTime(t);
    workspace->setState(q, u);
  }

};

std::shared_ptr<const Task> buildTask(const TaskSpec& t, const Skeleton& skeleton) {
  // the task's kind builds it from its attributes (control/task_kinds.h)
  const std::shared_ptr<const Task> task = makeTask(t.kind, TaskAttributes(t.name, t.attributes, t.source), skeleton);
  const int m = task->getDimension();
  for (const auto* gain : {&t.kx, &t.kv})
    if (gain->size() != 1 && static_cast<int>(gain->size()) != m)
      throw InputError(t.source, taskElement(t),
                       std::string(gain == &t.kx ? "kx" : "kv") + " has " + std::to_string(gain->size()) +
                           " numbers; give 1 or " + std::to_string(m) + " (one per task coordinate)");
  for (const TaskSpec::Goal& g : t.goals)
    if (static_cast<int>(g.value.size()) != m)
      throw InputError(g.source, "<target>", "value has " + std::to_string(g.value.size()) +
                                                 " numbers; the task has " + std::to_string(m) + " coordinates");
  return task;
}

ScenarioController::ScenarioController(const ControllerSpec& spec, MusculoskeletalPlant& plant, double start_time,
                                       const VectorX& y0)
    : m_impl(std::make_unique<Impl>(spec, plant)) {
  Impl& im = *m_impl;
  const Model& model = plant.model();
  Skeleton& skeleton = *im.workspace;
  const bool muscles = spec.actuation == ControllerSpec::Actuation::Muscles;
  const bool muscle_potential = spec.posture.potential == PostureSpec::Potential::GravityBounds ||
                                spec.posture.potential == PostureSpec::Potential::GravityEffort;
  if ((muscles || muscle_potential) && model.muscles().empty())
    throw InputError(spec.source, "<controller>",
                     muscles ? "actuation = \"muscles\" but the model has no muscles"
                             : "a muscle-effort posture potential needs muscles; the model has none");
  if (muscles || muscle_potential)
    for (const Muscle& m : model.muscles())
      if (!m.applies_force)
        throw InputError(spec.source, "<controller>",
                         "muscle \"" + m.name + "\" has applies_force = false; the controller's " +
                             (muscles ? "muscle actuation" : "muscle-effort posture potential") +
                             " would count on its force (use actuation=\"torques\" with posture potential "
                             "\"joint_centering\" or \"none\")");
  im.setState(start_time, y0);
  if (muscles || muscle_potential) im.actuation = std::make_unique<StiffTendonActuation>(skeleton);

  TaskControllerOptions options;
  options.mode = muscles ? ActuationMode::Muscles : ActuationMode::IdealTorque;
  options.posture.stiffness = spec.posture.kp;
  options.posture.damping = spec.posture.kd;
  options.posture.inertial_damping = spec.posture.damping == PostureSpec::Damping::Inertial;
  options.posture_gradient_period = spec.posture.gradient_rate > 0 ? 1.0 / spec.posture.gradient_rate : 0.0;
  options.posture_gravity_compensation = true;
  if (muscles) {
    options.effort_weights = VectorX::Ones(static_cast<Eigen::Index>(model.muscles().size()));
    for (const auto& [name, w] : spec.effort_weights) {
      const int m = model.findMuscleIndex(name);
      if (m < 0) throw InputError(spec.source, "<effort_weight muscle=\"" + name + "\">", "muscle = \"" + name + "\" is not a muscle of the model");
      options.effort_weights[m] = w;
    }
  }
  if (muscles) im.realisation = std::make_unique<IncrementalActuation>(plant, *im.actuation);
  if (muscles && !spec.reserves.empty()) im.reserves = std::make_unique<PlantReserves>(plant, spec.reserves);
  im.controller = std::make_unique<TaskController>(skeleton, options, muscles ? im.realisation.get() : nullptr,
                                                   im.reserves.get());

  for (const TaskSpec& t : spec.tasks) {
    const std::shared_ptr<const Task> task = buildTask(t, skeleton);
    const int m = task->getDimension();
    TaskKinematics kin;
    kin.resize(m, plant.layout().nu);
    task->calcKinematics(skeleton, kin);
    auto trajectory = std::make_shared<GoalSequence>(task, kin.x, t.goals);
    im.controller->addTask(task, makeGains(t, m), trajectory, t.priority);
    im.tasks.push_back(task);
    im.trajectories.push_back(trajectory);
    im.kinematics.push_back(kin);
    // columns: coordinates, targets, error
    const std::vector<std::string> names = task->getCoordinateNames();
    // the task's own values are T.actual_<n> (T.<n> could be a station's column)
    for (const std::string& n : names) m_columns.push_back(t.name + ".actual_" + n);
    for (const std::string& n : names) m_columns.push_back(t.name + ".target_" + n);
    m_columns.push_back(t.name + ".error");
  }
  switch (spec.posture.potential) {
    case PostureSpec::Potential::None:
      break;
    case PostureSpec::Potential::GravityBounds: {
      const VectorX weights = jointStrengthWeights(spec.posture, skeleton, *im.actuation);
      im.potential = makeMuscleEffortPotential(skeleton, *im.actuation, MuscleEffortMeasure::JointStrength, weights);
      im.potential_gradient =
          makeMuscleEffortGradient(skeleton, *im.actuation, MuscleEffortMeasure::JointStrength, weights);
      break;
    }
    case PostureSpec::Potential::GravityEffort:
      im.potential = makeMuscleEffortPotential(skeleton, *im.actuation, MuscleEffortMeasure::MuscleEffort);
      im.potential_gradient = makeMuscleEffortGradient(skeleton, *im.actuation, MuscleEffortMeasure::MuscleEffort);
      break;
    case PostureSpec::Potential::JointCentering:
      im.potential = JointCenteringPotential(skeleton, centeringWeights(spec.posture, skeleton)).asPotential();
      break;
  }
  if (im.potential) im.controller->setPosturePotential(im.potential, im.potential_gradient);
  m_columns.push_back("posture.effort");
  m_columns.push_back("control.torque_shortfall");
  if (muscles)
    for (const Muscle& mu : model.muscles()) m_columns.push_back(mu.name + ".desired_activation");
  for (const ReserveSpec& r : spec.reserves) m_columns.push_back(r.actuator + ".desired_control");
  for (const Muscle& mu : model.muscles()) im.activation_models.push_back(ActivationModel::of(mu.parameters));
  im.excitation = VectorX::Zero(static_cast<Eigen::Index>(model.muscles().size()));
  im.period = spec.rate > 0 ? 1.0 / spec.rate : 0.0;
  // torque mode checks the control law alone: the muscles produce no force
  if (!muscles) plant.setMuscleForcesEnabled(false);
  if (spec.rate == 0)
    plant.setTorqueFunction([this](double t, const Skeleton& plant_skeleton, VectorX& torque) {
      // continuous control inside the plant's right-hand side: the controller's workspace
      // follows the plant's state (read, not written)
      Impl& im = *m_impl;
      im.q = plant_skeleton.q();
      im.u = plant_skeleton.u();
      im.workspace->setTime(t);
      im.workspace->setState(im.q, im.u);
      torque = im.controller->compute(t).torque;
    });
}

ScenarioController::~ScenarioController() = default;

std::vector<double> ScenarioController::updateTimes(double start, double end) const {
  std::vector<double> times;
  if (m_impl->spec.rate <= 0) return times;
  for (long k = 1;; ++k) {
    const double t = start + static_cast<double>(k) / m_impl->spec.rate;
    if (t >= end - 1e-12) break;
    times.push_back(t);
  }
  return times;
}

void ScenarioController::update(double t, const VectorX& y) {
  Impl& im = *m_impl;
  if (im.spec.rate == 0) return;  // continuous: inside the right-hand side
  im.plant.evaluate(t, y);  // the muscles' current state, for PlantStateActuation
  im.setState(t, y);
  const ControlOutput& out = [&]() -> const ControlOutput& {
    const PlantPathsCurrent current(im.realisation.get());
    return im.controller->compute(t);
  }();
  if (im.spec.actuation == ControllerSpec::Actuation::Torques) {
    im.plant.setAppliedTorques(out.torque);
    return;
  }
  // excitations that reach the desired activations over one control period
  const PlantLayout& L = im.plant.layout();
  im.activation = y.segment(L.a_begin(), L.num_muscles);
  VectorX desired = out.activations.cwiseMax(0.0).cwiseMin(1.0);
  VectorX current = im.activation.cwiseMax(0.0).cwiseMin(1.0);
  const auto start = std::chrono::steady_clock::now();
  calcExcitations(im.activation_models, current, desired, im.period, im.excitation);
  im.excitation_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  im.plant.setHeldExcitations(im.excitation);
  // reserve actuators act at once (no activation dynamics), held until the next update
  if (im.reserves) im.plant.actuators().setControlOverrides(im.reserves->indices(), out.reserve_controls);
}

VectorX ScenarioController::settleActivations(double t, const VectorX& y0) {
  Impl& im = *m_impl;
  const PlantLayout& L = im.plant.layout();
  VectorX y = y0;
  constexpr int kSettlePasses = 3;  // the incremental actuation anchors at the plant's torque
  for (int pass = 0; pass < kSettlePasses; ++pass) {
    im.plant.evaluate(t, y);
    im.setState(t, y);
    const PlantPathsCurrent current(im.realisation.get());
    const VectorX desired = im.controller->compute(t).activations.cwiseMax(0.0).cwiseMin(1.0);
    y = im.plant.makeInitialState(t, y.segment(L.q_begin(), L.nq), y.segment(L.u_begin(), L.nu), desired);
  }
  return y;
}

const TaskController::Profile& ScenarioController::profile() const { return m_impl->controller->getProfile(); }

double ScenarioController::excitationSeconds() const { return m_impl->excitation_seconds; }

int ScenarioController::findTask(const std::string& name) const {
  const std::vector<TaskSpec>& tasks = m_impl->spec.tasks;
  for (size_t k = 0; k < tasks.size(); ++k)
    if (tasks[k].name == name) return static_cast<int>(k);
  return -1;
}

int ScenarioController::taskDimension(int task) const { return m_impl->tasks.at(static_cast<size_t>(task))->getDimension(); }

void ScenarioController::setTaskGoal(int task, double start, const VectorX& value, double duration) {
  Impl& im = *m_impl;
  const size_t k = static_cast<size_t>(task);
  MYO_DEMAND(k < im.tasks.size(), "task index");
  MYO_DEMAND(value.size() == im.tasks[k]->getDimension(), "goal size");
  im.trajectories[k]->replaceFrom(im.tasks[k], start, value, duration);
}

void ScenarioController::appendOutputs(double t, const VectorX& y, std::vector<double>& out) {
  Impl& im = *m_impl;
  im.setState(t, y);
  for (size_t k = 0; k < im.tasks.size(); ++k) {
    TaskKinematics& kin = im.kinematics[k];
    im.tasks[k]->calcKinematics(*im.workspace, kin);
    im.trajectories[k]->evaluate(t, im.x_desired, im.xdot_desired, im.xddot_desired);
    im.error.resize(kin.x.size());
    im.tasks[k]->calcError(kin.x, im.x_desired, im.error);
    for (int i = 0; i < kin.x.size(); ++i) out.push_back(kin.x[i]);
    for (int i = 0; i < im.x_desired.size(); ++i) out.push_back(im.x_desired[i]);
    out.push_back(im.error.norm());
  }
  out.push_back(im.potential ? im.potential(im.q) : 0.0);
  if (im.spec.rate == 0) im.controller->compute(t);
  const ControlOutput& control = im.controller->getOutput();
  out.push_back(control.torque_shortfall);
  if (im.spec.actuation == ControllerSpec::Actuation::Muscles)
    for (int i = 0; i < control.activations.size(); ++i) out.push_back(control.activations[i]);
  for (int j = 0; j < control.reserve_controls.size(); ++j) out.push_back(control.reserve_controls[j]);
}

}  // namespace myospace
