#pragma once
// Test helper: small native models, built in code, that exercise every path feature.
//
// rig: ground -pin-> link1 -universal-> link2 -slider-> link3 -ball-> link4 -custom-> link5,
//      and link1 -pin-> branch; the custom joint has two rotations and a translation that
//      is a spline of its first coordinate. Muscles (in this order):
//        straight2   ground -> link1 -> link2, fixed points, straight
//        via         link1 -> [via on link2 while q2a in [-0.5, 0.8]] -> link3 -> link4
//        spline      ground -> link1 -> [via on link2 while q1 in [0, 1.5]] -> link3 -> link5,
//                    Catmull-Rom
//        moving      link1 -> [moving on link2: x = spline(q1), z = linear(s3)] -> link4
//        spline_moving  branch -> [moving on link3: y = polynomial(k5)] -> link5, Catmull-Rom
//        branch      branch -> link4 -> link5 (q1 moves all three bodies alike)
//      Default coordinate values put every via point well inside its range (>= 0.2 from
//      either end) and the ball away from identity.
// chain: `links` pin-jointed links in a row with axes cycling z, x, y, and for each link k
//      a one-joint muscle (k -> k+1), a two-joint muscle with a via point (k -> k+2) and a
//      three-joint Catmull-Rom muscle (k -> k+3) where they fit.

#include "model/model.h"

namespace myospace::test {

Model buildPathRigModel();
Model buildChainModel(int links);

}  // namespace myospace::test
