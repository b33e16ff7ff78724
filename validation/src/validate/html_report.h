#pragma once
/// @file html_report.h
/// The validation report: DIR/index.html, one self-contained page (inline CSS and SVG; no
/// scripts, no network, no external fonts) with a summary table and, per case, what was
/// compared with what, the metric, and plots of reference against ours and of the error;
/// and DIR/summary.csv, one row per case. Both files are written atomically.

#include <string>
#include <vector>

#include "validate/case_result.h"

namespace myospace::validate {

/// What the page says about the run itself.
struct ReportInfo {
  std::string title = "myospace validation report";
  std::string version;     ///< e.g. "myospace 0.1.0"
  std::string root;        ///< repository root the cases were read from
  std::string generated;   ///< date and time, as text
};

/// The page's HTML.
std::string renderHtmlReport(const std::vector<CaseOutcome>& outcomes, const ReportInfo& info);

/// summary.csv: header "case,kind,status,metric,columns,value,unit,tolerance,mode,worst_series,seconds,title".
std::string renderSummaryCsv(const std::vector<CaseOutcome>& outcomes);

/// Creates `directory` (and parents) and writes index.html and summary.csv into it.
/// @throws InputError if the directory or a file cannot be written.
void writeReport(const std::vector<CaseOutcome>& outcomes, const ReportInfo& info, const std::string& directory);

}  // namespace myospace::validate
