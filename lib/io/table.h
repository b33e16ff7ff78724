#pragma once
/// @file table.h
/// Numeric tables with a time column: CSV (header row of column names, comma separated)
/// and OpenSim .sto (header lines up to "endheader", then tab- or space-separated column
/// labels and rows). Used for excitations read from files and for reference data.

#include <string>
#include <vector>

namespace myospace {

struct Table {
  std::string file;
  std::vector<std::string> columns;       ///< column labels, first is usually "time"
  std::vector<std::vector<double>> data;  ///< data[column][row]

  /// Index of a column, -1 if absent.
  int findColumn(const std::string& name) const;
  size_t numRows() const { return data.empty() ? 0 : data.front().size(); }
};

/// Reads a .csv or .sto table (by content: a line "endheader" marks .sto).
/// @throws InputError naming file:line and the bad text for a non-numeric cell, a row
///         with the wrong number of cells, or a missing file.
Table readTable(const std::string& path);

}  // namespace myospace
