// Test helper: the arm26 no-wrap model built in code (see arm26_model.h).

#include "skeleton/arm26_model.h"

#include <cmath>

#include <Eigen/Geometry>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace myospace::test {

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::string field;
    std::istringstream s(line);
    while (std::getline(s, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(std::move(fields));
  }
  return rows;
}

std::vector<double> parseNumbers(const std::string& field) {
  std::istringstream s(field);
  std::vector<double> out;
  double v;
  while (s >> v) out.push_back(v);
  return out;
}

namespace {

Vec3 vec3(const std::string& field) {
  const std::vector<double> v = parseNumbers(field);
  if (v.size() != 3) throw std::runtime_error("expected 3 numbers: '" + field + "'");
  return Vec3(v[0], v[1], v[2]);
}

// the column index of `name` in a header row
size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw std::runtime_error("no column " + name);
}

// two unit vectors completing `a` to an orthonormal basis
void completeBasis(const Vec3& a, Vec3& b, Vec3& c) {
  const Vec3 helper = std::fabs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  b = a.cross(helper).normalized();
  c = a.cross(b);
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

  // bodies and joints
  const auto rows = readCsv(bodies_joints_csv);
  const auto& h = rows.at(0);
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    if (row.at(column(h, "body")) == "ground") continue;
    Body body;
    body.name = row.at(column(h, "body"));
    body.mass = std::stod(row.at(column(h, "mass_kg")));
    body.mass_center = vec3(row.at(column(h, "com_m")));
    body.inertia_moments = Vec3(std::stod(row.at(column(h, "Ixx"))), std::stod(row.at(column(h, "Iyy"))),
                                std::stod(row.at(column(h, "Izz"))));
    data.bodies.push_back(body);

    Joint joint;
    joint.name = row.at(column(h, "joint"));
    joint.parent_body = row.at(column(h, "parent"));
    joint.child_body = body.name;
    joint.frame_in_parent.position = vec3(row.at(column(h, "location_in_parent_m")));
    joint.frame_in_parent.orientation = vec3(row.at(column(h, "orientation_in_parent_rad")));
    if (!joint.frame_in_parent.orientation.isZero())
      throw std::runtime_error("arm26 helper assumes zero joint orientations");
    Coordinate coordinate;
    coordinate.name = row.at(column(h, "coordinate"));
    const std::vector<double> range = parseNumbers(row.at(column(h, "range_rad")));
    coordinate.range_min = range.at(0);
    coordinate.range_max = range.at(1);
    joint.coordinates.push_back(coordinate);
    const Vec3 axis = vec3(row.at(column(h, "rotation1_axis(coordinate)"))).normalized();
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

  // muscles and their (straight, fixed-point) paths
  const auto mrows = readCsv(muscles_csv);
  const auto& mh = mrows.at(0);
  auto number = [&](const std::vector<std::string>& row, const char* name) {
    return std::stod(row.at(column(mh, name)));
  };
  for (size_t r = 1; r < mrows.size(); ++r) {
    const auto& row = mrows[r];
    Muscle muscle;
    muscle.name = row.at(column(mh, "muscle"));
    MuscleParameters& p = muscle.parameters;
    p.family = MuscleFamily::Thelen2003;
    p.max_isometric_force = number(row, "Fmax_N");
    p.optimal_fiber_length = number(row, "lopt_m");
    p.tendon_slack_length = number(row, "lts_m");
    p.pennation_angle_at_optimal = number(row, "penn_rad");
    p.max_contraction_velocity = number(row, "vmax_lopt_per_s");
    p.activation_time_constant = number(row, "tau_act_s");
    p.deactivation_time_constant = number(row, "tau_deact_s");
    p.thelen.tendon_strain_at_max_force = number(row, "FmaxTendonStrain");
    p.thelen.fiber_strain_at_max_passive = number(row, "FmaxMuscleStrain");
    p.thelen.active_force_length_width = number(row, "KshapeActive");
    p.thelen.passive_force_length_shape = number(row, "KshapePassive");
    p.thelen.force_velocity_shape = number(row, "Af");
    p.thelen.max_lengthening_force = number(row, "Flen");
    // "name@body:x y z | name@body:x y z | ..."
    std::istringstream points(row.at(column(mh, "path_points(name@body:x y z m)")));
    std::string item;
    while (std::getline(points, item, '|')) {
      const size_t at = item.find('@'), colon = item.find(':');
      if (at == std::string::npos || colon == std::string::npos)
        throw std::runtime_error("bad path point '" + item + "'");
      PathPoint point;
      std::string name = item.substr(0, at);
      name.erase(0, name.find_first_not_of(' '));
      point.name = name;
      point.body = item.substr(at + 1, colon - at - 1);
      point.kind = PathPointKind::Fixed;
      point.location = vec3(item.substr(colon + 1));
      muscle.path.points.push_back(point);
    }
    data.muscles.push_back(muscle);
  }
  return Model(std::move(data));
}

std::vector<Arm26Reference> readArm26Reference(const std::string& path) {
  const auto rows = readCsv(path);
  const auto& h = rows.at(0);
  std::vector<Arm26Reference> out;
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    Arm26Reference ref;
    ref.shoulder_deg = std::stod(row.at(column(h, "shoulder_elev_deg")));
    ref.elbow_deg = std::stod(row.at(column(h, "elbow_flex_deg")));
    ref.muscle = row.at(column(h, "muscle"));
    ref.length = std::stod(row.at(column(h, "mt_length_m")));
    ref.moment_arm_elbow = std::stod(row.at(column(h, "moment_arm_elbow_m")));
    ref.moment_arm_shoulder = std::stod(row.at(column(h, "moment_arm_shoulder_m")));
    out.push_back(ref);
  }
  return out;
}

}  // namespace myospace::test
