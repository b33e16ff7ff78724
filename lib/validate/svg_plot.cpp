/// @file svg_plot.cpp
/// Inline SVG plots (see svg_plot.h).

#include "validate/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace myospace::validate {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Axis {
  bool log = false;
  double lo = 0, hi = 1;  // in data units (log axes: the decades' values)
  double pixel_lo = 0, pixel_hi = 1;

  double transform(double v) const { return log ? std::log10(v) : v; }
  double toPixel(double v) const {
    const double a = transform(lo), b = transform(hi);
    return pixel_lo + (transform(v) - a) / (b - a) * (pixel_hi - pixel_lo);
  }
};

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// the data range of one axis over every line (and guide, for y)
void findRange(const PlotSpec& plot, bool x_axis, double& lo, double& hi) {
  lo = kInfinity;
  hi = -kInfinity;
  const bool log = x_axis ? plot.log_x : plot.log_y;
  for (const PlotLine& line : plot.lines)
    for (size_t i = 0; i < line.x.size() && i < line.y.size(); ++i) {
      if (!usable(line.x[i], plot.log_x) || !usable(line.y[i], plot.log_y)) continue;
      const double v = x_axis ? line.x[i] : line.y[i];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!x_axis)
    for (const PlotGuide& g : plot.guides)
      if (usable(g.y, log)) {
        lo = std::min(lo, g.y);
        hi = std::max(hi, g.y);
      }
  if (lo > hi) {  // nothing to show
    lo = log ? 0.1 : 0;
    hi = log ? 10 : 1;
  }
}

// widens a range to nice tick values; a flat range gets a margin
void niceRange(bool log, double& lo, double& hi, std::vector<double>& ticks) {
  if (log) {
    double a = std::floor(std::log10(lo)), b = std::ceil(std::log10(hi));
    if (a == b) {
      a -= 1;
      b += 1;
    }
    lo = std::pow(10.0, a);
    hi = std::pow(10.0, b);
    const int step = std::max(1, static_cast<int>(std::ceil((b - a) / 8)));
    for (double e = a; e <= b + 0.5; e += step) ticks.push_back(std::pow(10.0, e));
    return;
  }
  if (hi - lo <= 1e-300 + 1e-12 * std::max(std::fabs(lo), std::fabs(hi))) {
    const double margin = lo == 0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= margin;
    hi += margin;
  }
  ticks = calcLinearTicks(lo, hi, 6);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : (hi - lo);
  lo = std::min(lo, ticks.front() > lo ? ticks.front() - step : ticks.front());
  hi = std::max(hi, ticks.back() < hi ? ticks.back() + step : ticks.back());
  ticks = calcLinearTicks(lo, hi, 6);
}

std::string px(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

}  // namespace

std::string escapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string formatShort(double value, int digits) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0) return "0";
  char buffer[48];
  const double magnitude = std::fabs(value);
  if (magnitude < 1e-3 || magnitude >= 1e5)
    std::snprintf(buffer, sizeof buffer, "%.*e", std::max(0, digits - 1), value);
  else
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  std::string s = buffer;
  // 1.000e-06 -> 1e-06
  const size_t e = s.find('e');
  if (e != std::string::npos) {
    std::string mantissa = s.substr(0, e);
    if (mantissa.find('.') != std::string::npos) {
      while (!mantissa.empty() && mantissa.back() == '0') mantissa.pop_back();
      if (!mantissa.empty() && mantissa.back() == '.') mantissa.pop_back();
    }
    s = mantissa + s.substr(e);
  }
  return s;
}

std::vector<double> calcLinearTicks(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double factor : {1.0, 2.0, 5.0, 10.0})
    if (factor * power >= raw) {
      step = factor * power;
      break;
    }
  std::vector<double> ticks;
  // k * step, not an accumulated sum: no drift (and an exact 0)
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + 1e-9 * step; k += 1) ticks.push_back(k * step);
  return ticks;
}

std::string renderSvgPlot(const PlotSpec& plot) {
  // layout: margins for tick labels and axis labels, a legend column on the right
  const double legend_width = 200;
  const double left = 74, right = plot.width - legend_width, top = 30, bottom = plot.height - 46;
  Axis x_axis, y_axis;
  x_axis.log = plot.log_x;
  y_axis.log = plot.log_y;
  std::vector<double> x_ticks, y_ticks;
  findRange(plot, true, x_axis.lo, x_axis.hi);
  findRange(plot, false, y_axis.lo, y_axis.hi);
  niceRange(plot.log_x, x_axis.lo, x_axis.hi, x_ticks);
  niceRange(plot.log_y, y_axis.lo, y_axis.hi, y_ticks);
  // data inset from the frame so points at the range ends stay visible
  const double inset = 6;
  x_axis.pixel_lo = left + inset;
  x_axis.pixel_hi = right - inset;
  y_axis.pixel_lo = bottom - inset;
  y_axis.pixel_hi = top + inset;

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << plot.width << "\" height=\"" << plot.height
      << "\" viewBox=\"0 0 " << plot.width << " " << plot.height << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg << "<title>" << escapeXml(plot.title) << "</title>\n";
  svg << "<rect x=\"0\" y=\"0\" width=\"" << plot.width << "\" height=\"" << plot.height << "\" fill=\"#ffffff\"/>\n";
  svg << "<text x=\"" << px((left + right) / 2) << "\" y=\"18\" text-anchor=\"middle\" font-size=\"12\" font-weight=\"bold\">"
      << escapeXml(plot.title) << "</text>\n";
  // grid, ticks and tick labels
  for (double t : x_ticks) {
    const double p = x_axis.toPixel(t);
    svg << "<line x1=\"" << px(p) << "\" y1=\"" << px(top) << "\" x2=\"" << px(p) << "\" y2=\"" << px(bottom)
        << "\" stroke=\"#e6e6e6\"/>\n";
    svg << "<line x1=\"" << px(p) << "\" y1=\"" << px(bottom) << "\" x2=\"" << px(p) << "\" y2=\"" << px(bottom + 5)
        << "\" stroke=\"#333\"/>\n";
    svg << "<text x=\"" << px(p) << "\" y=\"" << px(bottom + 17) << "\" text-anchor=\"middle\">" << formatShort(t, 6)
        << "</text>\n";
  }
  for (double t : y_ticks) {
    const double p = y_axis.toPixel(t);
    svg << "<line x1=\"" << px(left) << "\" y1=\"" << px(p) << "\" x2=\"" << px(right) << "\" y2=\"" << px(p)
        << "\" stroke=\"#e6e6e6\"/>\n";
    svg << "<line x1=\"" << px(left - 5) << "\" y1=\"" << px(p) << "\" x2=\"" << px(left) << "\" y2=\"" << px(p)
        << "\" stroke=\"#333\"/>\n";
    svg << "<text x=\"" << px(left - 8) << "\" y=\"" << px(p + 4) << "\" text-anchor=\"end\">" << formatShort(t, 6)
        << "</text>\n";
  }
  svg << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(right - left) << "\" height=\""
      << px(bottom - top) << "\" fill=\"none\" stroke=\"#333\"/>\n";
  // axis labels
  svg << "<text x=\"" << px((left + right) / 2) << "\" y=\"" << px(plot.height - 10) << "\" text-anchor=\"middle\">"
      << escapeXml(plot.x_label) << "</text>\n";
  svg << "<text transform=\"translate(14 " << px((top + bottom) / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
      << escapeXml(plot.y_label) << "</text>\n";

  // data, clipped to the plot area
  const std::string clip = "clip-" + (plot.id.empty() ? std::string("plot") : plot.id);
  svg << "<clipPath id=\"" << clip << "\"><rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\""
      << px(right - left) << "\" height=\"" << px(bottom - top) << "\"/></clipPath>\n";
  svg << "<g clip-path=\"url(#" << clip << ")\">\n";
  for (const PlotGuide& g : plot.guides) {
    if (!usable(g.y, plot.log_y)) continue;
    const double p = y_axis.toPixel(g.y);
    svg << "<line x1=\"" << px(left) << "\" y1=\"" << px(p) << "\" x2=\"" << px(right) << "\" y2=\"" << px(p)
        << "\" stroke=\"" << g.color << "\" stroke-dasharray=\"6 4\" stroke-width=\"1.2\"/>\n";
  }
  for (const PlotLine& line : plot.lines) {
    std::vector<std::pair<double, double>> points;
    for (size_t i = 0; i < line.x.size() && i < line.y.size(); ++i)
      if (usable(line.x[i], plot.log_x) && usable(line.y[i], plot.log_y))
        points.emplace_back(x_axis.toPixel(line.x[i]), y_axis.toPixel(line.y[i]));
    if (points.empty()) continue;
    if (line.markers) {
      svg << "<g fill=\"none\" stroke=\"" << line.color << "\" stroke-width=\"1.3\">";
      for (const auto& [a, b] : points) svg << "<circle cx=\"" << px(a) << "\" cy=\"" << px(b) << "\" r=\"3\"/>";
      svg << "</g>\n";
    } else {
      std::sort(points.begin(), points.end());
      svg << "<polyline fill=\"none\" stroke=\"" << line.color << "\" stroke-width=\"" << line.width << "\""
          << (line.dashed ? " stroke-dasharray=\"5 3\"" : "") << " points=\"";
      for (const auto& [a, b] : points) svg << px(a) << "," << px(b) << " ";
      svg << "\"/>\n";
    }
  }
  svg << "</g>\n";

  // legend
  double y = top + 8;
  int shown = 0;
  const int max_entries = static_cast<int>((bottom - top) / 16);
  std::vector<const PlotLine*> entries;
  for (const PlotLine& line : plot.lines)
    if (!line.label.empty()) entries.push_back(&line);
  for (const PlotLine* line : entries) {
    if (shown == max_entries - 1 && static_cast<int>(entries.size()) > max_entries) {
      svg << "<text x=\"" << px(right + 14) << "\" y=\"" << px(y + 4) << "\">... " << entries.size() - shown
          << " more</text>\n";
      break;
    }
    const double x0 = right + 12;
    if (line->markers)
      svg << "<circle cx=\"" << px(x0 + 10) << "\" cy=\"" << px(y) << "\" r=\"3\" fill=\"none\" stroke=\"" << line->color
          << "\" stroke-width=\"1.3\"/>";
    else
      svg << "<line x1=\"" << px(x0) << "\" y1=\"" << px(y) << "\" x2=\"" << px(x0 + 20) << "\" y2=\"" << px(y)
          << "\" stroke=\"" << line->color << "\" stroke-width=\"" << line->width << "\""
          << (line->dashed ? " stroke-dasharray=\"5 3\"" : "") << "/>";
    std::string label = line->label;
    if (label.size() > 32) label = label.substr(0, 31) + "...";
    svg << "<text x=\"" << px(x0 + 26) << "\" y=\"" << px(y + 4) << "\">" << escapeXml(label) << "</text>\n";
    y += 16;
    ++shown;
  }
  for (const PlotGuide& g : plot.guides) {
    if (g.label.empty() || shown >= max_entries) continue;
    const double x0 = right + 12;
    svg << "<line x1=\"" << px(x0) << "\" y1=\"" << px(y) << "\" x2=\"" << px(x0 + 20) << "\" y2=\"" << px(y)
        << "\" stroke=\"" << g.color << "\" stroke-dasharray=\"6 4\"/>";
    svg << "<text x=\"" << px(x0 + 26) << "\" y=\"" << px(y + 4) << "\">" << escapeXml(g.label) << "</text>\n";
    y += 16;
    ++shown;
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace myospace::validate
