#pragma once
/// @file metric.h
/// Evaluating a case's metric on a computation's series.
///
/// Per series s, over its points i with x_min <= x_i <= x_max and d_i = ours_i - ref_i:
///   max_abs:   max |d_i|                                  (column unit)
///   rms:       sqrt(mean d_i^2)                           (column unit)
///   relative:  max |d_i| / max(|ref_i|, floor)           (dimensionless)
///   max_ratio: max |ours_i| / |ref_i|                     (dimensionless)
/// The case's value is the largest series value. max_abs and rms need every selected
/// column in one unit (a value in "N or m" means nothing).

#include "validate/case_result.h"

namespace myospace::validate {

/// Pointwise error of point i as the metric sees it (d_i, d_i / max(|ref|, floor), or
/// ours / ref): what the error plots show.
double calcPointError(const MetricSpec& metric, double reference, double computed);

/// Fills outcome.per_series, value, worst_series, unit and status (Pass, Fail, Report).
/// @throws InputError naming the metric's line when a selected column is not produced by
///   the computation, columns of different units are mixed in max_abs or rms, or no
///   point falls in the x range.
void evaluateMetric(CaseOutcome& outcome);

/// The metric's unit for a computation: the column unit for max_abs/rms, "1" otherwise.
std::string metricUnit(const MetricSpec& metric, const ComputationResult& result);

}  // namespace myospace::validate
