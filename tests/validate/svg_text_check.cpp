// See svg_text_check.h.

#include "svg_text_check.h"

#include <cstdio>
#include <regex>
#include <sstream>

#include "validate/svg_plot.h"

namespace myospace::test {
namespace {

// rounding of the coordinates to 0.1 px in the SVG
constexpr double kSlackPx = 0.1;

std::string attribute(const std::string& attributes, const std::string& name) {
  const std::regex pattern("(^|\\s)" + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(attributes, m, pattern) ? m[2].str() : std::string();
}

std::string unescape(std::string text) {
  const std::pair<const char*, const char*> entities[] = {{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}};
  for (const auto& [entity, ch] : entities)
    for (size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1))
      text.replace(at, std::string(entity).size(), ch);
  return text;
}

std::string describe(const std::string& title, const std::string& text, double x0, double x1, double y0, double y1,
                     double width, double height) {
  std::ostringstream out;
  out << "plot \"" << title << "\": text \"" << text << "\" spans x " << x0 << ".." << x1 << ", y " << y0 << ".." << y1
      << " outside the viewBox 0 0 " << width << " " << height;
  return out.str();
}

void checkSvg(const std::string& svg, std::vector<std::string>& problems) {
  const std::string head = svg.substr(0, svg.find('>'));
  std::smatch m;
  const std::string title = std::regex_search(svg, m, std::regex("<title>([^<]*)</title>")) ? m[1].str() : "";
  const std::string view_box = attribute(head, "viewBox");
  double width = 0, height = 0, zero_x = 1, zero_y = 1;
  if (std::sscanf(view_box.c_str(), "%lf %lf %lf %lf", &zero_x, &zero_y, &width, &height) != 4 || zero_x != 0 ||
      zero_y != 0) {
    problems.push_back("plot \"" + title + "\": no viewBox \"0 0 W H\"");
    return;
  }
  const std::string default_size = attribute(head, "font-size");
  static const std::regex text_element("<text([^>]*)>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text_element); it != std::sregex_iterator(); ++it) {
    const std::string attributes = (*it)[1].str(), text = unescape((*it)[2].str());
    const std::string size_text = attribute(attributes, "font-size");
    const double size = std::stod(size_text.empty() ? (default_size.empty() ? "16" : default_size) : size_text);
    const bool bold = attribute(attributes, "font-weight") == "bold";
    const std::string anchor = attribute(attributes, "text-anchor");
    const double w = validate::estimateTextWidth(text, size, bold);
    // along the text from its anchor point, and across it from its baseline
    const double along0 = anchor == "middle" ? -w / 2 : anchor == "end" ? -w : 0;
    const double along1 = along0 + w;
    const double up = validate::textAscent(size), down = validate::textDescent(size);
    double x0, x1, y0, y1;
    const std::string transform = attribute(attributes, "transform");
    if (transform.empty()) {
      const double x = std::stod(attribute(attributes, "x")), y = std::stod(attribute(attributes, "y"));
      x0 = x + along0;
      x1 = x + along1;
      y0 = y - up;
      y1 = y + down;
    } else {
      // the y label: translate(a b) rotate(-90) runs the text upwards, its top to the left
      double a = 0, b = 0;
      if (std::sscanf(transform.c_str(), "translate(%lf %lf) rotate(-90)", &a, &b) != 2 ||
          transform.find("rotate(-90)") == std::string::npos) {
        problems.push_back("plot \"" + title + "\": text \"" + text + "\" has a transform the check cannot read: " + transform);
        continue;
      }
      x0 = a - up;
      x1 = a + down;
      y0 = b - along1;
      y1 = b - along0;
    }
    if (x0 < -kSlackPx || y0 < -kSlackPx || x1 > width + kSlackPx || y1 > height + kSlackPx)
      problems.push_back(describe(title, text, x0, x1, y0, y1, width, height));
  }
}

}  // namespace

std::vector<std::string> findTextOutsideSvg(const std::string& document) {
  std::vector<std::string> problems;
  for (size_t at = document.find("<svg"); at != std::string::npos; at = document.find("<svg", at + 1)) {
    const size_t end = document.find("</svg>", at);
    if (end == std::string::npos) {
      problems.push_back("an <svg> without </svg>");
      break;
    }
    checkSvg(document.substr(at, end - at), problems);
    at = end;
  }
  return problems;
}

size_t countSvgElements(const std::string& document) {
  size_t n = 0;
  for (size_t at = document.find("<svg"); at != std::string::npos; at = document.find("<svg", at + 1)) ++n;
  return n;
}

}  // namespace myospace::test
