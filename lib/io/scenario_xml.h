#pragma once
/// @file scenario_xml.h
/// The scenario XML format (docs/scenario-format.md): what to simulate and how.
/// Strict like the model reader: unknown elements or attributes, missing values, bad
/// numbers and inconsistent settings are InputErrors naming file, line, element and the
/// bad value. Paths in a scenario are relative to the scenario file.

#include <string>

#include "model/scenario.h"

namespace myospace {

/// Reads a scenario file (tables it references are loaded too).
/// @throws InputError for any problem with the file or the tables it names.
Scenario readScenarioXml(const std::string& path);

/// Parses scenario XML held in memory; relative paths resolve against `base_directory`.
Scenario parseScenarioXml(const std::string& text, const std::string& file_name_for_messages,
                          const std::string& base_directory);

}  // namespace myospace
