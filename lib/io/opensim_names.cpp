#include "io/opensim_names.h"

#include <map>

namespace myospace {

namespace {

// coordinate name -> name of the joint that owns it
std::map<std::string, std::string> findJointOfCoordinates(const Model& model) {
  std::map<std::string, std::string> joint_of;
  for (const Joint& j : model.joints())
    for (const Coordinate& c : j.coordinates) joint_of[c.name] = j.name;
  return joint_of;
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
  if (model.findMuscleIndex(element) >= 0) {
    if (quantity == "activation" || quantity == "fiber_length") return "/forceset/" + element + "/" + quantity;
    if (quantity == "excitation" || quantity == "tendon_force") return "/forceset/" + element + "|" + quantity;
  }
  if (model.findStationIndex(element) >= 0) {
    if (quantity == "x") return "/markerset/" + element + "|location_1";
    if (quantity == "y") return "/markerset/" + element + "|location_2";
    if (quantity == "z") return "/markerset/" + element + "|location_3";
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

}  // namespace myospace
