#pragma once
/// @file svg_plot.h
/// Line and marker plots as self-contained inline SVG (no scripts, no fonts beyond the
/// browser's generic families): linear or logarithmic axes with ticks and tick labels,
/// axis labels with units, a legend, optional horizontal guide lines (tolerances), or a
/// categorical x axis. Every text is laid out by its estimated extent (estimateTextWidth)
/// so that it lies inside the SVG: long titles, axis labels and legend entries wrap onto
/// more lines and are shortened with "..." only past that.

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
  /// Non-empty: x is categorical, x = k (1-based) names x_categories[k - 1]; ticks carry
  /// the names, points are drawn as markers (a wide line as a short bar, a thin one as a
  /// dot), never joined, and points at other x are left out.
  std::vector<std::string> x_categories;
  int width = 600, height = 330;  ///< px, including margins and legend
};

/// Font sizes (px) of the plot's texts.
constexpr double kPlotFontSize = 11;       ///< ticks, axis labels, legend
constexpr double kPlotTitleFontSize = 12;  ///< the title (bold)

/// Estimated advance width (px) of `text` (UTF-8) in the browser's generic sans-serif:
/// the widths of DejaVu Sans (bold: DejaVu Sans Bold), the widest of the common defaults
/// (Liberation Sans, Arial and Helvetica are narrower), plus 5%; a non-ASCII character
/// counts 1 em. Conservative: a layout that fits the estimate fits the rendering.
double estimateTextWidth(const std::string& text, double font_size, bool bold = false);

/// Extent of a line of text above and below its baseline (px): DejaVu Sans's ascender
/// (0.928 em) and descender (0.236 em), rounded up.
inline double textAscent(double font_size) { return 0.93 * font_size; }
inline double textDescent(double font_size) { return 0.24 * font_size; }

/// `text` broken at spaces into at most `max_lines` lines no wider than `max_width` px
/// (estimateTextWidth); what does not fit is cut and marked with "...".
std::vector<std::string> wrapText(const std::string& text, double font_size, bool bold, double max_width,
                                  int max_lines);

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
