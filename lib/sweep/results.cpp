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
#include "validate/svg_plot.h"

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

namespace {

// The numbers of a summary row: parameters then metrics (NaN for an empty cell).
struct ParsedRow {
  bool ok = false;
  std::vector<double> values;  // parameters then metrics
  std::string status, failure;
};

ParsedRow parseRow(const std::string& row, size_t numbers) {
  ParsedRow p;
  size_t pos = row.find(',') + 1;  // after the run index
  size_t comma = row.find(',', pos);
  p.status = row.substr(pos, comma - pos);
  p.ok = p.status == "ok";
  pos = comma + 1;
  for (size_t i = 0; i < numbers; ++i) {
    comma = row.find(',', pos);
    const std::string cell = row.substr(pos, comma - pos);
    p.values.push_back(cell.empty() ? std::numeric_limits<double>::quiet_NaN() : std::strtod(cell.c_str(), nullptr));
    pos = comma + 1;
  }
  std::string f = row.substr(pos);
  if (!f.empty() && f.front() == '"') {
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

struct Stats {
  double mean = 0, sd = 0, min = 0, max = 0;
  long n = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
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

std::vector<ParsedRow> parseAll(const SweepRunner& runner, const std::map<long, JournalEntry>& entries) {
  const size_t numbers = runner.sweep().parameters.size() + runner.sweep().metrics.size();
  std::vector<ParsedRow> rows;
  for (const auto& [index, e] : entries) rows.push_back(parseRow(e.row, numbers));
  return rows;
}

// the runs a sensitivity of parameter j uses
bool usesRun(const SweepRunner& runner, long run, int j) {
  if (runner.sweep().design != DesignKind::OneAtATime) return true;
  const int v = runner.design().variedParameter(run);
  return v < 0 || v == j;
}

}  // namespace

std::vector<Sensitivity> computeSensitivities(const SweepRunner& runner, const std::map<long, JournalEntry>& entries) {
  const std::vector<ParsedRow> rows = parseAll(runner, entries);
  const size_t np = runner.sweep().parameters.size(), nm = runner.sweep().metrics.size();
  const bool sampled = runner.sweep().design == DesignKind::Random || runner.sweep().design == DesignKind::LatinHypercube;
  std::vector<Sensitivity> out;
  for (size_t j = 0; j < np; ++j)
    for (size_t m = 0; m < nm; ++m) {
      std::vector<double> x, y;
      long r = 0;
      for (const auto& [index, e] : entries) {
        const ParsedRow& row = rows[static_cast<size_t>(r++)];
        if (!row.ok || !usesRun(runner, index, static_cast<int>(j))) continue;
        const double yv = row.values[np + m];
        if (!std::isfinite(yv)) continue;
        x.push_back(row.values[j]);
        y.push_back(yv);
      }
      const Stats sx = stats(x), sy = stats(y);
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

namespace {

const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string histogram(const std::string& id, const std::string& name, const std::vector<double>& v) {
  validate::PlotSpec plot;
  plot.id = id;
  plot.title = name + " (" + std::to_string(v.size()) + " successful runs)";
  plot.x_label = name;
  plot.y_label = "runs";
  plot.width = 460;
  plot.height = 280;
  const Stats s = stats(v);
  double lo = s.min, hi = s.max;
  if (!(hi > lo)) {
    const double pad = lo == 0 ? 1 : std::fabs(lo) * 1e-3;
    lo -= pad, hi += pad;
  }
  const int bins = std::max(5, std::min(30, static_cast<int>(std::sqrt(double(v.size())) + 0.5)));
  std::vector<int> count(static_cast<size_t>(bins), 0);
  for (double x : v) {
    int b = static_cast<int>((x - lo) / (hi - lo) * bins);
    count[static_cast<size_t>(std::clamp(b, 0, bins - 1))]++;
  }
  // the outline of the bars; the plot joins points in x order, so each bar's top runs
  // from just after its left edge to just before its right edge
  validate::PlotLine line;
  line.color = kColors[0];
  const double nudge = (hi - lo) * 1e-7;
  line.x.push_back(lo - nudge);
  line.y.push_back(0);
  for (int b = 0; b < bins; ++b) {
    const double e0 = lo + (hi - lo) * b / bins, e1 = lo + (hi - lo) * (b + 1) / bins;
    line.x.insert(line.x.end(), {e0 + nudge, e1 - nudge});
    line.y.insert(line.y.end(), {double(count[size_t(b)]), double(count[size_t(b)])});
  }
  line.x.push_back(hi + nudge);
  line.y.push_back(0);
  plot.lines.push_back(line);
  return validate::renderSvgPlot(plot);
}

std::string cell(double v) { return std::isfinite(v) ? validate::formatShort(v, 4) : "&ndash;"; }

}  // namespace

std::string renderReport(const SweepRunner& runner, const std::map<long, JournalEntry>& entries) {
  using validate::escapeXml;
  const Sweep& sw = runner.sweep();
  const std::vector<ParsedRow> rows = parseAll(runner, entries);
  const size_t np = sw.parameters.size(), nm = sw.metrics.size();
  long ok = 0, invalid = 0, failed = 0;
  for (const ParsedRow& r : rows) (r.ok ? ok : r.status == "invalid" ? invalid : failed)++;
  const char* design = sw.design == DesignKind::Grid ? "grid" : sw.design == DesignKind::List ? "list"
                       : sw.design == DesignKind::OneAtATime ? "one at a time" : sw.design == DesignKind::Random ? "random sampling"
                       : "Latin hypercube";

  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>sweep " + escapeXml(sw.name) +
       "</title>\n<style>body{font-family:sans-serif;margin:1.5em;max-width:1100px}table{border-collapse:collapse;"
       "margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#f3f3f3}"
       "td.l,th.l{text-align:left}.plots{display:flex;flex-wrap:wrap;gap:8px}</style></head><body>\n";
  h += "<h1>Sweep " + escapeXml(sw.name) + "</h1>\n<p>Base scenario <code>" + escapeXml(sw.scenario_file) + "</code>; " +
       design + " design; " + std::to_string(rows.size()) + " runs: " + std::to_string(ok) + " ok, " +
       std::to_string(invalid) + " invalid, " + std::to_string(failed) + " failed.</p>\n";

  h += "<h2>Parameters</h2>\n<table><tr><th class=\"l\">column</th><th class=\"l\">path</th><th class=\"l\">mode</th>"
       "<th>min</th><th>max</th></tr>\n";
  for (size_t j = 0; j < np; ++j) {
    std::vector<double> x;
    for (const ParsedRow& r : rows) x.push_back(r.values[j]);
    const Stats s = stats(x);
    const ParameterSpec& p = sw.parameters[j];
    h += "<tr><td class=\"l\">" + escapeXml(p.name) + "</td><td class=\"l\"><code>" + escapeXml(p.path) +
         "</code></td><td class=\"l\">" + (p.mode == ParameterMode::Set ? "set" : p.mode == ParameterMode::Scale ? "scale" : "add") +
         "</td><td>" + cell(s.min) + "</td><td>" + cell(s.max) + "</td></tr>\n";
  }
  h += "</table>\n";

  if (nm > 0) {
    h += "<h2>Metric distributions</h2>\n<table><tr><th class=\"l\">metric</th><th>runs</th><th>mean</th><th>sd</th>"
         "<th>min</th><th>max</th></tr>\n";
    std::vector<std::vector<double>> metric(nm);
    for (const ParsedRow& r : rows)
      if (r.ok)
        for (size_t m = 0; m < nm; ++m)
          if (std::isfinite(r.values[np + m])) metric[m].push_back(r.values[np + m]);
    for (size_t m = 0; m < nm; ++m) {
      const Stats s = stats(metric[m]);
      h += "<tr><td class=\"l\">" + escapeXml(sw.metrics[m].name) + "</td><td>" + std::to_string(s.n) + "</td><td>" +
           cell(s.mean) + "</td><td>" + cell(s.sd) + "</td><td>" + cell(s.min) + "</td><td>" + cell(s.max) + "</td></tr>\n";
    }
    h += "</table>\n<div class=\"plots\">\n";
    for (size_t m = 0; m < nm; ++m)
      if (!metric[m].empty()) h += histogram("hist" + std::to_string(m), sw.metrics[m].name, metric[m]) + "\n";
    h += "</div>\n";

    const std::vector<Sensitivity> sens = computeSensitivities(runner, entries);
    h += "<h2>Sensitivity</h2>\n<p>Least-squares slope of each metric against each parameter over the successful runs"
         + std::string(sw.design == DesignKind::OneAtATime ? " (one at a time: the baseline and the runs that vary the parameter)" : "") +
         "; <em>effect</em> is the slope times the parameter's range (the change of the metric over it); the "
         "standardised coefficient is slope &times; sd(parameter) / sd(metric) (sampled designs). Ranked by |effect|.</p>\n";
    for (size_t m = 0; m < nm; ++m) {
      std::vector<Sensitivity> s;
      for (const Sensitivity& x : sens)
        if (x.metric == static_cast<int>(m)) s.push_back(x);
      if (s.empty()) continue;
      std::stable_sort(s.begin(), s.end(), [](const Sensitivity& a, const Sensitivity& b) { return std::fabs(a.effect) > std::fabs(b.effect); });
      h += "<h3>" + escapeXml(sw.metrics[m].name) + "</h3>\n<table><tr><th>rank</th><th class=\"l\">parameter</th><th>runs</th>"
           "<th>slope</th><th>effect</th><th>standardised</th></tr>\n";
      for (size_t i = 0; i < s.size(); ++i)
        h += "<tr><td>" + std::to_string(i + 1) + "</td><td class=\"l\">" + escapeXml(sw.parameters[size_t(s[i].parameter)].name) +
             "</td><td>" + std::to_string(s[i].runs) + "</td><td>" + cell(s[i].slope) + "</td><td>" + cell(s[i].effect) +
             "</td><td>" + cell(s[i].standardized) + "</td></tr>\n";
      h += "</table>\n";
    }

    // a plot per parameter: every metric, standardised over the successful runs, against it
    std::vector<Stats> ms(nm);
    for (size_t m = 0; m < nm; ++m) ms[m] = stats(metric[m]);
    h += "<h2>Sensitivity plots</h2>\n<p>Each metric as (value &minus; mean) / sd over the successful runs, against the "
         "parameter, with its least-squares line.</p>\n<div class=\"plots\">\n";
    for (size_t j = 0; j < np; ++j) {
      validate::PlotSpec plot;
      plot.id = "sens" + std::to_string(j);
      plot.title = sw.parameters[j].name;
      plot.x_label = sw.parameters[j].name;
      plot.y_label = "metric (standardised)";
      plot.width = 520;
      plot.height = 300;
      bool any = false;
      for (size_t m = 0; m < nm; ++m) {
        if (!(ms[m].sd > 0)) continue;
        validate::PlotLine pts;
        pts.markers = true;
        pts.color = kColors[m % 8];
        long r = 0;
        for (const auto& [index, e] : entries) {
          const ParsedRow& row = rows[size_t(r++)];
          if (!row.ok || !usesRun(runner, index, static_cast<int>(j)) || !std::isfinite(row.values[np + m])) continue;
          pts.x.push_back(row.values[j]);
          pts.y.push_back((row.values[np + m] - ms[m].mean) / ms[m].sd);
        }
        pts.label = sw.metrics[m].name;
        for (const Sensitivity& x : sens)
          if (x.parameter == static_cast<int>(j) && x.metric == static_cast<int>(m) && !pts.x.empty()) {
            const Stats sx = stats(pts.x);
            validate::PlotLine fit;
            fit.color = pts.color;
            const double y0 = (stats(pts.y).mean);
            for (double xv : {sx.min, sx.max}) {
              fit.x.push_back(xv);
              fit.y.push_back(y0 + x.slope / ms[m].sd * (xv - sx.mean));
            }
            pts.label += " (slope " + validate::formatShort(x.slope, 3) + ")";
            plot.lines.push_back(fit);
            any = true;
          }
        plot.lines.push_back(pts);
      }
      if (any) h += validate::renderSvgPlot(plot) + "\n";
    }
    h += "</div>\n";
  }

  if (ok < static_cast<long>(rows.size())) {
    h += "<h2>Runs that did not succeed</h2>\n<table><tr><th>run</th><th class=\"l\">status</th><th class=\"l\">reason</th></tr>\n";
    long shown = 0, r = 0;
    for (const auto& [index, e] : entries) {
      const ParsedRow& row = rows[size_t(r++)];
      if (row.ok) continue;
      if (++shown > 100) {
        h += "<tr><td>&hellip;</td><td class=\"l\"></td><td class=\"l\">(the rest: summary.csv)</td></tr>\n";
        break;
      }
      h += "<tr><td>" + std::to_string(index) + "</td><td class=\"l\">" + row.status + "</td><td class=\"l\">" +
           escapeXml(row.failure) + "</td></tr>\n";
    }
    h += "</table>\n";
  }
  h += "<p>Rows: <code>summary.csv</code> (one per run); wall times: <code>timing.csv</code>.</p>\n</body></html>\n";
  return h;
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
  writeFileAtomically(directory + "/report.html", renderReport(runner, entries));
}

}  // namespace myospace::sweep
