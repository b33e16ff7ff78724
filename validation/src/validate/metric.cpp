/// @file metric.cpp
/// Metric evaluation (see metric.h).

#include "validate/metric.h"

#include <cmath>
#include <limits>

#include "common/error.h"

namespace myospace::validate {
namespace {

bool selected(const MetricSpec& metric, const ComputationResult& result, const std::string& column) {
  const ColumnInfo* info = result.findColumn(column);
  if (info != nullptr && info->illustration) return false;
  if (metric.columns.empty()) return true;
  for (const std::string& c : metric.columns)
    if (c == column) return true;
  return false;
}

std::string columnList(const ComputationResult& result) {
  std::string out;
  for (const ColumnInfo& c : result.columns)
    if (!c.illustration) out += (out.empty() ? "" : ", ") + c.name;
  return out;
}

}  // namespace

const ColumnInfo* ComputationResult::findColumn(const std::string& name) const {
  for (const ColumnInfo& c : columns)
    if (c.name == name) return &c;
  return nullptr;
}

const char* caseStatusName(CaseStatus status) {
  switch (status) {
    case CaseStatus::Pass: return "pass";
    case CaseStatus::Fail: return "FAIL";
    case CaseStatus::Report: return "report";
    case CaseStatus::Error: return "ERROR";
  }
  return "?";
}

double calcPointError(const MetricSpec& metric, double reference, double computed) {
  switch (metric.kind) {
    case MetricKind::MaxAbs:
    case MetricKind::Rms: return computed - reference;
    case MetricKind::Relative: {
      const double denominator = std::max(std::fabs(reference), metric.floor);
      if (denominator == 0) return computed == reference ? 0.0 : std::numeric_limits<double>::infinity();
      return (computed - reference) / denominator;
    }
    case MetricKind::MaxRatio:
      if (reference == 0) return computed == 0 ? 0.0 : std::numeric_limits<double>::infinity();
      return computed / reference;
  }
  return 0;
}

std::string metricUnit(const MetricSpec& metric, const ComputationResult& result) {
  if (metric.kind == MetricKind::Relative || metric.kind == MetricKind::MaxRatio) return "1";
  for (const ColumnInfo& c : result.columns)
    if (selected(metric, result, c.name)) return c.unit;
  return "";
}

void evaluateMetric(CaseOutcome& outcome) {
  const MetricSpec& metric = outcome.spec.metric;
  const ComputationResult& result = outcome.result;
  // the selected columns exist and, for absolute metrics, share one unit
  for (const std::string& c : metric.columns) {
    const ColumnInfo* info = result.findColumn(c);
    if (info == nullptr || info->illustration)
      throw InputError(metric.where, "<metric>",
                       "columns: \"" + c + "\" is not compared by kind \"" + outcome.spec.kind +
                           "\"" + (info ? " (it is drawn only)" : "") + "; columns: " + columnList(result));
  }
  const std::string unit = metricUnit(metric, result);
  if (metric.kind == MetricKind::MaxAbs || metric.kind == MetricKind::Rms)
    for (const ColumnInfo& c : result.columns)
      if (selected(metric, result, c.name) && c.unit != unit)
        throw InputError(metric.where, "<metric>",
                         std::string("kind = \"") + metricKindName(metric.kind) + "\" over columns of different units (" +
                             unit + ", " + c.unit + "); select columns of one unit or use kind=\"relative\"");
  outcome.unit = unit;

  outcome.per_series.clear();
  outcome.value = 0;
  outcome.worst_series.clear();
  bool any = false;
  for (const Series& s : result.series) {
    if (!selected(metric, result, s.column)) continue;
    SeriesMetric m{s.group, s.name, s.column, 0.0, 0, 0.0};
    double sum_squares = 0, worst_point = -1;
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (s.x[i] < metric.x_min || s.x[i] > metric.x_max) continue;
      const double e = std::fabs(calcPointError(metric, s.reference[i], s.computed[i]));
      // NaN (a computation that produced nothing sensible) must never pass
      const double counted = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
      sum_squares += counted * counted;
      if (counted > worst_point) {
        worst_point = counted;
        m.worst_x = s.x[i];
      }
      ++m.points;
    }
    if (m.points == 0) continue;
    m.value = metric.kind == MetricKind::Rms ? std::sqrt(sum_squares / m.points) : worst_point;
    if (!any || m.value > outcome.value) {
      outcome.value = m.value;
      outcome.worst_series = (s.group.empty() ? "" : s.group + " / ") + s.name + " / " + s.column;
    }
    any = true;
    outcome.per_series.push_back(m);
  }
  if (!any)
    throw InputError(metric.where, "<metric>",
                     "no point of the selected columns lies in x in [" + detail::formatNumber(metric.x_min) + ", " +
                         detail::formatNumber(metric.x_max) + "]");
  if (metric.mode == CaseMode::ReportOnly)
    outcome.status = CaseStatus::Report;
  else
    outcome.status = outcome.value <= metric.tolerance ? CaseStatus::Pass : CaseStatus::Fail;
}

}  // namespace myospace::validate
