#pragma once
/// @file reference_table.h
/// Reference data files of the validation suite: comma-separated text with a header row,
/// cells that may be double-quoted (labels containing commas), numeric or text columns.
/// A blank line ends a block; a file may hold several blocks, each with its own header
/// (the digitised-experiment files stack curves that way). Lines starting with '#' are
/// comments.

#include <string>
#include <vector>

namespace myospace::validate {

/// One block of a reference file: a header and rows of text cells.
struct ReferenceBlock {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_lines;  ///< 1-based line of each row in the file, for messages

  /// Index of a column, -1 if absent.
  int findColumn(const std::string& name) const;
};

/// A reference file: its blocks in file order.
struct ReferenceTable {
  std::string file;
  std::vector<ReferenceBlock> blocks;

  /// The first block whose header has `column`.
  /// @throws InputError naming the file, the column and the columns there are.
  const ReferenceBlock& findBlockWithColumn(const std::string& column) const;
  /// Column index in `block`. @throws InputError as findBlockWithColumn().
  int requireColumn(const ReferenceBlock& block, const std::string& column) const;
  /// The number in row `row`, column `column` of `block`.
  /// @throws InputError "file:line: column "x" = "abc" is not a number".
  double number(const ReferenceBlock& block, size_t row, int column) const;
};

/// Splits one CSV line into cells (double quotes group, are removed; no escapes).
std::vector<std::string> splitCsvLine(const std::string& line);

/// Reads a reference file. @throws InputError "path: cannot open reference ..." or for a
/// row whose cell count differs from its header's, naming file:line.
ReferenceTable readReferenceTable(const std::string& path);

}  // namespace myospace::validate
