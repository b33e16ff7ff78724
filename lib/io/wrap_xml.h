#pragma once
/// @file wrap_xml.h
/// Native XML for wrap objects and muscle-path wraps (docs/model-format.md, "Wrap objects"):
/// `<wrap_objects>` / `<wrap_object>` under the root and `<wrap>` inside a muscle's
/// `<path>`. Internal to lib/io (used by model_xml.cpp; exposes tinyxml2).

#include <vector>

#include <tinyxml2.h>

#include "io/xml_reader.h"
#include "model/model.h"

namespace myospace {

/// Native word of a wrap kind: cylinder, sphere, ellipsoid, torus.
const char* wrapKindWord(WrapKind kind);

/// Reads the `<wrap_object>` children of `<wrap_objects>` (strict, line numbers kept).
/// @throws InputError for anything that does not follow the format.
void readWrapObjects(const xml::Element& wrap_objects, std::vector<WrapObject>& out);
/// Reads one `<wrap>` element of a `<path>`.
PathWrap readPathWrap(const xml::Element& wrap);

/// Writes `<wrap_objects>` (nothing when `objects` is empty).
void writeWrapObjects(tinyxml2::XMLPrinter& printer, const std::vector<WrapObject>& objects);
/// Writes one `<wrap>` element.
void writePathWrap(tinyxml2::XMLPrinter& printer, const PathWrap& wrap);

}  // namespace myospace
