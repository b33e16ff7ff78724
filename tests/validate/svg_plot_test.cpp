// Tests of the inline SVG plots (lib/validate/svg_plot.h).

#include "validate/svg_plot.h"

#include <catch2/catch.hpp>

#include <string>

using namespace myospace::validate;

namespace {

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("Linear ticks fall on 1, 2 or 5 times a power of ten inside the range") {
  const std::vector<double> unit = calcLinearTicks(0, 1, 5);
  REQUIRE(unit.size() == 6);
  for (int k = 0; k <= 5; ++k) CHECK(unit[k] == Approx(0.2 * k).margin(1e-15));
  const std::vector<double> ticks = calcLinearTicks(-0.037, 0.061, 6);
  REQUIRE(ticks.size() >= 4);
  for (double t : ticks) CHECK((t >= -0.037 && t <= 0.061));
  CHECK(ticks[1] - ticks[0] == Approx(0.02));
}

TEST_CASE("Short numbers use scientific notation only for very small or large magnitudes") {
  CHECK(formatShort(0.25) == "0.25");
  CHECK(formatShort(1000, 6) == "1000");
  CHECK(formatShort(1.5e-7, 3) == "1.5e-07");
  CHECK(formatShort(0) == "0");
}

TEST_CASE("A plot has its title, axis labels, tick labels, legend and one polyline per line") {
  PlotSpec plot;
  plot.id = "p1";
  plot.title = "tendon force <F_iso = 1 N>";
  plot.x_label = "time (s)";
  plot.y_label = "force (N)";
  plot.lines.push_back({"OpenSim 4.6", "#000000", {0, 1, 2}, {0, 1, 4}, true, false, 1.6});
  plot.lines.push_back({"myospace", "#1f77b4", {0, 1, 2}, {0, 1.1, 3.9}, false, false, 1.6});
  plot.guides.push_back({3.0, "tolerance", "#d62728"});
  const std::string svg = renderSvgPlot(plot);
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("tendon force &lt;F_iso = 1 N&gt;") != std::string::npos);  // escaped
  CHECK(svg.find(">time (s)</text>") != std::string::npos);
  CHECK(svg.find(">force (N)</text>") != std::string::npos);
  CHECK(svg.find(">OpenSim 4.6</text>") != std::string::npos);
  CHECK(svg.find(">tolerance</text>") != std::string::npos);
  CHECK(countOf(svg, "<polyline") == 1);
  CHECK(countOf(svg, "<circle") == 3 + 1);  // three markers and the legend's
  CHECK(svg.find(">0.5</text>") != std::string::npos);  // an x tick label
}

TEST_CASE("Log axes drop non-positive points and label decades") {
  PlotSpec plot;
  plot.log_x = plot.log_y = true;
  plot.lines.push_back({"error", "#1f77b4", {1e-6, 1e-4, 0}, {1e-7, 1e-5, -1}, false, false, 1.6});
  const std::string svg = renderSvgPlot(plot);
  CHECK(svg.find(">1e-06</text>") != std::string::npos);
  CHECK(svg.find(">1e-04</text>") != std::string::npos);
  CHECK(svg.find("nan") == std::string::npos);
}
