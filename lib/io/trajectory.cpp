#include "io/trajectory.h"

#include <cstdio>

#include "common/atomic_file.h"
#include "common/error.h"

namespace myospace {

int Trajectory::findColumn(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> Trajectory::column(const std::string& name) const {
  const int c = findColumn(name);
  if (c < 0) throw InputError("trajectory has no column \"" + name + "\"");
  std::vector<double> out(numRows());
  for (size_t r = 0; r < numRows(); ++r) out[r] = at(r, static_cast<size_t>(c));
  return out;
}

namespace {

void writeRows(const Trajectory& t, AtomicOutputFile& file, char separator) {
  std::FILE* out = file.stream();
  const size_t nc = t.columns.size();
  for (size_t r = 0; r < t.numRows(); ++r) {
    std::fprintf(out, "%.10g", t.times[r]);
    for (size_t c = 0; c < nc; ++c) std::fprintf(out, "%c%.10g", separator, t.values[r * nc + c]);
    std::fputc('\n', out);
  }
}

// `text` with line breaks and tabs as spaces, for a header line
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return text;
}

}  // namespace

void writeTrajectoryCsv(const Trajectory& t, const std::string& path) {
  AtomicOutputFile file(path);
  std::string header = "time";
  for (const std::string& c : t.columns) header += "," + c;
  file.write(header + "\n");
  writeRows(t, file, ',');
  if (!t.complete) file.write("# incomplete: " + t.failure + "\n");
  file.commit();
}

void writeTrajectorySto(const Trajectory& t, const std::string& path, const std::string& name,
                        const std::vector<std::string>& labels) {
  MYO_DEMAND(labels.empty() || labels.size() == t.columns.size(), "one label per trajectory column");
  AtomicOutputFile file(path);
  std::string header = (name.empty() ? "myospace" : name) + "\nversion=1\nnRows=" +
                       std::to_string(t.numRows()) + "\nnColumns=" + std::to_string(t.columns.size() + 1) +
                       "\ninDegrees=no\n";
  if (!t.complete) header += "incomplete=" + oneLine(t.failure) + "\n";
  header += "endheader\ntime";
  for (const std::string& c : labels.empty() ? t.columns : labels) header += "\t" + c;
  file.write(header + "\n");
  writeRows(t, file, '\t');
  file.commit();
}

void writeTrajectory(const Trajectory& t, const std::string& path, const std::string& format,
                     const std::string& name) {
  if (format == "csv")
    writeTrajectoryCsv(t, path);
  else if (format == "sto")
    writeTrajectorySto(t, path, name);
  else
    throw InputError("unknown output format \"" + format + "\"; allowed: csv, sto");
}

}  // namespace myospace
