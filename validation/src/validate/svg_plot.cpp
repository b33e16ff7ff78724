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

// DejaVu Sans advance widths of ' ' .. '~' in 1/1000 em (hmtx and cmap of DejaVuSans.ttf
// and DejaVuSans-Bold.ttf 2.37, Debian fonts-dejavu-core)
constexpr short kRegularWidths[95] = {
    318, 401, 460, 838, 636, 950, 780, 275, 390, 390, 500, 838, 318, 361, 318, 337,
    636, 636, 636, 636, 636, 636, 636, 636, 636, 636, 337, 337, 838, 838, 838, 531,
    1000, 684, 686, 698, 770, 632, 575, 775, 752, 295, 295, 656, 557, 863, 748, 787,
    603, 787, 695, 635, 611, 732, 684, 989, 685, 611, 685, 390, 337, 390, 838, 500,
    500, 613, 635, 550, 635, 615, 352, 635, 634, 278, 278, 579, 278, 974, 634, 612,
    635, 635, 411, 521, 392, 634, 592, 818, 592, 592, 525, 636, 337, 636, 838};
constexpr short kBoldWidths[95] = {
    348, 456, 521, 838, 696, 1002, 872, 306, 457, 457, 523, 838, 380, 415, 380, 365,
    696, 696, 696, 696, 696, 696, 696, 696, 696, 696, 400, 400, 838, 838, 838, 580,
    1000, 774, 762, 734, 830, 683, 683, 821, 837, 372, 372, 775, 637, 995, 837, 850,
    733, 850, 770, 720, 682, 812, 774, 1103, 771, 724, 725, 457, 365, 457, 838, 500,
    500, 675, 716, 593, 716, 678, 435, 716, 712, 343, 343, 665, 343, 1042, 712, 687,
    716, 716, 493, 595, 478, 712, 652, 924, 645, 652, 582, 712, 365, 712, 838};
// hinting and kerning vary by renderer; 5% covers them
constexpr double kWidthMargin = 1.05;

void popCharacter(std::string& s) {
  while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();  // continuation bytes
  if (!s.empty()) s.pop_back();
}

// `text` as it is if it fits max_width (and is not `cut`), else cut to fit with "..."
// appended (empty if not even that fits)
std::string shorten(const std::string& text, double font_size, bool bold, double max_width, bool cut) {
  if (!cut && estimateTextWidth(text, font_size, bold) <= max_width) return text;
  std::string s = text;
  while (!s.empty() && estimateTextWidth(s + "...", font_size, bold) > max_width) popCharacter(s);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return estimateTextWidth(s + "...", font_size, bold) <= max_width ? s + "..." : "";
}

}  // namespace

double estimateTextWidth(const std::string& text, double font_size, bool bold) {
  const short* widths = bold ? kBoldWidths : kRegularWidths;
  double em = 0;
  for (unsigned char ch : text) {
    if (ch >= 32 && ch < 127)
      em += widths[ch - 32] / 1000.0;
    else if ((ch & 0xC0) != 0x80)  // a UTF-8 lead byte (or a control character): one character
      em += 1.0;
  }
  return em * font_size * kWidthMargin;
}

std::vector<std::string> wrapText(const std::string& text, double font_size, bool bold, double max_width,
                                  int max_lines) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string current;
  for (std::string word; words >> word;) {
    const std::string candidate = current.empty() ? word : current + " " + word;
    if (current.empty() || estimateTextWidth(candidate, font_size, bold) <= max_width) {
      current = candidate;
      continue;
    }
    lines.push_back(current);
    current = word;
  }
  if (!current.empty()) lines.push_back(current);
  // what does not fit in max_lines joins the last line, which is then cut
  bool cut = false;
  if (static_cast<int>(lines.size()) > max_lines) {
    const size_t keep = static_cast<size_t>(std::max(1, max_lines));
    for (size_t i = keep; i < lines.size(); ++i) lines[keep - 1] += " " + lines[i];
    lines.resize(keep);
    cut = true;
  }
  for (size_t i = 0; i < lines.size(); ++i)
    lines[i] = shorten(lines[i], font_size, bold, max_width, cut && i + 1 == lines.size());
  lines.erase(std::remove(lines.begin(), lines.end(), std::string()), lines.end());
  return lines;
}

namespace {

constexpr double kPad = 4;               // px of blank edge around every text
constexpr double kLineHeight = 13;       // px between lines of kPlotFontSize text
constexpr double kTitleLineHeight = 15;  // px between title lines
constexpr double kTickLength = 5;        // px
constexpr double kTickGap = 3;           // px between a tick and its label
constexpr double kInset = 6;             // px: data inset from the frame, so points at the ends stay visible
constexpr double kLegendGap = 12;        // px between the frame and the legend
constexpr double kLegendSample = 26;     // px: the style sample and the gap before its label
constexpr double kLegendRow = 16;        // px per legend entry (plus kLineHeight per further line)
constexpr double kLegendShare = 0.36;    // the legend takes at most this fraction of the width
constexpr double kBarHalfWidth = 9;      // px: half a categorical bar (a wide reference line)
constexpr int kMaxLabelLines = 2;        // titles, axis labels, legend entries, category names

bool categorical(const PlotSpec& plot) { return !plot.x_categories.empty(); }

// a categorical x is a category's number, 1..N
bool usableX(const PlotSpec& plot, double x) {
  if (categorical(plot))
    return x == std::round(x) && x >= 1 && x <= static_cast<double>(plot.x_categories.size());
  return usable(x, plot.log_x);
}

// the data range of y over every line and guide
void findYRange(const PlotSpec& plot, double& lo, double& hi) {
  lo = kInfinity;
  hi = -kInfinity;
  for (const PlotLine& line : plot.lines)
    for (size_t i = 0; i < line.x.size() && i < line.y.size(); ++i) {
      if (!usableX(plot, line.x[i]) || !usable(line.y[i], plot.log_y)) continue;
      lo = std::min(lo, line.y[i]);
      hi = std::max(hi, line.y[i]);
    }
  for (const PlotGuide& g : plot.guides)
    if (usable(g.y, plot.log_y)) {
      lo = std::min(lo, g.y);
      hi = std::max(hi, g.y);
    }
  if (lo > hi) {  // nothing to show
    lo = plot.log_y ? 0.1 : 0;
    hi = plot.log_y ? 10 : 1;
  }
}

void findXRange(const PlotSpec& plot, double& lo, double& hi) {
  lo = kInfinity;
  hi = -kInfinity;
  for (const PlotLine& line : plot.lines)
    for (size_t i = 0; i < line.x.size() && i < line.y.size(); ++i) {
      if (!usableX(plot, line.x[i]) || !usable(line.y[i], plot.log_y)) continue;
      lo = std::min(lo, line.x[i]);
      hi = std::max(hi, line.x[i]);
    }
  if (lo > hi) {
    lo = plot.log_x ? 0.1 : 0;
    hi = plot.log_x ? 10 : 1;
  }
}

// one legend entry: a line or a guide, its label in lines
struct LegendRow {
  const PlotLine* line = nullptr;
  const PlotGuide* guide = nullptr;
  std::vector<std::string> text;
  double y = 0;  // px, the sample's centre and the first line's middle
};

// where everything goes (px), fitted to the data and to the texts' estimated extents
struct Frame {
  double left = 0, right = 0, top = 0, bottom = 0;
  Axis x, y;
  std::vector<double> x_ticks, y_ticks;
  std::vector<std::vector<std::string>> x_tick_text;  // per tick, its lines
  std::vector<std::string> y_tick_text;
  std::vector<std::string> title, x_label, y_label;   // lines
  double tick_baseline = 0;                           // of the first x tick label line
  std::vector<LegendRow> legend;
  size_t legend_left_out = 0;                         // entries replaced by "... N more"
  double legend_x = 0;
};

double widest(const std::vector<std::string>& lines, double font_size, bool bold) {
  double w = 0;
  for (const std::string& line : lines) w = std::max(w, estimateTextWidth(line, font_size, bold));
  return w;
}

void fitAxes(const PlotSpec& plot, Frame& f) {
  f.x.log = plot.log_x;
  f.y.log = plot.log_y;
  findYRange(plot, f.y.lo, f.y.hi);
  niceRange(plot.log_y, f.y.lo, f.y.hi, f.y_ticks);
  for (double t : f.y_ticks) f.y_tick_text.push_back(formatShort(t, 6));
  if (categorical(plot)) {
    f.x.log = false;
    f.x.lo = 0.5;
    f.x.hi = static_cast<double>(plot.x_categories.size()) + 0.5;
    for (size_t k = 1; k <= plot.x_categories.size(); ++k) f.x_ticks.push_back(static_cast<double>(k));
    return;
  }
  findXRange(plot, f.x.lo, f.x.hi);
  niceRange(plot.log_x, f.x.lo, f.x.hi, f.x_ticks);
  for (double t : f.x_ticks) f.x_tick_text.push_back({formatShort(t, 6)});
}

// the legend column: as wide as its longest label, at most kLegendShare of the plot
double layoutLegendWidth(const PlotSpec& plot, Frame& f) {
  const double fixed = kLegendGap + kLegendSample + kPad;
  const double max_text = std::max(40.0, kLegendShare * plot.width - fixed);
  double natural = 0;
  for (const PlotLine& line : plot.lines)
    if (!line.label.empty()) natural = std::max(natural, estimateTextWidth(line.label, kPlotFontSize));
  for (const PlotGuide& g : plot.guides)
    if (!g.label.empty()) natural = std::max(natural, estimateTextWidth(g.label, kPlotFontSize));
  if (natural == 0) return kPad;
  const double text_width = std::min(natural, max_text);
  for (const PlotLine& line : plot.lines)
    if (!line.label.empty())
      f.legend.push_back({&line, nullptr, wrapText(line.label, kPlotFontSize, false, text_width, kMaxLabelLines)});
  for (const PlotGuide& g : plot.guides)
    if (!g.label.empty())
      f.legend.push_back({nullptr, &g, wrapText(g.label, kPlotFontSize, false, text_width, kMaxLabelLines)});
  return fixed + text_width;
}

// legend rows from the frame's top down, within the plot; the last that fits says how
// many are left out when not all do
void placeLegend(Frame& f) {
  const double limit = f.bottom;  // beside the frame: below it are the x tick labels
  double y = f.top + 8;
  auto last_baseline = [](const LegendRow& row, double at) { return at + 4 + (row.text.size() - 1.0) * kLineHeight; };
  for (size_t i = 0; i < f.legend.size(); ++i) {
    LegendRow& row = f.legend[i];
    const bool fits = last_baseline(row, y) <= limit;
    // room for this row and, unless it is the last, for the "... more" line after it
    const bool room_after = i + 1 == f.legend.size() || last_baseline(row, y) + kLegendRow <= limit;
    if (!fits || !room_after) {
      f.legend_left_out = f.legend.size() - i;
      f.legend.resize(i);
      f.legend.push_back({nullptr, nullptr, {"... " + std::to_string(f.legend_left_out) + " more"}, y});
      return;
    }
    row.y = y;
    y += kLegendRow + (row.text.size() - 1.0) * kLineHeight;
  }
}

Frame layoutFrame(const PlotSpec& plot) {
  Frame f;
  fitAxes(plot, f);
  const double text_width = plot.width - 2 * kPad;
  // title lines at the top
  f.title = wrapText(plot.title, kPlotTitleFontSize, true, text_width, kMaxLabelLines);
  f.top = f.title.empty() ? kPad + 8
                          : kPad + textAscent(kPlotTitleFontSize) + (f.title.size() - 1.0) * kTitleLineHeight +
                                textDescent(kPlotTitleFontSize) + 8;
  // legend column on the right
  f.right = plot.width - layoutLegendWidth(plot, f);
  f.legend_x = f.right + kLegendGap;
  // below the frame: ticks, tick labels (categories may take two lines), the x label
  f.x_label = wrapText(plot.x_label, kPlotFontSize, false, text_width, kMaxLabelLines);
  const double tick_lines = categorical(plot) ? kMaxLabelLines : 1;
  const double below = kTickLength + kTickGap + textAscent(kPlotFontSize) + (tick_lines - 1) * kLineHeight +
                       (f.x_label.empty() ? 0 : 15 + (f.x_label.size() - 1.0) * kLineHeight) +
                       textDescent(kPlotFontSize) + kPad;
  f.bottom = plot.height - below;
  f.tick_baseline = f.bottom + kTickLength + kTickGap + textAscent(kPlotFontSize);
  // left of the frame: the y label (rotated, along the frame's height), the y tick labels
  f.y_label = wrapText(plot.y_label, kPlotFontSize, false, f.bottom - f.top, kMaxLabelLines);
  const double label_band = f.y_label.empty() ? 0
                                              : textAscent(kPlotFontSize) + (f.y_label.size() - 1.0) * kLineHeight +
                                                    textDescent(kPlotFontSize) + 6;
  f.left = kPad + label_band + widest(f.y_tick_text, kPlotFontSize, false) + kTickGap + kTickLength;
  // the end x tick labels are centred on their ticks: keep their halves inside the plot
  if (!categorical(plot) && !f.x_tick_text.empty()) {
    f.left = std::max(f.left, kPad + estimateTextWidth(f.x_tick_text.front()[0], kPlotFontSize) / 2 - kInset);
    f.right = std::min(f.right, plot.width - kPad - estimateTextWidth(f.x_tick_text.back()[0], kPlotFontSize) / 2 + kInset);
  }
  const double inset = categorical(plot) ? 0 : kInset;  // categories sit half a spacing from the frame
  f.x.pixel_lo = f.left + inset;
  f.x.pixel_hi = f.right - inset;
  f.y.pixel_lo = f.bottom - kInset;
  f.y.pixel_hi = f.top + kInset;
  if (categorical(plot)) {
    const double spacing = (f.right - f.left) / static_cast<double>(plot.x_categories.size());
    for (const std::string& name : plot.x_categories)
      f.x_tick_text.push_back(wrapText(name, kPlotFontSize, false, spacing - 4, kMaxLabelLines));
  }
  placeLegend(f);
  return f;
}

// a text line centred at x, moved inward to lie inside the plot
double centredInside(double x, const std::string& text, double font_size, bool bold, double width) {
  const double half = estimateTextWidth(text, font_size, bold) / 2;
  return std::max(kPad + half, std::min(x, width - kPad - half));
}

void drawText(std::ostringstream& svg, double x, double y, const char* anchor, double font_size, bool bold,
              const std::string& text) {
  svg << "<text x=\"" << px(x) << "\" y=\"" << px(y) << "\"" << (anchor ? std::string(" text-anchor=\"") + anchor + "\"" : "")
      << " font-size=\"" << font_size << "\"" << (bold ? " font-weight=\"bold\"" : "") << ">" << escapeXml(text)
      << "</text>\n";
}

void drawAxes(std::ostringstream& svg, const PlotSpec& plot, const Frame& f) {
  const double middle = (f.left + f.right) / 2;
  for (size_t i = 0; i < f.title.size(); ++i)
    drawText(svg, centredInside(middle, f.title[i], kPlotTitleFontSize, true, plot.width),
             kPad + textAscent(kPlotTitleFontSize) + i * kTitleLineHeight, "middle", kPlotTitleFontSize, true, f.title[i]);
  // grid, ticks and tick labels
  for (size_t k = 0; k < f.x_ticks.size(); ++k) {
    const double p = f.x.toPixel(f.x_ticks[k]);
    if (!categorical(plot))
      svg << "<line x1=\"" << px(p) << "\" y1=\"" << px(f.top) << "\" x2=\"" << px(p) << "\" y2=\"" << px(f.bottom)
          << "\" stroke=\"#e6e6e6\"/>\n";
    svg << "<line x1=\"" << px(p) << "\" y1=\"" << px(f.bottom) << "\" x2=\"" << px(p) << "\" y2=\""
        << px(f.bottom + kTickLength) << "\" stroke=\"#333\"/>\n";
    for (size_t i = 0; i < f.x_tick_text[k].size(); ++i)
      drawText(svg, p, f.tick_baseline + i * kLineHeight, "middle", kPlotFontSize, false, f.x_tick_text[k][i]);
  }
  for (size_t k = 0; k < f.y_ticks.size(); ++k) {
    const double p = f.y.toPixel(f.y_ticks[k]);
    svg << "<line x1=\"" << px(f.left) << "\" y1=\"" << px(p) << "\" x2=\"" << px(f.right) << "\" y2=\"" << px(p)
        << "\" stroke=\"#e6e6e6\"/>\n"
        << "<line x1=\"" << px(f.left - kTickLength) << "\" y1=\"" << px(p) << "\" x2=\"" << px(f.left) << "\" y2=\""
        << px(p) << "\" stroke=\"#333\"/>\n";
    drawText(svg, f.left - kTickLength - kTickGap, p + 4, "end", kPlotFontSize, false, f.y_tick_text[k]);
  }
  svg << "<rect x=\"" << px(f.left) << "\" y=\"" << px(f.top) << "\" width=\"" << px(f.right - f.left) << "\" height=\""
      << px(f.bottom - f.top) << "\" fill=\"none\" stroke=\"#333\"/>\n";
  // axis labels: x under the tick labels, y rotated along the frame's left
  const double tick_lines = categorical(plot) ? kMaxLabelLines : 1;
  const double x_label_baseline = f.tick_baseline + (tick_lines - 1) * kLineHeight + 15;
  for (size_t i = 0; i < f.x_label.size(); ++i)
    drawText(svg, centredInside(middle, f.x_label[i], kPlotFontSize, false, plot.width),
             x_label_baseline + i * kLineHeight, "middle", kPlotFontSize, false, f.x_label[i]);
  for (size_t i = 0; i < f.y_label.size(); ++i)
    svg << "<text transform=\"translate(" << px(kPad + textAscent(kPlotFontSize) + i * kLineHeight) << " "
        << px((f.top + f.bottom) / 2) << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"" << kPlotFontSize << "\">"
        << escapeXml(f.y_label[i]) << "</text>\n";
}

// how a line is drawn on a categorical axis
enum class Glyph { Line, Circle, Dot, Bar };

Glyph glyphOf(const PlotSpec& plot, const PlotLine& line) {
  if (line.markers) return Glyph::Circle;
  if (!categorical(plot)) return Glyph::Line;
  return line.width >= 4 ? Glyph::Bar : Glyph::Dot;
}

void drawGlyph(std::ostringstream& svg, Glyph glyph, double x, double y, const PlotLine& line) {
  switch (glyph) {
    case Glyph::Circle:
      svg << "<circle cx=\"" << px(x) << "\" cy=\"" << px(y) << "\" r=\"3\" fill=\"none\" stroke=\"" << line.color
          << "\" stroke-width=\"1.3\"/>";
      break;
    case Glyph::Dot:
      svg << "<circle cx=\"" << px(x) << "\" cy=\"" << px(y) << "\" r=\"2.6\" fill=\"" << line.color << "\"/>";
      break;
    case Glyph::Bar:
    case Glyph::Line:
      svg << "<line x1=\"" << px(x - kBarHalfWidth) << "\" y1=\"" << px(y) << "\" x2=\"" << px(x + kBarHalfWidth)
          << "\" y2=\"" << px(y) << "\" stroke=\"" << line.color << "\" stroke-width=\"" << line.width << "\""
          << (line.dashed ? " stroke-dasharray=\"5 3\"" : "") << "/>";
      break;
  }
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
      if (usableX(plot, line.x[i]) && usable(line.y[i], plot.log_y))
        points.emplace_back(f.x.toPixel(line.x[i]), f.y.toPixel(line.y[i]));
    if (points.empty()) continue;
    const Glyph glyph = glyphOf(plot, line);
    if (glyph != Glyph::Line) {
      // markers only: categories (and scattered points) are not joined
      for (const auto& [a, b] : points) drawGlyph(svg, glyph, a, b, line);
      svg << "\n";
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

void drawLegend(std::ostringstream& svg, const PlotSpec& plot, const Frame& f) {
  const double x0 = f.legend_x;
  for (const LegendRow& row : f.legend) {
    if (row.line != nullptr) {
      PlotLine sample = *row.line;
      const Glyph glyph = glyphOf(plot, sample);
      // a line sample spans the sample's width; markers sit in its middle
      drawGlyph(svg, glyph, glyph == Glyph::Line ? x0 + kBarHalfWidth + 1 : x0 + 10, row.y, sample);
    } else if (row.guide != nullptr) {
      svg << "<line x1=\"" << px(x0) << "\" y1=\"" << px(row.y) << "\" x2=\"" << px(x0 + 20) << "\" y2=\"" << px(row.y)
          << "\" stroke=\"" << row.guide->color << "\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"/>";
    }
    const double text_x = row.line || row.guide ? x0 + kLegendSample : x0 + 2;
    for (size_t i = 0; i < row.text.size(); ++i)
      drawText(svg, text_x, row.y + 4 + i * kLineHeight, nullptr, kPlotFontSize, false, row.text[i]);
  }
}

}  // namespace

std::string renderSvgPlot(const PlotSpec& plot) {
  const Frame frame = layoutFrame(plot);
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << plot.width << "\" height=\"" << plot.height
      << "\" viewBox=\"0 0 " << plot.width << " " << plot.height << "\" font-family=\"sans-serif\" font-size=\""
      << kPlotFontSize << "\">\n"
      << "<title>" << escapeXml(plot.title) << "</title>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << plot.width << "\" height=\"" << plot.height << "\" fill=\"#ffffff\"/>\n";
  drawAxes(svg, plot, frame);
  drawData(svg, plot, frame);
  drawLegend(svg, plot, frame);
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace myospace::validate
