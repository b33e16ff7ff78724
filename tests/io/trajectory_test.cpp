// Tests of the streaming trajectory sinks of io/trajectory.h and io/opensim_names.h: rows
// reach the file system as they come (nothing is held until the end), the target appears
// only when the sink ends (complete or marked incomplete), a sink destroyed before its end
// leaves nothing in the directory, and the OpenSim writer splits states from outputs.

#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "io/model_xml.h"
#include "io/opensim_names.h"
#include "io/table.h"
#include "io/trajectory.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> directoryEntries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// total size of the files in `dir`: a sink's temporary (named or not, the unnamed scratch
// file is counted through the file system's free space elsewhere) is among them
uintmax_t bytesInDirectory(const std::string& dir) {
  uintmax_t bytes = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) bytes += e.file_size();
  return bytes;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// 20 000 rows of 5 columns: ~1 MB of text, far above any stdio buffer (BUFSIZ is 8 KB)
constexpr int kRows = 20000;
const std::vector<std::string> kColumns = {"a.q", "a.u", "m.activation", "m.fiber_length", "m.tendon_force"};

void addRows(TrajectorySink& sink, int from, int to) {
  for (int k = from; k < to; ++k) {
    const double t = 1e-3 * k;
    sink.addRow(t, {t, 2 * t, 0.5, 0.1 + 1e-7 * k, 100.0 + k});
  }
}

}  // namespace

TEST_CASE("The CSV writer streams rows to its temporary and renames it onto the target at the end") {
  const test::ScratchDirectory dir("csv_stream");
  const std::string target = dir.file("run.csv");
  {
    CsvTrajectoryWriter writer(target);
    writer.begin(kColumns);
    addRows(writer, 0, kRows / 2);
    // half the rows are on disk already (all but the last stdio buffer), under the
    // temporary's name, not the target's
    CHECK_FALSE(fs::exists(target));
    const uintmax_t half = bytesInDirectory(dir.path());
    CHECK(half > 100000u);
    addRows(writer, kRows / 2, kRows);
    CHECK(bytesInDirectory(dir.path()) > half + 100000u);
    writer.end(true, "");
  }
  CHECK(directoryEntries(dir.path()) == std::vector<std::string>{"run.csv"});
  const std::vector<std::string> text = lines(test::readFile(target));
  REQUIRE(text.size() == kRows + 1u);
  CHECK(text[0] == "time,a.q,a.u,m.activation,m.fiber_length,m.tendon_force");
  CHECK(text[1] == "0,0,0,0.5,0.1,100");
  CHECK(text.back() == "19.999,19.999,39.998,0.5,0.1019999,20099");
}

TEST_CASE("A CSV writer destroyed before its end (an exception, a failed run) leaves no file") {
  const test::ScratchDirectory dir("csv_abandon");
  {
    CsvTrajectoryWriter writer(dir.file("run.csv"));
    writer.begin(kColumns);
    addRows(writer, 0, 1000);
  }
  CHECK(directoryEntries(dir.path()).empty());
}

TEST_CASE("An incomplete CSV run keeps its rows and ends with the failure") {
  const test::ScratchDirectory dir("csv_incomplete");
  const std::string target = dir.file("run.csv");
  {
    CsvTrajectoryWriter writer(target);
    writer.begin(kColumns);
    addRows(writer, 0, 3);
    writer.end(false, "t = 0.002 s: muscle m: fibre length -1");
  }
  const std::vector<std::string> text = lines(test::readFile(target));
  REQUIRE(text.size() == 5u);
  CHECK(text[4] == "# incomplete: t = 0.002 s: muscle m: fibre length -1");
}

TEST_CASE("The .sto writer spools rows to an unnamed scratch file and writes the header with the row count at the end") {
  const test::ScratchDirectory dir("sto_stream");
  const std::string target = dir.file("run.sto");
  {
    StoTrajectoryWriter writer(target, "run");
    writer.begin(kColumns);
    addRows(writer, 0, kRows);
    // the rows are in a file without a name (unlinked at once), so nothing the run leaves
    // if killed: the directory holds only the (still empty) temporary of the target
    CHECK_FALSE(fs::exists(target));
    CHECK(directoryEntries(dir.path()).size() == 1u);
    writer.end(true, "");
  }
  CHECK(directoryEntries(dir.path()) == std::vector<std::string>{"run.sto"});
  const std::vector<std::string> text = lines(test::readFile(target));
  REQUIRE(text.size() == 7u + kRows);
  CHECK(text[2] == "nRows=" + std::to_string(kRows));
  CHECK(text[3] == "nColumns=6");
  CHECK(text.back() == "19.999\t19.999\t39.998\t0.5\t0.1019999\t20099");
}

TEST_CASE("A .sto writer destroyed before its end leaves no file") {
  const test::ScratchDirectory dir("sto_abandon");
  {
    StoTrajectoryWriter writer(dir.file("run.sto"), "run");
    writer.begin(kColumns);
    addRows(writer, 0, 1000);
  }
  CHECK(directoryEntries(dir.path()).empty());
}

TEST_CASE("The OpenSim writer puts the state variables in the states file and every other column in the outputs file") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  const std::string coordinate = model.joints().front().coordinates.front().name;
  const std::string muscle = model.muscles().front().name;
  const std::string station = model.stations().front().name;
  const std::vector<std::string> columns = {coordinate + ".q",        coordinate + ".u",
                                            muscle + ".activation",   muscle + ".excitation",
                                            muscle + ".fiber_length", muscle + ".tendon_force",
                                            station + ".x",           "reach.error"};
  const test::ScratchDirectory dir("sto_split");
  const std::string states = dir.file("run.sto");
  const std::string outputs = openSimOutputsPath(states);
  CHECK(outputs == dir.file("run_outputs.sto"));
  {
    OpenSimStoWriter writer(model, states, outputs, "run");
    writer.begin(columns);
    for (int k = 0; k < 4; ++k) writer.addRow(0.01 * k, {1. + k, 2. + k, 3. + k, 4. + k, 5. + k, 6. + k, 7. + k, 8. + k});
    writer.end(true, "");
  }
  const Table s = readTable(states);
  const Table o = readTable(outputs);
  const bool elastic = model.muscles().front().parameters.tendon == TendonModel::Elastic;
  std::vector<std::string> state_labels = {"time", "/jointset/" + model.joints().front().name + "/" + coordinate + "/value",
                                           "/jointset/" + model.joints().front().name + "/" + coordinate + "/speed",
                                           "/forceset/" + muscle + "/activation"};
  std::vector<std::string> output_labels = {"time", "/forceset/" + muscle + "|excitation"};
  (elastic ? state_labels : output_labels).push_back("/forceset/" + muscle + (elastic ? "/" : "|") + "fiber_length");
  output_labels.insert(output_labels.end(), {"/forceset/" + muscle + "|tendon_force",
                                             "/markerset/" + station + "|location_1", "reach.error"});
  CHECK(s.columns == state_labels);
  CHECK(o.columns == output_labels);
  REQUIRE(s.numRows() == 4u);
  REQUIRE(o.numRows() == 4u);
  // row 2 (t = 0.02): q 3, u 4, activation 5; excitation 6 first among the outputs,
  // reach.error 10 last
  CHECK(s.data[0][2] == 0.02);
  CHECK(s.data[1][2] == 3.0);
  CHECK(s.data[3][2] == 5.0);
  CHECK(o.data[1][2] == 6.0);
  CHECK(o.data.back()[2] == 10.0);
}
