#pragma once
// Minimal CSV reading for the muscle tests: a header row, then rows of fields. Fields may be
// double-quoted (the reference files quote labels that contain commas).

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace myospace::test {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

inline std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      fields.push_back(field);
      field.clear();
    } else if (ch != '\r') {
      field += ch;
    }
  }
  fields.push_back(field);
  return fields;
}

inline CsvTable readCsv(const std::string& path) {
  CsvTable table;
  std::ifstream in(path);
  std::string line;
  if (std::getline(in, line)) table.header = splitCsvLine(line);
  while (std::getline(in, line))
    if (!line.empty()) table.rows.push_back(splitCsvLine(line));
  return table;
}

}  // namespace myospace::test
