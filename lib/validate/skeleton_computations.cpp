/// @file skeleton_computations.cpp
/// Computation kinds on the skeleton (computations.h): muscle lengths and moment arms.

#include <cmath>
#include <map>

#include "common/error.h"
#include "common/math.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"
#include "validate/arm26_model.h"
#include "validate/computation_kinds.h"

namespace myospace::validate {

ComputationResult computeMomentArms(const ValidationCase& c, const std::string& root) {
  const Attributes& a = c.computation;
  a.allow({"kind", "model", "bodies_joints", "muscles", "joint_style", "shoulder", "elbow"});
  a.requireWord("model", {"arm26_nowrap"});
  const std::string style_word = a.string("joint_style", "custom");
  if (style_word != "custom" && style_word != "rotated_pin")
    a.fail("joint_style = \"" + style_word + "\" is not allowed; allowed: custom, rotated_pin");
  const Arm26JointStyle style = style_word == "custom" ? Arm26JointStyle::Custom : Arm26JointStyle::RotatedPin;
  const Model model = buildArm26NoWrapModel(resolveCasePath(a.requireString("bodies_joints"), root),
                                            resolveCasePath(a.requireString("muscles"), root), style);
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
    const int m = model.findMuscleIndex(row.muscle);
    if (m < 0) throw InputError(c.reference.resolved_file + ": muscle \"" + row.muscle + "\" is not in the arm26 model");
    VectorX q = skeleton.defaultQ();
    q[skeleton.coordinateQIndex(shoulder)] = row.shoulder_deg * kPi / 180;
    q[skeleton.coordinateQIndex(elbow)] = row.elbow_deg * kPi / 180;
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    paths.updatePositions();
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
  r.notes.push_back("arm26 built from the CSVs OpenSim 4.6 exported (" + a.requireString("bodies_joints") + ", " +
                    a.requireString("muscles") + "), joints as " + style_word +
                    " joints, paths straight through their points (no wrapping)");
  return r;
}

}  // namespace myospace::validate
