// The shipped feed-forward example (data/scenarios/arm_feedforward.xml on
// data/models/planar_arm.xml): its excitations drive the elbow far past its range when the
// joints have no limits; the model's coordinate limit forces (OpenSim CoordinateLimitForce
// semantics, data/models/generate_planar_arm.py) keep every coordinate within its range.

#include <catch2/catch.hpp>

#include <algorithm>

#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "sim/simulation.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// per coordinate: the smallest and largest value over the run
std::vector<std::pair<double, double>> extremes(const Model& model, const Scenario& scenario) {
  Simulation simulation(model, scenario);
  const Trajectory t = simulation.run();
  INFO(t.failure);
  REQUIRE(t.complete);
  std::vector<std::pair<double, double>> out;
  for (const std::string& name : model.coordinateNames()) {
    const std::vector<double> q = t.column(name + ".q");
    out.emplace_back(*std::min_element(q.begin(), q.end()), *std::max_element(q.begin(), q.end()));
  }
  return out;
}

}  // namespace

TEST_CASE("the feed-forward example's coordinate limit forces keep the arm within its joint ranges") {
  Scenario scenario = readScenarioXml(test::repoPath("data/scenarios/arm_feedforward.xml"));
  scenario.output.file.clear();
  const ModelData data = readModelXml(scenario.model_file).data();
  REQUIRE(data.forces.coordinate_limits.size() == 3);
  const Model limited(data);
  const std::vector<std::pair<double, double>> with = extremes(limited, scenario);
  for (int c = 0; c < limited.numCoordinates(); ++c) {
    const Coordinate& coordinate = limited.coordinate(c);
    INFO(coordinate.name << " in [" << with[c].first << ", " << with[c].second << "] rad, range [" << coordinate.range_min
                         << ", " << coordinate.range_max << "]");
    CHECK(with[c].first >= coordinate.range_min);
    CHECK(with[c].second <= coordinate.range_max);
  }
  // without them the elbow leaves its range (the limits are what keeps it there)
  ModelData free = data;
  free.forces.coordinate_limits.clear();
  const Model unlimited(free);
  const int elbow = unlimited.findCoordinateIndex("elbow");
  const std::vector<std::pair<double, double>> without = extremes(unlimited, scenario);
  WARN("elbow: " << with[elbow].second << " rad with limit forces, " << without[elbow].second << " rad without (range max "
                 << unlimited.coordinate(elbow).range_max << " rad)");
  CHECK(without[elbow].second > unlimited.coordinate(elbow).range_max);
}
