#pragma once
/// @file scenario.h
/// What to simulate and how: the model reference, the time span, the integrator, the
/// initial state, the inputs (feed-forward excitations, external forces) and the outputs.
/// Plain data; readers fill it (lib/io/scenario_xml.h) or C++ code builds it directly.
/// Units: SI, radians; times in s; forces in N in the ground frame.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/math.h"

namespace myospace {

/// A scalar signal of time: an excitation, or one component of a force.
struct Signal {
  enum class Kind {
    Constant,         ///< value
    Step,             ///< before for t < time, after for t >= time
    PiecewiseLinear,  ///< linear through (times, values), held beyond the ends
    Sine,             ///< offset + amplitude sin(2 pi frequency t + phase)
    Table,            ///< a column of a CSV or .sto table, linear between rows, held beyond
  };
  Kind kind = Kind::Constant;
  double value = 0;                    ///< Constant
  double time = 0, before = 0, after = 0;  ///< Step
  std::vector<double> times, values;   ///< PiecewiseLinear, and Table once loaded
  double offset = 0, amplitude = 0, frequency = 0, phase = 0;  ///< Sine (Hz, rad)
  std::string table_file, table_column;  ///< Table (file resolved to an absolute path)
  SourceLocation source;
  std::string element;  ///< the XML tag it was read from (for messages), e.g. "step"

  static Signal constant(double v) {
    Signal s;
    s.value = v;
    return s;
  }
  /// Value at time t.
  double calcValue(double t) const;
  /// Times at which the signal is not smooth (steps, corners): integration boundaries.
  std::vector<double> breakpoints() const;
};

/// A force (N, ground frame) applied at a point of a body during [start, end).
struct ExternalForce {
  std::string name;
  std::string body;              ///< model body name (or the body of `station`)
  std::string station;           ///< optional: apply at this station instead of `point`
  Vec3 point = Vec3::Zero();     ///< m, in the body frame
  /// N, in ground: each evaluated at every time t of [start, end). The XML reader gives
  /// constants. Only start and end are integration boundaries, not the signals' own
  /// steps or corners (Signal::breakpoints()).
  Signal fx, fy, fz;
  double start = 0, end = 1e300; ///< s
  SourceLocation source;
};

/// A coordinate driven as a function of time: q(t) = offset + amplitude sin(2 pi
/// frequency t + phase) (rad or m, Hz, rad), enforced by a constraint (the rest of the
/// model responds to it). amplitude 0 holds the coordinate at offset.
struct PrescribedMotion {
  std::string coordinate;
  double offset = 0, amplitude = 0, frequency = 0, phase = 0;
  SourceLocation source;
};

/// Integrator settings (CVODE BDF/Newton).
struct IntegratorSettings {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-6;  ///< scaled per state by its typical size
  double max_step = 0.01;            ///< s (0 = unlimited)
  std::string jacobian = "grouped";  ///< "grouped" (structured FD) or "dense" (CVODE DQ)
  /// At the restarts of a controlled run (one per control update), start from the last
  /// Jacobian instead of a new one (CvodeSettings::reuse_jacobian_across_restarts).
  bool reuse_jacobian = true;
  long max_steps = 100000;           ///< most internal steps between two outputs or boundaries
  /// "bdf": CVODE's variable-order BDF (sim/cvode_integrator.h); "ros2": the linearly
  /// implicit Rosenbrock-W method of order 2 (sim/rosenbrock_integrator.h), whose steps a
  /// control update does not interrupt.
  std::string method = "bdf";
};

/// What is wrong with the integrator's method and Jacobian as a pair (an unknown method;
/// ROS2 with CVODE's own dense Jacobian), as the message after the element's name, or an
/// empty string. The scenario reader and Simulation both ask it.
std::string checkIntegratorMethod(const IntegratorSettings& settings);

/// Output selection. Empty lists mean "all".
struct OutputSettings {
  std::string file;             ///< resolved path; empty: <scenario>.csv next to the scenario
  std::string format = "csv";   ///< csv | sto
  double rate = 100;            ///< Hz
  bool coordinates = true;      ///< <coord>.q and <coord>.u
  bool muscles = true;          ///< excitation, activation, fiber_length, tendon_force
  bool stations = true;         ///< <station>.x/.y/.z
  bool actuators = true;        ///< <actuator>.control (not for path springs), <actuator>.force
};

/// One task of the operational-space controller (paper Sect. 4-5). Its kind (a word:
/// station, orientation, center_of_mass, coordinate, or one registered through
/// control/task_kinds.h) reads its own attributes, kept here as written; the controller
/// checks them against the kind and the model when the simulation is built.
struct TaskSpec {
  /// One goal: reach `value` (task coordinates) by a minimum-jerk move that starts at
  /// `start` (s) from wherever the previous goal left off and lasts `duration` (s; 0 = a
  /// step change of the target at `start`).
  struct Goal {
    std::vector<double> value;
    double start = 0, duration = 0;
    SourceLocation source;
  };
  std::string name;
  std::string kind = "station";
  /// The kind's own attributes (e.g. station, body, point, axes, coordinate), as written.
  std::map<std::string, std::string> attributes;
  int priority = 0;              ///< 0 is the highest; equal priorities are stacked (Eq 20-27)
  /// K_x (1/s^2) and K_v (1/s) of Eq 30: one number (scalar gain) or one per task coordinate.
  std::vector<double> kx{100.0}, kv{20.0};
  std::vector<Goal> goals;       ///< sequential via-targets; empty: hold the initial value
  SourceLocation source;
};

/// The posture servo in the task's null space: Gamma_p = -K_p grad U_p - K_d qdot (Eq 35, 39).
struct PostureSpec {
  enum class Potential {
    None,            ///< Gamma_p = -K_d qdot only
    GravityBounds,   ///< Eq 32: sum_i w_i (g_i / Gamma_B,i)^2
    GravityEffort,   ///< Eq 33: g^T (K_Gamma K_Gamma^T)^-1 g
    JointCentering,  ///< sum_i w_i ((q_i - mid_i) / half-range_i)^2
  };
  Potential potential = Potential::GravityEffort;
  double kp = 0.3, kd = 3.0;
  /// Joint: Gamma_p's damping is -kd qdot (Eq 39; kd in N m s/rad). Inertial: -kd A qdot
  /// (kd in 1/s), the same damping rate on every dof (control/posture.h PostureGains).
  enum class Damping { Joint, Inertial } damping = Damping::Joint;
  /// How often grad U_p is recomputed, Hz (0: at every control update); held in between
  /// (TaskControllerOptions::posture_gradient_period).
  double gradient_rate = 0;
  /// w_i >= 0 by coordinate, default 1: of Eq 32 (the coordinate's generalized speed; it
  /// must be one the muscles act on) or of joint centering. Eq 33 and None have none.
  std::map<std::string, double> weights;
  std::map<std::string, SourceLocation> weight_sources;  ///< where each weight was given
  SourceLocation source;
};

/// The task-level controller (paper Fig 6). Empty `tasks` and enabled == false: feed-forward.
/// An actuator of the model (model/actuator.h) the controller uses beside the muscles: a
/// reserve actuator, as in OpenSim's CMC. Its control is an unknown of the activation solve
/// with effort weight w (w c^2 beside the muscles' w_i a_i^2) within its min_control,
/// max_control (finite).
struct ReserveSpec {
  std::string actuator;
  double weight = 1;
  SourceLocation source;
};

struct ControllerSpec {
  bool enabled = false;
  enum class Actuation { Muscles, Torques } actuation = Actuation::Muscles;
  /// Control updates per second (zero-order hold between updates, each update an
  /// integration boundary). 0: continuous, inside the right-hand side (torques only).
  double rate = 1000;
  /// Start with the muscles at the activations the controller asks for at the start time
  /// (its activation solve, three passes with the fibres in equilibrium at each), instead of
  /// the scenario's initial activations: a posture the muscles must hold (standing) does
  /// not sag while the activations rise. Muscle actuation only.
  bool settle = false;
  std::vector<TaskSpec> tasks;
  PostureSpec posture;
  /// Effort weights w_i of the activation solve (sum w_i a_i^2), by muscle; default 1.
  std::map<std::string, double> effort_weights;
  std::vector<ReserveSpec> reserves;  ///< muscle actuation only
  SourceLocation source;
};

struct Scenario {
  std::string name;
  std::string model_file;     ///< resolved path to the model (.xml, .osim or SIMM .jnt)
  std::string model_muscle_file;  ///< SIMM .msl next to a .jnt model (resolved), optional
  bool model_lenient = false;           ///< convert with unrepresentable parts left out (warned)
  bool model_ignore_wrapping = false;   ///< drop wrapping (warned): straight paths
  SourceLocation model_source;  ///< where the scenario names the model
  double start_time = 0, end_time = 1;
  IntegratorSettings integrator;
  OutputSettings output;
  /// Initial coordinate values/speeds by name (others: model defaults).
  std::map<std::string, double> initial_values, initial_speeds;
  /// Initial activations by muscle (others: the excitation at start_time).
  std::map<std::string, double> initial_activations;
  /// Where each initial value was given (by coordinate or muscle name), for messages.
  std::map<std::string, SourceLocation> initial_sources;
  /// Feed-forward excitations by muscle; muscles not listed use default_excitation.
  std::map<std::string, Signal> excitations;
  Signal default_excitation = Signal::constant(0.0);
  /// Controls by actuator (model/actuator.h; any finite value); actuators not listed get 0
  /// (OpenSim's control without a controller). Path springs take none.
  std::map<std::string, Signal> controls;
  std::vector<ExternalForce> forces;
  std::vector<PrescribedMotion> prescribed_motions;
  ControllerSpec controller;
  SourceLocation source;
};

}  // namespace myospace
