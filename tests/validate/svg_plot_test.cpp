// Tests of the inline SVG plots (validation/src/validate/svg_plot.h).

#include "validate/svg_plot.h"

#include <catch2/catch.hpp>

#include <string>

#include "svg_text_check.h"

using namespace myospace::validate;
using myospace::test::findTextOutsideSvg;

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

TEST_CASE("Text widths are estimated at least as wide as DejaVu Sans, the widest common sans-serif") {
  // DejaVuSans.ttf advance widths (hmtx, 2048 units per em): digits 1303 (0.636 em), "m"
  // 1995 (0.974 em); Arial's and Liberation Sans's digits are 0.556 em
  CHECK(estimateTextWidth("0123456789", 11) >= 10 * 0.636 * 11);
  CHECK(estimateTextWidth("mmmm", 10) >= 4 * 0.974 * 10);
  // bold is wider (DejaVu Sans Bold digits 0.696 em)
  CHECK(estimateTextWidth("0123456789", 11, true) >= 10 * 0.696 * 11);
  // a non-ASCII character (two UTF-8 bytes) counts one em, not two
  CHECK(estimateTextWidth("\xc2\xb5", 10) == Approx(10 * 1.05));
}

TEST_CASE("Wrapped text keeps every line within the width and marks what was cut") {
  const std::string text = "relative error (myospace - OpenSim 4.6) / |OpenSim 4.6| over every muscle and coordinate";
  const std::vector<std::string> two = wrapText(text, 11, false, 150, 2);
  REQUIRE(two.size() == 2);
  for (const std::string& line : two) CHECK(estimateTextWidth(line, 11) <= 150);
  CHECK(two[1].size() > 3);
  CHECK(two[1].substr(two[1].size() - 3) == "...");
  const std::vector<std::string> all = wrapText(text, 11, false, 150, 10);
  std::string joined;
  for (const std::string& line : all) joined += (joined.empty() ? "" : " ") + line;
  CHECK(joined == text);  // nothing lost when the lines suffice
  CHECK(wrapText("short", 11, false, 150, 1) == std::vector<std::string>{"short"});
}

TEST_CASE("Long titles, labels, legends and tick labels stay inside the plot") {
  PlotSpec plot;
  plot.id = "long";
  plot.title = "error: rajagopal2016 hip_flexion_r (knee 0 deg): moment arm about hip_flexion_r  (tolerance 1e-06)  "
               "[metric over x in -0.5..2.094]";
  plot.x_label = "hip_flexion_r angle along the constrained motion with the knee couplers assembled (rad)";
  plot.y_label = "relative error (myospace - OpenSim 4.6) / |OpenSim 4.6| over every compared point (1)";
  for (int k = 0; k < 30; ++k)
    plot.lines.push_back({"semimembranosus_r over the femoral condyle cylinder " + std::to_string(k), "#1f77b4",
                          {-1.5e5, 0, 2.5e5}, {-123456.7, 0.5 * k, 234567.8}, k % 2 == 0, false, 1.6});
  plot.guides.push_back({1e5, "tolerance of the case, stated with its reason", "#d62728"});
  const std::string svg = renderSvgPlot(plot);
  const std::vector<std::string> problems = findTextOutsideSvg(svg);
  for (const std::string& p : problems) INFO(p);
  CHECK(problems.empty());
  CHECK(svg.find("... ") != std::string::npos);  // 31 legend entries cannot all fit
  CHECK(svg.find(">semimembranosus_r") != std::string::npos);
}

TEST_CASE("The text check finds a text outside its SVG") {
  // the old layout: a long bold title centred over the frame (x 237 of 600) runs off the left
  const std::string title(90, 'w');
  const std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"330\" viewBox=\"0 0 600 330\" "
                          "font-size=\"11\"><text x=\"237\" y=\"18\" text-anchor=\"middle\" font-size=\"12\" "
                          "font-weight=\"bold\">" + title + "</text><text transform=\"translate(14 160) rotate(-90)\" "
                          "text-anchor=\"middle\">" + std::string(60, 'm') + "</text></svg>";
  CHECK(findTextOutsideSvg(svg).size() == 2);
}

TEST_CASE("A categorical x axis names its categories and draws markers, never lines") {
  PlotSpec plot;
  plot.id = "joints";
  plot.title = "settled vs minimum: joint angle";
  plot.x_label = "joint";
  plot.y_label = "joint angle (deg)";
  plot.x_categories = {"shoulder", "elbow", "wrist"};
  plot.lines.push_back({"U_p minimum", "#000000", {1, 2, 3}, {48.2, 95.1, 10.3}, true, false, 1.6});
  plot.lines.push_back({"nominal", "#1f77b4", {1, 2, 3}, {48.21, 95.08, 10.31}, false, false, 1.6});
  plot.lines.push_back({"wide reference", "#999999", {1, 2, 3, 2.5}, {48, 95, 10, 70}, false, false, 5});
  const std::string svg = renderSvgPlot(plot);
  CHECK(countOf(svg, "<polyline") == 0);
  for (const char* name : {">shoulder</text>", ">elbow</text>", ">wrist</text>"}) CHECK(svg.find(name) != std::string::npos);
  CHECK(svg.find(">1</text>") == std::string::npos);  // no numeric x ticks
  // markers: 3 hollow circles and 3 dots for the data and one of each in the legend
  CHECK(countOf(svg, "<circle") == 3 + 3 + 2);
  // the wide line: a bar per category (x = 2.5 is no category) and the legend's
  CHECK(countOf(svg, "stroke-width=\"5\"") == 3 + 1);
  CHECK(findTextOutsideSvg(svg).empty());
}
