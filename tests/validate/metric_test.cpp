// Tests of the validation metrics (validation/src/validate/metric.h) on hand-made series.

#include "validate/metric.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "common/error.h"

using namespace myospace;
using namespace myospace::validate;

namespace {

// sums of a few O(1) terms: rounding only
constexpr double kRounding = 1e-14;

CaseOutcome makeOutcome(MetricKind kind, double tolerance) {
  CaseOutcome o;
  o.spec.name = "hand_made";
  o.spec.kind = "test";
  o.spec.metric.kind = kind;
  o.spec.metric.tolerance = tolerance;
  o.spec.metric.has_tolerance = true;
  o.spec.metric.where = SourceLocation{"hand_made.xml", 7};
  o.result.columns = {{"force", "force", "N"}};
  Series a;
  a.group = "g";
  a.name = "a";
  a.column = "force";
  a.x = {0, 1, 2, 3};
  a.reference = {1, 2, 4, -2};
  a.computed = {1, 2.5, 3, -2};  // differences 0, 0.5, -1, 0
  Series b = a;
  b.name = "b";
  b.computed = {1.1, 2.1, 4.1, -1.9};  // differences 0.1 everywhere
  o.result.series = {a, b};
  return o;
}

}  // namespace

TEST_CASE("max_abs is the largest pointwise difference over every series") {
  CaseOutcome o = makeOutcome(MetricKind::MaxAbs, 2.0);
  evaluateMetric(o);
  CHECK(o.value == Approx(1.0).margin(kRounding));
  CHECK(o.worst_series == "g / a / force");
  CHECK(o.unit == "N");
  CHECK(o.status == CaseStatus::Pass);
  REQUIRE(o.per_series.size() == 2);
  CHECK(o.per_series[0].worst_x == 2.0);
}

TEST_CASE("rms is taken per series and the worst series decides") {
  CaseOutcome o = makeOutcome(MetricKind::Rms, 0.5);
  evaluateMetric(o);
  // series a: sqrt((0 + 0.25 + 1 + 0) / 4) = sqrt(1.25) / 2; series b: 0.1
  CHECK(o.value == Approx(std::sqrt(1.25) / 2).margin(kRounding));
  CHECK(o.status == CaseStatus::Fail);  // 0.559 > 0.5
}

TEST_CASE("relative divides by the reference magnitude, floored") {
  CaseOutcome o = makeOutcome(MetricKind::Relative, 1.0);
  evaluateMetric(o);
  // series a: |-1| / 4 = 0.25, 0.5 / 2 = 0.25; series b: 0.1 / 1 = 0.1 (largest of b)
  CHECK(o.value == Approx(0.25).margin(kRounding));
  CHECK(o.unit == "1");
  o.spec.metric.floor = 10;
  evaluateMetric(o);
  CHECK(o.value == Approx(0.1).margin(kRounding));  // 1 / max(4, 10)
}

TEST_CASE("max_ratio is the largest ours over reference") {
  CaseOutcome o = makeOutcome(MetricKind::MaxRatio, 2.0);
  evaluateMetric(o);
  CHECK(o.value == Approx(1.25).margin(kRounding));  // 2.5 / 2
}

TEST_CASE("the x range selects the points the metric sees") {
  CaseOutcome o = makeOutcome(MetricKind::MaxAbs, 2.0);
  o.spec.metric.x_min = 2.5;
  evaluateMetric(o);
  CHECK(o.value == Approx(0.1).margin(kRounding));  // only x = 3: a differs by 0, b by 0.1
  o.spec.metric.x_min = 10;
  CHECK_THROWS_WITH(evaluateMetric(o), Catch::Contains("hand_made.xml:7") && Catch::Contains("no point"));
}

TEST_CASE("a NaN in ours fails the case instead of vanishing from the maximum") {
  CaseOutcome o = makeOutcome(MetricKind::MaxAbs, 1e300);
  o.result.series[1].computed[2] = std::numeric_limits<double>::quiet_NaN();
  evaluateMetric(o);
  CHECK(std::isinf(o.value));
  CHECK(o.status == CaseStatus::Fail);
}

TEST_CASE("report-only cases report their value and never fail") {
  CaseOutcome o = makeOutcome(MetricKind::MaxAbs, 1e-9);
  o.spec.metric.mode = CaseMode::ReportOnly;
  evaluateMetric(o);
  CHECK(o.status == CaseStatus::Report);
  CHECK(o.value == Approx(1.0).margin(kRounding));
}

TEST_CASE("absolute metrics refuse columns of different units, and unknown columns") {
  CaseOutcome o = makeOutcome(MetricKind::MaxAbs, 1.0);
  o.result.columns.push_back({"length", "length", "m"});
  Series length = o.result.series[0];
  length.column = "length";
  o.result.series.push_back(length);
  CHECK_THROWS_WITH(evaluateMetric(o), Catch::Contains("hand_made.xml:7") && Catch::Contains("different units"));
  o.spec.metric.columns = {"force"};
  CHECK_NOTHROW(evaluateMetric(o));
  o.spec.metric.columns = {"speed"};
  CHECK_THROWS_WITH(evaluateMetric(o), Catch::Contains("\"speed\" is not compared") && Catch::Contains("force, length"));
}
