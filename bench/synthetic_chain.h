#pragma once
/// @file synthetic_chain.h
/// The scalable synthetic model of the benchmarks (plant_bench, closed_loop_bench): an
/// N-link planar chain with M Millard muscles (see makeChain).

#include <algorithm>
#include <string>

#include "model/model.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"

namespace myospace::bench {

constexpr double kLinkLength = 0.3;

// N-link planar chain hanging from ground (pin joints about z, links along -y at q = 0),
// M muscles; muscle k spans 1 + k % 3 joints starting at joint (k / 2) % N, alternating
// sides (flexors and extensors), origin and insertion 0.1 m from the spanned joints.
inline Model makeChain(int links, int muscles) {
  ModelData d;
  d.name = "chain_" + std::to_string(links) + "_" + std::to_string(muscles);
  d.gravity = Vec3(0, -9.81, 0);
  for (int i = 0; i < links; ++i) {
    Body b;
    b.name = "link" + std::to_string(i);
    b.mass = 1.0;
    b.mass_center = Vec3(0, -kLinkLength / 2, 0);
    b.inertia_moments = Vec3(0.0075, 0.0005, 0.0075);
    d.bodies.push_back(b);
    Joint j;
    j.name = "joint" + std::to_string(i);
    j.kind = JointKind::Pin;
    j.parent_body = i == 0 ? "ground" : "link" + std::to_string(i - 1);
    j.child_body = b.name;
    if (i > 0) j.frame_in_parent.position = Vec3(0, -kLinkLength, 0);
    Coordinate c;
    c.name = "q" + std::to_string(i);
    c.default_value = 0.1;
    j.coordinates.push_back(c);
    d.joints.push_back(j);
  }
  // the chain's free end, for tasks
  d.stations.push_back({"tip", "link" + std::to_string(links - 1), Vec3(0, -kLinkLength, 0), {}});
  for (int k = 0; k < muscles; ++k) {
    const int span = 1 + k % 3;
    const int first = std::min((k / 2) % links, std::max(0, links - span));
    const int last = std::min(links - 1, first + span - 1);
    const double side = (k % 2 == 0) ? 0.03 : -0.03;
    Muscle m;
    m.name = "muscle" + std::to_string(k);
    m.parameters.family = MuscleFamily::Millard2012;
    m.parameters.tendon = TendonModel::Elastic;
    m.parameters.max_isometric_force = 200;
    PathPoint origin, insertion;
    origin.name = "origin";
    origin.body = first == 0 ? "ground" : "link" + std::to_string(first - 1);
    origin.location = Vec3(side, first == 0 ? -0.1 : -kLinkLength + 0.1, 0);
    insertion.name = "insertion";
    insertion.body = "link" + std::to_string(last);
    insertion.location = Vec3(side, -0.1, 0);
    m.path.points = {origin, insertion};
    d.muscles.push_back(m);
  }
  // size each muscle to its default-pose length: half fibre, half tendon
  Model probe(d);
  Skeleton skeleton(probe);
  MusclePaths paths(skeleton);
  skeleton.setState(skeleton.defaultQ(), skeleton.defaultU());
  paths.update();
  for (int k = 0; k < muscles; ++k) {
    const double l = paths.getLengths()[k];
    d.muscles[k].parameters.optimal_fiber_length = 0.5 * l;
    d.muscles[k].parameters.tendon_slack_length = 0.48 * l;
  }
  return Model(d);
}

}  // namespace myospace::bench
