#pragma once
/// @file osim_convert.h
/// OpenSim-specific extras of the .osim converter (convert.h has convertOsim()).

#include <map>
#include <string>

#include "convert/convert.h"

namespace myospace {

/// What an OpenSim forward simulation starts from besides the model's coordinate defaults.
struct OsimInitialState {
  /// Each muscle's default_activation (OpenSim's class default, 0.05 for Thelen2003Muscle
  /// and Millard2012EquilibriumMuscle, where the file omits it). OpenSim starts a
  /// simulation from these activations; a Scenario's initial_activations can take them.
  std::map<std::string, double> activations;
};

/// convertOsim() that also returns the initial muscle state the file specifies.
/// @throws InputError as convertOsim().
ModelData convertOsim(const std::string& osim_file, const ConvertOptions& options, ConversionReport* report,
                      OsimInitialState* initial_state);

}  // namespace myospace
