#pragma once
/// @file trajectory.h
/// A simulated trajectory in memory (time plus named columns) and its writers: CSV
/// (DESIGN.md: header row, `time` then `<element>.<quantity>`, SI units) and OpenSim
/// storage (.sto). Files are written atomically: complete or absent.

#include <string>
#include <vector>

namespace myospace {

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

/// CSV: header "time,<columns>", one row per output time, numbers with 10 significant
/// digits. An incomplete trajectory ends with a line "# incomplete: <failure>".
void writeTrajectoryCsv(const Trajectory& trajectory, const std::string& path);
/// OpenSim storage (.sto) version 1, as OpenSim's Storage and STOFileAdapter read it: the
/// header lines `name`, `version=1`, `nRows=`, `nColumns=` (counting time), `inDegrees=no`
/// (an incomplete trajectory adds `incomplete=<failure>` on one line), `endheader`, then
/// tab-separated labels and rows. `labels` (one per column, e.g. openSimColumnNames() of
/// io/opensim_names.h) replace the column names in the file; empty keeps them.
void writeTrajectorySto(const Trajectory& trajectory, const std::string& path, const std::string& name,
                        const std::vector<std::string>& labels = {});
/// By format word: "csv" or "sto".
void writeTrajectory(const Trajectory& trajectory, const std::string& path, const std::string& format,
                     const std::string& name);

}  // namespace myospace
