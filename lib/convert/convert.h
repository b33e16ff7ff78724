#pragma once
/// @file convert.h
/// Model converters: SIMM joint (.jnt) and muscle (.msl) files, and OpenSim .osim files,
/// into a native Model description (which lib/io writes as native XML).
///
/// Conversion never drops anything silently: every element the native format cannot
/// represent is an InputError naming file:line, the element and why; with
/// ConvertOptions::lenient it is a warning appended to ConversionReport::warnings
/// instead, and the element is left out.

#include <string>
#include <vector>

#include "model/model.h"

namespace myospace {

struct ConvertOptions {
  /// Unrepresentable elements become warnings instead of errors.
  bool lenient = false;
  /// Drop every muscle path's wraps (PathWrap) and the model's wrap objects, with a
  /// warning (`--ignore-wrapping`): paths become the straight lines through their points.
  bool ignore_wrapping = false;
};

/// What a conversion did not carry over, and other notes for the user.
struct ConversionReport {
  std::vector<std::string> warnings;  ///< "file:line: <element>: what was left out and why"
  std::vector<std::string> notes;     ///< informational (defaults applied, units converted)
};

/// SIMM: a joint file and an optional muscle file (empty string: none).
/// @throws InputError naming file:line for malformed input or unrepresentable elements.
ModelData convertSimm(const std::string& joint_file, const std::string& muscle_file,
                      const ConvertOptions& options = {}, ConversionReport* report = nullptr);

/// OpenSim 4.x (and 3.x where the same elements appear) .osim file.
/// @throws InputError naming file:line for malformed input or unrepresentable elements.
ModelData convertOsim(const std::string& osim_file, const ConvertOptions& options = {},
                      ConversionReport* report = nullptr);

/// By file type: one .osim, or a .jnt and an optional .msl in either order, or one native
/// .xml (read as is). Validates the result into a Model.
/// @throws InputError for an unknown combination of files, and as the readers.
Model loadModelFiles(const std::vector<std::string>& files, const ConvertOptions& options = {},
                     ConversionReport* report = nullptr);

/// Removes every muscle path's wraps and all wrap objects, with one warning per wrapped
/// muscle in `report` (when given) naming its wraps. Used for ConvertOptions::ignore_wrapping
/// (every model file type: .osim, SIMM and native .xml).
void stripWrapping(ModelData& data, ConversionReport* report);

}  // namespace myospace
