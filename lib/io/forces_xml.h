#pragma once
/// @file forces_xml.h
/// Native XML for the passive force elements (`<forces>` under the root) and the
/// point-on-line and constant-distance constraints (`<point_on_line>`,
/// `<constant_distance>` in `<constraints>`); docs/model-format.md. Internal to lib/io
/// (used by model_xml.cpp; exposes tinyxml2).

#include <tinyxml2.h>

#include "io/xml_reader.h"
#include "model/model.h"

namespace myospace {

/// Reads the children of `<forces>` (strict, line numbers kept).
/// @throws InputError for anything that does not follow the format.
void readForceElements(const xml::Element& forces, ForceElements& out);
PointOnLineConstraint readPointOnLine(const xml::Element& e);
ConstantDistanceConstraint readConstantDistance(const xml::Element& e);

/// Writes `<forces>` (nothing when there are none).
void writeForceElements(tinyxml2::XMLPrinter& printer, const ForceElements& forces);
/// Writes the point-on-line and constant-distance constraints (inside `<constraints>`).
void writeLineAndDistanceConstraints(tinyxml2::XMLPrinter& printer, const ModelData& data);

}  // namespace myospace
