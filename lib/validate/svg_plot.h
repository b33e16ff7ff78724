#pragma once
/// @file svg_plot.h
/// Line and marker plots as self-contained inline SVG (no scripts, no fonts beyond the
/// browser's generic families): linear or logarithmic axes with ticks and tick labels,
/// axis labels with units, a legend, optional horizontal guide lines (tolerances).

#include <string>
#include <vector>

namespace myospace::validate {

/// One curve of a plot. Non-finite points (and non-positive ones on a log axis) are
/// left out. A line without points but with a label appears in the legend only (a style
/// key, e.g. "markers: reference").
struct PlotLine {
  std::string label;          ///< legend text; empty: not in the legend
  std::string color = "#1f77b4";
  std::vector<double> x, y;
  bool markers = false;       ///< circles at the points instead of a polyline
  bool dashed = false;
  double width = 1.6;         ///< px
};

/// A horizontal guide line at y (e.g. +tolerance), drawn dashed across the plot.
struct PlotGuide {
  double y = 0;
  std::string label;
  std::string color = "#d62728";
};

struct PlotSpec {
  std::string id;       ///< unique within the page (names the SVG clip path)
  std::string title;
  std::string x_label;  ///< with unit, e.g. "time (s)"
  std::string y_label;
  bool log_x = false, log_y = false;
  std::vector<PlotLine> lines;
  std::vector<PlotGuide> guides;
  int width = 600, height = 330;  ///< px, including margins and legend
};

/// The <svg> element of a plot.
std::string renderSvgPlot(const PlotSpec& plot);

/// Tick positions for a linear axis over [lo, hi]: about `target` values at 1, 2 or 5
/// times a power of ten. @pre lo < hi.
std::vector<double> calcLinearTicks(double lo, double hi, int target);

/// Escapes &, <, >, " for HTML/SVG text and attributes.
std::string escapeXml(const std::string& text);

/// A number for tick labels and tables: up to `digits` significant digits, scientific
/// notation for very small or large magnitudes.
std::string formatShort(double value, int digits = 4);

}  // namespace myospace::validate
