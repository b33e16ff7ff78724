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
  Signal fx, fy, fz;             ///< N, in ground
  double start = 0, end = 1e300; ///< s
  SourceLocation source;
};

/// Integrator settings (CVODE BDF/Newton).
struct IntegratorSettings {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-6;  ///< scaled per state by its typical size
  double max_step = 0.01;            ///< s (0 = unlimited)
  std::string jacobian = "grouped";  ///< "grouped" (structured FD) or "dense" (CVODE DQ)
};

/// Output selection. Empty lists mean "all".
struct OutputSettings {
  std::string file;             ///< resolved path; empty: <scenario>.csv next to the scenario
  std::string format = "csv";   ///< csv | sto
  double rate = 100;            ///< Hz
  bool coordinates = true;      ///< <coord>.q and <coord>.u
  bool muscles = true;          ///< excitation, activation, fiber_length, tendon_force
  bool stations = true;         ///< <station>.x/.y/.z
};

struct Scenario {
  std::string name;
  std::string model_file;     ///< resolved path to the model (.xml, .osim or SIMM .jnt)
  std::string model_muscle_file;  ///< SIMM .msl next to a .jnt model (resolved), optional
  bool model_lenient = false;           ///< convert with unrepresentable parts left out (warned)
  bool model_ignore_wrapping = false;   ///< drop wrapping (warned); simulation does not wrap yet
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
  std::vector<ExternalForce> forces;
  SourceLocation source;
};

}  // namespace myospace
