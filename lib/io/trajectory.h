#pragma once
/// @file trajectory.h
/// A simulated trajectory in memory (time plus named columns), the sink interface that
/// receives one row by row, and the file writers: CSV (docs/architecture.md: header row, `time` then
/// `<element>.<quantity>`, SI units) and OpenSim storage (.sto). Files are written
/// atomically: complete or absent.

#include <memory>
#include <string>
#include <vector>

namespace myospace {

class Model;


struct Trajectory {
  std::vector<std::string> columns;  ///< not including "time"
  std::vector<double> times;         ///< s
  std::vector<double> values;        ///< row-major, times.size() x columns.size()
  /// False when the run stopped early; `failure` then says why.
  bool complete = true;
  std::string failure;

  size_t numRows() const { return times.size(); }
  /// Value at row `row` of column index `column`.
  double at(size_t row, size_t column) const { return values[row * columns.size() + column]; }
  /// Index of a column by name, -1 if absent.
  int findColumn(const std::string& name) const;
  /// A whole column by name. @throws InputError if absent.
  std::vector<double> column(const std::string& name) const;
};

/// Receives a trajectory row by row as it is computed (Simulation::run(TrajectorySink&)):
/// begin() once, then addRow() per output time, then end() once. A file sink keeps no
/// rows in memory; it writes a temporary next to its target and renames it onto the target
/// in end(), so a sink destroyed before end() (an exception, a killed run) leaves no file
/// under the target's name.
class TrajectorySink {
 public:
  virtual ~TrajectorySink() = default;
  /// The column names, without "time".
  virtual void begin(const std::vector<std::string>& columns) = 0;
  /// One row: time (s) and one value per column.
  virtual void addRow(double time, const std::vector<double>& values) = 0;
  /// After the last row: whether the run completed, else why it stopped.
  virtual void end(bool complete, const std::string& failure) = 0;
};

/// Keeps the rows in a Trajectory (the in-memory API: Simulation::run() returning one).
class TrajectoryRecorder : public TrajectorySink {
 public:
  void begin(const std::vector<std::string>& columns) override;
  void addRow(double time, const std::vector<double>& values) override;
  void end(bool complete, const std::string& failure) override;
  Trajectory& trajectory() { return m_trajectory; }

 private:
  Trajectory m_trajectory;
};

/// CSV: header "time,<columns>", one row per output time, numbers with 10 significant
/// digits. An incomplete trajectory ends with a line "# incomplete: <failure>". Rows go to
/// the temporary file as they come.
class CsvTrajectoryWriter : public TrajectorySink {
 public:
  /// Creates the temporary next to `path`. @throws InputError if it cannot.
  explicit CsvTrajectoryWriter(const std::string& path);
  ~CsvTrajectoryWriter() override;
  void begin(const std::vector<std::string>& columns) override;
  void addRow(double time, const std::vector<double>& values) override;
  void end(bool complete, const std::string& failure) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// OpenSim storage (.sto) version 1, as OpenSim's Storage and STOFileAdapter read it: the
/// header lines `name`, `version=1`, `nRows=`, `nColumns=` (counting time), `inDegrees=no`
/// (an incomplete trajectory adds `incomplete=<failure>` on one line), `endheader`, then
/// tab-separated labels (the names given to begin()) and rows. The header depends on the
/// row count and the outcome, so the rows are spooled to an unnamed scratch file on the
/// target's file system and copied after the header in end().
class StoTrajectoryWriter : public TrajectorySink {
 public:
  /// Creates the temporary and the scratch file next to `path`. @throws InputError if it cannot.
  StoTrajectoryWriter(const std::string& path, const std::string& name);
  ~StoTrajectoryWriter() override;
  void begin(const std::vector<std::string>& columns) override;
  void addRow(double time, const std::vector<double>& values) override;
  void end(bool complete, const std::string& failure) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// Hands a whole trajectory to `sink` (begin, its rows, end).
void sendTrajectory(const Trajectory& trajectory, TrajectorySink& sink);

/// Writes a trajectory held in memory as CsvTrajectoryWriter does.
void writeTrajectoryCsv(const Trajectory& trajectory, const std::string& path);
/// Writes a trajectory held in memory as StoTrajectoryWriter does. `labels` (one per
/// column, e.g. openSimColumnNames() of io/opensim_names.h) replace the column names in
/// the file; empty keeps them.
void writeTrajectorySto(const Trajectory& trajectory, const std::string& path, const std::string& name,
                        const std::vector<std::string>& labels = {});
/// By format word (io/output_format.h: csv, sto, or a registered one), with our column names.
void writeTrajectory(const Trajectory& trajectory, const std::string& path, const std::string& format,
                     const std::string& name);
/// The file sink of a format word (io/output_format.h) for `path`; `model`, when given, is
/// the model simulated (sto then writes OpenSim's names and files). @throws InputError for
/// a word that no format has, or a file that cannot be created.
std::unique_ptr<TrajectorySink> makeTrajectoryWriter(const std::string& path, const std::string& format,
                                                     const std::string& name, const Model* model = nullptr);

}  // namespace myospace
