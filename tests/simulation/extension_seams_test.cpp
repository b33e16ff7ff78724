// The extension seams (docs/architecture.md, "Extension seams"): each test adds a new kind
// in test code only, through the seam's registration, and uses it as a shipped kind is
// used. Nothing in lib/ knows these kinds: that one file suffices is what is tested.
//
// Independent computations: the rows a new output format writes are compared with the
// rows the in-memory recorder keeps for the same run (the same numbers, printed by the
// test's own formatting); a new task kind, the midpoint of two stations, drives the arm as
// the built-in station task on the body point that is that midpoint does (the same task
// function, computed another way).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "control/task_kinds.h"
#include "io/model_xml.h"
#include "io/output_format.h"
#include "io/scenario_xml.h"
#include "sim/simulation.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

// ---- a new output format: tab-separated values, in this file only ----
class TsvSink : public TrajectorySink {
 public:
  explicit TsvSink(std::string path) : m_path(std::move(path)) {}
  void begin(const std::vector<std::string>& columns) override {
    m_text << "time";
    for (const std::string& c : columns) m_text << '\t' << c;
    m_text << '\n';
  }
  void addRow(double time, const std::vector<double>& values) override {
    m_text << format(time);
    for (double v : values) m_text << '\t' << format(v);
    m_text << '\n';
  }
  void end(bool complete, const std::string& failure) override {
    if (!complete) m_text << "# incomplete: " << failure << '\n';
    std::ofstream(m_path) << m_text.str();
  }
  static std::string format(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
  }

 private:
  std::string m_path;
  std::ostringstream m_text;
};

void registerTsvOnce() {
  static const bool registered = [] {
    OutputFormat tsv;
    tsv.word = "tsv";
    tsv.extension = ".tsv";
    tsv.description = "tab-separated values (a test's format)";
    tsv.make_sink = [](const OutputTarget& target) { return std::make_unique<TsvSink>(target.path); };
    registerOutputFormat(std::move(tsv));
    return true;
  }();
  (void)registered;
}

// ---- a new task kind: the midpoint of two stations, in this file only ----
class MidpointTask : public Task {
 public:
  MidpointTask(std::string name, int body_a, Vec3 point_a, int body_b, Vec3 point_b)
      : Task(std::move(name)), m_a{body_a, point_a}, m_b{body_b, point_b} {}
  int getDimension() const override { return 2; }
  std::vector<std::string> getCoordinateNames() const override { return {"x", "y"}; }
  void calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const override {
    const Vec3 p = 0.5 * (skeleton.calcStationPosition(m_a.body, m_a.point) +
                          skeleton.calcStationPosition(m_b.body, m_b.point));
    const Vec3 v = 0.5 * (skeleton.calcStationVelocity(m_a.body, m_a.point) +
                          skeleton.calcStationVelocity(m_b.body, m_b.point));
    const Vec3 bias = 0.5 * (skeleton.calcStationBiasAcceleration(m_a.body, m_a.point) +
                             skeleton.calcStationBiasAcceleration(m_b.body, m_b.point));
    skeleton.calcStationJacobian(m_a.body, m_a.point, kin.scratch);
    MatrixX J = 0.5 * kin.scratch;
    skeleton.calcStationJacobian(m_b.body, m_b.point, kin.scratch);
    J += 0.5 * kin.scratch;
    kin.x = p.head<2>();
    kin.xdot = v.head<2>();
    kin.bias = bias.head<2>();
    kin.J = J.topRows(2);
  }

 private:
  struct Point {
    int body;
    Vec3 point;
  } m_a, m_b;
};

void registerMidpointOnce() {
  static const bool registered = [] {
    TaskKind midpoint;
    midpoint.word = "midpoint";
    midpoint.attributes = {"station_a", "station_b"};
    midpoint.description = "the x, y midpoint of two stations (a test's kind)";
    midpoint.make = [](const TaskAttributes& a, const Skeleton& skeleton) -> std::shared_ptr<const Task> {
      const Model& model = skeleton.model();
      auto station = [&](const char* attribute) {
        const std::string name = a.requireString(attribute);
        const int s = model.findStationIndex(name);
        if (s < 0) a.fail(std::string(attribute) + " = \"" + name + "\" is not a station of the model");
        return model.stations()[static_cast<size_t>(s)];
      };
      const Station sa = station("station_a"), sb = station("station_b");
      return std::make_shared<MidpointTask>(a.taskName(), model.findBodyIndex(sa.body), sa.location,
                                            model.findBodyIndex(sb.body), sb.location);
    };
    registerTaskKind(std::move(midpoint));
    return true;
  }();
  (void)registered;
}

Scenario reachWith(const std::string& task_attributes) {
  test::ScratchDirectory scratch("seam_task");
  const std::string file = scratch.file("reach.xml");
  std::ofstream(file) << R"(<scenario name="seam_task" version="1">
  <model file=")" + test::repoPath("data/models/planar_arm.xml") + R"("/>
  <time start="0" end="0.4"/>
  <integrator relative_tolerance="1e-9" absolute_tolerance="1e-9"/>
  <output rate="100"/>
  <controller actuation="torques" rate="0">
    <task name="grip" )" + task_attributes + R"( kx="100" kv="20">
      <target value="0.16 0.52" start="0" duration="0.3"/>
    </task>
    <posture potential="joint_centering" kp="0.3" kd="3"/>
  </controller>
</scenario>)";
  return readScenarioXml(file);
}

std::string scenarioText(const std::string& format) {
  return R"(<scenario name="seam" version="1">
  <model file=")" + test::repoPath("data/models/planar_arm.xml") + R"("/>
  <time start="0" end="0.05"/>
  <output format=")" + format + R"(" rate="200"/>
  <excitations default="0.2"/>
</scenario>)";
}

}  // namespace

TEST_CASE("an output format registered in test code is read from a scenario and gets the rows", "[seam][output]") {
  test::ScratchDirectory scratch("seam_output");
  const std::string scenario_file = scratch.file("seam.xml");
  // before registration the word is unknown, and the error lists the formats there are
  std::ofstream(scenario_file) << scenarioText("tsv");
  if (!findOutputFormat("tsv"))
    REQUIRE_THROWS_WITH(readScenarioXml(scenario_file), Contains("seam.xml:4") && Contains("format = \"tsv\"") &&
                                                            Contains("allowed: csv, sto"));
  registerTsvOnce();
  REQUIRE_THROWS_WITH(registerOutputFormat(*findOutputFormat("tsv")), Contains("already registered"));
  CHECK(outputFormatForFile("run.tsv") == findOutputFormat("tsv"));
  CHECK(outputFormatList() == "csv, sto, tsv");

  const Scenario scenario = readScenarioXml(scenario_file);
  REQUIRE(scenario.output.format == "tsv");
  const Model model = readModelXml(scenario.model_file);
  const std::string out = scratch.file("seam.tsv");
  Simulation streamed(model, scenario);
  const std::unique_ptr<TrajectorySink> sink = makeTrajectoryWriter(out, scenario.output.format, scenario.name, &model);
  const RunOutcome outcome = streamed.run(*sink);
  REQUIRE(outcome.complete);

  Simulation recorded(model, scenario);
  const Trajectory t = recorded.run();
  REQUIRE(t.complete);
  REQUIRE(outcome.rows == t.numRows());
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  std::string header = "time";
  for (const std::string& c : t.columns) header += "\t" + c;
  CHECK(line == header);
  for (size_t r = 0; r < t.numRows(); ++r) {
    REQUIRE(std::getline(in, line));
    std::string expected = TsvSink::format(t.times[r]);
    for (size_t c = 0; c < t.columns.size(); ++c) expected += "\t" + TsvSink::format(t.values[r * t.columns.size() + c]);
    CHECK(line == expected);  // the same run, bit for bit (%.17g round-trips doubles)
  }
  CHECK_FALSE(std::getline(in, line));
}

TEST_CASE("a task kind registered in test code drives the controller like the built-in kind it equals",
          "[seam][task]") {
  const Scenario midpoint = reachWith(R"(kind="midpoint" station_a="hand" station_b="wrist_point")");
  const Model model = readModelXml(midpoint.model_file);
  // unknown until registered: the error names the task's element and the kinds there are
  if (!findTaskKind("midpoint"))
    REQUIRE_THROWS_WITH(Simulation(model, midpoint), Contains("reach.xml:7") && Contains("<task name=\"grip\">") &&
                                                         Contains("kind = \"midpoint\" is not a task kind") &&
                                                         Contains("station, orientation, center_of_mass, coordinate"));
  registerMidpointOnce();
  CHECK_THROWS_WITH(Simulation(model, reachWith(R"(kind="midpoint" station_a="hand" station_b="nose")")),
                    Contains("station_b = \"nose\" is not a station of the model"));
  CHECK_THROWS_WITH(Simulation(model, reachWith(R"(kind="midpoint" station_a="hand" station_b="wrist_point" axes="x")")),
                    Contains("axes does not apply to a task of kind midpoint (its attributes: station_a, station_b)"));

  // hand at 0.15 m and wrist_point at 0 on the hand body: their midpoint is the hand body's
  // point 0.075 0 0, a built-in station task
  const Scenario station = reachWith(R"(kind="station" body="hand" point="0.075 0 0" axes="x y")");
  Simulation by_kind(model, midpoint), built_in(model, station);
  const Trajectory a = by_kind.run(), b = built_in.run();
  REQUIRE(a.complete);
  REQUIRE(b.complete);
  REQUIRE(a.numRows() == b.numRows());
  for (const char* column : {"grip.actual_x", "grip.actual_y", "grip.error", "shoulder.q", "elbow.q", "wrist.q"}) {
    INFO(column);
    const std::vector<double> x = a.column(column), y = b.column(column);
    double worst = 0;
    for (size_t r = 0; r < x.size(); ++r) worst = std::max(worst, std::abs(x[r] - y[r]));
    // one task function computed two ways (round-off, 1e-16), carried through a 0.4 s run at
    // rtol 1e-9: the integrators' paths may differ by a few tolerances
    CHECK(worst < 1e-7);
  }
  // and the motion is a real reach: the point moves by centimetres
  const std::vector<double> x = a.column("grip.actual_x"), y = a.column("grip.actual_y");
  CHECK(std::hypot(x.back() - x.front(), y.back() - y.front()) > 0.01);
}
