/// @file wrap_xml.cpp
/// Native XML for wrap objects and path wraps (see wrap_xml.h, docs/model-format.md).

#include "io/wrap_xml.h"

#include <string>
#include <utility>

namespace myospace {
namespace {

const std::vector<std::pair<const char*, WrapKind>> kWrapKinds = {
    {"cylinder", WrapKind::Cylinder}, {"sphere", WrapKind::Sphere},
    {"ellipsoid", WrapKind::Ellipsoid}, {"torus", WrapKind::Torus}};

const char* const kQuadrants[] = {"all", "+x", "-x", "+y", "-y", "+z", "-z"};
const char* const kMethods[] = {"hybrid", "midpoint", "axial"};

template <size_t N>
bool isOneOf(const std::string& word, const char* const (&words)[N]) {
  for (const char* w : words)
    if (word == w) return true;
  return false;
}

std::string num(double v) { return detail::formatNumber(v); }
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

}  // namespace

const char* wrapKindWord(WrapKind kind) {
  for (const auto& [word, value] : kWrapKinds)
    if (value == kind) return word;
  MYO_DEMAND(false, "wrap kind missing from its XML table");
  return "";
}

void readWrapObjects(const xml::Element& wrap_objects, std::vector<WrapObject>& out) {
  wrap_objects.allowAttributes({});
  for (const xml::Element& e : wrap_objects.children({"wrap_object"})) {
    e.allowAttributes({"name", "body", "kind", "dimensions", "quadrant", "active"});
    WrapObject w;
    w.source = e.where();
    w.name = e.requireString("name");
    w.body = e.requireString("body");
    w.kind = e.requireWord("kind", "a wrap object kind", kWrapKinds);
    w.dimensions = e.requireVec3("dimensions");
    w.quadrant = e.string("quadrant", "all");
    if (!isOneOf(w.quadrant, kQuadrants))
      e.fail("quadrant = \"" + w.quadrant + "\" is not a quadrant; allowed: all, +x, -x, +y, -y, +z, -z");
    w.active = e.boolean("active", true);
    e.children({"frame"});
    if (const std::optional<xml::Element> frame = e.optionalChild("frame")) {
      frame->allowAttributes({"position", "orientation"});
      frame->children({});
      w.frame.position = frame->vec3("position", Vec3::Zero());
      w.frame.orientation = frame->vec3("orientation", Vec3::Zero());
    }
    out.push_back(std::move(w));
  }
}

PathWrap readPathWrap(const xml::Element& e) {
  e.allowAttributes({"object", "method", "range"});
  e.children({});
  PathWrap w;
  w.source = e.where();
  w.wrap_object = e.requireString("object");
  w.method = e.string("method", "hybrid");
  if (!isOneOf(w.method, kMethods))
    e.fail("method = \"" + w.method + "\" is not a wrapping method; allowed: hybrid, midpoint, axial");
  if (e.has("range")) {
    const std::vector<double> range = e.requireNumbers("range", 2);
    for (double r : range)
      if (r != static_cast<int>(r) || (r < 1 && r != -1))
        e.fail("range = \"" + e.requireString("range") +
               "\": path point numbers are whole numbers >= 1, or -1 -1 for the whole path");
    w.range_begin = static_cast<int>(range[0]);
    w.range_end = static_cast<int>(range[1]);
  }
  return w;
}

void writeWrapObjects(tinyxml2::XMLPrinter& printer, const std::vector<WrapObject>& objects) {
  if (objects.empty()) return;
  printer.OpenElement("wrap_objects");
  for (const WrapObject& w : objects) {
    printer.OpenElement("wrap_object");
    printer.PushAttribute("name", w.name.c_str());
    printer.PushAttribute("body", w.body.c_str());
    printer.PushAttribute("kind", wrapKindWord(w.kind));
    printer.PushAttribute("dimensions", vec(w.dimensions).c_str());
    printer.PushAttribute("quadrant", w.quadrant.c_str());
    printer.PushAttribute("active", w.active ? "true" : "false");
    if (!w.frame.position.isZero(0) || !w.frame.orientation.isZero(0)) {
      printer.OpenElement("frame");
      printer.PushAttribute("position", vec(w.frame.position).c_str());
      printer.PushAttribute("orientation", vec(w.frame.orientation).c_str());
      printer.CloseElement();
    }
    printer.CloseElement();
  }
  printer.CloseElement();
}

void writePathWrap(tinyxml2::XMLPrinter& printer, const PathWrap& w) {
  printer.OpenElement("wrap");
  printer.PushAttribute("object", w.wrap_object.c_str());
  printer.PushAttribute("method", w.method.c_str());
  printer.PushAttribute("range", (std::to_string(w.range_begin) + " " + std::to_string(w.range_end)).c_str());
  printer.CloseElement();
}

}  // namespace myospace
