#pragma once
/// @file opensim_names.h
/// OpenSim 4 names for trajectory columns, so a .sto we write reads in OpenSim's GUI and
/// scripts as a states table (docs/convert-osim.md, "Output names").

#include <string>
#include <vector>

#include "model/model.h"

namespace myospace {

/// The OpenSim 4 name of each of `columns` (our `<element>.<quantity>` names, without
/// "time"), in the same order:
/// - `<coordinate>.q`, `.u` -> `/jointset/<joint>/<coordinate>/value`, `/speed` (states);
/// - `<muscle>.activation`, `.fiber_length` -> `/forceset/<muscle>/activation`,
///   `/fiber_length` (states);
/// - `<muscle>.excitation`, `.tendon_force` -> `/forceset/<muscle>|excitation`,
///   `|tendon_force` (not states in OpenSim: the muscle's outputs, named as a
///   TableReporter names them);
/// - `<station>.x`, `.y`, `.z` -> `/markerset/<station>|location_1`, `_2`, `_3` (the
///   marker's Vec3 output `location`, flattened as TimeSeriesTableVec3::flatten() does);
/// - anything else (controller columns such as `<task>.error`) is kept as it is.
std::vector<std::string> openSimColumnNames(const Model& model, const std::vector<std::string>& columns);

}  // namespace myospace
