#pragma once
/// @file validation_case.h
/// One validation case: what is computed, which reference it is compared with (and where
/// that reference comes from), the metric, the tolerance and whether the case decides
/// pass/fail or is reported only. Read from a case file (docs/validation.md):
///
///   <validation_case version="1" title="..." description="...">
///     <computation kind="static_equilibrium" ...kind-specific attributes...>
///       <muscle max_isometric_force="1000" .../>          (kinds that need one)
///     </computation>
///     <reference file="../shared/data/published/..." source="OpenSim 4.6 ..."/>
///     <metric kind="relative" columns="tendon_force_N fiber_length_m" tolerance="1e-4"
///             mode="pass_fail" reason="..."/>
///   </validation_case>
///
/// The case name is the file name without ".xml". Paths in a case are relative to the
/// repository root (the directory holding validation/), so "../shared/..." names the
/// shared data next to the repository; absolute paths are used as they are.
/// Strict like the other formats: unknown elements and attributes, bad numbers and words
/// are InputErrors naming file, line, element and the bad value.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"

namespace myospace::validate {

/// The attributes of one element, read on demand with typed, strict accessors. Each
/// computation declares the attributes it knows with allow(); reads of absent or
/// malformed values throw InputError "file:line: <tag kind="x">: what, with the value".
class Attributes {
 public:
  Attributes() = default;
  Attributes(std::string tag, std::map<std::string, std::string> values, SourceLocation where);

  /// Fails on any attribute not listed (naming the allowed ones).
  void allow(const std::vector<std::string>& allowed) const;
  bool has(const std::string& name) const { return m_values.count(name) != 0; }
  std::string requireString(const std::string& name) const;
  std::string string(const std::string& name, const std::string& default_value) const;
  /// A finite number.
  double requireNumber(const std::string& name) const;
  double number(const std::string& name, double default_value) const;
  /// Space-separated finite numbers (at least one).
  std::vector<double> requireNumbers(const std::string& name) const;
  /// Space-separated words (at least one).
  std::vector<std::string> requireWords(const std::string& name) const;
  std::vector<std::string> words(const std::string& name, const std::vector<std::string>& default_value) const;
  /// One of `allowed`.
  std::string requireWord(const std::string& name, const std::vector<std::string>& allowed) const;

  const SourceLocation& where() const { return m_where; }
  /// "<tag kind="x">" or "<tag>", for messages.
  std::string label() const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string m_tag;
  std::map<std::string, std::string> m_values;
  SourceLocation m_where;
};

/// How the case's comparison is summarised (metric.h computes it).
enum class MetricKind {
  MaxAbs,    ///< max |ours - reference| over the selected points, in the column's unit
  Rms,       ///< root mean square of ours - reference, per series; the worst series counts
  Relative,  ///< max |ours - reference| / max(|reference|, floor), dimensionless
  MaxRatio,  ///< max |ours| / |reference| (e.g. measured error over requested tolerance)
};

/// Whether the case decides the suite's exit status.
enum class CaseMode {
  PassFail,    ///< value > tolerance fails the case (and the suite)
  ReportOnly,  ///< value is shown (e.g. against digitised experiments the model is not fit to)
};

struct MetricSpec {
  MetricKind kind = MetricKind::MaxAbs;
  /// Reference columns compared; empty: every column the computation produces.
  std::vector<std::string> columns;
  /// Range of the swept variable (x) included, in the x unit of the computation.
  double x_min = -1e300, x_max = 1e300;
  double tolerance = 0;       ///< in the metric's unit; required for PassFail
  bool has_tolerance = false;
  double floor = 0;           ///< Relative: denominator floor, column unit
  CaseMode mode = CaseMode::PassFail;
  std::string reason;         ///< why this tolerance (shown in the report)
  SourceLocation where;
};

struct ReferenceSpec {
  std::string file;           ///< as written in the case (empty: closed form in code)
  std::string resolved_file;  ///< absolute or root-relative path that is opened
  std::string source;         ///< publication (table/figure) or simulator+version+script
  std::string details;        ///< optional: units, normalisation, what was done to it
  std::string label;          ///< optional: the reference's legend word in plots (e.g. "OpenSim 4.6")
  SourceLocation where;
};

struct ValidationCase {
  std::string name;         ///< file stem
  std::string file;         ///< the case file
  std::string title;
  std::string description;
  std::string kind;         ///< computation kind
  Attributes computation;   ///< the <computation> element's attributes
  std::optional<Attributes> muscle;  ///< its optional <muscle> child
  ReferenceSpec reference;
  MetricSpec metric;
};

/// Metric kind words: max_abs, rms, relative, max_ratio.
const char* metricKindName(MetricKind kind);

/// Reads a case file; paths resolve against `root` (the repository root).
/// @throws InputError for anything wrong with the file.
ValidationCase readValidationCase(const std::string& path, const std::string& root);

/// Resolves a path written in a case: absolute as is, else `root`/path.
std::string resolveCasePath(const std::string& path, const std::string& root);

}  // namespace myospace::validate
