#include "io/trajectory.h"

#include <algorithm>
#include <cstdio>

#include "common/atomic_file.h"
#include "common/error.h"
#include "io/output_format.h"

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

// one row: time then the values, 10 significant digits
void writeRow(std::FILE* out, double time, const std::vector<double>& values, char separator) {
  std::fprintf(out, "%.10g", time);
  for (double v : values) std::fprintf(out, "%c%.10g", separator, v);
  std::fputc('\n', out);
}

// `text` with line breaks and tabs as spaces, for a header line
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return text;
}

// the row has one value per column (a sink fed by hand could get this wrong)
void checkRowSize(const std::vector<double>& values, size_t columns) {
  MYO_DEMAND(values.size() == columns, "one value per trajectory column in every row");
}

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

}  // namespace

void TrajectoryRecorder::begin(const std::vector<std::string>& columns) { m_trajectory.columns = columns; }

void TrajectoryRecorder::addRow(double time, const std::vector<double>& values) {
  checkRowSize(values, m_trajectory.columns.size());
  m_trajectory.times.push_back(time);
  m_trajectory.values.insert(m_trajectory.values.end(), values.begin(), values.end());
}

void TrajectoryRecorder::end(bool complete, const std::string& failure) {
  m_trajectory.complete = complete;
  m_trajectory.failure = complete ? std::string() : failure;
}

struct CsvTrajectoryWriter::Impl {
  AtomicOutputFile file;
  size_t columns = 0;
  explicit Impl(const std::string& path) : file(path) {}
};

CsvTrajectoryWriter::CsvTrajectoryWriter(const std::string& path) : m_impl(std::make_unique<Impl>(path)) {}
CsvTrajectoryWriter::~CsvTrajectoryWriter() = default;

void CsvTrajectoryWriter::begin(const std::vector<std::string>& columns) {
  m_impl->columns = columns.size();
  std::string header = "time";
  for (const std::string& c : columns) header += "," + c;
  m_impl->file.write(header + "\n");
}

void CsvTrajectoryWriter::addRow(double time, const std::vector<double>& values) {
  checkRowSize(values, m_impl->columns);
  writeRow(m_impl->file.stream(), time, values, ',');
}

void CsvTrajectoryWriter::end(bool complete, const std::string& failure) {
  if (!complete) m_impl->file.write("# incomplete: " + failure + "\n");
  m_impl->file.commit();
}

struct StoTrajectoryWriter::Impl {
  AtomicOutputFile file;
  std::unique_ptr<std::FILE, FileCloser> rows;  // the rows until the header is known
  std::string name;
  std::vector<std::string> labels;
  size_t num_rows = 0;
  Impl(const std::string& path, const std::string& n)
      : file(path), rows(openScratchFile(path)), name(n.empty() ? "myospace" : n) {}

  // the spooled rows after the header, in blocks (the rows may not fit in memory)
  void copyRows() {
    constexpr size_t kBlockBytes = 1 << 16;
    std::vector<char> block(kBlockBytes);
    std::FILE* in = rows.get();
    if (std::fflush(in) != 0 || std::fseek(in, 0, SEEK_SET) != 0)
      throw InputError(file.path() + ": write failed (scratch file)");
    for (size_t n; (n = std::fread(block.data(), 1, block.size(), in)) > 0;)
      file.write(std::string(block.data(), n));
    if (std::ferror(in)) throw InputError(file.path() + ": read failed (scratch file)");
  }
};

StoTrajectoryWriter::StoTrajectoryWriter(const std::string& path, const std::string& name)
    : m_impl(std::make_unique<Impl>(path, name)) {}
StoTrajectoryWriter::~StoTrajectoryWriter() = default;

void StoTrajectoryWriter::begin(const std::vector<std::string>& columns) { m_impl->labels = columns; }

void StoTrajectoryWriter::addRow(double time, const std::vector<double>& values) {
  checkRowSize(values, m_impl->labels.size());
  writeRow(m_impl->rows.get(), time, values, '\t');
  ++m_impl->num_rows;
}

void StoTrajectoryWriter::end(bool complete, const std::string& failure) {
  Impl& im = *m_impl;
  std::string header = im.name + "\nversion=1\nnRows=" + std::to_string(im.num_rows) +
                       "\nnColumns=" + std::to_string(im.labels.size() + 1) + "\ninDegrees=no\n";
  if (!complete) header += "incomplete=" + oneLine(failure) + "\n";
  header += "endheader\ntime";
  for (const std::string& c : im.labels) header += "\t" + c;
  im.file.write(header + "\n");
  im.copyRows();
  im.rows.reset();
  im.file.commit();
}

namespace {

// the trajectory to `sink` under the names `columns` (its own or labels for them)
void sendRows(const Trajectory& t, TrajectorySink& sink, const std::vector<std::string>& columns) {
  sink.begin(columns);
  const size_t nc = t.columns.size();
  std::vector<double> row(nc);
  for (size_t r = 0; r < t.numRows(); ++r) {
    const auto first = t.values.begin() + static_cast<std::ptrdiff_t>(r * nc);
    std::copy(first, first + static_cast<std::ptrdiff_t>(nc), row.begin());
    sink.addRow(t.times[r], row);
  }
  sink.end(t.complete, t.failure);
}

}  // namespace

void sendTrajectory(const Trajectory& t, TrajectorySink& sink) { sendRows(t, sink, t.columns); }

void writeTrajectoryCsv(const Trajectory& t, const std::string& path) {
  CsvTrajectoryWriter writer(path);
  sendTrajectory(t, writer);
}

void writeTrajectorySto(const Trajectory& t, const std::string& path, const std::string& name,
                        const std::vector<std::string>& labels) {
  MYO_DEMAND(labels.empty() || labels.size() == t.columns.size(), "one label per trajectory column");
  StoTrajectoryWriter writer(path, name);
  sendRows(t, writer, labels.empty() ? t.columns : labels);
}

std::unique_ptr<TrajectorySink> makeTrajectoryWriter(const std::string& path, const std::string& format,
                                                     const std::string& name, const Model* model) {
  const OutputFormat* f = findOutputFormat(format);
  if (!f) throw InputError("unknown output format \"" + format + "\"; allowed: " + outputFormatList());
  return f->make_sink(OutputTarget{path, name, model});
}

void writeTrajectory(const Trajectory& t, const std::string& path, const std::string& format,
                     const std::string& name) {
  const std::unique_ptr<TrajectorySink> writer = makeTrajectoryWriter(path, format, name);
  sendTrajectory(t, *writer);
}

}  // namespace myospace
