#pragma once
/// @file actuator_xml.h
/// Native XML for actuators (docs/model-format.md, "`<actuators>`"): the `<actuators>`
/// section under the root with `<coordinate_actuator>`, `<torque_actuator>`,
/// `<point_actuator>`, `<path_actuator>` and `<path_spring>`. Internal to lib/io (used by
/// model_xml.cpp; exposes tinyxml2).

#include <vector>

#include <tinyxml2.h>

#include "io/xml_reader.h"
#include "model/model.h"

namespace myospace {

/// Reads the children of `<actuators>` (strict, line numbers kept).
/// @throws InputError for anything that does not follow the format.
void readActuators(const xml::Element& actuators, std::vector<Actuator>& out);
/// Writes `<actuators>` (nothing when `actuators` is empty); values equal to the default
/// are left out, infinite control bounds always (they are the default).
void writeActuators(tinyxml2::XMLPrinter& printer, const std::vector<Actuator>& actuators);

/// A `<path>` element (model_xml.cpp, shared by muscles and actuators).
MusclePath readPathElement(const xml::Element& path);
void writePathElement(tinyxml2::XMLPrinter& printer, const MusclePath& path);

}  // namespace myospace
