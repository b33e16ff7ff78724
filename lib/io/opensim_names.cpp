#include "io/opensim_names.h"

#include <map>

#include "common/error.h"

namespace myospace {

namespace {

// coordinate name -> name of the joint that owns it
std::map<std::string, std::string> findJointOfCoordinates(const Model& model) {
  std::map<std::string, std::string> joint_of;
  for (const Joint& j : model.joints())
    for (const Coordinate& c : j.coordinates) joint_of[c.name] = j.name;
  return joint_of;
}

// OpenSim's muscles have a fibre-length state only with a compliant tendon
bool hasFiberLengthState(const Model& model, int muscle) {
  return model.muscles()[static_cast<size_t>(muscle)].parameters.tendon == TendonModel::Elastic;
}

std::string calcOpenSimName(const Model& model, const std::map<std::string, std::string>& joint_of,
                            const std::string& column) {
  const size_t dot = column.rfind('.');
  if (dot == std::string::npos) return column;
  const std::string element = column.substr(0, dot);
  const std::string quantity = column.substr(dot + 1);
  if (quantity == "q" || quantity == "u") {
    const auto j = joint_of.find(element);
    if (j != joint_of.end()) return "/jointset/" + j->second + "/" + element + (quantity == "q" ? "/value" : "/speed");
  }
  const int muscle = model.findMuscleIndex(element);
  if (muscle >= 0) {
    if (quantity == "activation" || (quantity == "fiber_length" && hasFiberLengthState(model, muscle)))
      return "/forceset/" + element + "/" + quantity;
    if (quantity == "excitation" || quantity == "tendon_force" || quantity == "fiber_length")
      return "/forceset/" + element + "|" + quantity;
  }
  const int actuator = model.findActuatorIndex(element);
  if (actuator >= 0) {
    // outputs, not states: ScalarActuator's `actuation` (PathSpring's `tension`); OpenSim
    // has no control output (Moco names controls by the actuator's path), so `|control`
    const bool spring = model.actuators()[static_cast<size_t>(actuator)].kind == ActuatorKind::PathSpring;
    if (quantity == "control") return "/forceset/" + element + "|control";
    if (quantity == "force") return "/forceset/" + element + (spring ? "|tension" : "|actuation");
  }
  if (model.findStationIndex(element) >= 0) {
    if (quantity == "x") return "/markerset/" + element + "|location_1";
    if (quantity == "y") return "/markerset/" + element + "|location_2";
    if (quantity == "z") return "/markerset/" + element + "|location_3";
  }
  // metabolics probes: OpenSim's ProbeReporter labels (getProbeOutputLabels)
  for (const MetabolicsProbe& p : model.probes()) {
    if (column == p.name + ".total_rate") return p.name + "_TOTAL";
    if (column == p.name + ".basal_rate") return p.name + "_BASAL";
    for (const MetabolicMuscleParameters& m : p.muscles)
      if (column == p.name + "." + m.muscle + ".rate") return p.name + "_" + m.muscle;
  }
  return column;
}

}  // namespace

std::vector<std::string> openSimColumnNames(const Model& model, const std::vector<std::string>& columns) {
  const std::map<std::string, std::string> joint_of = findJointOfCoordinates(model);
  std::vector<std::string> names;
  names.reserve(columns.size());
  for (const std::string& c : columns) names.push_back(calcOpenSimName(model, joint_of, c));
  return names;
}

bool isOpenSimState(const Model& model, const std::string& column) {
  // the state names are the ones with a '/' after the component path, outputs have '|'
  const std::string name = openSimColumnNames(model, {column}).front();
  if (name == column || name.find('|') != std::string::npos) return false;
  return name.rfind("/jointset/", 0) == 0 || name.rfind("/forceset/", 0) == 0;
}

std::string openSimOutputsPath(const std::string& states_path) {
  const size_t slash = states_path.rfind('/');
  const size_t name_begin = slash == std::string::npos ? 0 : slash + 1;
  const size_t dot = states_path.rfind('.');
  // a leading dot (".sto", a hidden file) is part of the name, not an extension
  const size_t insert = dot == std::string::npos || dot <= name_begin ? states_path.size() : dot;
  return states_path.substr(0, insert) + "_outputs" + states_path.substr(insert);
}

OpenSimStoWriter::OpenSimStoWriter(const Model& model, const std::string& states_path,
                                   const std::string& outputs_path, const std::string& name)
    : m_model(model),
      m_states(states_path, name),
      m_outputs(outputs_path, (name.empty() ? std::string("myospace") : name) + "_outputs") {
  MYO_DEMAND(states_path != outputs_path, "the states and outputs files differ");
}

void OpenSimStoWriter::begin(const std::vector<std::string>& columns) {
  const std::vector<std::string> labels = openSimColumnNames(m_model, columns);
  std::vector<std::string> state_labels, output_labels;
  m_is_state.clear();
  for (size_t c = 0; c < columns.size(); ++c) {
    m_is_state.push_back(isOpenSimState(m_model, columns[c]));
    (m_is_state.back() ? state_labels : output_labels).push_back(labels[c]);
  }
  m_states.begin(state_labels);
  m_outputs.begin(output_labels);
}

void OpenSimStoWriter::addRow(double time, const std::vector<double>& values) {
  MYO_DEMAND(values.size() == m_is_state.size(), "one value per trajectory column in every row");
  m_state_row.clear();
  m_output_row.clear();
  for (size_t c = 0; c < values.size(); ++c) (m_is_state[c] ? m_state_row : m_output_row).push_back(values[c]);
  m_states.addRow(time, m_state_row);
  m_outputs.addRow(time, m_output_row);
}

void OpenSimStoWriter::end(bool complete, const std::string& failure) {
  m_outputs.end(complete, failure);
  m_states.end(complete, failure);
}

}  // namespace myospace
