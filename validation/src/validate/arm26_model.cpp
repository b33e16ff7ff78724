/// @file arm26_model.cpp
/// The arm26 no-wrap model built in code (see arm26_model.h).

#include "validate/arm26_model.h"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>  // cross

#include "common/error.h"
#include "validate/reference_table.h"

namespace myospace::validate {
namespace {

std::vector<double> parseNumbers(const std::string& field) {
  std::istringstream s(field);
  std::vector<double> out;
  for (double v; s >> v;) out.push_back(v);
  return out;
}

// a block's rows with named access and file:line errors
class Rows {
 public:
  Rows(const ReferenceTable& table, const ReferenceBlock& block) : m_table(table), m_block(block) {}
  size_t size() const { return m_block.rows.size(); }
  const std::string& text(size_t row, const std::string& column) const {
    return m_block.rows[row][static_cast<size_t>(m_table.requireColumn(m_block, column))];
  }
  double number(size_t row, const std::string& column) const {
    return m_table.number(m_block, row, m_table.requireColumn(m_block, column));
  }
  Vec3 vec3(size_t row, const std::string& column) const {
    const std::vector<double> v = parseNumbers(text(row, column));
    if (v.size() != 3) fail(row, "column \"" + column + "\" = \"" + text(row, column) + "\": expected 3 numbers");
    return Vec3(v[0], v[1], v[2]);
  }
  [[noreturn]] void fail(size_t row, const std::string& message) const {
    throw InputError(SourceLocation{m_table.file, m_block.row_lines[row]}.prefix() + message);
  }

 private:
  const ReferenceTable& m_table;
  const ReferenceBlock& m_block;
};

// two unit vectors completing `a` to an orthonormal basis
void completeBasis(const Vec3& a, Vec3& b, Vec3& c) {
  const Vec3 helper = std::fabs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  b = a.cross(helper).normalized();
  c = a.cross(b);
}

void addBodiesAndJoints(const std::string& path, Arm26JointStyle style, ModelData& data) {
  const ReferenceTable table = readReferenceTable(path);
  const Rows rows(table, table.blocks.front());
  for (size_t r = 0; r < rows.size(); ++r) {
    if (rows.text(r, "body") == "ground") continue;
    Body body;
    body.name = rows.text(r, "body");
    body.mass = rows.number(r, "mass_kg");
    body.mass_center = rows.vec3(r, "com_m");
    body.inertia_moments = Vec3(rows.number(r, "Ixx"), rows.number(r, "Iyy"), rows.number(r, "Izz"));
    body.source = SourceLocation{path, table.blocks.front().row_lines[r]};
    data.bodies.push_back(body);

    Joint joint;
    joint.name = rows.text(r, "joint");
    joint.parent_body = rows.text(r, "parent");
    joint.child_body = body.name;
    joint.source = body.source;
    joint.frame_in_parent.position = rows.vec3(r, "location_in_parent_m");
    joint.frame_in_parent.orientation = rows.vec3(r, "orientation_in_parent_rad");
    if (!joint.frame_in_parent.orientation.isZero())
      rows.fail(r, "joint " + joint.name + ": the arm26 builder handles zero joint orientations only");
    Coordinate coordinate;
    coordinate.name = rows.text(r, "coordinate");
    const std::vector<double> range = parseNumbers(rows.text(r, "range_rad"));
    if (range.size() != 2) rows.fail(r, "column \"range_rad\" = \"" + rows.text(r, "range_rad") + "\": expected 2 numbers");
    coordinate.range_min = range[0];
    coordinate.range_max = range[1];
    joint.coordinates.push_back(coordinate);
    const Vec3 axis = rows.vec3(r, "rotation1_axis(coordinate)").normalized();
    if (style == Arm26JointStyle::Custom) {
      joint.kind = JointKind::Custom;
      Vec3 b, c;
      completeBasis(axis, b, c);
      joint.spatial[0] = {axis, coordinate.name, Function::linear(1.0, 0.0)};
      joint.spatial[1] = {b, "", Function::constant(0.0)};
      joint.spatial[2] = {c, "", Function::constant(0.0)};
      joint.spatial[3] = {Vec3::UnitX(), "", Function::constant(0.0)};
      joint.spatial[4] = {Vec3::UnitY(), "", Function::constant(0.0)};
      joint.spatial[5] = {Vec3::UnitZ(), "", Function::constant(0.0)};
    } else {
      joint.kind = JointKind::Pin;
      joint.frame_in_parent.orientation = orientationWithZAxis(axis);
      joint.frame_in_child.orientation = joint.frame_in_parent.orientation;
    }
    data.joints.push_back(joint);
  }
}

void addMuscles(const std::string& path, ModelData& data) {
  const ReferenceTable table = readReferenceTable(path);
  const Rows rows(table, table.blocks.front());
  for (size_t r = 0; r < rows.size(); ++r) {
    Muscle muscle;
    muscle.name = rows.text(r, "muscle");
    muscle.source = SourceLocation{path, table.blocks.front().row_lines[r]};
    MuscleParameters& p = muscle.parameters;
    p.family = MuscleFamily::Thelen2003;
    p.max_isometric_force = rows.number(r, "Fmax_N");
    p.optimal_fiber_length = rows.number(r, "lopt_m");
    p.tendon_slack_length = rows.number(r, "lts_m");
    p.pennation_angle_at_optimal = rows.number(r, "penn_rad");
    p.max_contraction_velocity = rows.number(r, "vmax_lopt_per_s");
    p.activation_time_constant = rows.number(r, "tau_act_s");
    p.deactivation_time_constant = rows.number(r, "tau_deact_s");
    p.thelen.tendon_strain_at_max_force = rows.number(r, "FmaxTendonStrain");
    p.thelen.fiber_strain_at_max_passive = rows.number(r, "FmaxMuscleStrain");
    p.thelen.active_force_length_width = rows.number(r, "KshapeActive");
    p.thelen.passive_force_length_shape = rows.number(r, "KshapePassive");
    p.thelen.force_velocity_shape = rows.number(r, "Af");
    p.thelen.max_lengthening_force = rows.number(r, "Flen");
    // "name@body:x y z | name@body:x y z | ..."
    std::istringstream points(rows.text(r, "path_points(name@body:x y z m)"));
    for (std::string item; std::getline(points, item, '|');) {
      const size_t at = item.find('@'), colon = item.find(':');
      if (at == std::string::npos || colon == std::string::npos || colon < at)
        rows.fail(r, "path point \"" + item + "\": expected name@body:x y z");
      PathPoint point;
      std::string name = item.substr(0, at);
      name.erase(0, name.find_first_not_of(' '));
      point.name = name;
      point.body = item.substr(at + 1, colon - at - 1);
      point.kind = PathPointKind::Fixed;
      const std::vector<double> xyz = parseNumbers(item.substr(colon + 1));
      if (xyz.size() != 3) rows.fail(r, "path point \"" + item + "\": expected 3 coordinates");
      point.location = Vec3(xyz[0], xyz[1], xyz[2]);
      point.source = muscle.source;
      muscle.path.points.push_back(point);
    }
    data.muscles.push_back(muscle);
  }
}

}  // namespace

Vec3 orientationWithZAxis(const Vec3& axis) {
  // R = Rx(alpha) Ry(beta): R z = (sin beta, -sin alpha cos beta, cos alpha cos beta)
  const double beta = std::asin(axis.x());
  const double alpha = std::atan2(-axis.y(), axis.z());
  return Vec3(alpha, beta, 0.0);
}

Model buildArm26NoWrapModel(const std::string& bodies_joints_csv, const std::string& muscles_csv,
                            Arm26JointStyle style) {
  ModelData data;
  data.name = "arm26_nowrap";
  data.gravity = Vec3(0, -9.80665, 0);
  data.source = SourceLocation{bodies_joints_csv, 0};
  addBodiesAndJoints(bodies_joints_csv, style, data);
  addMuscles(muscles_csv, data);
  return Model(std::move(data));
}

std::vector<Arm26Reference> readArm26Reference(const std::string& path) {
  const ReferenceTable table = readReferenceTable(path);
  const Rows rows(table, table.blocks.front());
  std::vector<Arm26Reference> out;
  for (size_t r = 0; r < rows.size(); ++r) {
    Arm26Reference ref;
    ref.shoulder_deg = rows.number(r, "shoulder_elev_deg");
    ref.elbow_deg = rows.number(r, "elbow_flex_deg");
    ref.muscle = rows.text(r, "muscle");
    ref.length = rows.number(r, "mt_length_m");
    ref.moment_arm_elbow = rows.number(r, "moment_arm_elbow_m");
    ref.moment_arm_shoulder = rows.number(r, "moment_arm_shoulder_m");
    out.push_back(ref);
  }
  return out;
}

}  // namespace myospace::validate
