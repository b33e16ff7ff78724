#pragma once
/// @file case_result.h
/// What a computation hands back for comparison and plotting: series of (x, reference,
/// ours) for named reference columns, grouped into plots, and the metric's evaluation.
///
/// A computation produces, for each reference column it compares (a quantity with a unit,
/// e.g. "moment_arm_elbow_m", m), one Series per curve (e.g. one muscle at one shoulder
/// angle). Series that share a `group` and a column are drawn in one plot. The metric
/// (metric.h) is evaluated per series over the selected columns and x range; the case's
/// value is the worst series.

#include <string>
#include <vector>

#include "validate/validation_case.h"

namespace myospace::validate {

/// One reference column the computation compares: its name in the reference (or the
/// computation's name for closed forms), what it is, and its unit.
struct ColumnInfo {
  std::string name;   ///< e.g. "tendon_force_N"
  std::string label;  ///< axis label, e.g. "tendon force"
  std::string unit;   ///< e.g. "N", "m", "1" (dimensionless: normalised by what `label` says)
  /// Drawn in the report (values only: the series' curve and markers at x, computed) but
  /// never compared: a metric cannot select it and "every column" leaves it out (e.g. the
  /// effort curve along which a compared posture is the minimum).
  bool illustration = false;
};

/// One compared curve. x ascending is not required (plots sort by x).
struct Series {
  std::string group;   ///< plot group, e.g. "shoulder 45 deg"
  std::string name;    ///< legend label, e.g. "BIClong"
  std::string column;  ///< ColumnInfo::name
  /// Label and unit of x in this series' plot (empty: ComputationResult::x_label, x_unit).
  std::string x_label, x_unit;
  /// Non-empty: x is categorical, x = k (1-based) stands for x_categories[k - 1] (e.g.
  /// joints, model variants); the plot names the categories and joins no points.
  std::vector<std::string> x_categories;
  std::vector<double> x, reference, computed;
  /// Optional dense curve of ours for the plot (e.g. a model curve over the range of
  /// scattered experimental points); the metric never uses it.
  std::vector<double> curve_x, curve_y;
};

/// Everything a computation produced.
struct ComputationResult {
  std::string x_label;  ///< e.g. "elbow flexion"
  std::string x_unit;   ///< e.g. "deg"
  bool log_x = false, log_y = false;
  std::vector<ColumnInfo> columns;
  std::vector<Series> series;
  std::vector<std::string> notes;  ///< shown with the case (normalisations, what is skipped)
  std::string reference_label = "reference";  ///< legend word for the reference
  std::string computed_label = "myospace";    ///< legend word for ours
  bool reference_markers = true;              ///< draw the reference as markers (else a line)
  /// Every series of a group compares with the same reference points (e.g. several model
  /// families against one experiment): the plot draws the reference once.
  bool shared_reference = false;
  /// A viewer page of the motion (forward simulations; lib/view/view_page.h), written
  /// beside the report as views/<case>.html and linked from the case; empty: none.
  std::string view_page;

  /// The column by name, nullptr if absent.
  const ColumnInfo* findColumn(const std::string& name) const;
};

/// The metric evaluated on one series.
struct SeriesMetric {
  std::string group, name, column;
  double value = 0;       ///< in the metric's unit
  int points = 0;         ///< points inside the x range
  double worst_x = 0;     ///< x of the largest pointwise error
};

/// The outcome of one case.
enum class CaseStatus { Pass, Fail, Report, Error };
const char* caseStatusName(CaseStatus status);

struct CaseOutcome {
  ValidationCase spec;
  ComputationResult result;
  std::vector<SeriesMetric> per_series;
  double value = 0;          ///< worst series
  std::string worst_series;  ///< "group / name / column" of the worst series
  std::string unit;          ///< of value
  CaseStatus status = CaseStatus::Error;
  std::string error;         ///< why the case could not be evaluated (status Error)
  double seconds = 0;        ///< wall time of the computation
};

}  // namespace myospace::validate
