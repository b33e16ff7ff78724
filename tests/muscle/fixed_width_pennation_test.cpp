// Tests of the constant-width pennation geometry (lib/muscle/fixed_width_pennation.h).

#include "muscle/fixed_width_pennation.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace myospace;

TEST_CASE("Pennation keeps the fibre's parallelogram height constant") {
  const double l_opt = 0.1, alpha_opt = 0.3;
  const FixedWidthPennation p(l_opt, alpha_opt, std::acos(0.1), 0.0);
  CHECK(p.getHeight() == Approx(l_opt * std::sin(alpha_opt)).epsilon(1e-15));
  for (double l = 0.035; l < 0.3; l += 0.005) {
    const Pennation pen = p.calcPennation(l);
    CHECK(l * pen.sin == Approx(p.getHeight()).epsilon(1e-14));
    CHECK(std::sin(pen.angle) == Approx(pen.sin).epsilon(1e-14));
    CHECK(std::cos(pen.angle) == Approx(pen.cos).epsilon(1e-14));
  }
  CHECK(p.calcPennation(l_opt).angle == Approx(alpha_opt).epsilon(1e-14));
}

TEST_CASE("Pennation is held at its maximum below the minimum fibre length") {
  const double max_angle = std::acos(0.1);
  const FixedWidthPennation p(0.1, 0.3, max_angle, 0.0);
  CHECK(p.getMinimumFiberLength() == Approx(0.1 * std::sin(0.3) / std::sin(max_angle)).epsilon(1e-15));
  for (double l : {p.getMinimumFiberLength(), 0.01, 0.0, -1.0}) {
    const Pennation pen = p.calcPennation(l);
    CHECK(pen.angle == max_angle);
    CHECK(pen.cos == Approx(0.1).epsilon(1e-15));
  }
  CHECK(p.clampFiberLength(0.0) == p.getMinimumFiberLength());
  CHECK(p.getMinimumFiberLengthAlongTendon() == Approx(p.getMinimumFiberLength() * 0.1).epsilon(1e-14));
}

TEST_CASE("An unpennated muscle has zero pennation and the floor as minimum length") {
  const FixedWidthPennation p(0.1, 0.0, std::acos(0.1), 0.001);
  CHECK(p.calcPennation(0.05).angle == 0.0);
  CHECK(p.calcPennation(0.05).cos == 1.0);
  CHECK(p.getMinimumFiberLength() == 0.001);
  CHECK(p.calcFiberLength(0.3, 0.2) == Approx(0.1).epsilon(1e-15));
}

TEST_CASE("The rigid-tendon fibre length projects onto the path minus the tendon") {
  const FixedWidthPennation p(0.1, 0.4, std::acos(0.1), 0.0);
  for (double l = 0.25; l < 0.4; l += 0.01) {
    const double l_m = p.calcFiberLength(l, 0.2);
    CHECK(l_m * p.calcPennation(l_m).cos == Approx(l - 0.2).epsilon(1e-14));
  }
  CHECK(p.calcFiberLength(0.2, 0.2) == p.getMinimumFiberLength());  // no room along the tendon
}

TEST_CASE("The pennation slope agrees with finite differences") {
  const FixedWidthPennation p(0.1, 0.5, std::acos(0.1), 0.0);
  const double h = 1e-8;  // truncation ~h^2 alpha''' ~ 1e-12, rounding eps/h ~ 1e-8
  for (double l = 0.06; l < 0.2; l += 0.01) {
    const double fd = (p.calcPennation(l + h).angle - p.calcPennation(l - h).angle) / (2 * h);
    CHECK(p.calcPennationSlope(l, p.calcPennation(l)) == Approx(fd).epsilon(1e-6));
  }
}
