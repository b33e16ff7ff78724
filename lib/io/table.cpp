#include "io/table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/decimal.h"
#include "common/input_file.h"

namespace myospace {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// splits on commas (csv) or on runs of tabs/spaces (sto)
std::vector<std::string> splitCells(const std::string& line, bool comma) {
  std::vector<std::string> cells;
  if (comma) {
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') cells.push_back("");
  } else {
    std::istringstream in(line);
    std::string cell;
    while (in >> cell) cells.push_back(cell);
  }
  return cells;
}

}  // namespace

int Table::findColumn(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

Table readTable(const std::string& path) {
  std::istringstream in(readInputFile(path, "table"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  // a .sto file has a header ending in "endheader"
  size_t header_end = 0;
  bool sto = false;
  for (size_t i = 0; i < lines.size(); ++i)
    if (trim(lines[i]) == "endheader") {
      header_end = i + 1;
      sto = true;
      break;
    }
  // skip blank lines before the labels
  while (header_end < lines.size() && trim(lines[header_end]).empty()) ++header_end;
  if (header_end >= lines.size()) throw InputError(path + ": table has no column labels");
  const bool comma = !sto || lines[header_end].find(',') != std::string::npos;
  Table table;
  table.file = path;
  table.columns = splitCells(lines[header_end], comma);
  table.data.assign(table.columns.size(), {});
  for (size_t i = header_end + 1; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    const std::vector<std::string> cells = splitCells(lines[i], comma);
    const std::string where = path + ":" + std::to_string(i + 1) + ": ";
    if (cells.size() != table.columns.size())
      throw InputError(where + "row has " + std::to_string(cells.size()) + " cells; the header has " +
                       std::to_string(table.columns.size()));
    for (size_t c = 0; c < cells.size(); ++c) {
      double v = 0;
      if (!parseDecimal(cells[c], v))
        throw InputError(where + "column \"" + table.columns[c] + "\" = \"" + cells[c] +
                         "\" is not a finite number");
      if (std::fabs(v) > kMaxInputMagnitude)
        throw InputError(where + "column \"" + table.columns[c] + "\" = " + cells[c] +
                         ": implausible (|value| > 1e12; no quantity of a table is that large in SI units)");
      table.data[c].push_back(v);
    }
  }
  if (table.numRows() == 0) throw InputError(path + ": table has no rows");
  return table;
}

}  // namespace myospace
