#pragma once
/// @file results.h
/// A sweep's results directory (docs/sweep-format.md):
///   journal.txt (or journal-shard-I-of-N.txt): one line per finished run, written as
///       each run ends (a killed process loses none) and flushed to disk (fdatasync) at
///       least once a second, so that an interrupted sweep resumes without rerunning
///       them; its first line names the sweep's fingerprint;
///   summary.csv: one row per run sorted by run index (byte-identical whatever the number
///       of processes or shards: no wall times in it);
///   timing.csv: each run's wall time;
///   report.html: written by the command line (tools/sweep_report.h) from what is here.

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "sweep/sweep.h"

namespace myospace::sweep {

/// One finished run as a journal holds it.
struct JournalEntry {
  long index = 0;
  double wall_seconds = 0;
  std::string row;  ///< the summary.csv line, without the newline
};

/// A journal this process appends to. Opening it creates the directory and the file when
/// absent, takes an exclusive lock on it (another process writing the same journal is an
/// error), checks its header against `fingerprint` and `runs` (or writes the header) and
/// drops a last line cut short by a kill.
class ResultJournal {
 public:
  /// @throws InputError when the directory or file cannot be made, the journal belongs
  ///   to another sweep, or another process holds it.
  ResultJournal(const std::string& directory, const std::string& name, const std::string& fingerprint, long runs);
  ~ResultJournal();
  ResultJournal(const ResultJournal&) = delete;
  ResultJournal& operator=(const ResultJournal&) = delete;
  /// Appends one line (one write()); flushes the journal to disk when the last flush is
  /// a second old, and when the journal is closed. @throws InputError on an I/O failure.
  void append(const RunResult& result);
  const std::string& path() const { return m_path; }

 private:
  std::string m_path;
  int m_fd = -1;
  std::chrono::steady_clock::time_point m_last_sync;
};

/// The journal's file name: "journal.txt", or "journal-shard-I-of-N.txt" for shard I of N.
std::string journalName(long shard, long shards);

/// Every finished run recorded in the journals (journal*.txt) of `directory` (absent:
/// none). A journal of another fingerprint or run count is an error, as is a malformed
/// line other than a last one cut short (file:line).
std::map<long, JournalEntry> readJournals(const std::string& directory, const std::string& fingerprint, long runs);

/// Writes summary.csv and timing.csv into `directory` (each atomically).
/// @pre `entries` holds every run 0..runCount()-1.
void writeSummary(const std::string& directory, const SweepRunner& runner, const std::map<long, JournalEntry>& entries);

/// A summary.csv row read back: the run, its status, the parameters' then the metrics'
/// values (NaN for an empty cell) and the failure (unquoted).
struct SummaryRow {
  long index = 0;
  std::string status;
  std::vector<double> values;
  std::string failure;
  bool ok() const { return status == "ok"; }
};
/// `numbers`: how many parameter and metric cells the row has.
SummaryRow parseSummaryRow(const std::string& row, size_t numbers);
/// Every entry's row, in run order.
std::vector<SummaryRow> parseSummaryRows(const SweepRunner& runner, const std::map<long, JournalEntry>& entries);

/// Mean, sample standard deviation, extremes and count of the finite values.
struct SampleStatistics {
  double mean = 0, sd = 0, min = 0, max = 0;
  long n = 0;
};
SampleStatistics sampleStatistics(const std::vector<double>& values);

/// Whether run `run` enters the sensitivity to `parameter`: every run, except in a
/// one-at-a-time design (there the baseline and the runs that vary it).
bool sensitivityUsesRun(const SweepRunner& runner, long run, int parameter);

/// One sensitivity figure: the least-squares line of a metric against a parameter over
/// the successful runs (one-at-a-time designs: the baseline and the runs that vary it).
struct Sensitivity {
  int parameter = -1, metric = -1;
  long runs = 0;          ///< points used
  double slope = 0;       ///< metric units per parameter unit
  double effect = 0;      ///< slope * (largest - smallest parameter value): the change over its range
  double standardized = 0;  ///< slope * sd(parameter) / sd(metric) (sampled designs), else NaN
};
/// Every (parameter, metric) pair with at least two distinct parameter values.
std::vector<Sensitivity> computeSensitivities(const SweepRunner& runner, const std::map<long, JournalEntry>& entries);

}  // namespace myospace::sweep
