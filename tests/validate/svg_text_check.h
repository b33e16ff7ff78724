#pragma once
// Test helper: every <text> of every <svg> in a document lies inside its SVG's viewBox, by
// the plots' own conservative extent estimate (validate/svg_plot.h estimateTextWidth,
// textAscent, textDescent). A check on the generated SVG, not on pixels: it catches a
// layout that does not reserve room for a title, label, tick label or legend entry.

#include <string>
#include <vector>

namespace myospace::test {

/// One line per text that sticks out: the plot's title, the text, its box and the viewBox.
/// Also reports an <svg> without a "0 0 W H" viewBox and a <text> it cannot read.
std::vector<std::string> findTextOutsideSvg(const std::string& document);

/// How many <svg> elements the document has.
size_t countSvgElements(const std::string& document);

}  // namespace myospace::test
