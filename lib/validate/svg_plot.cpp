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

namespace {

// the plot frame (px) and both axes, fitted to the data
struct Frame {
  double left = 74, right = 0, top = 30, bottom = 0;
  Axis x, y;
  std::vector<double> x_ticks, y_ticks;
};

Frame layoutFrame(const PlotSpec& plot) {
  // margins for tick and axis labels, a legend column on the right
  const double legend_width = 200;
  Frame f;
  f.right = plot.width - legend_width;
  f.bottom = plot.height - 46;
  f.x.log = plot.log_x;
  f.y.log = plot.log_y;
  findRange(plot, true, f.x.lo, f.x.hi);
  findRange(plot, false, f.y.lo, f.y.hi);
  niceRange(plot.log_x, f.x.lo, f.x.hi, f.x_ticks);
  niceRange(plot.log_y, f.y.lo, f.y.hi, f.y_ticks);
  // data inset from the frame so points at the range ends stay visible
  const double inset = 6;
  f.x.pixel_lo = f.left + inset;
  f.x.pixel_hi = f.right - inset;
  f.y.pixel_lo = f.bottom - inset;
  f.y.pixel_hi = f.top + inset;
  return f;
}

void drawAxes(std::ostringstream& svg, const PlotSpec& plot, const Frame& f) {
  svg << "<text x=\"" << px((f.left + f.right) / 2) << "\" y=\"18\" text-anchor=\"middle\" font-size=\"12\" "
      << "font-weight=\"bold\">" << escapeXml(plot.title) << "</text>\n";
  // grid, ticks and tick labels
  for (double t : f.x_ticks) {
    const double p = f.x.toPixel(t);
    svg << "<line x1=\"" << px(p) << "\" y1=\"" << px(f.top) << "\" x2=\"" << px(p) << "\" y2=\"" << px(f.bottom)
        << "\" stroke=\"#e6e6e6\"/>\n"
        << "<line x1=\"" << px(p) << "\" y1=\"" << px(f.bottom) << "\" x2=\"" << px(p) << "\" y2=\"" << px(f.bottom + 5)
        << "\" stroke=\"#333\"/>\n"
        << "<text x=\"" << px(p) << "\" y=\"" << px(f.bottom + 17) << "\" text-anchor=\"middle\">" << formatShort(t, 6)
        << "</text>\n";
  }
  for (double t : f.y_ticks) {
    const double p = f.y.toPixel(t);
    svg << "<line x1=\"" << px(f.left) << "\" y1=\"" << px(p) << "\" x2=\"" << px(f.right) << "\" y2=\"" << px(p)
        << "\" stroke=\"#e6e6e6\"/>\n"
        << "<line x1=\"" << px(f.left - 5) << "\" y1=\"" << px(p) << "\" x2=\"" << px(f.left) << "\" y2=\"" << px(p)
        << "\" stroke=\"#333\"/>\n"
        << "<text x=\"" << px(f.left - 8) << "\" y=\"" << px(p + 4) << "\" text-anchor=\"end\">" << formatShort(t, 6)
        << "</text>\n";
  }
  svg << "<rect x=\"" << px(f.left) << "\" y=\"" << px(f.top) << "\" width=\"" << px(f.right - f.left) << "\" height=\""
      << px(f.bottom - f.top) << "\" fill=\"none\" stroke=\"#333\"/>\n";
  // axis labels
  svg << "<text x=\"" << px((f.left + f.right) / 2) << "\" y=\"" << px(plot.height - 10) << "\" text-anchor=\"middle\">"
      << escapeXml(plot.x_label) << "</text>\n"
      << "<text transform=\"translate(14 " << px((f.top + f.bottom) / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
      << escapeXml(plot.y_label) << "</text>\n";
}

// guides and lines, clipped to the frame
void drawData(std::ostringstream& svg, const PlotSpec& plot, const Frame& f) {
  const std::string clip = "clip-" + (plot.id.empty() ? std::string("plot") : plot.id);
  svg << "<clipPath id=\"" << clip << "\"><rect x=\"" << px(f.left) << "\" y=\"" << px(f.top) << "\" width=\""
      << px(f.right - f.left) << "\" height=\"" << px(f.bottom - f.top) << "\"/></clipPath>\n"
      << "<g clip-path=\"url(#" << clip << ")\">\n";
  for (const PlotGuide& g : plot.guides) {
    if (!usable(g.y, plot.log_y)) continue;
    const double p = f.y.toPixel(g.y);
    svg << "<line x1=\"" << px(f.left) << "\" y1=\"" << px(p) << "\" x2=\"" << px(f.right) << "\" y2=\"" << px(p)
        << "\" stroke=\"" << g.color << "\" stroke-dasharray=\"6 4\" stroke-width=\"1.2\"/>\n";
  }
  for (const PlotLine& line : plot.lines) {
    std::vector<std::pair<double, double>> points;
    for (size_t i = 0; i < line.x.size() && i < line.y.size(); ++i)
      if (usable(line.x[i], plot.log_x) && usable(line.y[i], plot.log_y))
        points.emplace_back(f.x.toPixel(line.x[i]), f.y.toPixel(line.y[i]));
    if (points.empty()) continue;
    if (line.markers) {
      svg << "<g fill=\"none\" stroke=\"" << line.color << "\" stroke-width=\"1.3\">";
      for (const auto& [a, b] : points) svg << "<circle cx=\"" << px(a) << "\" cy=\"" << px(b) << "\" r=\"3\"/>";
      svg << "</g>\n";
      continue;
    }
    std::sort(points.begin(), points.end());
    svg << "<polyline fill=\"none\" stroke=\"" << line.color << "\" stroke-width=\"" << line.width << "\""
        << (line.dashed ? " stroke-dasharray=\"5 3\"" : "") << " points=\"";
    for (const auto& [a, b] : points) svg << px(a) << "," << px(b) << " ";
    svg << "\"/>\n";
  }
  svg << "</g>\n";
}

// one legend row: a marker or line sample and its label
void drawLegendEntry(std::ostringstream& svg, double x0, double y, const std::string& color, bool marker, double width,
                     const char* dash, const std::string& text) {
  if (marker)
    svg << "<circle cx=\"" << px(x0 + 10) << "\" cy=\"" << px(y) << "\" r=\"3\" fill=\"none\" stroke=\"" << color
        << "\" stroke-width=\"1.3\"/>";
  else
    svg << "<line x1=\"" << px(x0) << "\" y1=\"" << px(y) << "\" x2=\"" << px(x0 + 20) << "\" y2=\"" << px(y)
        << "\" stroke=\"" << color << "\" stroke-width=\"" << width << "\"" << (dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : "")
        << "/>";
  const std::string label = text.size() > 32 ? text.substr(0, 31) + "..." : text;
  svg << "<text x=\"" << px(x0 + 26) << "\" y=\"" << px(y + 4) << "\">" << escapeXml(label) << "</text>\n";
}

void drawLegend(std::ostringstream& svg, const PlotSpec& plot, const Frame& f) {
  const double x0 = f.right + 12;
  const int max_entries = static_cast<int>((f.bottom - f.top) / 16);
  std::vector<const PlotLine*> entries;
  for (const PlotLine& line : plot.lines)
    if (!line.label.empty()) entries.push_back(&line);
  double y = f.top + 8;
  int shown = 0;
  for (const PlotLine* line : entries) {
    if (shown == max_entries - 1 && static_cast<int>(entries.size()) > max_entries) {
      svg << "<text x=\"" << px(x0 + 2) << "\" y=\"" << px(y + 4) << "\">... " << entries.size() - shown << " more</text>\n";
      return;
    }
    drawLegendEntry(svg, x0, y, line->color, line->markers, line->width, line->dashed ? "5 3" : nullptr, line->label);
    y += 16;
    ++shown;
  }
  for (const PlotGuide& g : plot.guides) {
    if (g.label.empty() || shown >= max_entries) continue;
    drawLegendEntry(svg, x0, y, g.color, false, 1.2, "6 4", g.label);
    y += 16;
    ++shown;
  }
}

}  // namespace

std::string renderSvgPlot(const PlotSpec& plot) {
  const Frame frame = layoutFrame(plot);
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << plot.width << "\" height=\"" << plot.height
      << "\" viewBox=\"0 0 " << plot.width << " " << plot.height << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<title>" << escapeXml(plot.title) << "</title>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << plot.width << "\" height=\"" << plot.height << "\" fill=\"#ffffff\"/>\n";
  drawAxes(svg, plot, frame);
  drawData(svg, plot, frame);
  drawLegend(svg, plot, frame);
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace myospace::validate
