/// @file reference_table.cpp
/// Reading the validation suite's reference CSV files.

#include "validate/reference_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "common/error.h"

namespace myospace::validate {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::string joinColumns(const std::vector<std::string>& header) {
  std::string out;
  for (const std::string& name : header) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

int ReferenceBlock::findColumn(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

const ReferenceBlock& ReferenceTable::findBlockWithColumn(const std::string& column) const {
  for (const ReferenceBlock& block : blocks)
    if (block.findColumn(column) >= 0) return block;
  std::string all;
  for (const ReferenceBlock& block : blocks) all += (all.empty() ? "" : "; ") + joinColumns(block.header);
  throw InputError(file + ": reference has no column \"" + column + "\"; columns: " + (all.empty() ? "(none)" : all));
}

int ReferenceTable::requireColumn(const ReferenceBlock& block, const std::string& column) const {
  const int index = block.findColumn(column);
  if (index < 0)
    throw InputError(file + ": reference has no column \"" + column + "\"; columns: " + joinColumns(block.header));
  return index;
}

double ReferenceTable::number(const ReferenceBlock& block, size_t row, int column) const {
  const std::string& text = block.rows.at(row).at(static_cast<size_t>(column));
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    throw InputError(SourceLocation{file, block.row_lines.at(row)}.prefix() + "column \"" +
                     block.header.at(static_cast<size_t>(column)) + "\" = \"" + text + "\" is not a finite number");
  return value;
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      cells.push_back(trim(cell));
      cell.clear();
    } else if (ch != '\r') {
      cell += ch;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

ReferenceTable readReferenceTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open reference file: " + std::strerror(errno));
  ReferenceTable table;
  table.file = path;
  bool in_block = false;
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::string text = trim(line);
    if (text.empty()) {
      in_block = false;
      continue;
    }
    if (text[0] == '#') continue;
    std::vector<std::string> cells = splitCsvLine(text);
    if (!in_block) {
      table.blocks.emplace_back();
      table.blocks.back().header = std::move(cells);
      in_block = true;
      continue;
    }
    ReferenceBlock& block = table.blocks.back();
    if (cells.size() != block.header.size())
      throw InputError(SourceLocation{path, line_number}.prefix() + "row has " + std::to_string(cells.size()) +
                       " cells, header has " + std::to_string(block.header.size()));
    block.rows.push_back(std::move(cells));
    block.row_lines.push_back(line_number);
  }
  if (table.blocks.empty()) throw InputError(path + ": reference file is empty");
  return table;
}

}  // namespace myospace::validate
