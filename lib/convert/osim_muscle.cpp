/// @file osim_muscle.cpp
/// OpenSim .osim reader, the ForceSet: muscles (Thelen2003Muscle,
/// Millard2012EquilibriumMuscle, DeGrooteFregly2016Muscle, Schutte1993Muscle(_Deprecated);
/// RigidTendonMuscle only approximately, in lenient mode) with every property at
/// OpenSim 4.x's default where the file omits it, and their GeometryPaths (PathPoint,
/// ConditionalPathPoint, MovingPathPoint, PathWrap). Other forces are unrepresentable.
///
/// OpenSim 4.x defaults (opensim-org/opensim-core constructProperties):
/// - Muscle: max_isometric_force 1000 N, optimal_fiber_length 0.1 m, tendon_slack_length
///   0.2 m, pennation_angle_at_optimal 0, max_contraction_velocity 10 l_opt/s,
///   ignore_tendon_compliance false, ignore_activation_dynamics false.
/// - Thelen2003Muscle: activation/deactivation time constants 0.015/0.050 s (not the
///   0.01/0.04 of muscle_parameters.h), minimum_activation 0.01, FmaxTendonStrain 0.04,
///   FmaxMuscleStrain 0.6, KshapeActive 0.45, KshapePassive 5, Af 0.25, Flen 1.4,
///   fv_linear_extrap_threshold 0.95, maximum_pennation_angle acos(0.1).
/// - Millard2012EquilibriumMuscle: time constants 0.010/0.040 s, minimum_activation 0.01,
///   fiber_damping 0.1, maximum_pennation_angle acos(0.1); the curves' defaults as in
///   muscle_parameters.h; FiberForceLengthCurve's optional stiffness_at_low_force,
///   stiffness_at_one_norm_force, curviness are all given or all computed (0.2,
///   2 / (e1 - e0), 0.75); TendonForceLengthCurve's stiffness_at_one_norm_force,
///   norm_force_at_toe_end, curviness likewise (1.375 / e0, 2/3, 0.5).
/// - ActivationFiberLengthMuscle / Millard: default_activation 0.05.
/// - Schutte1993Muscle_Deprecated: time_scale 0.1 s, activation1 7.667, activation2
///   1.459854, damping 0.1, the tendon / active / passive curves of its constructProperties
///   (a passive curve left at its default means the exponential exp(8 (l~ - 1)) / exp(4));
///   no minimum activation, no fibre-length clamp; ignore_tendon_compliance has no effect;
///   default activation 0 (ActivationFiberLengthMuscle_Deprecated's constructor).
/// - DeGrooteFregly2016Muscle: time constants 0.015/0.060 s, active_force_width_scale 1,
///   fiber_damping 0, passive_fiber_strain_at_one_norm_force 0.6,
///   tendon_strain_at_one_norm_force 0.049, default_activation 0.5; no minimum activation
///   (ours: 0, or 0.01 with an elastic tendon and fiber_damping 0, whose fibre velocity is
///   singular at zero activation, with the warning below). Its activation law (rate (u - a) times a tanh(0.1 (u - a)) blend of 1 / (tau_a (0.5 +
///   1.5 a)) and (0.5 + 1.5 a) / tau_d) becomes Thelen's law (the same time constants, a
///   hard switch at u = a), with a warning.

#include <cmath>
#include <cstring>

#include "convert/osim_reader.h"
#include "muscle/musculotendon.h"

namespace myospace::osim {
namespace {

constexpr double kOpenSimMaxPennation = 1.4706289056333368;  // acos(0.1)
// rad or m: OpenSim's ConditionalPathPoint is active within its range widened by this
constexpr double kConditionalPointSlack = 1e-5;

// properties every muscle class has (PathActuator, Muscle), handled by readMuscle
const std::vector<const char*> kMuscleCommon = {
    "appliesForce", "isDisabled", "min_control", "max_control", "optimal_force", "GeometryPath",
    "max_isometric_force", "optimal_fiber_length", "tendon_slack_length", "pennation_angle_at_optimal",
    "pennation_angle", "max_contraction_velocity", "ignore_tendon_compliance", "ignore_activation_dynamics",
    "default_activation", "default_fiber_length"};

std::vector<const char*> withCommon(std::vector<const char*> specific) {
  specific.insert(specific.end(), kMuscleCommon.begin(), kMuscleCommon.end());
  return specific;
}

template <typename Struct>
struct CurveField {
  const char* property;
  double Struct::*member;
};

// Thelen2003Muscle properties -> ThelenCurveParameters
const std::vector<CurveField<ThelenCurveParameters>> kThelenFields = {
    {"FmaxTendonStrain", &ThelenCurveParameters::tendon_strain_at_max_force},
    {"FmaxMuscleStrain", &ThelenCurveParameters::fiber_strain_at_max_passive},
    {"KshapeActive", &ThelenCurveParameters::active_force_length_width},
    {"KshapePassive", &ThelenCurveParameters::passive_force_length_shape},
    {"Af", &ThelenCurveParameters::force_velocity_shape},
    {"Flen", &ThelenCurveParameters::max_lengthening_force},
    {"fv_linear_extrap_threshold", &ThelenCurveParameters::fv_linear_extrapolation_threshold}};

const std::vector<CurveField<MillardCurveParameters>> kActiveFields = {
    {"min_norm_active_fiber_length", &MillardCurveParameters::active_min_norm_fiber_length},
    {"transition_norm_fiber_length", &MillardCurveParameters::active_transition_norm_fiber_length},
    {"max_norm_active_fiber_length", &MillardCurveParameters::active_max_norm_fiber_length},
    {"shallow_ascending_slope", &MillardCurveParameters::active_shallow_ascending_slope},
    {"minimum_value", &MillardCurveParameters::active_minimum_value}};
const std::vector<CurveField<MillardCurveParameters>> kVelocityFields = {
    {"concentric_slope_at_vmax", &MillardCurveParameters::fv_concentric_slope_at_vmax},
    {"concentric_slope_near_vmax", &MillardCurveParameters::fv_concentric_slope_near_vmax},
    {"isometric_slope", &MillardCurveParameters::fv_isometric_slope},
    {"eccentric_slope_at_vmax", &MillardCurveParameters::fv_eccentric_slope_at_vmax},
    {"eccentric_slope_near_vmax", &MillardCurveParameters::fv_eccentric_slope_near_vmax},
    {"max_eccentric_velocity_force_multiplier", &MillardCurveParameters::fv_max_eccentric_force},
    {"concentric_curviness", &MillardCurveParameters::fv_concentric_curviness},
    {"eccentric_curviness", &MillardCurveParameters::fv_eccentric_curviness}};

template <typename Struct>
std::vector<const char*> propertyNames(const std::vector<CurveField<Struct>>& fields) {
  std::vector<const char*> names;
  for (const CurveField<Struct>& f : fields) names.push_back(f.property);
  return names;
}

template <typename Struct>
void readFields(const OsimNode& node, const std::vector<CurveField<Struct>>& fields, Struct& out) {
  for (const CurveField<Struct>& f : fields) out.*(f.member) = node.number(f.property, out.*(f.member));
}

std::string num(double v) { return detail::formatNumber(v); }

}  // namespace

const Coordinate* OsimReader::findCoordinate(const std::string& name) const {
  for (const Joint& j : m_data.joints)
    for (const Coordinate& c : j.coordinates)
      if (c.name == name) return &c;
  return nullptr;
}

void OsimReader::readForces(const OsimNode& model) {
  for (const OsimNode& force : forceObjects(model)) {  // ForceSet, <components>
    const std::string tag = force.tag();
    if (tag == "Thelen2003Muscle" || tag == "Millard2012EquilibriumMuscle" || tag == "Schutte1993Muscle" ||
        tag == "Schutte1993Muscle_Deprecated" || tag == "RigidTendonMuscle" || tag == "DeGrooteFregly2016Muscle" ||
        tag == "Thelen2003Muscle_Deprecated") {
      readMuscle(force);
    } else if (isPassiveForce(tag)) {
      readPassiveForce(force, model);  // osim_forces.cpp
    } else if (isActuatorClass(tag)) {
      readActuator(force);  // osim_actuator.cpp
    } else {
      m_diag.unrepresentable(force, "force class " + tag +
                                        " is not represented (muscles: Thelen2003Muscle, "
                                        "Millard2012EquilibriumMuscle, DeGrooteFregly2016Muscle, Schutte1993Muscle; actuators: "
                                        "CoordinateActuator, TorqueActuator, PointActuator, PathActuator, PathSpring)");
    }
  }
}

void OsimReader::readMuscle(const OsimNode& node) {
  const std::string tag = node.tag();
  Muscle m;
  m.name = node.name();
  m.source = node.where();
  if (m.name.empty()) node.fail("a muscle needs a name");
  MuscleParameters& p = m.parameters;
  p = MuscleParameters{};
  p.activation_law = ActivationLaw::Thelen2003;
  // appliesForce = false (isDisabled = true before 4.0): kept, applies no force
  m.applies_force = node.has("appliesForce") ? node.flag("appliesForce", true) : !node.flag("isDisabled", false);
  if (!m.applies_force) m_diag.note(node, "appliesForce = false: kept, applies no force");

  // the Muscle base properties
  p.max_isometric_force = node.number("max_isometric_force", 1000.0);
  p.optimal_fiber_length = node.number("optimal_fiber_length", 0.1);
  p.tendon_slack_length = node.number("tendon_slack_length", 0.2);
  p.pennation_angle_at_optimal =
      node.has("pennation_angle_at_optimal") ? node.number("pennation_angle_at_optimal", 0.0) : node.number("pennation_angle", 0.0);
  p.max_contraction_velocity = node.number("max_contraction_velocity", 10.0);
  p.tendon = node.flag("ignore_tendon_compliance", false) ? TendonModel::Stiff : TendonModel::Elastic;
  if (node.flag("ignore_activation_dynamics", false))
    m_diag.unrepresentable(node, "ignore_activation_dynamics = true (activation = excitation) is not represented");
  if (node.has("default_fiber_length"))
    m_diag.note(node, "default_fiber_length not used: fibre lengths start at static equilibrium");

  std::string approximate;  // lenient mappings: what is lost
  double default_activation = 0.05;
  if (tag == "Thelen2003Muscle" || tag == "Thelen2003Muscle_Deprecated") {
    m_diag.checkChildren(node, withCommon({"activation_time_constant", "deactivation_time_constant", "FmaxTendonStrain",
                                           "FmaxMuscleStrain", "KshapeActive", "KshapePassive", "Af", "Flen",
                                           "fv_linear_extrap_threshold", "maximum_pennation_angle",
                                           "minimum_activation", "Vmax", "Vmax0", "damping",
                                           "activation_minimum_value"}));
    p.family = MuscleFamily::Thelen2003;
    p.activation_time_constant = node.number("activation_time_constant", 0.015);
    p.deactivation_time_constant = node.number("deactivation_time_constant", 0.050);
    p.minimum_activation = node.number("minimum_activation", node.number("activation_minimum_value", 0.01));
    p.max_pennation_angle = node.number("maximum_pennation_angle", kOpenSimMaxPennation);
    p.thelen = ThelenCurveParameters{};
    readFields(node, kThelenFields, p.thelen);
    if (node.has("Vmax")) p.max_contraction_velocity = node.number("Vmax", 10.0);
    // OpenSim 2's Thelen2003Muscle had Vmax0 (the maximum contraction velocity at zero
    // activation) and a damping; OpenSim 4.6 reads such a file as today's Thelen2003Muscle,
    // Vmax as max_contraction_velocity, and ignores both (checked: tests/convert)
    if (tag == "Thelen2003Muscle_Deprecated")
      m_diag.unrepresentable(node, "Thelen2003Muscle_Deprecated (OpenSim 2's formulation, its force-velocity "
                                   "with Vmax0 and damping) is not represented; Thelen2003Muscle is");
    else if (node.has("Vmax0") || node.has("damping"))
      m_diag.note(node, "Vmax0 and damping (OpenSim 2's Thelen2003Muscle) ignored, as OpenSim 4.6 ignores them");
    if (p.tendon == TendonModel::Stiff)
      m_diag.note(node, "ignore_tendon_compliance = true: stiff tendon (OpenSim 4.6 itself refuses this for "
                        "Thelen2003Muscle)");
  } else if (tag == "Millard2012EquilibriumMuscle") {
    m_diag.checkChildren(node, withCommon({"activation_time_constant", "deactivation_time_constant",
                                           "minimum_activation", "maximum_pennation_angle", "fiber_damping",
                                           "use_fiber_damping", "ActiveForceLengthCurve", "ForceVelocityCurve",
                                           "FiberForceLengthCurve", "TendonForceLengthCurve",
                                           "ForceVelocityInverseCurve", "MuscleFirstOrderActivationDynamicModel",
                                           "use_second_order_activation", "MuscleSecondOrderActivationDynamicModel"}));
    p.family = MuscleFamily::Millard2012;
    p.activation_time_constant = 0.010;
    p.deactivation_time_constant = 0.040;
    p.minimum_activation = 0.01;
    if (const std::optional<OsimNode> act = node.child("MuscleFirstOrderActivationDynamicModel")) {
      // OpenSim 3.x: the activation model as a subcomponent
      m_diag.checkChildren(*act, {"activation_time_constant", "deactivation_time_constant", "minimum_activation"});
      p.activation_time_constant = act->number("activation_time_constant", p.activation_time_constant);
      p.deactivation_time_constant = act->number("deactivation_time_constant", p.deactivation_time_constant);
      p.minimum_activation = act->number("minimum_activation", p.minimum_activation);
    }
    p.activation_time_constant = node.number("activation_time_constant", p.activation_time_constant);
    p.deactivation_time_constant = node.number("deactivation_time_constant", p.deactivation_time_constant);
    p.minimum_activation = node.number("minimum_activation", p.minimum_activation);
    p.max_pennation_angle = node.number("maximum_pennation_angle", kOpenSimMaxPennation);
    if (node.flag("use_second_order_activation", false))
      m_diag.unrepresentable(node, "use_second_order_activation = true is not represented");
    MillardCurveParameters& c = p.millard;
    c = MillardCurveParameters{};
    c.fiber_damping = node.number("fiber_damping", 0.1);
    if (node.has("use_fiber_damping") && !node.flag("use_fiber_damping", false)) {
      c.fiber_damping = 0.0;  // OpenSim 3.x: the classic (undamped) formulation
      m_diag.note(node, "use_fiber_damping = false: undamped (classic Hill) formulation");
    }
    if (const std::optional<OsimNode> curve = node.child("ActiveForceLengthCurve")) {
      m_diag.checkChildren(*curve, propertyNames(kActiveFields));
      readFields(*curve, kActiveFields, c);
    }
    if (const std::optional<OsimNode> curve = node.child("ForceVelocityCurve")) {
      m_diag.checkChildren(*curve, propertyNames(kVelocityFields));
      readFields(*curve, kVelocityFields, c);
    }
    if (const std::optional<OsimNode> curve = node.child("FiberForceLengthCurve")) {
      m_diag.checkChildren(*curve, {"strain_at_zero_force", "strain_at_one_norm_force", "stiffness_at_low_force",
                                    "stiffness_at_one_norm_force", "curviness"});
      c.passive_strain_at_zero_force = curve->number("strain_at_zero_force", 0.0);
      c.passive_strain_at_one_norm_force = curve->number("strain_at_one_norm_force", 0.7);
      const int given = curve->has("stiffness_at_low_force") + curve->has("stiffness_at_one_norm_force") +
                        curve->has("curviness");
      if (given == 3) {
        c.passive_stiffness_at_low_force = curve->number("stiffness_at_low_force", 0);
        c.passive_stiffness_at_one_norm_force = curve->number("stiffness_at_one_norm_force", 0);
        c.passive_curviness = curve->number("curviness", 0);
      } else if (given == 0) {
        c.passive_stiffness_at_low_force = 0.2;
        c.passive_stiffness_at_one_norm_force = 2.0 / (c.passive_strain_at_one_norm_force - c.passive_strain_at_zero_force);
        c.passive_curviness = 0.75;
      } else {
        curve->fail("stiffness_at_low_force, stiffness_at_one_norm_force and curviness must all be given or "
                    "all be omitted (OpenSim's rule)");
      }
    }
    if (const std::optional<OsimNode> curve = node.child("TendonForceLengthCurve")) {
      m_diag.checkChildren(*curve, {"strain_at_one_norm_force", "stiffness_at_one_norm_force",
                                    "norm_force_at_toe_end", "curviness"});
      c.tendon_strain_at_one_norm_force = curve->number("strain_at_one_norm_force", 0.049);
      const int given = curve->has("stiffness_at_one_norm_force") + curve->has("norm_force_at_toe_end") +
                        curve->has("curviness");
      if (given == 3) {
        c.tendon_stiffness_at_one_norm_force = curve->number("stiffness_at_one_norm_force", 0);
        c.tendon_norm_force_at_toe_end = curve->number("norm_force_at_toe_end", 0);
        c.tendon_curviness = curve->number("curviness", 0);
      } else if (given == 0) {
        c.tendon_stiffness_at_one_norm_force = 1.375 / c.tendon_strain_at_one_norm_force;
        c.tendon_norm_force_at_toe_end = 2.0 / 3.0;
        c.tendon_curviness = 0.5;
      } else {
        curve->fail("stiffness_at_one_norm_force, norm_force_at_toe_end and curviness must all be given or all "
                    "be omitted (OpenSim's rule)");
      }
    } else {
      c.tendon_stiffness_at_one_norm_force = 1.375 / c.tendon_strain_at_one_norm_force;
    }
  } else if (tag == "DeGrooteFregly2016Muscle") {
    m_diag.checkChildren(node, withCommon({"activation_time_constant", "deactivation_time_constant",
                                           "default_normalized_fiber_length", "default_normalized_tendon_force",
                                           "active_force_width_scale", "fiber_damping",
                                           "passive_fiber_strain_at_one_norm_force", "tendon_strain_at_one_norm_force",
                                           "ignore_passive_fiber_force", "tendon_compliance_dynamics_mode"}));
    p.family = MuscleFamily::DeGrooteFregly2016;
    p.activation_time_constant = node.number("activation_time_constant", 0.015);
    p.deactivation_time_constant = node.number("deactivation_time_constant", 0.060);
    default_activation = 0.5;
    DeGrooteFreglyCurveParameters& g = p.degroote;
    g = DeGrooteFreglyCurveParameters{};
    g.active_force_width_scale = node.number("active_force_width_scale", 1.0);
    g.fiber_damping = node.number("fiber_damping", 0.0);
    g.passive_fiber_strain_at_one_norm_force = node.number("passive_fiber_strain_at_one_norm_force", 0.6);
    g.tendon_strain_at_one_norm_force = node.number("tendon_strain_at_one_norm_force", 0.049);
    if (node.flag("ignore_passive_fiber_force", false))
      m_diag.unrepresentable(node, "ignore_passive_fiber_force = true is not represented");
    if (node.string("tendon_compliance_dynamics_mode", "explicit") != "explicit")
      m_diag.note(node, "tendon_compliance_dynamics_mode = " + node.string("tendon_compliance_dynamics_mode", "") +
                            ": the same dynamics, integrated with the fibre length as state");
    // OpenSim's DeGrooteFregly2016Muscle does not bound activation; an undamped elastic
    // tendon inverts f_V, singular at zero activation, so it gets the floor the model demands
    p.minimum_activation = invertsForceVelocity(p) ? kMinimumActivationWithoutDamping : 0.0;
    m_diag.warn(node, "DeGrooteFregly2016's activation dynamics (tanh-smoothed switch between the time "
                      "constants) is replaced by Thelen's law with the same time constants" +
                          std::string(invertsForceVelocity(p)
                                          ? ", and activation is kept >= " + num(kMinimumActivationWithoutDamping) +
                                                " (OpenSim: unbounded): with fiber_damping = 0 its fibre velocity "
                                                "is singular at zero activation"
                                          : ""));
  } else if (tag == "Schutte1993Muscle" || tag == "Schutte1993Muscle_Deprecated") {
    // exact: OpenSim 4.6 reads Schutte1993Muscle as Schutte1993Muscle_Deprecated
    // (muscle/schutte1993.h has its equations)
    m_diag.checkChildren(node, withCommon({"time_scale", "activation1", "activation2", "damping",
                                           "tendon_force_length_curve", "active_force_length_curve",
                                           "passive_force_length_curve", "force_velocity_curve"}));
    p.family = MuscleFamily::Schutte1993;
    p.activation_law = ActivationLaw::Schutte1993;
    p.minimum_activation = 0.0;  // OpenSim's class does not bound activation
    // ActivationFiberLengthMuscle_Deprecated's constructor: _defaultActivation = 0
    default_activation = 0.0;
    Schutte1993Parameters& sc = p.schutte;
    sc = Schutte1993Parameters{};  // constructProperties() defaults, curves included
    sc.time_scale = node.number("time_scale", sc.time_scale);
    sc.activation1 = node.number("activation1", sc.activation1);
    sc.activation2 = node.number("activation2", sc.activation2);
    sc.damping = node.number("damping", sc.damping);
    // the curves (OpenSim reads NaturalCubicSpline as SimmSpline); a given
    // passive_force_length_curve replaces calcNonzeroPassiveForce's exponential
    if (const std::optional<OsimNode> c = node.child("tendon_force_length_curve"))
      sc.tendon_force_length = readFunctionProperty(*c);
    if (const std::optional<OsimNode> c = node.child("active_force_length_curve"))
      sc.active_force_length = readFunctionProperty(*c);
    if (const std::optional<OsimNode> c = node.child("passive_force_length_curve")) {
      sc.passive_force_length = readFunctionProperty(*c);
      sc.passive_curve_given = true;
    }
    if (node.has("force_velocity_curve"))
      m_diag.note(node, "force_velocity_curve not used: OpenSim 4.6's Schutte1993Muscle_Deprecated has no such "
                        "property (its force-velocity law is closed-form, calcFiberVelocity)");
    if (p.tendon == TendonModel::Stiff) {
      m_diag.note(node, "ignore_tendon_compliance = true ignored, as OpenSim 4.6's Schutte1993Muscle_Deprecated "
                        "does: compliant tendon");
      p.tendon = TendonModel::Elastic;
    }
    if (!(p.max_pennation_angle > p.pennation_angle_at_optimal))
      p.max_pennation_angle = 0.5 * (p.pennation_angle_at_optimal + kPi / 2);  // no role in this family
  } else {  // RigidTendonMuscle
    m_diag.checkChildren(node, withCommon({"active_force_length_curve", "passive_force_length_curve",
                                           "force_velocity_curve"}));
    approximate = "RigidTendonMuscle (tabulated curves, activation = excitation) cannot be represented exactly; "
                  "lenient: stiff-tendon Thelen2003 with this muscle's forces, lengths and pennation";
    p.family = MuscleFamily::Thelen2003;
    p.tendon = TendonModel::Stiff;
    p.activation_time_constant = 0.015;
    p.deactivation_time_constant = 0.050;
  }
  if (!approximate.empty()) {
    if (!m_diag.lenient()) node.fail(approximate);
    m_diag.warn(node, approximate);  // lenient: the muscle is kept, approximately
  }

  // controls: OpenSim clamps the control to [min_control, max_control]; myospace clamps
  // excitations to [minimum_activation, 1]
  const double min_control = node.number("min_control", tag == "DeGrooteFregly2016Muscle" ? 0.0 : p.minimum_activation);
  const double max_control = node.number("max_control", 1.0);
  if (min_control != p.minimum_activation || max_control != 1.0)
    m_diag.note(node, "min_control " + num(min_control) + ", max_control " + num(max_control) +
                          " not carried: excitations are clamped to [minimum_activation, 1] = [" +
                          num(p.minimum_activation) + ", 1]");
  m_default_activations[m.name] = node.number("default_activation", default_activation);

  const std::optional<OsimNode> path = node.child("GeometryPath");
  if (!path) node.fail("missing property <GeometryPath>");
  readPath(node, *path, "/forceset/" + m.name + "/" + (path->name().empty() ? "geometrypath" : path->name()), m);
  m_data.muscles.push_back(std::move(m));
}

void OsimReader::readPath(const OsimNode& muscle, const OsimNode& path, const std::string& owner, Muscle& m) {
  m_diag.checkChildren(path, {"PathPointSet", "PathWrapSet", "default_color"});
  m.path.interpolation = PathInterpolation::Straight;
  for (const OsimNode& point : path.objects("PathPointSet")) {
    const std::string tag = point.tag();
    const std::string point_owner = owner + "/" + point.name();
    PathPoint p;
    p.name = point.name();
    p.source = point.where();
    if (tag == "PathPoint") {
      m_diag.checkChildren(point, {"socket_parent_frame", "body", "location"});
      p.kind = PathPointKind::Fixed;
    } else if (tag == "ConditionalPathPoint") {
      m_diag.checkChildren(point, {"socket_parent_frame", "body", "location", "socket_coordinate", "coordinate",
                                   "range"});
      p.kind = PathPointKind::Via;
      const char* coordinate_tag = point.has("socket_coordinate") ? "socket_coordinate" : "coordinate";
      const std::optional<OsimNode> coordinate = point.child(coordinate_tag);
      if (!coordinate) point.fail("missing property <socket_coordinate>");
      p.coordinate = resolveCoordinate(coordinate->text(), point_owner, *coordinate);
      const std::vector<double> range = point.has("range") ? point.numbers("range", 2) : std::vector<double>{0, 0};
      // OpenSim's ConditionalPathPoint::isActive is true for range(0) - 1e-5 <= q <= range(1) + 1e-5
      p.range_min = range[0] - kConditionalPointSlack;
      p.range_max = range[1] + kConditionalPointSlack;
    } else if (tag == "MovingPathPoint") {
      m_diag.checkChildren(point, {"socket_parent_frame", "body", "location", "socket_x_coordinate",
                                   "socket_y_coordinate", "socket_z_coordinate", "x_coordinate", "y_coordinate",
                                   "z_coordinate", "x_location", "y_location", "z_location"});
      p.kind = PathPointKind::Moving;
      static const char* const kSocket[3] = {"socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate"};
      static const char* const kOld[3] = {"x_coordinate", "y_coordinate", "z_coordinate"};
      static const char* const kLocation[3] = {"x_location", "y_location", "z_location"};
      for (int a = 0; a < 3; ++a) {
        const std::optional<OsimNode> location = point.child(kLocation[a]);
        const std::optional<OsimNode> coordinate = point.has(kSocket[a]) ? point.child(kSocket[a]) : point.child(kOld[a]);
        if (!location) continue;
        if (!coordinate || coordinate->text().empty())
          location->fail("a moving path point component without a coordinate is not supported");
        p.moving_coordinate[a] = resolveCoordinate(coordinate->text(), point_owner, *coordinate);
        // OpenSim's MovingPathPoint::getLocation evaluates at the coordinate clamped to its range
        const Coordinate* c = findCoordinate(p.moving_coordinate[a]);
        MYO_DEMAND(c != nullptr, "a resolved coordinate is in the model");
        p.moving_function[a] = readFunctionProperty(*location).clampedArgument(c->range_min, c->range_max);
      }
    } else {
      m_diag.unrepresentable(point, "path point class " + tag + " is not represented");
      continue;
    }
    const ResolvedFrame frame = resolvePointFrame(point, point_owner);
    if (p.kind == PathPointKind::Moving) {
      // the location functions are in the frame; they can be carried only on a body frame
      ResolvedFrame base;
      if (const std::optional<OsimNode> s = point.child("socket_parent_frame")) base = resolveFrame(s->text(), point_owner, *s);
      else if (const std::optional<OsimNode> b = point.child("body")) base = resolveFrame(b->text(), point_owner, *b);
      if (!base.offset.position.isZero(0) || !base.offset.orientation.isZero(0))
        point.fail("a moving path point on an offset frame (not a body frame) is not supported");
      p.location = point.vec3("location", Vec3::Zero());
    } else {
      p.location = frame.offset.position;
    }
    p.body = frame.body;
    m.path.points.push_back(std::move(p));
  }
  for (const OsimNode& wrap : path.objects("PathWrapSet")) {
    if (std::strcmp(wrap.tag(), "PathWrap") != 0) {
      m_diag.unrepresentable(wrap, std::string("path wrap class ") + wrap.tag() + " is not represented");
      continue;
    }
    m_diag.checkChildren(wrap, {"wrap_object", "method", "range"});
    PathWrap w;
    w.source = wrap.where();
    w.wrap_object = wrap.string("wrap_object", "");
    bool found = false;
    for (const WrapObject& o : m_data.wrap_objects) found = found || o.name == w.wrap_object;
    if (!found) {
      if (m_dropped_wraps.count(w.wrap_object)) {
        m_diag.unrepresentable(wrap, "wraps over \"" + w.wrap_object + "\", which was left out");
        continue;
      }
      wrap.fail("wrap_object = \"" + w.wrap_object + "\" is not a wrap object of the model");
    }
    std::string method = wrap.string("method", "hybrid");
    for (char& ch : method) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (method != "hybrid" && method != "midpoint" && method != "axial")
      wrap.child("method")->fail("method = \"" + method + "\"; expected hybrid, midpoint or axial");
    w.method = method;
    if (wrap.has("range")) {
      const std::vector<double> range = wrap.numbers("range", 2);
      w.range_begin = static_cast<int>(range[0]);
      w.range_end = static_cast<int>(range[1]);
    }
    m.path.wraps.push_back(std::move(w));
  }
  (void)muscle;
}

}  // namespace myospace::osim
