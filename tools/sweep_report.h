#pragma once
// report.html of a sweep: the runs' status, each parameter's range, each metric's
// distribution (table and histogram), the sensitivity tables (lib/sweep/results.h's
// computeSensitivities) and a sensitivity plot per parameter, the runs that did not
// succeed. Self-contained: inline SVG, no script, no external URL.

#include <map>
#include <string>

#include "sweep/results.h"

namespace myospace::tools {

/// The report of a complete sweep (every run in `entries`).
std::string renderSweepReport(const sweep::SweepRunner& runner, const std::map<long, sweep::JournalEntry>& entries);

}  // namespace myospace::tools
