/// @file skeleton_computations.cpp
/// Computation kinds on the skeleton (computations.h): muscle lengths and moment arms.

#include <cmath>
#include <map>
#include <set>

#include "common/error.h"
#include "convert/convert.h"
#include "common/math.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"
#include "validate/arm26_model.h"
#include "validate/reference_table.h"
#include "validate/computation_kinds.h"

namespace myospace::validate {

namespace {

// A case's model file (.osim, .jnt/.msl or native .xml), converted strictly.
Model loadCaseModelFile(const Attributes& a, const std::string& root) {
  ConvertOptions options;
  options.ignore_wrapping = a.string("ignore_wrapping", "false") == "true";
  options.lenient = a.string("lenient", "false") == "true";  // e.g. actuators a moment-arm case does not use
  return loadModelFiles({resolveCasePath(a.requireString("model_file"), root)}, options);
}

// Sets the working state to the model's defaults with `coordinate` at `value` (u = 0) and
// updates the paths; constrained models are projected onto their constraints first, as
// OpenSim assembles its state before it reports lengths and moment arms.
void setSweepState(Skeleton& skeleton, MusclePaths& paths, int coordinate, double value) {
  VectorX q = skeleton.defaultQ();
  q[skeleton.coordinateQIndex(coordinate)] = value;
  skeleton.setState(q, VectorX::Zero(skeleton.nu()));
  if (skeleton.calcConstraintErrors().size() > 0) skeleton.project(1e-12);
  paths.updatePositions();
}

// Number of the muscle's wraps in contact at the paths' current state.
int countWrappingSurfaces(const MusclePaths& paths, int muscle) {
  int n = 0;
  for (int w = 0; w < static_cast<int>(paths.skeleton().model().muscles()[muscle].path.wraps.size()); ++w)
    n += paths.getWrapGeometry(muscle, w).wraps() ? 1 : 0;
  return n;
}

// Rows kept by the optional attributes min_wrapping_surfaces / max_wrapping_surfaces (the
// count of the path's wraps in contact at the row's pose, ours).
struct WrapCountFilter {
  int min = 0, max = 1 << 30;
  explicit WrapCountFilter(const Attributes& a) {
    if (a.has("min_wrapping_surfaces")) min = static_cast<int>(a.number("min_wrapping_surfaces", 0));
    if (a.has("max_wrapping_surfaces")) max = static_cast<int>(a.number("max_wrapping_surfaces", 0));
  }
  bool keeps(const MusclePaths& paths, int muscle) const {
    const int n = countWrappingSurfaces(paths, muscle);
    return n >= min && n <= max;
  }
};

}  // namespace

ComputationResult computeMomentArms(const ValidationCase& c, const std::string& root) {
  const Attributes& a = c.computation;
  a.allow({"kind", "model", "model_file", "ignore_wrapping", "lenient", "bodies_joints", "muscles", "joint_style", "shoulder",
           "elbow", "names", "min_wrapping_surfaces", "max_wrapping_surfaces"});
  const WrapCountFilter wrap_filter(a);
  // optional subset of the reference's muscles (e.g. the paths over one surface kind)
  std::set<std::string> names;
  for (const std::string& w : a.words("names", {})) names.insert(w);
  const bool from_file = a.has("model_file");
  std::string style_word = "custom";
  Model model = [&] {
    if (from_file) return loadCaseModelFile(a, root);
    a.requireWord("model", {"arm26_nowrap"});
    style_word = a.string("joint_style", "custom");
    if (style_word != "custom" && style_word != "rotated_pin")
      a.fail("joint_style = \"" + style_word + "\" is not allowed; allowed: custom, rotated_pin");
    const Arm26JointStyle style = style_word == "custom" ? Arm26JointStyle::Custom : Arm26JointStyle::RotatedPin;
    return buildArm26NoWrapModel(resolveCasePath(a.requireString("bodies_joints"), root),
                                 resolveCasePath(a.requireString("muscles"), root), style);
  }();
  const std::string shoulder_name = a.string("shoulder", "r_shoulder_elev"), elbow_name = a.string("elbow", "r_elbow_flex");
  const int shoulder = model.findCoordinateIndex(shoulder_name), elbow = model.findCoordinateIndex(elbow_name);
  if (shoulder < 0) a.fail("shoulder = \"" + shoulder_name + "\" is not a coordinate of the model");
  if (elbow < 0) a.fail("elbow = \"" + elbow_name + "\" is not a coordinate of the model");
  const std::vector<Arm26Reference> reference = readArm26Reference(requireReferenceFile(c));

  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  ComputationResult r;
  r.x_label = "elbow flexion";
  r.x_unit = "deg";
  r.columns = {{"mt_length_m", "musculotendon length", "m"},
               {"moment_arm_elbow_m", "elbow moment arm -dl/dq", "m"},
               {"moment_arm_shoulder_m", "shoulder moment arm -dl/dq", "m"}};
  std::map<std::string, size_t> index;  // series by group, muscle and column
  for (const Arm26Reference& row : reference) {
    if (!names.empty() && !names.count(row.muscle)) continue;
    const int m = model.findMuscleIndex(row.muscle);
    if (m < 0) throw InputError(c.reference.resolved_file + ": muscle \"" + row.muscle + "\" is not in the arm26 model");
    VectorX q = skeleton.defaultQ();
    q[skeleton.coordinateQIndex(shoulder)] = row.shoulder_deg * kPi / 180;
    q[skeleton.coordinateQIndex(elbow)] = row.elbow_deg * kPi / 180;
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    paths.updatePositions();
    if (!wrap_filter.keeps(paths, m)) continue;
    const std::string group = "shoulder elevation " + detail::formatNumber(row.shoulder_deg) + " deg";
    const double ours[3] = {paths.getLengths()[m], paths.getMomentArm(m, elbow), paths.getMomentArm(m, shoulder)};
    const double theirs[3] = {row.length, row.moment_arm_elbow, row.moment_arm_shoulder};
    for (int k = 0; k < 3; ++k) {
      const std::string key = group + "|" + row.muscle + "|" + r.columns[k].name;
      if (!index.count(key)) {
        index[key] = r.series.size();
        Series s;
        s.group = group;
        s.name = row.muscle;
        s.column = r.columns[k].name;
        r.series.push_back(s);
      }
      Series& s = r.series[index.at(key)];
      s.x.push_back(row.elbow_deg);
      s.reference.push_back(theirs[k]);
      s.computed.push_back(ours[k]);
    }
  }
  if (from_file)
    r.notes.push_back("model converted from " + a.requireString("model_file") + " with its wrapping");
  else
    r.notes.push_back("arm26 built from the CSVs OpenSim 4.6 exported (" + a.requireString("bodies_joints") + ", " +
                      a.requireString("muscles") + "), joints as " + style_word +
                      " joints, paths straight through their points (no wrapping)");
  return r;
}

namespace {

// The poses of a sweep: per "coordinate|value" key (as written), every coordinate's value.
struct SweepStates {
  std::map<std::string, std::vector<std::pair<int, double>>> poses;  // q index, value
};

SweepStates readSweepStates(const std::string& path, const Model& model, const Skeleton& skeleton) {
  const ReferenceTable table = readReferenceTable(path);
  const ReferenceBlock& block = table.findBlockWithColumn("coordinate");
  const int col_coordinate = table.requireColumn(block, "coordinate"), col_value = table.requireColumn(block, "value");
  std::vector<std::pair<int, int>> columns;  // column, q index
  for (size_t k = 0; k < block.header.size(); ++k) {
    if (static_cast<int>(k) == col_coordinate || static_cast<int>(k) == col_value) continue;
    const int index = model.findCoordinateIndex(block.header[k]);
    if (index < 0 || skeleton.coordinateQIndex(index) < 0)
      throw InputError(path + ": column \"" + block.header[k] + "\" is not a scalar coordinate of the model");
    columns.emplace_back(static_cast<int>(k), skeleton.coordinateQIndex(index));
  }
  SweepStates states;
  for (size_t row = 0; row < block.rows.size(); ++row) {
    auto& pose = states.poses[block.rows[row][col_coordinate] + "|" + block.rows[row][col_value]];
    for (const auto& [column, qi] : columns) pose.emplace_back(qi, table.number(block, row, column));
  }
  return states;
}

}  // namespace

ComputationResult computeMomentArmSweep(const ValidationCase& c, const std::string& root) {
  const Attributes& a = c.computation;
  a.allow({"kind", "model_file", "ignore_wrapping", "lenient", "states", "names", "skip_names", "coordinates",
           "min_wrapping_surfaces", "max_wrapping_surfaces", "moment_arm", "reference_moment_arm"});
  const WrapCountFilter wrap_filter(a);
  const Model model = loadCaseModelFile(a, root);
  std::set<std::string> names, skip_names, coordinates;
  for (const std::string& w : a.words("names", {})) names.insert(w);
  for (const std::string& w : a.words("skip_names", {})) skip_names.insert(w);
  for (const std::string& w : a.words("coordinates", {})) coordinates.insert(w);
  // constrained: along the motion unit speed of the coordinate produces under the
  // constraints (OpenSim's MomentArmSolver); unconstrained: -dl/dq_c, the others held
  const bool constrained = a.string("moment_arm", "constrained") == "constrained";
  if (a.has("moment_arm")) a.requireWord("moment_arm", {"constrained", "unconstrained"});
  const ReferenceTable table = readReferenceTable(requireReferenceFile(c));
  const ReferenceBlock& block = table.findBlockWithColumn("moment_arm");
  const int col_muscle = table.requireColumn(block, "muscle"), col_coordinate = table.requireColumn(block, "coordinate");
  const int col_value = table.requireColumn(block, "value"), col_length = table.requireColumn(block, "length");
  const int col_arm = table.requireColumn(block, a.string("reference_moment_arm", "moment_arm"));

  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const bool has_states = a.has("states");
  const SweepStates states =
      has_states ? readSweepStates(resolveCasePath(a.requireString("states"), root), model, skeleton) : SweepStates{};
  ComputationResult r;
  r.x_label = "coordinate value";
  r.x_unit = "rad or m";
  r.columns = {{"length", "musculotendon length", "m"}, {"moment_arm", "moment arm -dl/dq", "m"}};
  std::map<std::string, size_t> index;  // series by coordinate, muscle and column
  int reference_nan = 0;
  for (size_t row = 0; row < block.rows.size(); ++row) {
    const std::string where = table.file + ":" + std::to_string(block.row_lines[row]);
    const std::string& muscle_name = block.rows[row][col_muscle];
    const std::string& coordinate_name = block.rows[row][col_coordinate];
    const int m = model.findMuscleIndex(muscle_name), q = model.findCoordinateIndex(coordinate_name);
    if (m < 0) throw InputError(where + ": muscle \"" + muscle_name + "\" is not in the model");
    if (q < 0 || skeleton.coordinateQIndex(q) < 0)
      throw InputError(where + ": coordinate \"" + coordinate_name + "\" is not a scalar coordinate of the model");
    if (!names.empty() && !names.count(muscle_name)) continue;
    if (skip_names.count(muscle_name)) continue;
    if (!coordinates.empty() && !coordinates.count(coordinate_name)) continue;
    // OpenSim reports NaN where two consecutive path points coincide (its force direction
    // is undefined there); such rows have no reference to compare with
    const std::string& arm_text = block.rows[row][col_arm];
    if (arm_text == "nan" || arm_text == "NaN" || arm_text == "-nan") {
      ++reference_nan;
      continue;
    }
    const double value = table.number(block, row, col_value);
    double moment_arm = 0;
    if (has_states) {
      // the reference's own pose; the moment arm along the constrained motion that unit
      // speed of the coordinate produces (OpenSim's MomentArmSolver): u = e_c projected
      // onto the velocity constraints, r = -L u
      const auto pose = states.poses.find(coordinate_name + "|" + block.rows[row][col_value]);
      if (pose == states.poses.end())
        throw InputError(where + ": no pose for " + coordinate_name + " = " + block.rows[row][col_value] +
                         " in the states file");
      VectorX qv = skeleton.defaultQ();
      for (const auto& [qi, v] : pose->second) qv[qi] = v;
      VectorX u = VectorX::Zero(skeleton.nu());
      u[skeleton.coordinateUIndex(q)] = 1;
      skeleton.setState(qv, u);
      if (constrained && skeleton.calcConstraintErrors().size() > 0) skeleton.project(1e-12);
      paths.update();
      moment_arm = -paths.getLengtheningSpeeds()[m] / skeleton.u()[skeleton.coordinateUIndex(q)];
    } else {
      setSweepState(skeleton, paths, q, value);
      moment_arm = paths.getMomentArm(m, q);
    }
    if (!wrap_filter.keeps(paths, m)) continue;
    const double ours[2] = {paths.getLengths()[m], moment_arm};
    const double theirs[2] = {table.number(block, row, col_length), table.number(block, row, col_arm)};
    for (int k = 0; k < 2; ++k) {
      const std::string key = coordinate_name + "|" + muscle_name + "|" + r.columns[k].name;
      if (!index.count(key)) {
        index[key] = r.series.size();
        Series s;
        s.group = coordinate_name;
        s.name = muscle_name;
        s.column = r.columns[k].name;
        r.series.push_back(s);
      }
      Series& s = r.series[index.at(key)];
      s.x.push_back(value);
      s.reference.push_back(theirs[k]);
      s.computed.push_back(ours[k]);
    }
  }
  r.notes.push_back("model converted from " + a.requireString("model_file") +
                    (has_states ? "; each row at the reference's own pose (states file)"
                                : "; each row: the model's default pose with one coordinate set (constraints projected)"));
  if (reference_nan > 0)
    r.notes.push_back(std::to_string(reference_nan) +
                      " rows skipped: the reference's moment arm is NaN (OpenSim's force direction between two "
                      "coincident path points)");
  return r;
}

}  // namespace myospace::validate
