// The results directory: journals (resume), summary.csv, timing.csv, report.html.

#include "sweep/results.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>

#include "common/atomic_file.h"

namespace myospace::sweep {
namespace fs = std::filesystem;

namespace {

std::string headerLine(const std::string& fingerprint, long runs) {
  return "# myospace sweep journal 1 fingerprint=" + fingerprint + " runs=" + std::to_string(runs) + "\n";
}

std::string readAll(int fd) {
  std::string text;
  char buffer[1 << 16];
  if (::lseek(fd, 0, SEEK_SET) < 0) return text;
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<size_t>(n));
  }
  return text;
}

void writeAll(int fd, const std::string& text, const std::string& path) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(path + ": cannot write: " + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}

// The header's fingerprint and run count, checked against this sweep's.
void checkHeader(const std::string& path, const std::string& first_line, const std::string& fingerprint, long runs) {
  const std::string expected = headerLine(fingerprint, runs);
  if (first_line + "\n" == expected) return;
  if (first_line.rfind("# myospace sweep journal 1 ", 0) != 0)
    throw InputError(path + ":1: not a myospace sweep journal (first line \"" + first_line.substr(0, 80) + "\")");
  throw InputError(path + ":1: the results of another sweep (" + first_line.substr(27) + "; this sweep: fingerprint=" +
                   fingerprint + " runs=" + std::to_string(runs) +
                   "): the sweep file, its scenario or model changed; give another -o directory or remove this one");
}

}  // namespace

std::string journalName(long shard, long shards) {
  if (shards <= 1) return "journal.txt";
  return "journal-shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".txt";
}

ResultJournal::ResultJournal(const std::string& directory, const std::string& name, const std::string& fingerprint,
                             long runs)
    : m_path(directory + "/" + name) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw InputError(directory + ": cannot create the results directory: " + (ec ? ec.message() : "not a directory"));
  m_fd = ::open(m_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (m_fd < 0) throw InputError(m_path + ": cannot open the journal: " + std::strerror(errno));
  if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(m_fd);
    m_fd = -1;
    throw InputError(m_path + ": another process is running this sweep into the same directory (the journal is locked)");
  }
  const std::string text = readAll(m_fd);
  if (text.empty()) {
    writeAll(m_fd, headerLine(fingerprint, runs), m_path);
  } else {
    const size_t eol = text.find('\n');
    checkHeader(m_path, text.substr(0, eol), fingerprint, runs);
    // a last line without its newline was cut short by a kill: drop it
    const size_t keep = text.find_last_of('\n') + 1;
    if (keep < text.size() && ::ftruncate(m_fd, static_cast<off_t>(keep)) != 0)
      throw InputError(m_path + ": cannot drop a cut-short last line: " + std::strerror(errno));
  }
  ::lseek(m_fd, 0, SEEK_END);
  ::fdatasync(m_fd);
  m_last_sync = std::chrono::steady_clock::now();
}

ResultJournal::~ResultJournal() {
  if (m_fd >= 0) {
    ::fdatasync(m_fd);
    ::close(m_fd);
  }
}

void ResultJournal::append(const RunResult& r) {
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.6f", r.wall_seconds);
  // one write() per line: in the file (the kernel's) as soon as the run ends, so a killed
  // process loses nothing; flushed to the disk at most once a second (an fdatasync costs
  // milliseconds, as much as a short run), so an operating-system crash loses at most the
  // last second's runs
  writeAll(m_fd, std::to_string(r.index) + "\t" + wall + "\t" + r.row + "\n", m_path);
  const auto now = std::chrono::steady_clock::now();
  if (now - m_last_sync >= std::chrono::seconds(1)) {
    if (::fdatasync(m_fd) != 0) throw InputError(m_path + ": cannot flush the journal: " + std::strerror(errno));
    m_last_sync = now;
  }
}

std::map<long, JournalEntry> readJournals(const std::string& directory, const std::string& fingerprint, long runs) {
  std::map<long, JournalEntry> entries;
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) return entries;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(directory, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("journal", 0) == 0 && name.size() > 4 && name.compare(name.size() - 4, 4, ".txt") == 0)
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  for (const std::string& path : files) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(path + ": cannot open the journal: " + std::strerror(errno));
    const std::string text = readAll(fd);
    ::close(fd);
    if (text.empty()) continue;  // created, killed before its header
    size_t pos = 0;
    int line = 0;
    while (pos < text.size()) {
      const size_t eol = text.find('\n', pos);
      if (eol == std::string::npos) break;  // cut short by a kill
      const std::string l = text.substr(pos, eol - pos);
      pos = eol + 1;
      ++line;
      if (line == 1) {
        checkHeader(path, l, fingerprint, runs);
        continue;
      }
      const size_t t1 = l.find('\t'), t2 = t1 == std::string::npos ? t1 : l.find('\t', t1 + 1);
      char* end = nullptr;
      const long index = t1 == std::string::npos ? -1 : std::strtol(l.c_str(), &end, 10);
      if (t2 == std::string::npos || end != l.c_str() + t1 || index < 0 || index >= runs ||
          l.compare(t2 + 1, t1 + 1, l.substr(0, t1) + ",") != 0)
        throw InputError(path + ":" + std::to_string(line) + ": not a journal line (\"" + l.substr(0, 60) + "\")");
      JournalEntry entry{index, std::strtod(l.c_str() + t1 + 1, nullptr), l.substr(t2 + 1)};
      entries.emplace(index, std::move(entry));  // the first journal (by name) to hold a run wins
    }
  }
  return entries;
}



SummaryRow parseSummaryRow(const std::string& row, size_t numbers) {
  SummaryRow p;
  p.index = std::strtol(row.c_str(), nullptr, 10);
  size_t pos = row.find(',') + 1;  // after the run index
  size_t comma = row.find(',', pos);
  p.status = row.substr(pos, comma - pos);
  pos = comma + 1;
  for (size_t i = 0; i < numbers; ++i) {
    comma = row.find(',', pos);
    const std::string cell = row.substr(pos, comma - pos);
    p.values.push_back(cell.empty() ? std::numeric_limits<double>::quiet_NaN() : std::strtod(cell.c_str(), nullptr));
    pos = comma + 1;
  }
  std::string f = row.substr(pos);
  if (!f.empty() && f.front() == '"') {  // csvField's quoting undone
    std::string u;
    for (size_t i = 1; i + 1 < f.size(); ++i) {
      u += f[i];
      if (f[i] == '"') ++i;
    }
    f = u;
  }
  p.failure = f;
  return p;
}

std::vector<SummaryRow> parseSummaryRows(const SweepRunner& runner, const std::map<long, JournalEntry>& entries) {
  const size_t numbers = runner.sweep().parameters.size() + runner.sweep().metrics.size();
  std::vector<SummaryRow> rows;
  for (const auto& [index, e] : entries) rows.push_back(parseSummaryRow(e.row, numbers));
  return rows;
}

SampleStatistics sampleStatistics(const std::vector<double>& v) {
  SampleStatistics s;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    if (s.n == 0) s.min = s.max = x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
    s.mean += x;
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean /= double(s.n);
  double ss = 0;
  for (double x : v)
    if (std::isfinite(x)) ss += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / double(s.n - 1)) : 0;
  return s;
}

bool sensitivityUsesRun(const SweepRunner& runner, long run, int parameter) {
  if (runner.sweep().design != DesignKind::OneAtATime) return true;
  const int v = runner.design().variedParameter(run);
  return v < 0 || v == parameter;
}

std::vector<Sensitivity> computeSensitivities(const SweepRunner& runner, const std::map<long, JournalEntry>& entries) {
  const std::vector<SummaryRow> rows = parseSummaryRows(runner, entries);
  const size_t np = runner.sweep().parameters.size(), nm = runner.sweep().metrics.size();
  const bool sampled = runner.sweep().design == DesignKind::Random || runner.sweep().design == DesignKind::LatinHypercube;
  std::vector<Sensitivity> out;
  for (size_t j = 0; j < np; ++j)
    for (size_t m = 0; m < nm; ++m) {
      std::vector<double> x, y;
      long r = 0;
      for (const auto& [index, e] : entries) {
        const SummaryRow& row = rows[static_cast<size_t>(r++)];
        if (!row.ok() || !sensitivityUsesRun(runner, index, static_cast<int>(j))) continue;
        const double yv = row.values[np + m];
        if (!std::isfinite(yv)) continue;
        x.push_back(row.values[j]);
        y.push_back(yv);
      }
      const SampleStatistics sx = sampleStatistics(x), sy = sampleStatistics(y);
      if (sx.n < 2 || !(sx.max > sx.min)) continue;
      double cov = 0, var = 0;
      for (size_t i = 0; i < x.size(); ++i) {
        cov += (x[i] - sx.mean) * (y[i] - sy.mean);
        var += (x[i] - sx.mean) * (x[i] - sx.mean);
      }
      Sensitivity s;
      s.parameter = static_cast<int>(j);
      s.metric = static_cast<int>(m);
      s.runs = sx.n;
      s.slope = cov / var;
      s.effect = s.slope * (sx.max - sx.min);
      s.standardized = sampled && sy.sd > 0 ? s.slope * sx.sd / sy.sd : std::numeric_limits<double>::quiet_NaN();
      out.push_back(s);
    }
  return out;
}

void writeSummary(const std::string& directory, const SweepRunner& runner, const std::map<long, JournalEntry>& entries) {
  MYO_DEMAND(static_cast<long>(entries.size()) == runner.design().runCount(), "writeSummary needs every run");
  std::string summary = runner.header() + "\n", timing = "run,wall_seconds\n";
  for (const auto& [index, e] : entries) {
    summary += e.row + "\n";
    char wall[48];
    std::snprintf(wall, sizeof wall, "%ld,%.6f\n", index, e.wall_seconds);
    timing += wall;
  }
  writeFileAtomically(directory + "/summary.csv", summary);
  writeFileAtomically(directory + "/timing.csv", timing);
}

}  // namespace myospace::sweep
