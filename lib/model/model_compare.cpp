/// @file model_compare.cpp
/// Field-by-field comparison of ModelData; reports the first difference.

#include "model/model_compare.h"
#include "model/model_probes.h"

#include <sstream>

namespace myospace {
namespace {

// Collects the path of the field being compared and stops at the first difference.
class Comparer {
 public:
  bool different() const { return !m_difference.empty(); }
  const std::string& difference() const { return m_difference; }

  void field(const std::string& where, double a, double b) {
    // exact: a written-then-read number is bit-identical (formatNumber round-trips)
    if (!different() && !(a == b) && !(a != a && b != b))
      m_difference = where + ": " + detail::formatNumber(a) + " vs " + detail::formatNumber(b);
  }
  void field(const std::string& where, const Vec3& a, const Vec3& b) {
    for (int i = 0; i < 3; ++i) field(where + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  void field(const std::string& where, const std::string& a, const std::string& b) {
    if (!different() && a != b) m_difference = where + ": \"" + a + "\" vs \"" + b + "\"";
  }
  void field(const std::string& where, bool a, bool b) {
    if (!different() && a != b)
      m_difference = where + ": " + (a ? "true" : "false") + " vs " + (b ? "true" : "false");
  }
  template <typename Enum>
  void enumField(const std::string& where, Enum a, Enum b) {
    if (!different() && a != b)
      m_difference = where + ": " + std::to_string(static_cast<int>(a)) + " vs " +
                     std::to_string(static_cast<int>(b)) + " (enum values)";
  }
  void count(const std::string& where, size_t a, size_t b) {
    if (!different() && a != b)
      m_difference = where + ": " + std::to_string(a) + " vs " + std::to_string(b) + " entries";
  }
  void function(const std::string& where, const Function& a, const Function& b) {
    if (different()) return;
    if (a.kind() != b.kind()) {
      m_difference = where + ": <" + std::string(functionKindName(a.kind())) + "> vs <" +
                     functionKindName(b.kind()) + ">";
      return;
    }
    numbers(where + ".x", a.x(), b.x());
    numbers(where + ".y", a.y(), b.y());
    numbers(where + ".coefficients", a.coefficients(), b.coefficients());
  }
  void numbers(const std::string& where, const std::vector<double>& a, const std::vector<double>& b) {
    count(where, a.size(), b.size());
    for (size_t i = 0; i < a.size() && !different(); ++i) field(where + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  void frame(const std::string& where, const FrameOffset& a, const FrameOffset& b) {
    field(where + ".position", a.position, b.position);
    field(where + ".orientation", a.orientation, b.orientation);
  }

 private:
  std::string m_difference;
};

std::string item(const char* list, size_t i, const std::string& name) {
  return std::string(list) + "[" + std::to_string(i) + "] \"" + name + "\"";
}

void compareParameters(Comparer& c, const std::string& w, const MuscleParameters& a, const MuscleParameters& b) {
  c.field(w + ".family", std::string(a.family.word()), std::string(b.family.word()));
  c.enumField(w + ".activation_law", a.activation_law, b.activation_law);
  c.enumField(w + ".tendon", a.tendon, b.tendon);
  c.field(w + ".max_isometric_force", a.max_isometric_force, b.max_isometric_force);
  c.field(w + ".optimal_fiber_length", a.optimal_fiber_length, b.optimal_fiber_length);
  c.field(w + ".tendon_slack_length", a.tendon_slack_length, b.tendon_slack_length);
  c.field(w + ".pennation_angle_at_optimal", a.pennation_angle_at_optimal, b.pennation_angle_at_optimal);
  c.field(w + ".max_contraction_velocity", a.max_contraction_velocity, b.max_contraction_velocity);
  c.field(w + ".activation_time_constant", a.activation_time_constant, b.activation_time_constant);
  c.field(w + ".deactivation_time_constant", a.deactivation_time_constant, b.deactivation_time_constant);
  c.field(w + ".minimum_activation", a.minimum_activation, b.minimum_activation);
  c.field(w + ".max_pennation_angle", a.max_pennation_angle, b.max_pennation_angle);
  const ThelenCurveParameters &ta = a.thelen, &tb = b.thelen;
  const std::string t = w + ".thelen.";
  c.field(t + "tendon_strain_at_max_force", ta.tendon_strain_at_max_force, tb.tendon_strain_at_max_force);
  c.field(t + "fiber_strain_at_max_passive", ta.fiber_strain_at_max_passive, tb.fiber_strain_at_max_passive);
  c.field(t + "active_force_length_width", ta.active_force_length_width, tb.active_force_length_width);
  c.field(t + "passive_force_length_shape", ta.passive_force_length_shape, tb.passive_force_length_shape);
  c.field(t + "force_velocity_shape", ta.force_velocity_shape, tb.force_velocity_shape);
  c.field(t + "max_lengthening_force", ta.max_lengthening_force, tb.max_lengthening_force);
  c.field(t + "fv_linear_extrapolation_threshold", ta.fv_linear_extrapolation_threshold,
          tb.fv_linear_extrapolation_threshold);
  const MillardCurveParameters &ma = a.millard, &mb = b.millard;
  const std::string m = w + ".millard.";
#define MYO_COMPARE_MILLARD(f) c.field(m + #f, ma.f, mb.f)
  MYO_COMPARE_MILLARD(active_min_norm_fiber_length);
  MYO_COMPARE_MILLARD(active_transition_norm_fiber_length);
  MYO_COMPARE_MILLARD(active_max_norm_fiber_length);
  MYO_COMPARE_MILLARD(active_shallow_ascending_slope);
  MYO_COMPARE_MILLARD(active_minimum_value);
  MYO_COMPARE_MILLARD(passive_strain_at_zero_force);
  MYO_COMPARE_MILLARD(passive_strain_at_one_norm_force);
  MYO_COMPARE_MILLARD(passive_stiffness_at_low_force);
  MYO_COMPARE_MILLARD(passive_stiffness_at_one_norm_force);
  MYO_COMPARE_MILLARD(passive_curviness);
  MYO_COMPARE_MILLARD(fv_concentric_slope_at_vmax);
  MYO_COMPARE_MILLARD(fv_concentric_slope_near_vmax);
  MYO_COMPARE_MILLARD(fv_isometric_slope);
  MYO_COMPARE_MILLARD(fv_eccentric_slope_at_vmax);
  MYO_COMPARE_MILLARD(fv_eccentric_slope_near_vmax);
  MYO_COMPARE_MILLARD(fv_max_eccentric_force);
  MYO_COMPARE_MILLARD(fv_concentric_curviness);
  MYO_COMPARE_MILLARD(fv_eccentric_curviness);
  MYO_COMPARE_MILLARD(tendon_strain_at_one_norm_force);
  MYO_COMPARE_MILLARD(tendon_stiffness_at_one_norm_force);
  MYO_COMPARE_MILLARD(tendon_norm_force_at_toe_end);
  MYO_COMPARE_MILLARD(tendon_curviness);
  MYO_COMPARE_MILLARD(fiber_damping);
#undef MYO_COMPARE_MILLARD
  const DeGrooteFreglyCurveParameters &ga = a.degroote, &gb = b.degroote;
  const std::string g = w + ".degroote.";
  c.field(g + "active_force_width_scale", ga.active_force_width_scale, gb.active_force_width_scale);
  c.field(g + "passive_fiber_strain_at_one_norm_force", ga.passive_fiber_strain_at_one_norm_force,
          gb.passive_fiber_strain_at_one_norm_force);
  c.field(g + "tendon_strain_at_one_norm_force", ga.tendon_strain_at_one_norm_force,
          gb.tendon_strain_at_one_norm_force);
  c.field(g + "fiber_damping", ga.fiber_damping, gb.fiber_damping);
  const Schutte1993Parameters &sa = a.schutte, &sb = b.schutte;
  const std::string s = w + ".schutte1993.";
  c.field(s + "time_scale", sa.time_scale, sb.time_scale);
  c.field(s + "activation1", sa.activation1, sb.activation1);
  c.field(s + "activation2", sa.activation2, sb.activation2);
  c.field(s + "damping", sa.damping, sb.damping);
  c.function(s + "tendon_force_length", sa.tendon_force_length, sb.tendon_force_length);
  c.function(s + "active_force_length", sa.active_force_length, sb.active_force_length);
  c.field(s + "passive_curve_given", sa.passive_curve_given, sb.passive_curve_given);
  c.function(s + "passive_force_length", sa.passive_force_length, sb.passive_force_length);
  // the block of a family registered outside the library (its own type: equals() decides)
  const FamilyParameters *fa = a.family_parameters.get(), *fb = b.family_parameters.get();
  if (!c.different() && (fa != nullptr) != (fb != nullptr))
    c.field(w + ".family_parameters", std::string(fa ? "given" : "absent"), std::string(fb ? "given" : "absent"));
  if (!c.different() && fa && fb && !fa->equals(*fb))
    c.field(w + ".family_parameters", std::string("one block"), std::string("a different block"));
}

// point-on-line and constant-distance constraints, and the passive force elements
void compareLineDistanceAndForces(Comparer& c, const ModelData& a, const ModelData& b) {
  c.count("points_on_line", a.points_on_line.size(), b.points_on_line.size());
  for (size_t i = 0; i < a.points_on_line.size() && !c.different(); ++i) {
    const PointOnLineConstraint &x = a.points_on_line[i], &y = b.points_on_line[i];
    const std::string w = item("points_on_line", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".line_body", x.line_body, y.line_body);
    c.field(w + ".follower_body", x.follower_body, y.follower_body);
    c.field(w + ".line_direction", x.line_direction, y.line_direction);
    c.field(w + ".point_on_line", x.point_on_line, y.point_on_line);
    c.field(w + ".point_on_follower", x.point_on_follower, y.point_on_follower);
  }
  c.count("constant_distances", a.constant_distances.size(), b.constant_distances.size());
  for (size_t i = 0; i < a.constant_distances.size() && !c.different(); ++i) {
    const ConstantDistanceConstraint &x = a.constant_distances[i], &y = b.constant_distances[i];
    const std::string w = item("constant_distances", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".body1", x.body1, y.body1);
    c.field(w + ".body2", x.body2, y.body2);
    c.field(w + ".point1", x.point1, y.point1);
    c.field(w + ".point2", x.point2, y.point2);
    c.field(w + ".distance", x.distance, y.distance);
  }
  const ForceElements &fa = a.forces, &fb = b.forces;
  c.count("coordinate_limits", fa.coordinate_limits.size(), fb.coordinate_limits.size());
  for (size_t i = 0; i < fa.coordinate_limits.size() && !c.different(); ++i) {
    const CoordinateLimitForce &x = fa.coordinate_limits[i], &y = fb.coordinate_limits[i];
    const std::string w = item("coordinate_limits", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".coordinate", x.coordinate, y.coordinate);
    c.field(w + ".upper_limit", x.upper_limit, y.upper_limit);
    c.field(w + ".lower_limit", x.lower_limit, y.lower_limit);
    c.field(w + ".upper_stiffness", x.upper_stiffness, y.upper_stiffness);
    c.field(w + ".lower_stiffness", x.lower_stiffness, y.lower_stiffness);
    c.field(w + ".damping", x.damping, y.damping);
    c.field(w + ".transition", x.transition, y.transition);
  }
  c.count("coordinate_springs", fa.coordinate_springs.size(), fb.coordinate_springs.size());
  for (size_t i = 0; i < fa.coordinate_springs.size() && !c.different(); ++i) {
    const CoordinateSpring &x = fa.coordinate_springs[i], &y = fb.coordinate_springs[i];
    const std::string w = item("coordinate_springs", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".coordinate", x.coordinate, y.coordinate);
    c.field(w + ".stiffness", x.stiffness, y.stiffness);
    c.field(w + ".rest_value", x.rest_value, y.rest_value);
    c.field(w + ".viscosity", x.viscosity, y.viscosity);
  }
  c.count("point_springs", fa.point_springs.size(), fb.point_springs.size());
  for (size_t i = 0; i < fa.point_springs.size() && !c.different(); ++i) {
    const PointSpring &x = fa.point_springs[i], &y = fb.point_springs[i];
    const std::string w = item("point_springs", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".body1", x.body1, y.body1);
    c.field(w + ".body2", x.body2, y.body2);
    c.field(w + ".point1", x.point1, y.point1);
    c.field(w + ".point2", x.point2, y.point2);
    c.field(w + ".stiffness", x.stiffness, y.stiffness);
    c.field(w + ".rest_length", x.rest_length, y.rest_length);
  }
  c.count("bushings", fa.bushings.size(), fb.bushings.size());
  for (size_t i = 0; i < fa.bushings.size() && !c.different(); ++i) {
    const Bushing &x = fa.bushings[i], &y = fb.bushings[i];
    const std::string w = item("bushings", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".body1", x.body1, y.body1);
    c.field(w + ".body2", x.body2, y.body2);
    c.frame(w + ".frame1", x.frame1, y.frame1);
    c.frame(w + ".frame2", x.frame2, y.frame2);
    c.field(w + ".rotational_stiffness", x.rotational_stiffness, y.rotational_stiffness);
    c.field(w + ".translational_stiffness", x.translational_stiffness, y.translational_stiffness);
    c.field(w + ".rotational_damping", x.rotational_damping, y.rotational_damping);
    c.field(w + ".translational_damping", x.translational_damping, y.translational_damping);
  }
  c.count("contacts", fa.contacts.size(), fb.contacts.size());
  for (size_t i = 0; i < fa.contacts.size() && !c.different(); ++i) {
    const ContactForce &x = fa.contacts[i], &y = fb.contacts[i];
    const std::string w = item("contacts", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".transition_velocity", x.transition_velocity, y.transition_velocity);
    c.count(w + ".surfaces", x.surfaces.size(), y.surfaces.size());
    for (size_t k = 0; k < x.surfaces.size() && !c.different(); ++k) {
      const ContactSurface &p = x.surfaces[k], &q = y.surfaces[k];
      const std::string v = w + "." + item("surfaces", k, p.name);
      c.field(v + ".name", p.name, q.name);
      c.enumField(v + ".shape", p.shape, q.shape);
      c.field(v + ".body", p.body, q.body);
      c.frame(v + ".frame", p.frame, q.frame);
      c.field(v + ".radius", p.radius, q.radius);
      c.field(v + ".stiffness", p.stiffness, q.stiffness);
      c.field(v + ".dissipation", p.dissipation, q.dissipation);
      c.field(v + ".static_friction", p.static_friction, q.static_friction);
      c.field(v + ".dynamic_friction", p.dynamic_friction, q.dynamic_friction);
      c.field(v + ".viscous_friction", p.viscous_friction, q.viscous_friction);
    }
  }
  c.count("coordinate_expressions", fa.coordinate_expressions.size(), fb.coordinate_expressions.size());
  for (size_t i = 0; i < fa.coordinate_expressions.size() && !c.different(); ++i) {
    const CoordinateExpression &x = fa.coordinate_expressions[i], &y = fb.coordinate_expressions[i];
    const std::string w = item("coordinate_expressions", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".coordinate", x.coordinate, y.coordinate);
    c.field(w + ".expression", x.expression, y.expression);
  }
  c.count("point_expressions", fa.point_expressions.size(), fb.point_expressions.size());
  for (size_t i = 0; i < fa.point_expressions.size() && !c.different(); ++i) {
    const PointExpression &x = fa.point_expressions[i], &y = fb.point_expressions[i];
    const std::string w = item("point_expressions", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".body1", x.body1, y.body1);
    c.field(w + ".body2", x.body2, y.body2);
    c.field(w + ".point1", x.point1, y.point1);
    c.field(w + ".point2", x.point2, y.point2);
    c.field(w + ".expression", x.expression, y.expression);
  }
  c.count("smooth_contacts", fa.smooth_contacts.size(), fb.smooth_contacts.size());
  for (size_t i = 0; i < fa.smooth_contacts.size() && !c.different(); ++i) {
    const SmoothContact &x = fa.smooth_contacts[i], &y = fb.smooth_contacts[i];
    const std::string w = item("smooth_contacts", i, x.name);
    c.field(w + ".name", x.name, y.name);
    const std::pair<const char*, std::pair<const SmoothContactSurface*, const SmoothContactSurface*>> surfaces[] = {
        {".sphere", {&x.sphere, &y.sphere}}, {".half_space", {&x.half_space, &y.half_space}}};
    for (const auto& [tag, pair] : surfaces) {
      const std::string v = w + tag;
      c.field(v + ".name", pair.first->name, pair.second->name);
      c.field(v + ".body", pair.first->body, pair.second->body);
      c.frame(v + ".frame", pair.first->frame, pair.second->frame);
      c.field(v + ".radius", pair.first->radius, pair.second->radius);
    }
    c.field(w + ".stiffness", x.stiffness, y.stiffness);
    c.field(w + ".dissipation", x.dissipation, y.dissipation);
    c.field(w + ".static_friction", x.static_friction, y.static_friction);
    c.field(w + ".dynamic_friction", x.dynamic_friction, y.dynamic_friction);
    c.field(w + ".viscous_friction", x.viscous_friction, y.viscous_friction);
    c.field(w + ".transition_velocity", x.transition_velocity, y.transition_velocity);
    c.field(w + ".constant_contact_force", x.constant_contact_force, y.constant_contact_force);
    c.field(w + ".hertz_smoothing", x.hertz_smoothing, y.hertz_smoothing);
    c.field(w + ".hunt_crossley_smoothing", x.hunt_crossley_smoothing, y.hunt_crossley_smoothing);
  }
}

}  // namespace

bool sameModel(const ModelData& a, const ModelData& b, std::string* first_difference) {
  Comparer c;
  c.field("name", a.name, b.name);
  c.field("gravity", a.gravity, b.gravity);

  c.count("bodies", a.bodies.size(), b.bodies.size());
  for (size_t i = 0; i < a.bodies.size() && !c.different(); ++i) {
    const Body &x = a.bodies[i], &y = b.bodies[i];
    const std::string w = item("bodies", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".mass", x.mass, y.mass);
    c.field(w + ".mass_center", x.mass_center, y.mass_center);
    c.field(w + ".inertia_moments", x.inertia_moments, y.inertia_moments);
    c.field(w + ".inertia_products", x.inertia_products, y.inertia_products);
    c.field(w + ".allow_nonphysical_inertia", x.allow_nonphysical_inertia, y.allow_nonphysical_inertia);
  }

  c.count("joints", a.joints.size(), b.joints.size());
  for (size_t i = 0; i < a.joints.size() && !c.different(); ++i) {
    const Joint &x = a.joints[i], &y = b.joints[i];
    const std::string w = item("joints", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.enumField(w + ".kind", x.kind, y.kind);
    c.field(w + ".parent_body", x.parent_body, y.parent_body);
    c.field(w + ".child_body", x.child_body, y.child_body);
    c.frame(w + ".frame_in_parent", x.frame_in_parent, y.frame_in_parent);
    c.frame(w + ".frame_in_child", x.frame_in_child, y.frame_in_child);
    c.count(w + ".coordinates", x.coordinates.size(), y.coordinates.size());
    for (size_t k = 0; k < x.coordinates.size() && !c.different(); ++k) {
      const Coordinate &p = x.coordinates[k], &q = y.coordinates[k];
      const std::string v = w + "." + item("coordinates", k, p.name);
      c.field(v + ".name", p.name, q.name);
      c.enumField(v + ".motion", p.motion, q.motion);
      c.field(v + ".default_value", p.default_value, q.default_value);
      c.field(v + ".default_speed", p.default_speed, q.default_speed);
      c.field(v + ".range_min", p.range_min, q.range_min);
      c.field(v + ".range_max", p.range_max, q.range_max);
      c.field(v + ".clamped", p.clamped, q.clamped);
      c.field(v + ".locked", p.locked, q.locked);
    }
    // spatial axes mean something for custom joints only
    if (x.kind == JointKind::Custom && y.kind == JointKind::Custom)
      for (int k = 0; k < 6 && !c.different(); ++k) {
        const std::string v = w + ".spatial[" + std::to_string(k) + "]";
        c.field(v + ".axis", x.spatial[k].axis, y.spatial[k].axis);
        c.field(v + ".coordinate", x.spatial[k].coordinate, y.spatial[k].coordinate);
        c.function(v + ".function", x.spatial[k].function, y.spatial[k].function);
      }
    if (x.kind == JointKind::Scapulothoracic && y.kind == JointKind::Scapulothoracic && !c.different()) {
      const ScapulothoracicParameters &p = x.scapulothoracic, &q = y.scapulothoracic;
      const std::string v = w + ".scapulothoracic";
      c.field(v + ".ellipsoid_radii", p.ellipsoid_radii, q.ellipsoid_radii);
      c.field(v + ".winging_axis_origin[0]", p.winging_axis_origin[0], q.winging_axis_origin[0]);
      c.field(v + ".winging_axis_origin[1]", p.winging_axis_origin[1], q.winging_axis_origin[1]);
      c.field(v + ".winging_axis_direction", p.winging_axis_direction, q.winging_axis_direction);
    }
    if (x.kind == JointKind::Ellipsoid && y.kind == JointKind::Ellipsoid && !c.different())
      c.field(w + ".ellipsoid_radii", x.ellipsoid_radii, y.ellipsoid_radii);
  }

  c.count("couplers", a.couplers.size(), b.couplers.size());
  for (size_t i = 0; i < a.couplers.size() && !c.different(); ++i) {
    const CoordinateCouplerConstraint &x = a.couplers[i], &y = b.couplers[i];
    const std::string w = item("couplers", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".dependent", x.dependent, y.dependent);
    c.field(w + ".independent", x.independent, y.independent);
    c.function(w + ".function", x.function, y.function);
  }
  c.count("welds", a.welds.size(), b.welds.size());
  for (size_t i = 0; i < a.welds.size() && !c.different(); ++i) {
    const WeldConstraint &x = a.welds[i], &y = b.welds[i];
    const std::string w = item("welds", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".body1", x.body1, y.body1);
    c.field(w + ".body2", x.body2, y.body2);
    c.frame(w + ".frame1", x.frame1, y.frame1);
    c.frame(w + ".frame2", x.frame2, y.frame2);
  }
  c.count("points", a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size() && !c.different(); ++i) {
    const PointConstraint &x = a.points[i], &y = b.points[i];
    const std::string w = item("points", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".body1", x.body1, y.body1);
    c.field(w + ".body2", x.body2, y.body2);
    c.field(w + ".point1", x.point1, y.point1);
    c.field(w + ".point2", x.point2, y.point2);
  }
  c.count("stations", a.stations.size(), b.stations.size());
  for (size_t i = 0; i < a.stations.size() && !c.different(); ++i) {
    const Station &x = a.stations[i], &y = b.stations[i];
    const std::string w = item("stations", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".body", x.body, y.body);
    c.field(w + ".location", x.location, y.location);
  }

  c.count("wrap_objects", a.wrap_objects.size(), b.wrap_objects.size());
  for (size_t i = 0; i < a.wrap_objects.size() && !c.different(); ++i) {
    const WrapObject &x = a.wrap_objects[i], &y = b.wrap_objects[i];
    const std::string w = item("wrap_objects", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.field(w + ".body", x.body, y.body);
    c.enumField(w + ".kind", x.kind, y.kind);
    c.field(w + ".dimensions", x.dimensions, y.dimensions);
    c.frame(w + ".frame", x.frame, y.frame);
    c.field(w + ".quadrant", x.quadrant, y.quadrant);
    c.field(w + ".active", x.active, y.active);
  }

  // a muscle's or actuator's path
  auto comparePath = [&c](const std::string& w, const MusclePath& xp, const MusclePath& yp) {
    c.enumField(w + ".path.interpolation", xp.interpolation, yp.interpolation);
    c.count(w + ".path.points", xp.points.size(), yp.points.size());
    for (size_t k = 0; k < xp.points.size() && !c.different(); ++k) {
      const PathPoint &p = xp.points[k], &q = yp.points[k];
      const std::string v = w + ".path." + item("points", k, p.name);
      c.field(v + ".name", p.name, q.name);
      c.field(v + ".body", p.body, q.body);
      c.enumField(v + ".kind", p.kind, q.kind);
      c.field(v + ".location", p.location, q.location);
      if (p.kind == PathPointKind::Via) {
        c.field(v + ".coordinate", p.coordinate, q.coordinate);
        c.field(v + ".range_min", p.range_min, q.range_min);
        c.field(v + ".range_max", p.range_max, q.range_max);
      }
      if (p.kind == PathPointKind::Moving)
        for (int axis = 0; axis < 3; ++axis) {
          const std::string u = v + ".moving[" + std::to_string(axis) + "]";
          c.field(u + ".coordinate", p.moving_coordinate[axis], q.moving_coordinate[axis]);
          if (!p.moving_coordinate[axis].empty())
            c.function(u + ".function", p.moving_function[axis], q.moving_function[axis]);
        }
    }
    c.count(w + ".path.wraps", xp.wraps.size(), yp.wraps.size());
    for (size_t k = 0; k < xp.wraps.size() && !c.different(); ++k) {
      const PathWrap &p = xp.wraps[k], &q = yp.wraps[k];
      const std::string v = w + ".path.wraps[" + std::to_string(k) + "]";
      c.field(v + ".wrap_object", p.wrap_object, q.wrap_object);
      c.field(v + ".method", p.method, q.method);
      c.field(v + ".range_begin", static_cast<double>(p.range_begin), static_cast<double>(q.range_begin));
      c.field(v + ".range_end", static_cast<double>(p.range_end), static_cast<double>(q.range_end));
    }
  };

  c.count("muscles", a.muscles.size(), b.muscles.size());
  for (size_t i = 0; i < a.muscles.size() && !c.different(); ++i) {
    const Muscle &x = a.muscles[i], &y = b.muscles[i];
    const std::string w = item("muscles", i, x.name);
    c.field(w + ".name", x.name, y.name);
    compareParameters(c, w, x.parameters, y.parameters);
    c.field(w + ".applies_force", x.applies_force, y.applies_force);
    comparePath(w, x.path, y.path);
  }

  c.count("actuators", a.actuators.size(), b.actuators.size());
  for (size_t i = 0; i < a.actuators.size() && !c.different(); ++i) {
    const Actuator &x = a.actuators[i], &y = b.actuators[i];
    const std::string w = item("actuators", i, x.name);
    c.field(w + ".name", x.name, y.name);
    c.enumField(w + ".kind", x.kind, y.kind);
    c.field(w + ".optimal_force", x.optimal_force, y.optimal_force);
    c.field(w + ".min_control", x.min_control, y.min_control);
    c.field(w + ".max_control", x.max_control, y.max_control);
    c.field(w + ".applies_force", x.applies_force, y.applies_force);
    c.field(w + ".coordinate", x.coordinate, y.coordinate);
    c.field(w + ".body_a", x.body_a, y.body_a);
    c.field(w + ".body_b", x.body_b, y.body_b);
    c.field(w + ".axis", x.axis, y.axis);
    c.field(w + ".torque_is_global", x.torque_is_global, y.torque_is_global);
    c.field(w + ".body", x.body, y.body);
    c.field(w + ".point", x.point, y.point);
    c.field(w + ".point_is_global", x.point_is_global, y.point_is_global);
    c.field(w + ".direction", x.direction, y.direction);
    c.field(w + ".force_is_global", x.force_is_global, y.force_is_global);
    c.field(w + ".resting_length", x.resting_length, y.resting_length);
    c.field(w + ".stiffness", x.stiffness, y.stiffness);
    c.field(w + ".dissipation", x.dissipation, y.dissipation);
    comparePath(w, x.path, y.path);
  }

  compareLineDistanceAndForces(c, a, b);
  if (c.different() && first_difference) *first_difference = c.difference();
  if (c.different()) return false;
  return sameMetabolicsProbes(a.probes, b.probes, first_difference);  // model/model_probes.cpp
}

}  // namespace myospace
