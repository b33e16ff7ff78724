// The HTML report of a sweep (report.html, docs/sweep-format.md): self-contained, inline
// SVG drawn with the validation suite's plots (validate/svg_plot.h), which is why it lives
// with the command line and not in lib/sweep (the engine may not include the suite).

#include "tools/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "validate/svg_plot.h"

namespace myospace::tools {

using sweep::SampleStatistics;
using sweep::sampleStatistics;
namespace {

const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string histogram(const std::string& id, const std::string& name, const std::vector<double>& v) {
  validate::PlotSpec plot;
  plot.id = id;
  plot.title = name + " (" + std::to_string(v.size()) + " successful runs)";
  plot.x_label = name;
  plot.y_label = "runs";
  plot.width = 460;
  plot.height = 280;
  const SampleStatistics s = sampleStatistics(v);
  double lo = s.min, hi = s.max;
  if (!(hi > lo)) {
    const double pad = lo == 0 ? 1 : std::fabs(lo) * 1e-3;
    lo -= pad, hi += pad;
  }
  const int bins = std::max(5, std::min(30, static_cast<int>(std::sqrt(double(v.size())) + 0.5)));
  std::vector<int> count(static_cast<size_t>(bins), 0);
  for (double x : v) {
    int b = static_cast<int>((x - lo) / (hi - lo) * bins);
    count[static_cast<size_t>(std::clamp(b, 0, bins - 1))]++;
  }
  // the outline of the bars; the plot joins points in x order, so each bar's top runs
  // from just after its left edge to just before its right edge
  validate::PlotLine line;
  line.color = kColors[0];
  const double nudge = (hi - lo) * 1e-7;
  line.x.push_back(lo - nudge);
  line.y.push_back(0);
  for (int b = 0; b < bins; ++b) {
    const double e0 = lo + (hi - lo) * b / bins, e1 = lo + (hi - lo) * (b + 1) / bins;
    line.x.insert(line.x.end(), {e0 + nudge, e1 - nudge});
    line.y.insert(line.y.end(), {double(count[size_t(b)]), double(count[size_t(b)])});
  }
  line.x.push_back(hi + nudge);
  line.y.push_back(0);
  plot.lines.push_back(line);
  return validate::renderSvgPlot(plot);
}

std::string cell(double v) { return std::isfinite(v) ? validate::formatShort(v, 4) : "&ndash;"; }

}  // namespace

std::string renderSweepReport(const sweep::SweepRunner& runner, const std::map<long, sweep::JournalEntry>& entries) {
  using namespace sweep;
  using validate::escapeXml;
  const Sweep& sw = runner.sweep();
  const std::vector<sweep::SummaryRow> rows = sweep::parseSummaryRows(runner, entries);
  const size_t np = sw.parameters.size(), nm = sw.metrics.size();
  long ok = 0, invalid = 0, failed = 0;
  for (const sweep::SummaryRow& r : rows) (r.ok() ? ok : r.status == "invalid" ? invalid : failed)++;
  const char* design = sw.design == DesignKind::Grid ? "grid" : sw.design == DesignKind::List ? "list"
                       : sw.design == DesignKind::OneAtATime ? "one at a time" : sw.design == DesignKind::Random ? "random sampling"
                       : "Latin hypercube";

  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>sweep " + escapeXml(sw.name) +
       "</title>\n<style>body{font-family:sans-serif;margin:1.5em;max-width:1100px}table{border-collapse:collapse;"
       "margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#f3f3f3}"
       "td.l,th.l{text-align:left}.plots{display:flex;flex-wrap:wrap;gap:8px}</style></head><body>\n";
  h += "<h1>Sweep " + escapeXml(sw.name) + "</h1>\n<p>Base scenario <code>" + escapeXml(sw.scenario_file) + "</code>; " +
       design + " design; " + std::to_string(rows.size()) + " runs: " + std::to_string(ok) + " ok, " +
       std::to_string(invalid) + " invalid, " + std::to_string(failed) + " failed.</p>\n";

  h += "<h2>Parameters</h2>\n<table><tr><th class=\"l\">column</th><th class=\"l\">path</th><th class=\"l\">mode</th>"
       "<th>min</th><th>max</th></tr>\n";
  for (size_t j = 0; j < np; ++j) {
    std::vector<double> x;
    for (const sweep::SummaryRow& r : rows) x.push_back(r.values[j]);
    const SampleStatistics s = sampleStatistics(x);
    const ParameterSpec& p = sw.parameters[j];
    h += "<tr><td class=\"l\">" + escapeXml(p.name) + "</td><td class=\"l\"><code>" + escapeXml(p.path) +
         "</code></td><td class=\"l\">" + (p.mode == ParameterMode::Set ? "set" : p.mode == ParameterMode::Scale ? "scale" : "add") +
         "</td><td>" + cell(s.min) + "</td><td>" + cell(s.max) + "</td></tr>\n";
  }
  h += "</table>\n";

  if (nm > 0) {
    h += "<h2>Metric distributions</h2>\n<table><tr><th class=\"l\">metric</th><th>runs</th><th>mean</th><th>sd</th>"
         "<th>min</th><th>max</th></tr>\n";
    std::vector<std::vector<double>> metric(nm);
    for (const sweep::SummaryRow& r : rows)
      if (r.ok())
        for (size_t m = 0; m < nm; ++m)
          if (std::isfinite(r.values[np + m])) metric[m].push_back(r.values[np + m]);
    for (size_t m = 0; m < nm; ++m) {
      const SampleStatistics s = sampleStatistics(metric[m]);
      h += "<tr><td class=\"l\">" + escapeXml(sw.metrics[m].name) + "</td><td>" + std::to_string(s.n) + "</td><td>" +
           cell(s.mean) + "</td><td>" + cell(s.sd) + "</td><td>" + cell(s.min) + "</td><td>" + cell(s.max) + "</td></tr>\n";
    }
    h += "</table>\n<div class=\"plots\">\n";
    for (size_t m = 0; m < nm; ++m)
      if (!metric[m].empty()) h += histogram("hist" + std::to_string(m), sw.metrics[m].name, metric[m]) + "\n";
    h += "</div>\n";

    const std::vector<Sensitivity> sens = computeSensitivities(runner, entries);
    h += "<h2>Sensitivity</h2>\n<p>Least-squares slope of each metric against each parameter over the successful runs"
         + std::string(sw.design == DesignKind::OneAtATime ? " (one at a time: the baseline and the runs that vary the parameter)" : "") +
         "; <em>effect</em> is the slope times the parameter's range (the change of the metric over it); the "
         "standardised coefficient is slope &times; sd(parameter) / sd(metric) (sampled designs). Ranked by |effect|.</p>\n";
    for (size_t m = 0; m < nm; ++m) {
      std::vector<Sensitivity> s;
      for (const Sensitivity& x : sens)
        if (x.metric == static_cast<int>(m)) s.push_back(x);
      if (s.empty()) continue;
      std::stable_sort(s.begin(), s.end(), [](const Sensitivity& a, const Sensitivity& b) { return std::fabs(a.effect) > std::fabs(b.effect); });
      h += "<h3>" + escapeXml(sw.metrics[m].name) + "</h3>\n<table><tr><th>rank</th><th class=\"l\">parameter</th><th>runs</th>"
           "<th>slope</th><th>effect</th><th>standardised</th></tr>\n";
      for (size_t i = 0; i < s.size(); ++i)
        h += "<tr><td>" + std::to_string(i + 1) + "</td><td class=\"l\">" + escapeXml(sw.parameters[size_t(s[i].parameter)].name) +
             "</td><td>" + std::to_string(s[i].runs) + "</td><td>" + cell(s[i].slope) + "</td><td>" + cell(s[i].effect) +
             "</td><td>" + cell(s[i].standardized) + "</td></tr>\n";
      h += "</table>\n";
    }

    // a plot per parameter: every metric, standardised over the successful runs, against it
    std::vector<SampleStatistics> ms(nm);
    for (size_t m = 0; m < nm; ++m) ms[m] = sampleStatistics(metric[m]);
    h += "<h2>Sensitivity plots</h2>\n<p>Each metric as (value &minus; mean) / sd over the successful runs, against the "
         "parameter, with its least-squares line.</p>\n<div class=\"plots\">\n";
    for (size_t j = 0; j < np; ++j) {
      validate::PlotSpec plot;
      plot.id = "sens" + std::to_string(j);
      plot.title = sw.parameters[j].name;
      plot.x_label = sw.parameters[j].name;
      plot.y_label = "metric (standardised)";
      plot.width = 520;
      plot.height = 300;
      bool any = false;
      for (size_t m = 0; m < nm; ++m) {
        if (!(ms[m].sd > 0)) continue;
        validate::PlotLine pts;
        pts.markers = true;
        pts.color = kColors[m % 8];
        long r = 0;
        for (const auto& [index, e] : entries) {
          const sweep::SummaryRow& row = rows[size_t(r++)];
          if (!row.ok() || !sweep::sensitivityUsesRun(runner, index, static_cast<int>(j)) || !std::isfinite(row.values[np + m])) continue;
          pts.x.push_back(row.values[j]);
          pts.y.push_back((row.values[np + m] - ms[m].mean) / ms[m].sd);
        }
        pts.label = sw.metrics[m].name;
        for (const Sensitivity& x : sens)
          if (x.parameter == static_cast<int>(j) && x.metric == static_cast<int>(m) && !pts.x.empty()) {
            const SampleStatistics sx = sampleStatistics(pts.x);
            validate::PlotLine fit;
            fit.color = pts.color;
            const double y0 = (sampleStatistics(pts.y).mean);
            for (double xv : {sx.min, sx.max}) {
              fit.x.push_back(xv);
              fit.y.push_back(y0 + x.slope / ms[m].sd * (xv - sx.mean));
            }
            pts.label += " (slope " + validate::formatShort(x.slope, 3) + ")";
            plot.lines.push_back(fit);
            any = true;
          }
        plot.lines.push_back(pts);
      }
      if (any) h += validate::renderSvgPlot(plot) + "\n";
    }
    h += "</div>\n";
  }

  if (ok < static_cast<long>(rows.size())) {
    h += "<h2>Runs that did not succeed</h2>\n<table><tr><th>run</th><th class=\"l\">status</th><th class=\"l\">reason</th></tr>\n";
    long shown = 0, r = 0;
    for (const auto& [index, e] : entries) {
      const sweep::SummaryRow& row = rows[size_t(r++)];
      if (row.ok()) continue;
      if (++shown > 100) {
        h += "<tr><td>&hellip;</td><td class=\"l\"></td><td class=\"l\">(the rest: summary.csv)</td></tr>\n";
        break;
      }
      h += "<tr><td>" + std::to_string(index) + "</td><td class=\"l\">" + row.status + "</td><td class=\"l\">" +
           escapeXml(row.failure) + "</td></tr>\n";
    }
    h += "</table>\n";
  }
  h += "<p>Rows: <code>summary.csv</code> (one per run); wall times: <code>timing.csv</code>.</p>\n</body></html>\n";
  return h;
}

}  // namespace myospace::tools
