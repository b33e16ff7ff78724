#pragma once
/// @file opensim_names.h
/// OpenSim 4 names for trajectory columns, so a .sto we write reads in OpenSim's GUI and
/// scripts as a states table (docs/convert-osim.md, "Output names").

#include <string>
#include <vector>

#include "io/trajectory.h"
#include "model/model.h"

namespace myospace {

/// The OpenSim 4 name of each of `columns` (our `<element>.<quantity>` names, without
/// "time"), in the same order:
/// - `<coordinate>.q`, `.u` -> `/jointset/<joint>/<coordinate>/value`, `/speed` (states);
/// - `<muscle>.activation`, `.fiber_length` -> `/forceset/<muscle>/activation`,
///   `/fiber_length` (states; a stiff-tendon muscle's fibre length is no state in OpenSim
///   either, so it is named as the output `/forceset/<muscle>|fiber_length`);
/// - `<muscle>.excitation`, `.tendon_force` -> `/forceset/<muscle>|excitation`,
///   `|tendon_force` (not states in OpenSim: the muscle's outputs, named as a
///   TableReporter names them);
/// - `<station>.x`, `.y`, `.z` -> `/markerset/<station>|location_1`, `_2`, `_3` (the
///   marker's Vec3 output `location`, flattened as TimeSeriesTableVec3::flatten() does);
/// - `<actuator>.control`, `.force` -> `/forceset/<actuator>|control`, `|actuation`
///   (a path spring's force: `|tension`): outputs, not states;
/// - `<probe>.total_rate`, `.basal_rate`, `<probe>.<muscle>.rate` -> `<probe>_TOTAL`,
///   `_BASAL`, `<probe>_<muscle>` (outputs: OpenSim's getProbeOutputLabels());
/// - anything else (controller columns such as `<task>.error`) is kept as it is.
std::vector<std::string> openSimColumnNames(const Model& model, const std::vector<std::string>& columns);

/// Whether `column` holds one of OpenSim 4's state variables of the model (the `/value`,
/// `/speed`, `/activation` and `/fiber_length` names above), not an output.
bool isOpenSimState(const Model& model, const std::string& column);

/// The outputs file that goes with a states file: "_outputs" before the file name's
/// extension ("run.sto" -> "run_outputs.sto"; "run" -> "run_outputs").
std::string openSimOutputsPath(const std::string& states_path);

/// Writes a trajectory as two OpenSim storage files that OpenSim's default calls accept:
/// `states_path` holds time and the state variables only (isOpenSimState(), in the order
/// of the columns), so StatesTrajectory.createFromStatesStorage(model, Storage(file))
/// reads it without allowing extra columns; `outputs_path` holds time and every other
/// column (muscle excitations and tendon forces, stations, controller columns). Both with
/// OpenSim 4 names (openSimColumnNames()), streamed row by row, each atomic; the outputs
/// file is committed first, so a states file in place means both are complete.
class OpenSimStoWriter : public TrajectorySink {
 public:
  /// @param name the states file's header name; the outputs file's is name + "_outputs".
  /// @throws InputError if a file cannot be created.
  OpenSimStoWriter(const Model& model, const std::string& states_path, const std::string& outputs_path,
                   const std::string& name);
  void begin(const std::vector<std::string>& columns) override;
  void addRow(double time, const std::vector<double>& values) override;
  void end(bool complete, const std::string& failure) override;

 private:
  const Model& m_model;
  StoTrajectoryWriter m_states, m_outputs;
  std::vector<bool> m_is_state;  // per column
  std::vector<double> m_state_row, m_output_row;
};

}  // namespace myospace
