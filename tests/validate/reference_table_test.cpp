// Tests of the reference file reader (validation/src/validate/reference_table.h).

#include "validate/reference_table.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "common/error.h"

using namespace myospace;
using namespace myospace::validate;

namespace {

// a file in /tmp that removes itself
struct TemporaryFile {
  std::string path;
  explicit TemporaryFile(const std::string& contents) {
    char name[] = "/tmp/myospace_reference_XXXXXX";
    const int fd = ::mkstemp(name);
    REQUIRE(fd >= 0);
    ::close(fd);
    path = name;
    std::ofstream(path) << contents;
  }
  ~TemporaryFile() { std::remove(path.c_str()); }
};

}  // namespace

TEST_CASE("Quoted reference cells keep their commas") {
  const std::vector<std::string> cells = splitCsvLine("\"force_velocity(vN=v/vmax,+lengthening)\",-1.0, 0.5 ");
  REQUIRE(cells.size() == 3);
  CHECK(cells[0] == "force_velocity(vN=v/vmax,+lengthening)");
  CHECK(cells[2] == "0.5");
}

TEST_CASE("Blank lines separate blocks, each with its own header") {
  const TemporaryFile file("x,fl08\n0.5,0.1\n0.6,0.4\n\nx,fl09\n0.52,0.13\n# comment\n");
  const ReferenceTable table = readReferenceTable(file.path);
  REQUIRE(table.blocks.size() == 2);
  CHECK(table.blocks[0].rows.size() == 2);
  const ReferenceBlock& second = table.findBlockWithColumn("fl09");
  CHECK(table.number(second, 0, second.findColumn("x")) == 0.52);
  CHECK(second.row_lines[0] == 6);
  CHECK_THROWS_WITH(table.findBlockWithColumn("fl10"), Catch::Contains("no column \"fl10\"") && Catch::Contains("x, fl09"));
}

TEST_CASE("Reference errors name file and line with the bad text") {
  const TemporaryFile ragged("a,b\n1,2\n3\n");
  CHECK_THROWS_WITH(readReferenceTable(ragged.path), Catch::Contains(ragged.path + ":3:") && Catch::Contains("1 cells"));
  const TemporaryFile text("a,b\n1,x2\n");
  const ReferenceTable table = readReferenceTable(text.path);
  CHECK_THROWS_WITH(table.number(table.blocks[0], 0, 1), Catch::Contains(text.path + ":2:") && Catch::Contains("\"x2\""));
  CHECK_THROWS_AS(readReferenceTable("/nonexistent/reference.csv"), InputError);
}
