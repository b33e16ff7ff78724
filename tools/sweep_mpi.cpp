// myospace sweep under MPI (mpirun -n K myospace sweep ...): every rank loads the sweep;
// rank 0 owns the results directory and hands out run indices on request (dynamic: a
// slow run holds up only its rank); the other ranks run them and send back the result
// lines, which rank 0 appends to the journal. Rank 0 runs simulations too and answers
// requests between output rows (from the run's progress callback), so K ranks keep K
// cores busy. Waiting is done by polling with short sleeps, not in blocking MPI calls
// (Open MPI spins in those, which would take a core from the simulations).

#include <mpi.h>

#include <time.h>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <stdexcept>

#include "common/error.h"
#include "tools/sweep_command.h"

namespace myospace::tools {
namespace {

enum Tag : int { kRequest = 1, kResult = 2, kError = 3, kWork = 4 };

void nap() {
  const timespec t{0, 200000};  // 0.2 ms
  ::nanosleep(&t, nullptr);
}

void wait(MPI_Request& request) {
  int done = 0;
  for (;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    nap();
  }
}

// every rank reaches it, none spinning
void quietBarrier() {
  MPI_Request r;
  MPI_Ibarrier(MPI_COMM_WORLD, &r);
  wait(r);
}

// rank 0's status broadcast to all, none spinning
int shareStatus(int status) {
  MPI_Request r;
  MPI_Ibcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
  wait(r);
  return status;
}

int exitStatusOf(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e)) return 2;
  if (dynamic_cast<const SimulationError*>(&e)) return 3;
  return 4;
}

void report(const std::exception& e) {
  const int s = exitStatusOf(e);
  std::fprintf(stderr, "myospace: %s%s\n", s == 2 ? "error: " : s == 3 ? "simulation failed: " : "failed: ", e.what());
}

std::string resultMessage(const sweep::RunResult& r) {
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.9g", r.wall_seconds);
  return std::to_string(r.index) + "\t" + wall + "\t" + r.row;
}

sweep::RunResult parseResultMessage(const std::string& text) {
  sweep::RunResult r;
  const size_t t1 = text.find('\t'), t2 = text.find('\t', t1 + 1);
  r.index = std::strtol(text.c_str(), nullptr, 10);
  r.wall_seconds = std::strtod(text.c_str() + t1 + 1, nullptr);
  r.row = text.substr(t2 + 1);
  r.ok = r.row.compare(r.row.find(',') + 1, 3, "ok,") == 0;
  return r;
}

void sendText(const std::string& text, int tag) {
  MPI_Request r;
  MPI_Isend(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD, &r);
  wait(r);
}

// The coordinator: a queue of run indices, answers to requests, the journal.
class Coordinator {
 public:
  Coordinator(const SweepSetup& setup, std::vector<long> todo, sweep::ResultJournal& journal, SweepProgress& progress,
              int size)
      : m_setup(setup), m_todo(todo.begin(), todo.end()), m_journal(journal), m_progress(progress), m_workers(size - 1) {}

  // Answers every message waiting; never blocks for long.
  void serve() {
    for (;;) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) return;
      int count = 0;
      MPI_Get_count(&st, MPI_CHAR, &count);
      std::string text(static_cast<size_t>(count), '\0');
      MPI_Recv(text.data(), count, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (st.MPI_TAG == kResult) {
        record(parseResultMessage(text));
      } else if (st.MPI_TAG == kError && m_error.empty()) {
        m_error = text;
      }
      // every message asks for the next run
      const std::int64_t next = take();
      MPI_Send(&next, 1, MPI_INT64_T, st.MPI_SOURCE, kWork, MPI_COMM_WORLD);
      if (next < 0) --m_workers;
    }
  }
  std::int64_t take() {
    if (m_todo.empty() || !m_error.empty()) return -1;
    const long i = m_todo.front();
    m_todo.pop_front();
    return i;
  }
  void record(const sweep::RunResult& r) {
    m_journal.append(r);
    m_progress.finished(r);
  }
  bool workersActive() const { return m_workers > 0; }
  const std::string& error() const { return m_error; }
  void setError(const std::string& e) {
    if (m_error.empty()) m_error = e;
  }

 private:
  const SweepSetup& m_setup;
  std::deque<long> m_todo;
  sweep::ResultJournal& m_journal;
  SweepProgress& m_progress;
  int m_workers;
  std::string m_error;
};

int coordinate(const SweepOptions& options, SweepSetup& setup, int size) {
  // the results directory: only rank 0 touches it
  std::unique_ptr<sweep::ResultJournal> journal;
  std::vector<long> todo;
  std::map<long, sweep::JournalEntry> done;
  int status = 0;
  try {
    if (!options.merge) {
      journal = std::make_unique<sweep::ResultJournal>(setup.directory, sweep::journalName(options.shard, options.shards),
                                                       setup.fingerprint, setup.runs);
      done = sweep::readJournals(setup.directory, setup.fingerprint, setup.runs);
      todo = pendingRuns(setup, options, done);
    }
  } catch (const std::exception& e) {
    report(e);
    status = exitStatusOf(e);
  }
  if (shareStatus(status) != 0) return status;
  if (options.merge) {
    try {
      status = finishSweep(setup, options);
    } catch (const std::exception& e) {
      report(e);
      status = exitStatusOf(e);
    }
    return shareStatus(status);
  }
  if (!options.quiet)
    std::fprintf(stderr, "myospace: sweep %s: %ld runs; %zu done before, %zu to run on %d MPI processes\n",
                 setup.sweep.name.c_str(), setup.runs, done.size(), todo.size(), size);
  SweepProgress progress(options, static_cast<long>(todo.size()));
  Coordinator c(setup, todo, *journal, progress, size);
  try {
    for (;;) {
      c.serve();
      const std::int64_t index = c.take();
      if (index < 0) break;
      c.record(setup.runner->run(static_cast<long>(index), trajectoryPath(setup, static_cast<long>(index)),
                                 [&c] { c.serve(); }));
    }
  } catch (const std::exception& e) {
    c.setError(e.what());
  }
  while (c.workersActive()) {
    c.serve();
    nap();
  }
  progress.done();
  if (!c.error().empty()) {
    std::fprintf(stderr, "myospace: error: %s\n", c.error().c_str());
    status = 2;
  } else {
    try {
      status = finishSweep(setup, options);
    } catch (const std::exception& e) {
      report(e);
      status = exitStatusOf(e);
    }
  }
  return shareStatus(status);
}

int work(const SweepOptions& options, SweepSetup& setup) {
  const int opened = shareStatus(0);
  if (opened != 0) return opened;  // rank 0 could not open the results directory: it says why
  if (options.merge) return shareStatus(0);
  sendText("", kRequest);
  for (;;) {
    std::int64_t index = -1;
    MPI_Request r;
    MPI_Irecv(&index, 1, MPI_INT64_T, 0, kWork, MPI_COMM_WORLD, &r);
    wait(r);
    if (index < 0) break;
    try {
      sendText(resultMessage(setup.runner->run(static_cast<long>(index), trajectoryPath(setup, static_cast<long>(index)))),
               kResult);
    } catch (const std::exception& e) {
      sendText(e.what(), kError);
    }
  }
  return shareStatus(0);
}

}  // namespace

int runSweepMpi(const SweepOptions& options) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SINGLE, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  SweepOptions o = options;
  if (rank != 0) o.quiet = true;
  // every rank loads the sweep; a bad file fails on every rank alike, rank 0 says why
  SweepSetup setup;
  int status = 0;
  try {
    if (options.jobs > 1) throw InputError("--jobs is for one machine; under mpirun give the processes with -n");
    setup = loadSweep(o);
  } catch (const std::exception& e) {
    if (rank == 0) report(e);
    status = exitStatusOf(e);
  }
  int worst = 0;
  MPI_Request r;
  MPI_Iallreduce(&status, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD, &r);
  wait(r);
  if (worst == 0) status = rank == 0 ? coordinate(o, setup, size) : work(o, setup);
  else status = worst;
  quietBarrier();
  MPI_Finalize();
  return status;
}

}  // namespace myospace::tools
