// Tests of io/opensim_names.h and the .sto writer of io/trajectory.h: a small model's
// columns get OpenSim 4's state and output names (the names OpenSim 4.6's
// Model.getStateVariableNames() and Output.getPathName() give, e.g.
// "/jointset/ground_block/block_tz/value" and "/forceset/muscle1|tendon_force" for
// Tug_of_War), and the file has the header OpenSim's Storage and STOFileAdapter read.

#include "io/opensim_names.h"

#include <cstdio>
#include <sstream>
#include <unistd.h>

#include "io/model_xml.h"
#include "io/table.h"
#include "io/trajectory.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// two joints (so a coordinate's joint is looked up, not guessed), one muscle, one station
Model twoLinkModel() {
  return parseModelXml(R"(<myospace_model version="1" name="two_link">
  <bodies>
    <body name="upper" mass="1.5" mass_center="0 -0.25 0" inertia="0.03 0.001 0.03"/>
    <body name="lower" mass="1" mass_center="0 -0.2 0" inertia="0.02 0.001 0.02"/>
  </bodies>
  <joints>
    <joint name="shoulder" kind="pin" parent="ground" child="upper">
      <coordinate name="shoulder_angle" range="-2 2"/>
    </joint>
    <joint name="elbow" kind="pin" parent="upper" child="lower">
      <coordinate name="elbow_angle" range="-2 2"/>
    </joint>
  </joints>
  <stations>
    <station name="tip" body="lower" location="0 -0.4 0"/>
  </stations>
  <muscles>
    <muscle name="flexor" max_isometric_force="100" optimal_fiber_length="0.1" tendon_slack_length="0.2">
      <path>
        <fixed_point body="ground" location="0.05 0 0"/>
        <fixed_point body="upper" location="0.02 -0.2 0"/>
      </path>
    </muscle>
  </muscles>
</myospace_model>
)",
                       "two_link.xml");
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> cells;
  size_t begin = 0;
  for (size_t tab; (tab = line.find('\t', begin)) != std::string::npos; begin = tab + 1)
    cells.push_back(line.substr(begin, tab - begin));
  cells.push_back(line.substr(begin));
  return cells;
}

// in this program's scratch directory: unique per run, removed at exit
std::string temporaryPath(const std::string& stem) { return test::programScratchDirectory().file(stem + ".sto"); }

}  // namespace

TEST_CASE("coordinate and muscle columns get OpenSim 4's state names, with the joint that owns the coordinate") {
  const std::vector<std::string> names = openSimColumnNames(
      twoLinkModel(), {"shoulder_angle.q", "shoulder_angle.u", "elbow_angle.q", "elbow_angle.u",
                       "flexor.activation", "flexor.fiber_length"});
  CHECK(names == std::vector<std::string>{"/jointset/shoulder/shoulder_angle/value",
                                          "/jointset/shoulder/shoulder_angle/speed",
                                          "/jointset/elbow/elbow_angle/value", "/jointset/elbow/elbow_angle/speed",
                                          "/forceset/flexor/activation", "/forceset/flexor/fiber_length"});
}

TEST_CASE("muscle quantities that are not OpenSim states get the muscle's output names, stations a marker's location") {
  const std::vector<std::string> names = openSimColumnNames(
      twoLinkModel(), {"flexor.excitation", "flexor.tendon_force", "tip.x", "tip.y", "tip.z"});
  CHECK(names == std::vector<std::string>{"/forceset/flexor|excitation", "/forceset/flexor|tendon_force",
                                          "/markerset/tip|location_1", "/markerset/tip|location_2",
                                          "/markerset/tip|location_3"});
}

TEST_CASE("columns that are not model states or outputs keep their names") {
  // a controller's task columns, a muscle column the controller adds, a quantity a
  // coordinate does not have, and a name without a quantity
  const std::vector<std::string> columns = {"reach.x", "reach.error", "flexor.desired_activation",
                                            "elbow_angle.error", "tip.w", "time_of_day"};
  CHECK(openSimColumnNames(twoLinkModel(), columns) == columns);
}

TEST_CASE("the .sto file has OpenSim's version 1 header, the given labels and tab-separated rows") {
  Trajectory t;
  t.columns = {"elbow_angle.q", "flexor.activation"};
  t.times = {0.0, 0.01, 0.02};
  t.values = {0.1, 0.05, 0.2, 0.25, 0.3, 0.5};
  const std::vector<std::string> labels = openSimColumnNames(twoLinkModel(), t.columns);
  const std::string path = temporaryPath("sto_header");
  writeTrajectorySto(t, path, "two_link_run", labels);
  const std::vector<std::string> lines = splitLines(test::readFile(path));

  REQUIRE(lines.size() == 7 + t.numRows());
  CHECK(lines[0] == "two_link_run");
  CHECK(lines[1] == "version=1");
  CHECK(lines[2] == "nRows=3");
  CHECK(lines[3] == "nColumns=3");  // counts time
  CHECK(lines[4] == "inDegrees=no");
  CHECK(lines[5] == "endheader");
  CHECK(splitTabs(lines[6]) ==
        std::vector<std::string>{"time", "/jointset/elbow/elbow_angle/value", "/forceset/flexor/activation"});
  CHECK(splitTabs(lines[8]) == std::vector<std::string>{"0.01", "0.2", "0.25"});
  for (size_t r = 7; r < lines.size(); ++r) CHECK(splitTabs(lines[r]).size() == 3);

  // and our own table reader gives back the values under the new labels
  const Table back = readTable(path);
  REQUIRE(back.findColumn("/forceset/flexor/activation") == 2);
  CHECK(back.data[2] == std::vector<double>{0.05, 0.25, 0.5});
  std::remove(path.c_str());
}

TEST_CASE("an incomplete run's failure stays on one header line of the .sto file") {
  Trajectory t;
  t.columns = {"elbow_angle.q"};
  t.times = {0.0};
  t.values = {0.1};
  t.complete = false;
  t.failure = "CVODE: error test failed\nat t = 0.0123\ts";
  const std::string path = temporaryPath("sto_incomplete");
  writeTrajectorySto(t, path, "run");
  const std::vector<std::string> lines = splitLines(test::readFile(path));
  REQUIRE(lines.size() == 9);
  CHECK(lines[5] == "incomplete=CVODE: error test failed at t = 0.0123 s");
  CHECK(lines[6] == "endheader");
  CHECK(lines[7] == "time\telbow_angle.q");  // without labels the column names are kept
  std::remove(path.c_str());
}
