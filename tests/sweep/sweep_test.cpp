// The sweep module: the reader's errors (file:line), the designs (closed-form layouts,
// Latin hypercube strata, the normal quantile), parameter paths applied to the model and
// scenario, and runs: metrics equal to a plain Simulation's trajectory, a run with an
// impossible parameter recorded with its reason.

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <tuple>

#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "sim/simulation.h"
#include "sweep/results.h"
#include "sweep/sweep.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;
using namespace myospace::sweep;

namespace {

const std::string kFile = "study.xml";

Sweep parse(const std::string& body) {
  return parseSweepXml("<sweep name=\"t\">\n" + body + "</sweep>\n", kFile, test::repoPath("data/sweeps"));
}

// the InputError of a bad sweep: its line and that the message holds `text`
void requireError(const std::string& body, int line, const std::string& text) {
  try {
    parse(body);
    FAIL("no error for: " << body);
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.location().file == kFile);
    CHECK(e.location().line == line);
    CHECK(std::string(e.what()).find(text) != std::string::npos);
  }
}

const char* kScenario = "  <scenario file=\"../scenarios/arm_feedforward.xml\" end=\"0.05\"/>\n";

// a short feed-forward scenario of the planar arm (in code: no file)
Scenario feedforward(const Model&) {
  Scenario s = readScenarioXml(test::repoPath("data/scenarios/arm_feedforward.xml"));
  s.end_time = 0.05;
  return s;
}

}  // namespace

TEST_CASE("sweep reader: bad files name file, line, element and value", "[sweep]") {
  // line 1 is <sweep>; the body starts on line 2
  requireError("  <design kind=\"grid\"/>\n", 1, "missing <scenario");
  requireError(std::string(kScenario) + "  <design kind=\"spiral\"/>\n", 3, "kind = \"spiral\" is not a design");
  requireError(std::string(kScenario) + "  <design kind=\"random\" samples=\"0\"/>\n", 3, "samples = 0");
  requireError(std::string(kScenario) + "  <design kind=\"random\" samples=\"4\" seed=\"-3\"/>\n", 3, "seed = \"-3\"");
  requireError(std::string(kScenario) + "  <design kind=\"grid\" samples=\"4\"/>\n", 3, "samples is for random");
  requireError(std::string(kScenario) + "  <design kind=\"grid\"/>\n  <parameters>\n    <parameter path=\"muscle[*].max_isometric_force\"/>\n  </parameters>\n",
               5, "missing values=");
  requireError(std::string(kScenario) + "  <design kind=\"grid\"/>\n  <parameters>\n    <parameter path=\"muscle[*.x\" values=\"1\"/>\n  </parameters>\n",
               5, "path = \"muscle[*.x\" is not a parameter path");
  requireError(std::string(kScenario) + "  <design kind=\"grid\"/>\n  <parameters>\n    <parameter path=\"posture.kp\" values=\"1 x\"/>\n  </parameters>\n",
               5, "values");
  requireError(std::string(kScenario) + "  <design kind=\"latin_hypercube\" samples=\"8\"/>\n  <parameters>\n"
               "    <parameter path=\"posture.kp\" distribution=\"uniform\" low=\"2\" high=\"1\"/>\n  </parameters>\n",
               5, "low = 2, high = 1; must have low < high");
  requireError(std::string(kScenario) + "  <design kind=\"random\" samples=\"8\"/>\n  <parameters>\n"
               "    <parameter path=\"posture.kp\" distribution=\"normal\" mean=\"1\" sd=\"1\" low=\"0\"/>\n  </parameters>\n",
               5, "low is not a parameter of distribution = \"normal\"");
  requireError(std::string(kScenario) + "  <design kind=\"list\"/>\n  <parameters>\n    <parameter path=\"posture.kp\" values=\"1 2\"/>\n"
               "    <parameter path=\"posture.kd\" values=\"1 2 3\"/>\n  </parameters>\n",
               6, "3 values; the list design needs as many as the first parameter's (2)");
  requireError(std::string(kScenario) + "  <design kind=\"one_at_a_time\"/>\n  <parameters>\n    <parameter path=\"posture.kp\" values=\"1 2\"/>\n  </parameters>\n",
               5, "missing nominal");
  requireError(std::string(kScenario) + "  <design kind=\"grid\"/>\n  <parameters>\n    <parameter path=\"posture.kp\" values=\"1\"/>\n  </parameters>\n"
               "  <metrics>\n    <metric kind=\"final\"/>\n  </metrics>\n",
               8, "missing required attribute \"column\"");
  requireError(std::string(kScenario) + "  <design kind=\"grid\"/>\n  <parameters>\n    <parameter path=\"posture.kp\" values=\"1\"/>\n  </parameters>\n"
               "  <metrics>\n    <metric kind=\"final\" column=\"elbow.q\"/>\n    <metric kind=\"final\" column=\"elbow.q\"/>\n  </metrics>\n",
               9, "already a column");
  requireError(std::string(kScenario) + "  <design kind=\"grid\"/>\n  <parameters>\n    <parameter path=\"posture.kp\" name=\"a,b\" values=\"1\"/>\n  </parameters>\n",
               5, "may not hold commas");
  requireError(std::string(kScenario) + "  <bogus/>\n", 3, "bogus");
}

TEST_CASE("sweep paths: resolved against the base model, errors name the line", "[sweep]") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  const Scenario base = feedforward(model);
  auto runnerError = [&](const std::string& path, const std::string& text) {
    const Sweep s = parse(std::string(kScenario) + "  <design kind=\"grid\"/>\n  <parameters>\n    <parameter path=\"" + path +
                          "\" values=\"1\"/>\n  </parameters>\n");
    try {
      SweepRunner r(s, model, base);
      FAIL("no error for " << path);
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(e.location().line == 5);
      CHECK(std::string(e.what()).find(text) != std::string::npos);
    }
  };
  runnerError("muscle[x*].max_isometric_force", "[x*] matches no muscle");
  runnerError("muscle[*].strength", "\"strength\" is not a muscle parameter");
  runnerError("muscle.max_isometric_force", "needs a selector");
  runnerError("joint[*].mass", "\"joint\" is not a parameter kind");
  runnerError("excitation[m1_*].value", "the signal of muscle m1_shoulder_flexor is step");
  runnerError("posture.kp", "no controller");
  runnerError("initial[elbow].angle", "has value and speed");

  SECTION("scale, add and set change exactly what the path names") {
    const Sweep s = parse(std::string(kScenario) + "  <design kind=\"grid\"/>\n  <parameters>\n"
                          "    <parameter path=\"muscle[m?_elbow_*].max_isometric_force\" mode=\"scale\" values=\"2\"/>\n"
                          "    <parameter path=\"initial[elbow].value\" mode=\"add\" values=\"0.25\"/>\n"
                          "    <parameter path=\"excitation[m1_shoulder_flexor].after\" mode=\"set\" values=\"0.5\"/>\n"
                          "    <parameter path=\"excitation[m2_*].value\" mode=\"set\" values=\"0.2\"/>\n"
                          "    <parameter path=\"body[hand].mass\" mode=\"scale\" values=\"3\"/>\n"
                          "    <parameter path=\"integrator.max_step\" mode=\"set\" values=\"0.005\"/>\n"
                          "  </parameters>\n");
    SweepRunner runner(s, model, base);
    CHECK(runner.header() ==
          "run,status,muscle[m?_elbow_*].max_isometric_force,initial[elbow].value,excitation[m1_shoulder_flexor].after,"
          "excitation[m2_*].value,body[hand].mass,integrator.max_step,failure");
    Model m = model;
    Scenario sc;
    runner.buildRun(0, m, sc);
    for (size_t i = 0; i < model.muscles().size(); ++i) {
      const std::string& name = model.muscles()[i].name;
      // the glob m?_elbow_* : m3_elbow_flexor, m4_elbow_extensor, m9_elbow_wrist_flexor
      const bool elbow = name == "m3_elbow_flexor" || name == "m4_elbow_extensor" || name == "m9_elbow_wrist_flexor";
      CHECK(m.muscles()[i].parameters.max_isometric_force ==
            (elbow ? 2 : 1) * model.muscles()[i].parameters.max_isometric_force);
      CHECK(m.muscles()[i].parameters.optimal_fiber_length == model.muscles()[i].parameters.optimal_fiber_length);
    }
    const int elbow = model.findCoordinateIndex("elbow");
    CHECK(sc.initial_values.at("elbow") == model.coordinate(elbow).default_value + 0.25);
    CHECK(sc.excitations.at("m1_shoulder_flexor").after == 0.5);
    CHECK(sc.excitations.at("m1_shoulder_flexor").before == base.excitations.at("m1_shoulder_flexor").before);
    // m2 had the default excitation (a constant): it gets a copy, set
    CHECK(sc.excitations.at("m2_shoulder_extensor").value == 0.2);
    CHECK(base.excitations.count("m2_shoulder_extensor") == 0);
    CHECK(m.bodies()[static_cast<size_t>(model.findBodyIndex("hand") - 1)].mass ==
          3 * model.bodies()[static_cast<size_t>(model.findBodyIndex("hand") - 1)].mass);
    CHECK(sc.integrator.max_step == 0.005);
    CHECK(sc.integrator.relative_tolerance == base.integrator.relative_tolerance);
    CHECK(sc.end_time == 0.05);  // the sweep's <scenario end>
  }

  SECTION("each: one parameter per matched muscle, named by it") {
    const Sweep s = parse(std::string(kScenario) + "  <design kind=\"one_at_a_time\"/>\n  <parameters>\n"
                          "    <parameter path=\"muscle[m[78]_*].tendon_slack_length\" mode=\"scale\" each=\"true\" values=\"0.9 1.1\"/>\n"
                          "  </parameters>\n");
    SweepRunner runner(s, model, base);
    CHECK(runner.header() == "run,status,m7_wrist_flexor.tendon_slack_length,m8_wrist_extensor.tendon_slack_length,failure");
    CHECK(runner.design().runCount() == 5);
    Model m = model;
    Scenario sc;
    runner.buildRun(3, m, sc);  // the second parameter's first value
    const int m7 = model.findMuscleIndex("m7_wrist_flexor"), m8 = model.findMuscleIndex("m8_wrist_extensor");
    CHECK(m.muscles()[size_t(m7)].parameters.tendon_slack_length == model.muscles()[size_t(m7)].parameters.tendon_slack_length);
    CHECK(m.muscles()[size_t(m8)].parameters.tendon_slack_length == 0.9 * model.muscles()[size_t(m8)].parameters.tendon_slack_length);
  }
}

TEST_CASE("sweep designs: grid, list, one at a time, random, Latin hypercube", "[sweep]") {
  SECTION("grid: every combination, the first parameter slowest") {
    const Sweep s = parse(std::string(kScenario) + "  <design kind=\"grid\"/>\n  <parameters>\n"
                          "    <parameter path=\"posture.kp\" values=\"1 2\"/>\n"
                          "    <parameter path=\"posture.kd\" from=\"10\" to=\"30\" count=\"3\"/>\n  </parameters>\n");
    const Design d(s);
    REQUIRE(d.runCount() == 6);
    const std::vector<std::vector<double>> expected{{1, 10}, {1, 20}, {1, 30}, {2, 10}, {2, 20}, {2, 30}};
    for (long i = 0; i < 6; ++i) CHECK(d.values(i) == expected[size_t(i)]);
  }
  SECTION("one at a time: the baseline, then each parameter alone") {
    const Sweep s = parse(std::string(kScenario) + "  <design kind=\"one_at_a_time\"/>\n  <parameters>\n"
                          "    <parameter path=\"posture.kp\" mode=\"scale\" values=\"0.5 2\"/>\n"
                          "    <parameter path=\"posture.kd\" mode=\"set\" nominal=\"3\" values=\"1\"/>\n  </parameters>\n");
    const Design d(s);
    REQUIRE(d.runCount() == 4);
    const std::vector<std::vector<double>> expected{{1, 3}, {0.5, 3}, {2, 3}, {1, 1}};
    const std::vector<int> varied{-1, 0, 0, 1};
    for (long i = 0; i < 4; ++i) {
      CHECK(d.values(i) == expected[size_t(i)]);
      CHECK(d.variedParameter(i) == varied[size_t(i)]);
    }
  }
  SECTION("Latin hypercube: one sample in each of the N equal-probability strata of every parameter") {
    const long n = 50;
    const Sweep s = parse(std::string(kScenario) + "  <design kind=\"latin_hypercube\" samples=\"50\" seed=\"42\"/>\n  <parameters>\n"
                          "    <parameter path=\"posture.kp\" distribution=\"uniform\" low=\"2\" high=\"4\"/>\n"
                          "    <parameter path=\"posture.kd\" distribution=\"normal\" mean=\"1\" sd=\"0.5\"/>\n"
                          "    <parameter path=\"task[*].kx\" distribution=\"lognormal\" median=\"100\" log_sd=\"0.2\"/>\n"
                          "  </parameters>\n");
    const Design d(s);
    REQUIRE(d.runCount() == n);
    std::vector<std::set<long>> strata(3);
    for (long i = 0; i < n; ++i) {
      const std::vector<double> v = d.values(i);
      // each value's probability (the distribution's CDF, closed form) names its stratum
      const double p[3] = {(v[0] - 2) / 2, 0.5 * std::erfc(-(v[1] - 1) / 0.5 / std::sqrt(2.0)),
                           0.5 * std::erfc(-std::log(v[2] / 100) / 0.2 / std::sqrt(2.0))};
      for (int j = 0; j < 3; ++j) strata[size_t(j)].insert(static_cast<long>(std::floor(p[j] * n)));
    }
    for (int j = 0; j < 3; ++j) CHECK(strata[size_t(j)].size() == size_t(n));
    // the same sweep gives the same values: they depend on (seed, run) only
    const Design again(s);
    for (long i = n; i-- > 0;) CHECK(again.values(i) == d.values(i));
  }
  SECTION("random: independent of the order runs are asked for; another seed, other values") {
    const Sweep s = parse(std::string(kScenario) + "  <design kind=\"random\" samples=\"1000\" seed=\"7\"/>\n  <parameters>\n"
                          "    <parameter path=\"posture.kp\" distribution=\"uniform\" low=\"0\" high=\"1\"/>\n  </parameters>\n");
    const Design d(s);
    double sum = 0;
    for (long i = 0; i < 1000; ++i) {
      const double v = d.values(i)[0];
      REQUIRE(v > 0);
      REQUIRE(v < 1);
      sum += v;
    }
    // mean of 1000 U(0,1): sd 1/sqrt(12000) = 0.0091; 5 sd
    CHECK(sum / 1000 == Approx(0.5).margin(0.046));
    CHECK(d.values(999) == Design(s).values(999));
    Sweep other = s;
    other.seed = 8;
    CHECK(Design(other).values(3) != d.values(3));
  }
  SECTION("normal quantile: against known values and its own inverse") {
    CHECK(normalQuantile(0.5) == Approx(0).margin(1e-15));
    CHECK(normalQuantile(0.975) == Approx(1.959963984540054).epsilon(1e-14));  // tabulated
    CHECK(normalQuantile(1e-10) == Approx(-6.361340902404056).epsilon(1e-12));  // tabulated
    for (double p : {1e-8, 0.01, 0.2, 0.6, 0.9, 0.999}) {
      const double x = normalQuantile(p);
      CHECK(0.5 * std::erfc(-x / std::sqrt(2.0)) == Approx(p).epsilon(1e-13));
    }
  }
}

TEST_CASE("sweep runs: metrics from the streamed trajectory, impossible values recorded", "[sweep]") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  const Scenario base = feedforward(model);
  const Sweep s = parse(std::string(kScenario) + "  <design kind=\"list\"/>\n  <parameters>\n"
                        "    <parameter path=\"muscle[m3_elbow_flexor].max_isometric_force\" mode=\"set\" values=\"800 -5\"/>\n"
                        "  </parameters>\n  <metrics>\n"
                        "    <metric kind=\"final\" column=\"elbow.q\"/>\n"
                        "    <metric kind=\"peak\" column=\"elbow.u\"/>\n"
                        "    <metric kind=\"mean\" column=\"m3_elbow_flexor.activation\"/>\n"
                        "    <metric kind=\"steps\"/>\n"
                        "  </metrics>\n");
  SweepRunner runner(s, model, base);
  const RunResult ok = runner.run(0);
  const RunResult bad = runner.run(1);

  // the same run by hand: the plain Simulation of the modified model
  ModelData data = model.data();
  data.muscles[size_t(model.findMuscleIndex("m3_elbow_flexor"))].parameters.max_isometric_force = 800;
  const Model modified(data);
  Simulation sim(modified, base);
  const Trajectory t = sim.run();
  REQUIRE(t.complete);
  const std::vector<double> q = t.column("elbow.q"), u = t.column("elbow.u"), a = t.column("m3_elbow_flexor.activation");
  double peak = 0, mean = 0;
  for (double x : u) peak = std::max(peak, std::fabs(x));
  for (double x : a) mean += x;  // summed, then divided: the order the sink adds in
  mean /= double(a.size());
  CHECK(ok.ok);
  CHECK(ok.row == "0,ok,800," + formatValue(q.back()) + "," + formatValue(peak) + "," + formatValue(mean) + "," +
                      std::to_string(sim.statistics().steps) + ",");

  CHECK_FALSE(bad.ok);
  INFO(bad.row);
  CHECK(bad.row.rfind("1,invalid,-5,,,,,", 0) == 0);
  CHECK(bad.row.find("max_isometric_force") != std::string::npos);

  SECTION("a metric naming a column the outputs lack stops the sweep") {
    const Sweep s2 = parse(std::string(kScenario) + "  <design kind=\"list\"/>\n  <parameters>\n"
                           "    <parameter path=\"initial[elbow].value\" values=\"1\"/>\n  </parameters>\n"
                           "  <metrics>\n    <metric kind=\"final\" column=\"elbow.angle\"/>\n  </metrics>\n");
    SweepRunner r2(s2, model, base);
    // found before any run, from the base's initial state
    CHECK_THROWS_AS(r2.checkMetricColumns(), SweepDefinitionError);
    CHECK_NOTHROW(runner.checkMetricColumns());
    try {
      r2.run(0);
      FAIL("no error");
    } catch (const SweepDefinitionError& e) {
      CHECK(e.location().line == 8);
      CHECK(std::string(e.what()).find("column \"elbow.angle\" is not an output") != std::string::npos);
    }
  }
}

TEST_CASE("sweep results: CSV fields, the journal, sensitivities of a known line", "[sweep]") {
  CHECK(csvField("plain") == "plain");
  CHECK(csvField("a, b \"c\"\nd") == "\"a, b \"\"c\"\" d\"");
  CHECK(journalName(1, 1) == "journal.txt");
  CHECK(journalName(3, 16) == "journal-shard-3-of-16.txt");

  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  const Scenario base = feedforward(model);
  const Sweep s = parse(std::string(kScenario) + "  <design kind=\"latin_hypercube\" samples=\"20\" seed=\"3\"/>\n  <parameters>\n"
                        "    <parameter path=\"body[hand].mass\" distribution=\"uniform\" low=\"0.2\" high=\"0.6\"/>\n"
                        "  </parameters>\n  <metrics>\n    <metric kind=\"final\" column=\"elbow.q\"/>\n  </metrics>\n");
  SweepRunner runner(s, model, base);
  // made-up results on the line y = 2 x + 1 (run 4 failed): slope 2, standardised 1
  std::map<long, JournalEntry> entries;
  double lo = 1e9, hi = -1e9;
  for (long i = 0; i < 20; ++i) {
    const double x = runner.design().values(i)[0];
    const bool ok = i != 4;
    if (ok) lo = std::min(lo, x), hi = std::max(hi, x);
    entries[i] = {i, 0.5, runner.row(i, ok ? "ok" : "failed", {2 * x + 1}, ok ? "" : "made up, failed")};
  }
  const std::vector<Sensitivity> sens = computeSensitivities(runner, entries);
  REQUIRE(sens.size() == 1);
  CHECK(sens[0].runs == 19);
  CHECK(sens[0].slope == Approx(2).epsilon(1e-12));
  CHECK(sens[0].effect == Approx(2 * (hi - lo)).epsilon(1e-12));
  CHECK(sens[0].standardized == Approx(1).epsilon(1e-12));
  // the rows read back as written
  const SummaryRow failed = parseSummaryRow(entries[4].row, 2);
  CHECK(failed.index == 4);
  CHECK(failed.status == "failed");
  CHECK(failed.values[0] == runner.design().values(4)[0]);
  CHECK(std::isnan(failed.values[1]));
  CHECK(failed.failure == "made up, failed");

  SECTION("the journal: appended lines read back; another fingerprint is refused at line 1") {
    const test::ScratchDirectory dir("sweep_journal");
    {
      ResultJournal journal(dir.path(), "journal.txt", runner.fingerprint(), 20);
      RunResult r;
      r.index = 7;
      r.row = entries[7].row;
      journal.append(r);
      // a second writer of the same journal is refused while the first holds it
      CHECK_THROWS_WITH(ResultJournal(dir.path(), "journal.txt", runner.fingerprint(), 20),
                        Catch::Contains("another process is running this sweep"));
    }
    const auto read = readJournals(dir.path(), runner.fingerprint(), 20);
    REQUIRE(read.size() == 1);
    CHECK(read.at(7).row == entries[7].row);
    CHECK_THROWS_WITH(readJournals(dir.path(), "0123456789abcdef", 20),
                      Catch::Contains("journal.txt:1: the results of another sweep"));
  }
}

TEST_CASE("sweep: the shipped sweep files read, resolve and have their documented runs", "[sweep]") {
  for (const auto& [file, runs, parameters] :
       std::vector<std::tuple<std::string, long, size_t>>{
           // one at a time: a baseline + 9 muscles x (2 F_iso + 2 l_opt + 2 l_ts + 1 pennation) values
           {"data/sweeps/reach_sensitivity.xml", 1 + 9 * 7, 36},
           {"data/sweeps/reach_gains.xml", 32, 4}}) {
    INFO(file);
    const Sweep s = readSweepXml(test::repoPath(file));
    const Scenario base = readScenarioXml(s.scenario_file);
    const Model model = readModelXml(base.model_file);
    const SweepRunner runner(s, model, base);
    CHECK(runner.design().runCount() == runs);
    CHECK(runner.sweep().parameters.size() == parameters);
    CHECK_NOTHROW(runner.checkMetricColumns());
  }
}
