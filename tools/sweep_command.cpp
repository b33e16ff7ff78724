// myospace sweep SWEEP.xml [-o DIR] [--jobs N] [--shard I/N] [--merge]: many simulations
// of one scenario (docs/sweep-format.md). Runs go to a journal as they finish (resume);
// when every run is done, DIR/summary.csv, timing.csv and report.html are written.
// Local parallelism is a pool of forked worker processes, each with its own copy of the
// loaded model (fork copies it; nothing of Simbody is shared between two runs); under
// mpirun the MPI runner (sweep_mpi.cpp) hands out runs instead.

#include "tools/sweep_command.h"

#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include "common/atomic_file.h"
#include "common/error.h"
#include "io/scenario_xml.h"
#include "tools/commands.h"
#include "tools/model_loading.h"
#include "tools/output_guard.h"
#include "tools/sweep_report.h"

namespace myospace::tools {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void parseShard(const std::string& text, SweepOptions& o) {
  const size_t slash = text.find('/');
  char* end1 = nullptr;
  char* end2 = nullptr;
  const long i = slash == std::string::npos ? -1 : std::strtol(text.c_str(), &end1, 10);
  const long n = slash == std::string::npos ? -1 : std::strtol(text.c_str() + slash + 1, &end2, 10);
  if (slash == std::string::npos || end1 != text.c_str() + slash || *end2 != '\0' || slash == 0 ||
      slash + 1 == text.size() || n < 1 || i < 0 || i >= n)
    throw InputError("--shard = \"" + text + "\": give I/N with 0 <= I < N (e.g. 3/16, as $SLURM_ARRAY_TASK_ID/" +
                     "$SLURM_ARRAY_TASK_COUNT)");
  o.shard = i;
  o.shards = n;
}

bool readFull(int fd, void* data, size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

bool writeFull(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

// worker -> parent: one byte 'R' (result: "index\twall\trow") or 'E' (sweep error), a
// 4-byte length, the text
bool sendMessage(int fd, char type, const std::string& text) {
  const std::uint32_t n = static_cast<std::uint32_t>(text.size());
  return writeFull(fd, &type, 1) && writeFull(fd, &n, 4) && writeFull(fd, text.data(), text.size());
}

[[noreturn]] void workerMain(const SweepSetup& setup, int tasks, int results, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the parent killed outright takes its workers along
  if (::getppid() != parent) ::_exit(0);
  for (;;) {
    std::int64_t index = -1;
    if (!readFull(tasks, &index, sizeof index) || index < 0) ::_exit(0);
    bool ok;
    try {
      const sweep::RunResult r = setup.runner->run(static_cast<long>(index), trajectoryPath(setup, static_cast<long>(index)));
      char wall[32];
      std::snprintf(wall, sizeof wall, "%.9g", r.wall_seconds);
      ok = sendMessage(results, 'R', std::to_string(r.index) + "\t" + wall + "\t" + r.row);
    } catch (const std::exception& e) {
      ok = sendMessage(results, 'E', e.what());
    }
    if (!ok) ::_exit(1);
  }
}

struct Worker {
  pid_t pid = -1;
  int tasks = -1, results = -1;
  long current = -1;
  std::string buffer;
};

// A pool of forked workers handing each a run at a time (dynamic: a slow run holds up
// only its worker). Results are appended by this process only.
class WorkerPool {
 public:
  WorkerPool(const SweepSetup& setup, int jobs) : m_setup(setup), m_jobs(jobs) { ::signal(SIGPIPE, SIG_IGN); }
  ~WorkerPool() {
    for (Worker& w : m_workers) stop(w, true);
  }

  void run(const std::vector<long>& todo, sweep::ResultJournal& journal, SweepProgress& progress) {
    size_t next = 0;
    const int n = static_cast<int>(std::min<size_t>(static_cast<size_t>(m_jobs), todo.size()));
    for (int i = 0; i < n; ++i) m_workers.push_back(spawn());
    std::vector<long> retry;  // runs whose worker died once: run again
    std::map<long, int> deaths;
    auto more = [&] { return (next < todo.size() || !retry.empty()) && m_error.empty(); };
    auto assign = [&](Worker& w) {
      if (more()) {
        const std::int64_t index = retry.empty() ? todo[next] : retry.back();
        if (writeFull(w.tasks, &index, sizeof index)) {
          w.current = static_cast<long>(index);
          if (retry.empty()) ++next;
          else retry.pop_back();
          return;
        }
      }
      stop(w, false);
    };
    for (Worker& w : m_workers) assign(w);
    for (;;) {
      std::vector<pollfd> fds;
      std::vector<size_t> which;
      for (size_t i = 0; i < m_workers.size(); ++i)
        if (m_workers[i].results >= 0) {
          fds.push_back({m_workers[i].results, POLLIN, 0});
          which.push_back(i);
        }
      if (fds.empty()) break;
      if (::poll(fds.data(), fds.size(), -1) < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
      }
      for (size_t k = 0; k < fds.size(); ++k) {
        if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        Worker& w = m_workers[which[k]];
        char chunk[1 << 16];
        const ssize_t got = ::read(w.results, chunk, sizeof chunk);
        if (got < 0 && errno == EINTR) continue;
        if (got > 0) {
          w.buffer.append(chunk, static_cast<size_t>(got));
          while (w.buffer.size() >= 5) {
            std::uint32_t len;
            std::memcpy(&len, w.buffer.data() + 1, 4);
            if (w.buffer.size() < 5 + len) break;
            const char type = w.buffer[0];
            const std::string text = w.buffer.substr(5, len);
            w.buffer.erase(0, 5 + len);
            if (type == 'R') {
              record(parseResult(text), journal, progress);
            } else if (m_error.empty()) {
              m_error = text;
            }
            w.current = -1;
            assign(w);
          }
          continue;
        }
        // end of file: the worker is gone
        const long lost = w.current;
        const std::string why = reap(w);
        if (lost >= 0) {
          // killed from outside (or out of memory): the run gets a second worker; a run
          // that takes its worker down twice is recorded as failed
          if (deaths[lost]++ == 0) {
            std::fprintf(stderr, "myospace: the worker process running run %ld %s; running it again\n", lost, why.c_str());
            retry.push_back(lost);
          } else {
            sweep::RunResult r;
            r.index = lost;
            r.row = m_setup.runner->row(lost, "failed", {}, "the worker process running this run " + why + " (twice)");
            record(r, journal, progress);
          }
          if (more()) {
            w = spawn();
            assign(w);
          }
        }
      }
    }
    if (!m_error.empty()) throw InputError(m_error);
  }

 private:
  Worker spawn() {
    int to[2], from[2];
    if (::pipe2(to, O_CLOEXEC) != 0 || ::pipe2(from, O_CLOEXEC) != 0)
      throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    std::fflush(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(to[1]);
      ::close(from[0]);
      for (Worker& w : m_workers) {  // the other workers' pipes
        if (w.tasks >= 0) ::close(w.tasks);
        if (w.results >= 0) ::close(w.results);
      }
      workerMain(m_setup, to[0], from[1], parent);
    }
    ::close(to[0]);
    ::close(from[1]);
    Worker w;
    w.pid = pid;
    w.tasks = to[1];
    w.results = from[0];
    return w;
  }
  // no more work: closing its task pipe ends the worker (kill: at once)
  void stop(Worker& w, bool kill) {
    if (w.tasks >= 0) ::close(w.tasks), w.tasks = -1;
    if (kill && w.pid > 0) {
      ::kill(w.pid, SIGKILL);
      reap(w);
    }
  }
  std::string reap(Worker& w) {
    if (w.tasks >= 0) ::close(w.tasks), w.tasks = -1;
    if (w.results >= 0) ::close(w.results), w.results = -1;
    int status = 0;
    std::string why = "ended";
    if (w.pid > 0 && ::waitpid(w.pid, &status, 0) == w.pid) {
      if (WIFSIGNALED(status))
        why = "died of signal " + std::to_string(WTERMSIG(status)) + " (" + ::strsignal(WTERMSIG(status)) + ")";
      else if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
        why = "exited with status " + std::to_string(WEXITSTATUS(status));
    }
    w.pid = -1;
    return why;
  }
  static sweep::RunResult parseResult(const std::string& text) {
    sweep::RunResult r;
    const size_t t1 = text.find('\t'), t2 = text.find('\t', t1 + 1);
    r.index = std::strtol(text.c_str(), nullptr, 10);
    r.wall_seconds = std::strtod(text.c_str() + t1 + 1, nullptr);
    r.row = text.substr(t2 + 1);
    r.ok = r.row.compare(r.row.find(',') + 1, 3, "ok,") == 0;
    return r;
  }
  void record(const sweep::RunResult& r, sweep::ResultJournal& journal, SweepProgress& progress) {
    journal.append(r);
    progress.finished(r);
  }

  const SweepSetup& m_setup;
  int m_jobs;
  std::vector<Worker> m_workers;
  std::string m_error;
};

std::string defaultDirectory(const std::string& sweep_path) {
  std::string stem = sweep_path;
  if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".xml") == 0) stem.resize(stem.size() - 4);
  return stem + "_results";
}

int runSweep(const SweepOptions& options) {
  if (mpiWorldSize() > 1) return runSweepMpi(options);
  SweepSetup setup = loadSweep(options);
  if (options.merge) return finishSweep(setup, options);
  sweep::ResultJournal journal(setup.directory, sweep::journalName(options.shard, options.shards), setup.fingerprint,
                               setup.runs);
  const auto done = sweep::readJournals(setup.directory, setup.fingerprint, setup.runs);
  const std::vector<long> todo = pendingRuns(setup, options, done);
  if (!options.quiet) {
    std::string shard = options.shards > 1 ? " (shard " + std::to_string(options.shard) + "/" + std::to_string(options.shards) + ")" : "";
    std::fprintf(stderr, "myospace: sweep %s: %ld runs%s; %zu done before, %zu to run with %d job%s\n",
                 setup.sweep.name.c_str(), setup.runs, shard.c_str(), done.size(), todo.size(), options.jobs,
                 options.jobs == 1 ? "" : "s");
  }
  SweepProgress progress(options, static_cast<long>(todo.size()));
  if (options.jobs <= 1 || todo.size() <= 1) {
    for (long index : todo) {
      const sweep::RunResult r = setup.runner->run(index, trajectoryPath(setup, index));
      journal.append(r);
      progress.finished(r);
    }
  } else {
    WorkerPool pool(setup, options.jobs);
    pool.run(todo, journal, progress);
  }
  progress.done();
  return finishSweep(setup, options);
}

}  // namespace

SweepSetup loadSweep(const SweepOptions& options) {
  SweepSetup s;
  s.sweep = sweep::readSweepXml(options.sweep_path);
  s.scenario = readScenarioXml(s.sweep.scenario_file);
  s.model = std::make_unique<Model>(loadScenarioModel(s.scenario, options.ignore_wrapping));
  s.runner = std::make_unique<sweep::SweepRunner>(s.sweep, *s.model, s.scenario);
  s.runner->checkMetricColumns();
  s.directory = options.output.empty() ? defaultDirectory(options.sweep_path) : options.output;
  std::vector<std::string> inputs = scenarioInputs(s.sweep.scenario_file, s.scenario);
  inputs.push_back(options.sweep_path);
  refuseOutputOntoInputs(s.directory, inputs, "-o");
  s.fingerprint = s.runner->fingerprint();
  s.runs = s.runner->design().runCount();
  s.trajectories = options.trajectories || s.sweep.trajectories;
  if (s.trajectories) {
    std::error_code ec;
    std::filesystem::create_directories(s.directory + "/trajectories", ec);
    if (ec) throw InputError(s.directory + "/trajectories: cannot create: " + ec.message());
  }
  return s;
}

std::vector<long> pendingRuns(const SweepSetup& setup, const SweepOptions& options,
                              const std::map<long, sweep::JournalEntry>& done) {
  std::vector<long> todo;
  for (long i = options.shard; i < setup.runs; i += options.shards)
    if (!done.count(i)) todo.push_back(i);
  return todo;
}

std::string trajectoryPath(const SweepSetup& setup, long index) {
  if (!setup.trajectories) return "";
  char name[40];
  std::snprintf(name, sizeof name, "/trajectories/run-%06ld.csv", index);
  return setup.directory + name;
}

SweepProgress::SweepProgress(const SweepOptions& options, long total)
    : m_options(options), m_total(total), m_start(now()), m_last(now()) {}

void SweepProgress::finished(const sweep::RunResult& result) {
  ++m_done;
  if (!result.ok) ++m_failed;
  const double t = now();
  if (m_options.quiet || (t - m_last < m_options.progress_interval && m_done < m_total)) return;
  m_last = t;
  const double rate = m_done / std::max(t - m_start, 1e-9) * 60;
  std::fprintf(stderr, "myospace: %ld / %ld runs (%ld not ok), %.3g runs/min, ~%.0f s left\n", m_done, m_total, m_failed,
               rate, (m_total - m_done) / rate * 60);
}

void SweepProgress::done() {
  if (m_options.quiet || m_done == 0) return;
  const double t = now() - m_start;
  std::fprintf(stderr, "myospace: ran %ld runs in %.1f s (%.3g runs/min)\n", m_done, t, m_done / std::max(t, 1e-9) * 60);
}

int finishSweep(const SweepSetup& setup, const SweepOptions& options) {
  const auto entries = sweep::readJournals(setup.directory, setup.fingerprint, setup.runs);
  if (static_cast<long>(entries.size()) < setup.runs) {
    std::string missing;
    long shown = 0;
    for (long i = 0; i < setup.runs && shown < 8; ++i)
      if (!entries.count(i)) missing += (shown++ ? ", " : "") + std::to_string(i);
    if (static_cast<long>(entries.size()) + shown < setup.runs) missing += ", ...";
    const std::string state = setup.directory + " holds " + std::to_string(entries.size()) + " of the sweep's " +
                              std::to_string(setup.runs) + " runs (missing: " + missing + ")";
    if (options.merge) throw InputError(state + ": run the missing shards (or the sweep without --shard), then merge");
    if (!options.quiet)
      std::fprintf(stderr, "myospace: %s; when every shard is done: myospace sweep %s -o %s --merge\n", state.c_str(),
                   options.sweep_path.c_str(), setup.directory.c_str());
    return 0;
  }
  sweep::writeSummary(setup.directory, *setup.runner, entries);
  writeFileAtomically(setup.directory + "/report.html", renderSweepReport(*setup.runner, entries));
  if (!options.quiet) {
    long ok = 0;
    for (const auto& [i, e] : entries) ok += e.row.compare(e.row.find(',') + 1, 3, "ok,") == 0;
    std::fprintf(stderr, "myospace: wrote %s/summary.csv (%ld runs: %ld ok, %ld not), timing.csv, report.html\n",
                 setup.directory.c_str(), setup.runs, ok, setup.runs - ok);
  }
  return 0;
}

int mpiWorldSize() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}) {
    if (const char* s = std::getenv(v)) {
      const int n = std::atoi(s);
      if (n > 0) return n;
    }
  }
  return 1;
}

#ifndef MYOSPACE_HAVE_MPI
int runSweepMpi(const SweepOptions&) {
  throw InputError("started by mpirun with " + std::to_string(mpiWorldSize()) +
                   " processes, but this myospace was built without MPI (install libopenmpi-dev and rebuild)");
}
#endif

void registerSweepCommand(CLI::App& app, std::function<int()>& action) {
  auto options = std::make_shared<SweepOptions>();
  auto shard = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run many simulations of one scenario (docs/sweep-format.md): parameter sweeps and Monte Carlo "
               "studies, on local cores (--jobs), under mpirun, or as Slurm array shards (--shard, --merge).");
  cmd->add_option("sweep", options->sweep_path, "Sweep file (.xml)")->required();
  cmd->add_option("-o,--output", options->output,
                  "Results directory (default: <sweep file without .xml>_results): journal, summary.csv, "
                  "timing.csv, report.html; a sweep resumes from what it holds");
  cmd->add_option("-j,--jobs", options->jobs,
                  "Worker processes on this machine (default 1; 0: one per core; under mpirun give -n instead)")
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--shard", *shard, "Run only the runs with index % N == I (I/N, e.g. $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)");
  cmd->add_flag("--merge", options->merge,
                "Run nothing: join the shards' journals in the directory into summary.csv, timing.csv and "
                "report.html (an error when a run is missing)");
  cmd->add_flag("--trajectories", options->trajectories, "Write each run's trajectory (DIR/trajectories/run-NNNNNN.csv)");
  cmd->add_flag("-q,--quiet", options->quiet, "No progress lines");
  cmd->add_option("--progress-interval", options->progress_interval, "Seconds between progress lines (default 5)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--ignore-wrapping", options->ignore_wrapping, "Drop the model's wrap objects (warned), as run does");
  cmd->callback([&action, options, shard] {
    action = [options, shard] {
      if (!shard->empty()) parseShard(*shard, *options);
      if (options->jobs == 0) options->jobs = static_cast<int>(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
      if (options->merge && options->shards > 1) throw InputError("--merge joins every shard: give it without --shard");
      return runSweep(*options);
    };
  });
}

}  // namespace myospace::tools
