#pragma once
// myospace sweep: the parts shared by the local runner (sweep_command.cpp: one process or
// a pool of forked workers) and the MPI runner (sweep_mpi.cpp, built when MPI is found).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "model/model.h"
#include "model/scenario.h"
#include "sweep/results.h"
#include "sweep/sweep.h"

namespace myospace::tools {

struct SweepOptions {
  std::string sweep_path;
  std::string output;  ///< the results directory (default: <sweep file without .xml>_results)
  int jobs = 1;
  long shard = 0, shards = 1;
  bool merge = false;
  bool trajectories = false;
  bool quiet = false;
  bool ignore_wrapping = false;
  double progress_interval = 5.0;
};

/// A loaded sweep: the files read, the runner built, the results directory named.
struct SweepSetup {
  sweep::Sweep sweep;
  Scenario scenario;
  std::unique_ptr<Model> model;
  std::unique_ptr<sweep::SweepRunner> runner;
  std::string directory;
  std::string fingerprint;
  long runs = 0;
  bool trajectories = false;
};

/// Reads the sweep file, its scenario and model, and builds the runner; checks the
/// results directory is none of the inputs. @throws InputError.
SweepSetup loadSweep(const SweepOptions& options);

/// The runs of this shard not yet in `done`, in index order.
std::vector<long> pendingRuns(const SweepSetup& setup, const SweepOptions& options,
                              const std::map<long, sweep::JournalEntry>& done);

/// Where run `index`'s trajectory goes ("" when trajectories are not kept).
std::string trajectoryPath(const SweepSetup& setup, long index);

/// Progress lines on stderr (every progress_interval s, and at the end).
class SweepProgress {
 public:
  SweepProgress(const SweepOptions& options, long total);
  void finished(const sweep::RunResult& result);
  void done();

 private:
  const SweepOptions& m_options;
  long m_total, m_done = 0, m_failed = 0;
  double m_start, m_last;
};

/// After the runs: reads the journals and, when every run of the sweep is in them, writes
/// summary.csv, timing.csv and report.html. Prints what it did. Returns the exit status.
int finishSweep(const SweepSetup& setup, const SweepOptions& options);

/// Whether this process was started by mpirun/srun with more than one process, and how many.
int mpiWorldSize();
/// The sweep under MPI (rank 0 hands out runs on request and writes the results).
int runSweepMpi(const SweepOptions& options);

}  // namespace myospace::tools
