#pragma once
/// @file sweep.h
/// Many simulations of one scenario: parameter sweeps and Monte Carlo studies
/// (docs/sweep-format.md). A Sweep is read from a sweep file (readSweepXml) or built in
/// code; it names the base scenario, the parameters to vary (by path, e.g.
/// `muscle[m1_*].max_isometric_force`), the design that gives each run its parameter
/// values (grid, list, one-at-a-time, random sampling, Latin hypercube) and the metrics
/// recorded per run.
///
/// Every run's values are a function of (sweep, run index) only, with a PRNG of its own
/// (splitmix64 seeded from the seed, the run and the parameter), so a sweep gives the same
/// runs whatever the number of processes, shards or the order the runs are done in.
///
/// SweepRunner applies one run's values to in-memory copies of the base model and
/// scenario (no files are written per run), simulates, and reduces the trajectory to the
/// metrics as it streams (no rows are kept). The result is one line of summary.csv.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/error.h"
#include "model/model.h"
#include "model/scenario.h"
#include "sim/simulation.h"

namespace myospace::sweep {

/// How a parameter's run value acts on the quantity its path names.
enum class ParameterMode {
  Set,    ///< quantity = value
  Scale,  ///< quantity = nominal quantity * value
  Add,    ///< quantity = nominal quantity + value
};

/// How runs get their parameter values.
enum class DesignKind {
  Grid,            ///< every combination of the parameters' values (first parameter slowest)
  List,            ///< run i takes the i-th value of every parameter (all lists equally long)
  OneAtATime,      ///< run 0 all at nominal; then each parameter through its values, others at nominal
  Random,          ///< `samples` independent draws from each parameter's distribution
  LatinHypercube,  ///< `samples` draws, one in each of `samples` equal-probability strata per parameter
};

enum class Distribution {
  None,       ///< (value lists)
  Uniform,    ///< a = low, b = high
  Normal,     ///< a = mean, b = standard deviation
  LogNormal,  ///< a = median, b = standard deviation of the logarithm
};

struct ParameterSpec {
  std::string name;  ///< column of summary.csv (default: the path; `each` adds the element's name)
  std::string path;  ///< e.g. muscle[*].max_isometric_force (docs/sweep-format.md)
  ParameterMode mode = ParameterMode::Set;
  std::vector<double> values;  ///< Grid, List, OneAtATime
  Distribution distribution = Distribution::None;
  double a = 0, b = 0;         ///< the distribution's parameters (see Distribution)
  double nominal = 0;          ///< OneAtATime: the value of the runs that do not vary it
  /// The path's selector matches several elements: true gives each its own parameter
  /// (named <element>.<name>, <name> defaulting to the path's last part), false varies
  /// them together (one value for all). Expanded by SweepRunner.
  bool each = false;
  SourceLocation source;
};

enum class MetricKind {
  Final, Initial, Max, Min, Peak, Mean, Rms,  ///< of an output column over the output rows
  RmsTaskError,                               ///< RMS of a task's <task>.error column
  Steps, RhsEvaluations, JacobianEvaluations, NewtonIterations, NewtonConvergenceFailures,
  ErrorTestFailures, Restarts,                ///< integrator counters (sim/simulation.h)
  SimulatedTime,                              ///< end - start reached, s
};

struct MetricSpec {
  std::string name;    ///< column of summary.csv
  MetricKind kind = MetricKind::Final;
  std::string column;  ///< output column (task error: <task>.error)
  SourceLocation source;
};

struct Sweep {
  std::string name;
  std::string scenario_file;  ///< resolved path of the base scenario
  SourceLocation scenario_source;
  /// Overrides of the base scenario's end time and output rate (0: the scenario's), e.g. a
  /// short study of a long scenario.
  double end_time = 0, output_rate = 0;
  DesignKind design = DesignKind::Grid;
  long samples = 0;         ///< Random, LatinHypercube
  std::uint64_t seed = 1;   ///< Random, LatinHypercube
  std::vector<ParameterSpec> parameters;
  std::vector<MetricSpec> metrics;
  bool trajectories = false;  ///< write each run's trajectory (DIR/trajectories/run-NNNNNN.csv)
  SourceLocation source;
};

/// A problem of the sweep itself found while running (a metric naming a column the
/// scenario's outputs lack): every run would have it, so the sweep stops.
class SweepDefinitionError : public InputError {
 public:
  using InputError::InputError;
};

/// Reads a sweep file. @throws InputError "file:line: <element>: ..." for any problem.
Sweep readSweepXml(const std::string& path);
/// Parses sweep XML held in memory; relative paths resolve against `base_directory`.
Sweep parseSweepXml(const std::string& text, const std::string& file_name, const std::string& base_directory);

/// Deterministic PRNG (splitmix64) and the design's values.
std::uint64_t splitmix64(std::uint64_t& state);
/// A uniform number in (0, 1) from the 53 high bits of a hash of (seed, run, stream).
double uniformOpen01(std::uint64_t seed, std::uint64_t run, std::uint64_t stream);
/// The standard normal quantile Phi^-1(p), p in (0, 1), to about 1e-15 relative.
double normalQuantile(double p);

/// The runs of a sweep: their number and each run's parameter values.
class Design {
 public:
  /// Builds the design (Latin hypercube: the strata permutations).
  /// @throws InputError when it has no runs or too many (more than 2^40).
  explicit Design(const Sweep& sweep);
  long runCount() const { return m_runs; }
  /// One value per parameter of run `index` (0 <= index < runCount()).
  std::vector<double> values(long index) const;
  /// OneAtATime: the parameter run `index` varies, -1 for the baseline (run 0) and for
  /// other designs.
  int variedParameter(long index) const;

 private:
  const Sweep* m_sweep;
  long m_runs = 0;
  std::vector<std::vector<std::uint32_t>> m_strata;  ///< LatinHypercube: per parameter
  std::vector<long> m_oat_offsets;                   ///< OneAtATime: first run of each parameter
};

/// One run's outcome: a line of summary.csv (without the newline) and its wall time.
struct RunResult {
  long index = 0;
  bool ok = false;
  std::string row;
  double wall_seconds = 0;
};

/// Applies runs to a base model and scenario and simulates them.
class SweepRunner {
 public:
  /// Resolves every parameter path against the base (a path that matches nothing, an
  /// unknown quantity, a mode the quantity has not) and every metric's column where it can
  /// be known without running.
  /// @throws InputError naming the sweep file's line and the bad path.
  SweepRunner(const Sweep& sweep, const Model& base_model, const Scenario& base_scenario);
  ~SweepRunner();
  SweepRunner(const SweepRunner&) = delete;
  SweepRunner& operator=(const SweepRunner&) = delete;

  const Sweep& sweep() const;
  const Design& design() const;
  /// summary.csv's header: run,status,<parameters>,<metrics>,failure
  std::string header() const;
  /// Text that identifies the runs (parameters, values of every run, metrics, base files'
  /// contents): results in a directory are reused only when it matches.
  std::string fingerprint() const;

  /// Checks every metric's column against the base scenario's outputs, from its initial
  /// state (no integration step): a sweep whose metric names a missing column fails before
  /// it writes anything. Does nothing when the base's initial state cannot be built (the
  /// runs then say why).
  /// @throws SweepDefinitionError naming the metric's line.
  void checkMetricColumns() const;

  /// The model and scenario of run `index`: a copy of the base with the run's values.
  /// @throws InputError when a value is out of the model's or scenario's ranges (the run
  ///   then fails with that reason).
  void buildRun(long index, Model& model, Scenario& scenario) const;

  /// Runs `index`. A run that cannot be built (a value out of range), whose initial state
  /// fails or whose integration stops early is recorded as failed with its reason; its
  /// metrics are empty. `trajectory_file` non-empty: the trajectory is written there too.
  /// `progress` is called after each output row (e.g. to serve MPI requests).
  /// @throws InputError for a problem of the sweep itself (a metric naming a column the
  ///   outputs lack), which every run would have.
  RunResult run(long index, const std::string& trajectory_file = "",
                const std::function<void()>& progress = nullptr) const;
  /// The summary.csv line of run `index`: status ok (with `metrics`, one per metric),
  /// invalid or failed (with the reason), as run() makes it; for a run that ended outside
  /// run() (its worker process died).
  std::string row(long index, const std::string& status, const std::vector<double>& metrics,
                  const std::string& failure) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// "%.17g" trimmed: the round-trip text of a number, as summary.csv writes it.
std::string formatValue(double value);
/// A CSV field: quoted (with "" for ") when it holds a comma, a quote or a space.
std::string csvField(const std::string& text);

}  // namespace myospace::sweep
