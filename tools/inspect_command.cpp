// myospace inspect MODEL: the model's summary (bodies, joints, coordinates with ranges,
// constraints, muscles, stations), and with --moment-arms COORD a CSV of every crossing
// muscle's length and moment arm over COORD's range.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "model/model.h"
#include "muscle/muscle_family.h"
#include "tools/commands.h"
#include "tools/output_guard.h"
#include "tools/model_loading.h"

namespace myospace::tools {
namespace {

struct InspectOptions {
  std::vector<std::string> model_files;
  bool lenient = false;
  bool ignore_wrapping = false;
  std::string moment_arm_coordinate;
  std::string path_muscle;
  std::vector<std::string> at;
  std::string output;
  bool output_given = false;  ///< -o was given (so "" is an error, not stdout)
  int points = 0;
};

// numbers for people: 6 significant digits
std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string vec(const Vec3& v) { return "[" + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + "]"; }

const char* motionName(MotionType motion) {
  switch (motion) {
    case MotionType::Rotational: return "rotational";
    case MotionType::Translational: return "translational";
    case MotionType::Coupled: return "coupled";
  }
  return "?";
}

// "TRI (cylinder on r_humerus)", with the method for ellipsoids and a range when set
std::string describeWrap(const ModelData& d, const PathWrap& w) {
  std::string s = w.wrap_object;
  for (const WrapObject& o : d.wrap_objects) {
    if (o.name != w.wrap_object) continue;
    const char* kinds[] = {"cylinder", "sphere", "ellipsoid", "torus"};
    s += std::string(" (") + kinds[static_cast<int>(o.kind)] + " on " + o.body;
    if (o.kind == WrapKind::Ellipsoid) s += ", " + w.method;
    if (o.quadrant != "all") s += ", quadrant " + o.quadrant;
    if (!o.active) s += ", inactive";
    s += ")";
  }
  if (w.range_begin != -1 || w.range_end != -1)
    s += " over points " + std::to_string(w.range_begin) + "-" + std::to_string(w.range_end);
  return s;
}

std::string formatRange(const Coordinate& c) {
  std::ostringstream s;
  s << "[" << num(c.range_min) << ", " << num(c.range_max) << "]";
  if (c.motion == MotionType::Rotational) {
    char deg[64];
    std::snprintf(deg, sizeof deg, " rad (%.1f..%.1f deg)", c.range_min * 180 / kPi,
                  c.range_max * 180 / kPi);
    s << deg;
  } else if (c.motion == MotionType::Translational) {
    s << " m";
  }
  return s.str();
}

void printSummary(const Model& model, std::ostream& out) {
  const ModelData& d = model.data();
  out << "model " << (d.name.empty() ? "(unnamed)" : d.name) << "  (" << d.source.file << ")\n";
  out << "gravity " << vec(d.gravity) << " m/s^2\n";
  double total_mass = 0;
  for (const Body& b : d.bodies) total_mass += b.mass;
  out << "\nbodies: " << d.bodies.size() << " (total mass " << num(total_mass)
      << " kg)\n";
  for (const Body& b : d.bodies)
    out << "  " << b.name << "  mass " << num(b.mass) << " kg, com " << vec(b.mass_center) << " m\n";
  out << "\njoints: " << d.joints.size() << "\n";
  for (const Joint& j : d.joints) {
    out << "  " << j.name << "  " << jointKindName(j.kind) << "  " << j.parent_body << " -> "
        << j.child_body << "\n";
    for (const Coordinate& c : j.coordinates) {
      out << "    coordinate " << c.name << "  " << motionName(c.motion) << "  range "
          << formatRange(c) << "  default " << num(c.default_value);
      if (c.clamped) out << "  clamped";
      if (c.locked) out << "  locked";
      out << "\n";
    }
  }
  out << "\ncoordinates: " << model.numCoordinates() << "\n";
  const size_t n_constraints = d.couplers.size() + d.welds.size() + d.points.size();
  out << "\nconstraints: " << n_constraints << "\n";
  for (const auto& c : d.couplers)
    out << "  " << c.name << "  coordinate_coupler  " << c.dependent << " = "
        << functionKindName(c.function.kind()) << "(" << c.independent << ")\n";
  for (const auto& c : d.welds)
    out << "  " << c.name << "  weld  " << c.body1 << " ~ " << c.body2 << "\n";
  for (const auto& c : d.points)
    out << "  " << c.name << "  point  " << c.body1 << " ~ " << c.body2 << "\n";
  out << "\nmuscles: " << d.muscles.size() << "\n";
  for (const Muscle& m : d.muscles) {
    const MuscleParameters& p = m.parameters;
    out << "  " << m.name << "  " << p.family.word() << "  "
        << (p.tendon == TendonModel::Elastic ? "elastic" : "stiff") << " tendon  F_iso "
        << num(p.max_isometric_force) << " N  l_opt "
        << num(p.optimal_fiber_length) << " m  l_ts "
        << num(p.tendon_slack_length) << " m  alpha_o "
        << num(p.pennation_angle_at_optimal) << " rad  path "
        << m.path.points.size() << " points"
        << " (" << (m.path.interpolation == PathInterpolation::Straight ? "straight" : "catmull_rom") << ")";
    for (size_t w = 0; w < m.path.wraps.size(); ++w)
      out << (w == 0 ? ", wraps " : ", ") << describeWrap(d, m.path.wraps[w]);
    out << muscleFamilyDefinition(p.family).describe(p, num);  // e.g. Schutte1993's constants
    if (!m.applies_force) out << "  (applies no force)";
    out << "\n";
  }
  if (!d.actuators.empty()) {
    out << "\nactuators: " << d.actuators.size() << "\n";
    for (const Actuator& a : d.actuators) {
      out << "  " << a.name << "  " << actuatorKindName(a.kind);
      if (a.kind == ActuatorKind::Coordinate) out << " on " << a.coordinate;
      if (a.kind == ActuatorKind::Torque) out << " on " << a.body_a << (a.body_b.empty() ? "" : " / " + a.body_b);
      if (a.kind == ActuatorKind::Point) out << " on " << a.body;
      if (a.kind == ActuatorKind::PathSpring)
        out << "  resting " << num(a.resting_length) << " m  stiffness " << num(a.stiffness) << " N/m";
      else
        out << "  optimal_force " << num(a.optimal_force);
      if (a.kind == ActuatorKind::Path || a.kind == ActuatorKind::PathSpring) out << "  path " << a.path.points.size() << " points";
      if (!a.applies_force) out << "  (applies no force)";
      out << "\n";
    }
  }
  out << "\nstations: " << d.stations.size() << "\n";
  for (const Station& s : d.stations)
    out << "  " << s.name << "  on " << s.body << " at " << vec(s.location) << " m\n";
}

int runInspect(const InspectOptions& options) {
  ConvertOptions convert;
  convert.lenient = options.lenient;
  convert.ignore_wrapping = options.ignore_wrapping;
  if (options.output_given) refuseOutputOntoInputs(options.output, options.model_files, "-o");
  const Model model = loadModel(options.model_files, convert);
  if (!options.path_muscle.empty()) return writePathReport(model, options.path_muscle, options.at, std::cout);
  if (options.moment_arm_coordinate.empty()) {
    printSummary(model, std::cout);
    return 0;
  }
  return writeMomentArmTable(model, options.moment_arm_coordinate, options.at, options.points,
                             options.output);
}

}  // namespace

void registerInspectCommand(CLI::App& app, std::function<int()>& action) {
  auto options = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Print a model's summary (bodies, joints, coordinates with ranges, constraints, "
      "muscles, stations), or with --moment-arms a CSV of muscle lengths and moment arms.");
  cmd->add_option("model", options->model_files,
                  "Model: a native .xml, an OpenSim .osim, or a SIMM .jnt with an optional .msl")
      ->required();
  cmd->add_flag("--lenient", options->lenient,
                "Convert what can be converted; list what was left out as warnings");
  cmd->add_flag("--ignore-wrapping", options->ignore_wrapping,
                "Drop wrap objects from muscle paths (warned): straight paths through their points");
  cmd->add_option("--moment-arms", options->moment_arm_coordinate,
                  "Sweep this coordinate over its range and write, for every muscle crossing "
                  "it, M.length (m) and M.moment_arm (m or N per N), as CSV");
  cmd->add_option("--path", options->path_muscle,
                  "Print this muscle's current path (points and wrap tangent points in ground), "
                  "its length and the state of each wrap, at the default pose and --at settings");
  cmd->add_option("--at", options->at,
                  "coord=value: hold another coordinate at value (rad or m) during the sweep "
                  "(repeatable; others stay at their defaults)")
      ->allow_extra_args(false);
  cmd->add_option("--points", options->points,
                  "Number of sweep points (default: 1 degree or 1 mm steps, at least 11)");
  cmd->add_option("-o,--output", options->output, "Write the CSV here (default: stdout); never the model file")
      ->each([options](const std::string&) { options->output_given = true; });
  cmd->callback([&action, options] { action = [options] { return runInspect(*options); }; });
}

}  // namespace myospace::tools
