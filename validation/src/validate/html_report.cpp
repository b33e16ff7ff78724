/// @file html_report.cpp
/// The validation report page and summary (see html_report.h).

#include "validate/html_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

#include "common/atomic_file.h"
#include "common/error.h"
#include "validate/metric.h"
#include "validate/svg_plot.h"

namespace myospace::validate {
namespace {

// Tableau 10: distinguishable on screen and in grey scale print
const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr int kPaletteSize = 10;

// Large cases (hundreds of muscles over dozens of coordinates) would make hundreds of plots
// nobody can read: a plot shows at most the worst kMaxSeriesPerPlot series of its group
// (by the metric), a case at most the kMaxComparedPlots (group, column) plots holding the
// worst series; the per-series table lists every series.
constexpr size_t kMaxSeriesPerPlot = 6;
constexpr size_t kMaxComparedPlots = 12;

const char* kStyle = R"(
body { font-family: -apple-system, "Segoe UI", "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 24px auto;
       max-width: 1320px; color: #222; line-height: 1.4; padding: 0 16px; }
h1 { font-size: 24px; margin-bottom: 4px; } h2 { font-size: 19px; margin-top: 36px; border-bottom: 1px solid #ccc; }
h3 { font-size: 15px; margin: 18px 0 6px; }
table { border-collapse: collapse; font-size: 13px; margin: 8px 0; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f2f2f2; } td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.pass { background: #dff3df; color: #14561a; font-weight: bold; }
.FAIL, .ERROR { background: #fbdada; color: #8a1010; font-weight: bold; }
.report { background: #e4ecf7; color: #1d3d6b; font-weight: bold; }
dl.meta { display: grid; grid-template-columns: 150px 1fr; gap: 2px 12px; font-size: 13px; margin: 8px 0; }
dl.meta dt { font-weight: bold; color: #555; } dl.meta dd { margin: 0; }
.plots { display: flex; flex-wrap: wrap; gap: 8px; } .plots svg { border: 1px solid #ddd; }
.note { font-size: 13px; color: #444; margin: 2px 0; } .error { color: #8a1010; white-space: pre-wrap; font-family: monospace; }
.small { font-size: 12px; color: #666; }
)";

std::string statusCell(CaseStatus status) {
  const std::string name = caseStatusName(status);
  return "<td class=\"" + name + "\">" + name + "</td>";
}

std::string unitSuffix(const std::string& unit) { return unit.empty() || unit == "1" ? "" : " " + unit; }

std::string axisLabel(const std::string& label, const std::string& unit) {
  return unit.empty() || unit == "1" ? label : label + " (" + unit + ")";
}

std::string toleranceText(const CaseOutcome& o) {
  if (!o.spec.metric.has_tolerance) return "-";
  return formatShort(o.spec.metric.tolerance, 3) + unitSuffix(o.unit);
}

std::string metricText(const MetricSpec& m) {
  std::string text = metricKindName(m.kind);
  if (!m.columns.empty()) {
    text += " of ";
    for (size_t i = 0; i < m.columns.size(); ++i) text += (i ? ", " : "") + m.columns[i];
  }
  if (m.x_min > -1e299 || m.x_max < 1e299)
    text += " over x in [" + (m.x_min > -1e299 ? formatShort(m.x_min) : "-inf") + ", " +
            (m.x_max < 1e299 ? formatShort(m.x_max) : "inf") + "]";
  if (m.kind == MetricKind::Relative && m.floor > 0) text += " (denominator floor " + formatShort(m.floor) + ")";
  return text;
}

bool columnSelected(const MetricSpec& m, const std::string& column) {
  return m.columns.empty() || std::find(m.columns.begin(), m.columns.end(), column) != m.columns.end();
}

std::string errorAxisLabel(const MetricSpec& m, const ColumnInfo& column, const ComputationResult& r) {
  switch (m.kind) {
    case MetricKind::MaxAbs:
    case MetricKind::Rms: return axisLabel(r.computed_label + " - " + r.reference_label, column.unit);
    case MetricKind::Relative: return "relative error (" + r.computed_label + " - " + r.reference_label + ") / |" + r.reference_label + "|";
    case MetricKind::MaxRatio: return r.computed_label + " / " + r.reference_label;
  }
  return "";
}

// the value and error plots of one (group, column): of its `total` series those `shown`
void renderGroupPlots(std::ostringstream& html, const CaseOutcome& o, const std::string& group, const ColumnInfo& column,
                      const std::vector<const Series*>& shown, size_t total, int& plot_counter) {
  const ComputationResult& r = o.result;
  const MetricSpec& m = o.spec.metric;
  PlotSpec values, errors;
  values.id = o.spec.name + "-" + std::to_string(plot_counter++);
  errors.id = o.spec.name + "-" + std::to_string(plot_counter++);
  values.title = (group.empty() ? "" : group + ": ") + column.label;
  if (shown.size() < total)
    values.title += " (the " + std::to_string(shown.size()) + " worst of " + std::to_string(total) + " series)";
  errors.title = "error: " + values.title;
  values.y_label = axisLabel(column.label, column.unit);
  errors.y_label = errorAxisLabel(m, column, r);
  values.log_x = errors.log_x = r.log_x;
  values.log_y = r.log_y;
  errors.log_y = m.kind == MetricKind::MaxRatio && r.log_y;
  // legend: the two styles once (reference, ours), then one colour per series
  PlotLine reference_style, computed_style;
  reference_style.label = r.reference_label;
  reference_style.color = r.shared_reference ? "#000000" : "#555555";
  reference_style.markers = r.reference_markers;
  if (!r.reference_markers) {
    reference_style.width = 5;
    reference_style.color = "#bbbbbb";
  }
  computed_style.label = r.computed_label;
  computed_style.color = "#555555";
  values.lines.push_back(reference_style);
  values.lines.push_back(computed_style);
  int color = 0;
  bool reference_drawn = false;
  for (const Series* shown_series : shown) {
    const Series& s = *shown_series;
    values.x_categories = errors.x_categories = s.x_categories;
    const std::string x_label = s.x_label.empty() ? r.x_label : s.x_label;
    const std::string x_unit = s.x_label.empty() ? r.x_unit : s.x_unit;
    values.x_label = errors.x_label = axisLabel(x_label, x_unit);
    const std::string c = kPalette[color++ % kPaletteSize];
    // reference: markers (scattered or tabulated points) or a wide pale line
    if (!r.shared_reference || !reference_drawn) {
      PlotLine ref;
      ref.x = s.x;
      ref.y = s.reference;
      ref.markers = r.reference_markers;
      ref.color = r.shared_reference ? "#000000" : c;
      if (!r.reference_markers) {
        ref.width = 5;
        ref.color = r.shared_reference ? "#999999" : c + "55";
      }
      values.lines.insert(values.lines.begin(), ref);  // under the lines of ours
      reference_drawn = true;
    }
    PlotLine ours;
    ours.color = c;
    ours.label = s.name;
    if (!s.curve_x.empty()) {
      ours.x = s.curve_x;
      ours.y = s.curve_y;
    } else {
      ours.x = s.x;
      ours.y = s.computed;
    }
    values.lines.push_back(ours);
    PlotLine error;
    error.color = c;
    error.label = s.name;
    error.markers = s.x.size() <= 60;
    // the error where the metric looks (a transient outside its x range would set the scale)
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (s.x[i] < m.x_min || s.x[i] > m.x_max) continue;
      error.x.push_back(s.x[i]);
      error.y.push_back(calcPointError(m, s.reference[i], s.computed[i]));
    }
    errors.lines.push_back(error);
  }
  // tolerance lines where they fit the errors' scale (else they would flatten the errors)
  double largest = 0;
  for (const PlotLine& line : errors.lines)
    for (double e : line.y)
      if (std::isfinite(e)) largest = std::max(largest, std::fabs(e));
  if (m.has_tolerance && (m.kind == MetricKind::MaxAbs || m.kind == MetricKind::Relative || m.kind == MetricKind::MaxRatio)) {
    errors.title += "  (tolerance " + formatShort(m.tolerance, 3) + ")";
    if (largest >= 0.05 * m.tolerance || m.kind == MetricKind::MaxRatio) {
      errors.guides.push_back({m.tolerance, "tolerance", "#d62728"});
      if (m.kind != MetricKind::MaxRatio) errors.guides.push_back({-m.tolerance, "", "#d62728"});
    }
  }
  if (m.x_min > -1e299 || m.x_max < 1e299) {
    // the metric's x range, as a note in the title
    errors.title += "  [metric over x in " + (m.x_min > -1e299 ? formatShort(m.x_min) : "-inf") + ".." +
                    (m.x_max < 1e299 ? formatShort(m.x_max) : "inf") + "]";
  }
  html << renderSvgPlot(values) << renderSvgPlot(errors);
}

// the values plot of a column that is drawn but not compared (ColumnInfo::illustration):
// per series its curve as a line and its points (x, computed) as markers
void renderIllustrationPlot(std::ostringstream& html, const CaseOutcome& o, const std::string& group,
                            const ColumnInfo& column, int& plot_counter) {
  PlotSpec plot;
  plot.id = o.spec.name + "-" + std::to_string(plot_counter++);
  plot.title = (group.empty() ? "" : group + ": ") + column.label + " (drawn only)";
  plot.y_label = axisLabel(column.label, column.unit);
  plot.log_x = o.result.log_x;
  plot.log_y = o.result.log_y;
  int color = 0;
  for (const Series& s : o.result.series) {
    if (s.group != group || s.column != column.name) continue;
    plot.x_label = s.x_label.empty() ? axisLabel(o.result.x_label, o.result.x_unit) : axisLabel(s.x_label, s.x_unit);
    plot.x_categories = s.x_categories;
    const std::string c = kPalette[color++ % kPaletteSize];
    PlotLine curve;
    curve.color = c;
    curve.label = s.name;
    curve.x = s.curve_x;
    curve.y = s.curve_y;
    plot.lines.push_back(curve);
    PlotLine points;
    points.color = c;
    points.markers = true;
    points.x = s.x;
    points.y = s.computed;
    plot.lines.push_back(points);
  }
  html << renderSvgPlot(plot);
}

// the metric's value of each series, by (group, name, column)
using SeriesKey = std::tuple<std::string, std::string, std::string>;
std::map<SeriesKey, double> seriesValues(const CaseOutcome& o) {
  std::map<SeriesKey, double> values;
  for (const SeriesMetric& m : o.per_series) values.emplace(SeriesKey{m.group, m.name, m.column}, m.value);
  return values;
}

// one (group, column) plot pair and the series it draws
struct PlannedPlot {
  std::string group;
  const ColumnInfo* column = nullptr;
  std::vector<const Series*> shown;
  size_t total = 0;
  double worst = 0;  // the metric's largest value among its series
};

struct PlotSelection {
  std::vector<PlannedPlot> plots;
  size_t series_total = 0, series_shown = 0, series_left_out = 0, plots_left_out = 0;  // compared series
};

// the plots of a case, one per (group, column) in order of appearance, each with its worst
// kMaxSeriesPerPlot series, and of the compared ones the kMaxComparedPlots worst
PlotSelection selectPlots(const CaseOutcome& o) {
  const std::map<SeriesKey, double> values = seriesValues(o);
  auto value = [&](const Series& s) {
    const auto it = values.find(SeriesKey{s.group, s.name, s.column});
    return it == values.end() ? -1.0 : it->second;  // not evaluated (no point in the x range): least interesting
  };
  std::vector<std::string> groups;
  for (const Series& s : o.result.series)
    if (std::find(groups.begin(), groups.end(), s.group) == groups.end()) groups.push_back(s.group);
  PlotSelection selection;
  for (const std::string& group : groups)
    for (const ColumnInfo& column : o.result.columns) {
      if (!column.illustration && !columnSelected(o.spec.metric, column.name)) continue;
      PlannedPlot plot{group, &column, {}, 0, -1};
      for (const Series& s : o.result.series)
        if (s.group == group && s.column == column.name) plot.shown.push_back(&s);
      if (plot.shown.empty()) continue;
      plot.total = plot.shown.size();
      if (!column.illustration) {
        // the worst first, ties in order of appearance; then back in order for stable colours
        std::stable_sort(plot.shown.begin(), plot.shown.end(),
                         [&](const Series* a, const Series* b) { return value(*a) > value(*b); });
        plot.worst = value(*plot.shown.front());
        if (plot.shown.size() > kMaxSeriesPerPlot) plot.shown.resize(kMaxSeriesPerPlot);
        std::sort(plot.shown.begin(), plot.shown.end());  // pointers into one vector: order of appearance
      }
      selection.plots.push_back(std::move(plot));
    }
  std::vector<const PlannedPlot*> compared;
  for (const PlannedPlot& plot : selection.plots)
    if (!plot.column->illustration) compared.push_back(&plot);
  if (compared.size() > kMaxComparedPlots) {
    std::stable_sort(compared.begin(), compared.end(),
                     [](const PlannedPlot* a, const PlannedPlot* b) { return a->worst > b->worst; });
    compared.resize(kMaxComparedPlots);
    std::vector<PlannedPlot> plots;
    for (PlannedPlot& plot : selection.plots) {
      const bool keep =
          plot.column->illustration || std::find(compared.begin(), compared.end(), &plot) != compared.end();
      if (keep) plots.push_back(std::move(plot));
      else ++selection.plots_left_out;
    }
    selection.plots = std::move(plots);
  }
  for (const PlannedPlot& plot : selection.plots)
    if (!plot.column->illustration) selection.series_shown += plot.shown.size();
  for (const Series& s : o.result.series) {
    const ColumnInfo* column = o.result.findColumn(s.column);
    selection.series_total += column != nullptr && !column->illustration && columnSelected(o.spec.metric, s.column);
  }
  selection.series_left_out = selection.series_total - selection.series_shown;
  return selection;
}

// the metric per series (collapsed); worst first when not every series is plotted
void renderSeriesTable(std::ostringstream& html, const CaseOutcome& o, bool worst_first) {
  std::vector<const SeriesMetric*> rows;
  for (const SeriesMetric& s : o.per_series) rows.push_back(&s);
  if (worst_first)
    std::stable_sort(rows.begin(), rows.end(), [](const SeriesMetric* a, const SeriesMetric* b) { return a->value > b->value; });
  // a categorical x is named by its category
  std::map<SeriesKey, const Series*> series;
  for (const Series& s : o.result.series) series.emplace(SeriesKey{s.group, s.name, s.column}, &s);
  html << "<details><summary>per-series values (" << o.per_series.size() << (worst_first ? ", worst first" : "")
       << ")</summary>\n<table>\n<tr><th>group</th><th>series</th><th>column</th><th>points</th><th>"
       << metricKindName(o.spec.metric.kind) << "</th><th>at x</th></tr>\n";
  for (const SeriesMetric* s : rows) {
    std::string at = formatShort(s->worst_x, 4);
    const auto it = series.find(SeriesKey{s->group, s->name, s->column});
    if (it != series.end() && !it->second->x_categories.empty()) {
      const size_t k = static_cast<size_t>(std::lround(s->worst_x));
      if (k >= 1 && k <= it->second->x_categories.size()) at = it->second->x_categories[k - 1];
    }
    html << "<tr><td>" << escapeXml(s->group) << "</td><td>" << escapeXml(s->name) << "</td><td>" << escapeXml(s->column)
         << "</td><td class=\"num\">" << s->points << "</td><td class=\"num\">" << formatShort(s->value, 3)
         << "</td><td class=\"num\">" << escapeXml(at) << "</td></tr>\n";
  }
  html << "</table>\n</details>\n";
}

void renderCase(std::ostringstream& html, const CaseOutcome& o) {
  const ValidationCase& c = o.spec;
  html << "<section id=\"" << escapeXml(c.name) << "\">\n<h2>" << escapeXml(c.name) << ": " << escapeXml(c.title)
       << "</h2>\n";
  if (!c.description.empty()) html << "<p>" << escapeXml(c.description) << "</p>\n";
  html << "<dl class=\"meta\">\n";
  html << "<dt>status</dt><dd><span class=\"" << caseStatusName(o.status) << "\">&nbsp;" << caseStatusName(o.status)
       << "&nbsp;</span></dd>\n";
  html << "<dt>case file</dt><dd>" << escapeXml(c.file) << "</dd>\n";
  html << "<dt>computation</dt><dd>" << escapeXml(c.kind) << "</dd>\n";
  html << "<dt>reference</dt><dd>" << (c.reference.file.empty() ? "computed in code (see source)" : escapeXml(c.reference.file))
       << "</dd>\n";
  html << "<dt>source</dt><dd>" << escapeXml(c.reference.source) << "</dd>\n";
  if (!c.reference.details.empty()) html << "<dt>details</dt><dd>" << escapeXml(c.reference.details) << "</dd>\n";
  html << "<dt>metric</dt><dd>" << escapeXml(metricText(c.metric)) << "</dd>\n";
  html << "<dt>tolerance</dt><dd>" << escapeXml(toleranceText(o))
       << (c.metric.mode == CaseMode::ReportOnly ? " (report only: not pass/fail)" : "") << "</dd>\n";
  if (!c.metric.reason.empty()) html << "<dt>why</dt><dd>" << escapeXml(c.metric.reason) << "</dd>\n";
  if (o.status != CaseStatus::Error) {
    html << "<dt>value</dt><dd><b>" << formatShort(o.value, 4) << escapeXml(unitSuffix(o.unit)) << "</b>";
    if (!o.worst_series.empty()) html << " (worst: " << escapeXml(o.worst_series) << ")";
    html << "</dd>\n";
  }
  html << "<dt>time</dt><dd>" << formatShort(o.seconds, 3) << " s</dd>\n</dl>\n";
  if (o.status == CaseStatus::Error) {
    html << "<p class=\"error\">" << escapeXml(o.error) << "</p>\n</section>\n";
    return;
  }
  for (const std::string& note : o.result.notes) html << "<p class=\"note\">Note: " << escapeXml(note) << "</p>\n";
  if (!o.result.view_page.empty())
    html << "<p class=\"note\"><a href=\"views/" << escapeXml(c.name) << ".html\">View the motion in 3D</a> (bodies, "
         << "muscle paths coloured by activation, the compared columns plotted; a separate self-contained page)</p>\n";

  const PlotSelection selection = selectPlots(o);
  if (selection.series_left_out > 0)
    html << "<p class=\"note\">Plots: " << selection.series_shown << " of " << selection.series_total
         << " series are drawn: in each plot at most the " << kMaxSeriesPerPlot << " worst of its group (by "
         << metricKindName(c.metric.kind) << ")"
         << (selection.plots_left_out > 0 ? ", and only the " + std::to_string(selection.plots.size()) +
                                                " plots holding the worst series (" +
                                                std::to_string(selection.plots_left_out) + " more left out)"
                                          : std::string())
         << ". The table below lists every series, worst first.</p>\n";
  renderSeriesTable(html, o, selection.series_left_out > 0);
  int counter = 0;
  for (const PlannedPlot& plot : selection.plots) {
    html << "<div class=\"plots\">\n";
    if (plot.column->illustration)
      renderIllustrationPlot(html, o, plot.group, *plot.column, counter);
    else
      renderGroupPlots(html, o, plot.group, *plot.column, plot.shown, plot.total, counter);
    html << "</div>\n";
  }
  html << "</section>\n";
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

}  // namespace

std::string renderHtmlReport(const std::vector<CaseOutcome>& outcomes, const ReportInfo& info) {
  std::ostringstream html;
  int passed = 0, failed = 0, reported = 0;
  for (const CaseOutcome& o : outcomes) {
    if (o.status == CaseStatus::Pass) ++passed;
    else if (o.status == CaseStatus::Report) ++reported;
    else ++failed;
  }
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escapeXml(info.title)
       << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  html << "<h1>" << escapeXml(info.title) << "</h1>\n<p class=\"small\">" << escapeXml(info.version)
       << (info.generated.empty() ? "" : ", generated " + escapeXml(info.generated))
       << (info.root.empty() ? "" : ", cases from " + escapeXml(info.root)) << "</p>\n";
  html << "<p><b>" << passed << " passed, " << failed << " failed, " << reported << " report-only</b> of "
       << outcomes.size() << " cases. Pass/fail cases compare with a tolerance that has a stated reason; report-only "
       << "cases (digitised experiments the model is not fitted to) show their error without deciding the outcome.</p>\n";
  html << "<table>\n<tr><th>case</th><th>title</th><th>metric</th><th>value</th><th>tolerance</th><th>status</th>"
          "<th>time (s)</th></tr>\n";
  for (const CaseOutcome& o : outcomes) {
    html << "<tr><td><a href=\"#" << escapeXml(o.spec.name) << "\">" << escapeXml(o.spec.name) << "</a></td><td>"
         << escapeXml(o.spec.title) << "</td><td>" << escapeXml(o.status == CaseStatus::Error && o.spec.kind.empty()
                                                                   ? std::string("-")
                                                                   : metricText(o.spec.metric))
         << "</td><td class=\"num\">"
         << (o.status == CaseStatus::Error ? std::string("-") : formatShort(o.value, 3) + escapeXml(unitSuffix(o.unit)))
         << "</td><td class=\"num\">" << escapeXml(toleranceText(o)) << "</td>" << statusCell(o.status)
         << "<td class=\"num\">" << formatShort(o.seconds, 2) << "</td></tr>\n";
  }
  html << "</table>\n";
  for (const CaseOutcome& o : outcomes) renderCase(html, o);
  html << "</body>\n</html>\n";
  return html.str();
}

std::string renderSummaryCsv(const std::vector<CaseOutcome>& outcomes) {
  std::ostringstream csv;
  csv << "case,kind,status,metric,columns,value,unit,tolerance,mode,worst_series,seconds,title\n";
  for (const CaseOutcome& o : outcomes) {
    const MetricSpec& m = o.spec.metric;
    std::string columns;
    for (const std::string& c : m.columns) columns += (columns.empty() ? "" : " ") + c;
    csv << csvField(o.spec.name) << ',' << csvField(o.spec.kind) << ',' << caseStatusName(o.status) << ','
        << metricKindName(m.kind) << ',' << csvField(columns) << ','
        << (o.status == CaseStatus::Error ? std::string("") : detail::formatNumber(o.value)) << ',' << csvField(o.unit)
        << ',' << (m.has_tolerance ? detail::formatNumber(m.tolerance) : std::string("")) << ','
        << (m.mode == CaseMode::PassFail ? "pass_fail" : "report_only") << ','
        << csvField(o.status == CaseStatus::Error ? o.error : o.worst_series) << ',' << formatShort(o.seconds, 3) << ','
        << csvField(o.spec.title) << '\n';
  }
  return csv.str();
}

void writeReport(const std::vector<CaseOutcome>& outcomes, const ReportInfo& info, const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw InputError(directory + ": cannot create the report directory: " + error.message());
  for (const CaseOutcome& o : outcomes) {
    if (o.result.view_page.empty()) continue;
    std::filesystem::create_directories(directory + "/views", error);
    if (error) throw InputError(directory + "/views: cannot create the views directory: " + error.message());
    writeFileAtomically(directory + "/views/" + o.spec.name + ".html", o.result.view_page);
  }
  writeFileAtomically(directory + "/summary.csv", renderSummaryCsv(outcomes));
  writeFileAtomically(directory + "/index.html", renderHtmlReport(outcomes, info));
}

}  // namespace myospace::validate
