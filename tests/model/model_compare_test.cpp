// Tests of model/model_compare.h.

#include "model/model_compare.h"

#include "support/test_support.h"

using Catch::Matchers::Contains;
using namespace myospace;

namespace {
ModelData makeTwoBodies() {
  ModelData d;
  d.name = "pair";
  Body b;
  b.name = "link";
  b.mass = 1.5;
  b.inertia_moments = Vec3(0.01, 0.01, 0.01);
  d.bodies = {b};
  Joint j;
  j.name = "hinge";
  j.parent_body = "ground";
  j.child_body = "link";
  Coordinate c;
  c.name = "angle";
  j.coordinates = {c};
  d.joints = {j};
  Muscle m;
  m.name = "m";
  PathPoint p;
  p.body = "ground";
  PathPoint q;
  q.body = "link";
  m.path.points = {p, q};
  d.muscles = {m};
  return d;
}
}  // namespace

TEST_CASE("identical models compare equal and source locations are ignored") {
  ModelData a = makeTwoBodies(), b = makeTwoBodies();
  b.bodies[0].source = {"other.xml", 7};
  std::string difference;
  CHECK(sameModel(a, b, &difference));
  CHECK(difference.empty());
}

TEST_CASE("the first difference between two models is described") {
  ModelData a = makeTwoBodies();
  std::string difference;

  ModelData b = makeTwoBodies();
  b.bodies[0].mass = 1.5000000000000002;
  CHECK_FALSE(sameModel(a, b, &difference));
  CHECK_THAT(difference, Contains("bodies[0] \"link\".mass: 1.5 vs 1.5000000000000002"));

  b = makeTwoBodies();
  b.joints[0].coordinates[0].range_max = 3;
  CHECK_FALSE(sameModel(a, b, &difference));
  CHECK_THAT(difference, Contains("coordinates[0] \"angle\".range_max"));

  b = makeTwoBodies();
  b.muscles[0].parameters.millard.fiber_damping = 0.2;
  CHECK_FALSE(sameModel(a, b, &difference));
  CHECK_THAT(difference, Contains("muscles[0] \"m\".millard.fiber_damping: 0.1 vs 0.2"));

  b = makeTwoBodies();
  b.muscles[0].path.points[1].body = "ground";
  CHECK_FALSE(sameModel(a, b, &difference));
  CHECK_THAT(difference, Contains("path.points[1]"));

  b = makeTwoBodies();
  b.stations.push_back(Station{});
  CHECK_FALSE(sameModel(a, b));
}
