/// @file muscle_computations.cpp
/// Computation kinds of single muscles (computations.h): curves, activation, equilibrium,
/// the sinusoidal stretch, and model curves at digitised experimental points.
///
/// References:
/// - Thelen DG (2003) J Biomech Eng 125(1):70-77. doi:10.1115/1.1531112
/// - Millard M, Uchida T, Seth A, Delp SL (2013) J Biomech Eng 135(2):021005.
///   doi:10.1115/1.4023390 (curves; the sinusoidal-stretch benchmark of its Fig 9-10)
/// - De Sapio V, Warren J, Khatib O, Delp S (2005) Vis Comput 21:289-302 (Eq 4-5)

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "common/error.h"
#include "common/math.h"
#include "muscle/activation_dynamics.h"
#include "muscle/contraction_dynamics.h"
#include "muscle/equilibrium.h"
#include "muscle/millard2012_curves.h"
#include "muscle/musculotendon.h"
#include "muscle/stiff_tendon.h"
#include "muscle/thelen2003_curves.h"
#include "sim/cvode_integrator.h"
#include "validate/computation_kinds.h"
#include "validate/reference_table.h"

namespace myospace::validate {
namespace {

// "name(k1=v1,k2=v2) rest": the numbers after each key inside the parentheses
std::map<std::string, double> parseLabelParameters(const std::string& label) {
  std::map<std::string, double> out;
  const size_t open = label.find('('), close = label.find(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return out;
  std::istringstream in(label.substr(open + 1, close - open - 1));
  for (std::string item; std::getline(in, item, ',');) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos) continue;
    try {
      out[item.substr(0, eq)] = std::stod(item.substr(eq + 1));
    } catch (const std::exception&) {
      // a non-numeric setting (e.g. "vN=v/vmax") is a description, not a parameter
    }
  }
  return out;
}

double requireLabelParameter(const std::map<std::string, double>& parameters, const std::string& key,
                             const std::string& label, const ReferenceTable& table, int line) {
  const auto it = parameters.find(key);
  if (it == parameters.end())
    throw InputError(SourceLocation{table.file, line}.prefix() + "label \"" + label + "\" lacks the parameter " + key);
  return it->second;
}

// the series of `result` for (group, name, column), created on first use
Series& seriesFor(ComputationResult& result, const std::string& group, const std::string& name,
                  const std::string& column) {
  for (Series& s : result.series)
    if (s.group == group && s.name == name && s.column == column) return s;
  Series s;
  s.group = group;
  s.name = name;
  s.column = column;
  result.series.push_back(std::move(s));
  return result.series.back();
}

// ours on 200 points over the series' x range, for the plot
void fillDenseCurve(Series& s, const std::function<double(double)>& f) {
  if (s.x.empty()) return;
  const auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
  const int n = 200;
  for (int k = 0; k <= n; ++k) {
    const double x = *lo + (*hi - *lo) * k / n;
    s.curve_x.push_back(x);
    s.curve_y.push_back(f(x));
  }
}

MuscleFamily familyFromWord(const Attributes& where, const std::string& word) {
  if (word == "thelen2003") return MuscleFamily::Thelen2003;
  if (word == "millard2012") return MuscleFamily::Millard2012;
  if (word == "degroote_fregly2016") return MuscleFamily::DeGrooteFregly2016;
  if (word == "schutte1993") return MuscleFamily::Schutte1993;
  where.fail("families: \"" + word + "\" is not a muscle family; allowed: thelen2003, millard2012, degroote_fregly2016");
}

const char* familyTitle(MuscleFamily family) {
  switch (family) {
    case MuscleFamily::Thelen2003: return "Thelen 2003";
    case MuscleFamily::Millard2012: return "Millard 2012";
    case MuscleFamily::DeGrooteFregly2016: return "De Groote 2016";
    case MuscleFamily::Schutte1993: return "Schutte 1993";
  }
  return "?";
}

// a scalar ODE y' = f(t, y) for the integrator
class ScalarOde : public OdeSystem {
 public:
  explicit ScalarOde(std::function<double(double, double)> f) : m_f(std::move(f)) {}
  int size() const override { return 1; }
  OdeStatus calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) override {
    ydot[0] = m_f(t, y[0]);
    return OdeStatus::Ok;
  }

 private:
  std::function<double(double, double)> m_f;
};

// the single-muscle ODE of the sinusoidal stretch: y = [a, l_M], path length prescribed
class StretchedMuscle : public OdeSystem {
 public:
  StretchedMuscle(const Musculotendon& muscle, double excitation, std::function<double(double)> length,
                  std::function<double(double)> speed)
      : m_muscle(muscle), m_excitation(excitation), m_length(std::move(length)), m_speed(std::move(speed)) {}
  int size() const override { return 2; }
  std::string getComponentName(int i) const override { return i == 0 ? "activation" : "fiber_length"; }
  OdeStatus calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) override {
    ydot[0] = m_muscle.getActivationDynamics().calcActivationRate(y[0], m_excitation);  // paper Eq 4
    ydot[1] = calcElasticTendonContraction(m_muscle, y[0], m_length(t), m_speed(t), y[1]).fiber_velocity;  // Eq 8
    return OdeStatus::Ok;
  }

 private:
  const Musculotendon& m_muscle;
  double m_excitation;
  std::function<double(double)> m_length, m_speed;
};

// integrator settings for the small validation ODEs: tight enough that the integration
// error (~rtol) stays far below the references' printed precision
CvodeSettings tightSettings(const Attributes& a, double default_atol) {
  CvodeSettings settings;
  settings.relative_tolerance = a.number("relative_tolerance", 1e-10);
  settings.absolute_tolerance = a.number("absolute_tolerance", default_atol);
  if (!(settings.relative_tolerance > 0)) a.fail("relative_tolerance must be > 0");
  if (!(settings.absolute_tolerance > 0)) a.fail("absolute_tolerance must be > 0");
  settings.max_steps = 200000;
  return settings;
}

}  // namespace

// ---- Thelen 2003 curves ------------------------------------------------------------------

ComputationResult computeThelenCurves(const ValidationCase& c) {
  c.computation.allow({"kind"});
  const ReferenceTable table = readReferenceTable(requireReferenceFile(c));
  const ReferenceBlock& block = table.findBlockWithColumn("quantity");
  const int q_col = table.requireColumn(block, "quantity"), x_col = table.requireColumn(block, "x"),
            v_col = table.requireColumn(block, "value");
  ComputationResult r;
  r.x_label = "normalised length or force";
  r.x_unit = "1";
  r.columns = {{"value", "curve value (force / F_iso, or v / (v_max l_M^o))", "1"}};
  int skipped = 0;
  std::map<std::string, std::function<double(double)>> dense;
  for (size_t i = 0; i < block.rows.size(); ++i) {
    const std::string& label = block.rows[i][static_cast<size_t>(q_col)];
    const int line = block.row_lines[i];
    const auto parameters = parseLabelParameters(label);
    ThelenCurveParameters p;
    std::string group, x_label, name;
    std::function<double(const Thelen2003Curves&, double)> evaluate;
    if (label.rfind("thelen_fal", 0) == 0) {
      p.active_force_length_width = requireLabelParameter(parameters, "gamma", label, table, line);
      group = "active force-length f_L (Thelen Eq 3)";
      x_label = "normalised fibre length l_M / l_M^o";
      evaluate = [](const Thelen2003Curves& t, double x) { return t.calcActiveForceLength(x).value; };
    } else if (label.rfind("thelen_fpe", 0) == 0) {
      p.fiber_strain_at_max_passive = requireLabelParameter(parameters, "e0M", label, table, line);
      p.passive_force_length_shape = requireLabelParameter(parameters, "kPE", label, table, line);
      group = "passive force-length f_PE (Thelen Eq 2)";
      x_label = "normalised fibre length l_M / l_M^o";
      evaluate = [](const Thelen2003Curves& t, double x) { return t.calcPassiveForceLength(x).value; };
    } else if (label.rfind("thelen_fse", 0) == 0) {
      p.tendon_strain_at_max_force = requireLabelParameter(parameters, "e0T", label, table, line);
      group = "tendon force-length f_T (Thelen Eq 1)";
      x_label = "normalised tendon length l_T / l_T^s";
      evaluate = [](const Thelen2003Curves& t, double x) { return t.calcTendonForceLength(x).value; };
    } else if (label.rfind("thelen_fv_inverse", 0) == 0) {
      const double a = requireLabelParameter(parameters, "a", label, table, line);
      const double fl = requireLabelParameter(parameters, "fl", label, table, line);
      group = "inverse force-velocity v~(F) (Thelen Eq 6-7)";
      x_label = "fibre force F / F_iso (f_L = 1)";
      name = "a=" + detail::formatNumber(a);
      // x is F / F_iso at f_L = fl: the multiplier is f_V = F / (a f_L)
      evaluate = [a, fl](const Thelen2003Curves& t, double x) { return t.calcNormFiberVelocity(x / (a * fl), a).value; };
    } else {
      ++skipped;  // other quantities of the file (activation rates, tendon constants)
      continue;
    }
    if (name.empty()) name = label.substr(label.find('('));
    const Thelen2003Curves curves(p);
    const double x = table.number(block, i, x_col);
    Series& s = seriesFor(r, group, name, "value");
    s.x_label = x_label;
    s.x.push_back(x);
    s.reference.push_back(table.number(block, i, v_col));
    s.computed.push_back(evaluate(curves, x));
    dense[group + "\n" + name] = [curves, evaluate](double v) { return evaluate(curves, v); };
  }
  for (Series& s : r.series) fillDenseCurve(s, dense.at(s.group + "\n" + s.name));
  r.notes.push_back("rows of other quantities in the file (" + std::to_string(skipped) +
                    ": activation rates, tendon constants) belong to other cases or are constants");
  return r;
}

// ---- Millard 2012 curves -----------------------------------------------------------------

ComputationResult computeMillardCurves(const ValidationCase& c) {
  c.computation.allow({"kind"});
  const ReferenceTable table = readReferenceTable(requireReferenceFile(c));
  const ReferenceBlock& block = table.findBlockWithColumn("curve");
  const int curve_col = table.requireColumn(block, "curve"), x_col = table.requireColumn(block, "x"),
            y_col = table.requireColumn(block, "y"), d_col = table.requireColumn(block, "dydx");
  // OpenSim 4.6's default curve objects (standalone: the active curve keeps its 0.1 floor)
  const MillardCurveParameters p;
  struct Curve {
    const char* prefix;
    const char* group;
    const char* x_label;
    QuinticBezierCurve curve;
  };
  const std::vector<Curve> curves = {
      {"active_force_length", "active force-length f_L", "normalised fibre length l_M / l_M^o",
       Millard2012Curves::makeActiveForceLengthCurve(p.active_min_norm_fiber_length, p.active_transition_norm_fiber_length,
                                                     1.0, p.active_max_norm_fiber_length, p.active_minimum_value,
                                                     p.active_shallow_ascending_slope, 1.0)},
      {"fiber_passive_force_length", "passive force-length f_PE", "normalised fibre length l_M / l_M^o",
       Millard2012Curves::makeFiberForceLengthCurve(p.passive_strain_at_zero_force, p.passive_strain_at_one_norm_force,
                                                    p.passive_stiffness_at_low_force,
                                                    p.passive_stiffness_at_one_norm_force, p.passive_curviness)},
      {"force_velocity", "force-velocity f_V", "normalised fibre velocity v_M / (v_max l_M^o), lengthening > 0",
       Millard2012Curves::makeForceVelocityCurve(p.fv_max_eccentric_force, p.fv_concentric_slope_at_vmax,
                                                 p.fv_concentric_slope_near_vmax, p.fv_isometric_slope,
                                                 p.fv_eccentric_slope_at_vmax, p.fv_eccentric_slope_near_vmax,
                                                 p.fv_concentric_curviness, p.fv_eccentric_curviness)},
      {"tendon_force_length", "tendon force-length f_T", "normalised tendon length l_T / l_T^s",
       Millard2012Curves::makeTendonForceLengthCurve(p.tendon_strain_at_one_norm_force,
                                                     p.tendon_stiffness_at_one_norm_force,
                                                     p.tendon_norm_force_at_toe_end, p.tendon_curviness)},
  };
  ComputationResult r;
  r.x_label = "normalised length or velocity";
  r.x_unit = "1";
  r.columns = {{"y", "curve value (force / F_iso)", "1"}, {"dydx", "curve slope dy/dx", "1"}};
  for (size_t i = 0; i < block.rows.size(); ++i) {
    const std::string& label = block.rows[i][static_cast<size_t>(curve_col)];
    const Curve* curve = nullptr;
    for (const Curve& k : curves)
      if (label.rfind(k.prefix, 0) == 0) curve = &k;
    if (curve == nullptr)
      throw InputError(SourceLocation{table.file, block.row_lines[i]}.prefix() + "curve \"" + label +
                       "\" is not a Millard curve this kind knows (active_force_length, fiber_passive_force_length, "
                       "force_velocity, tendon_force_length)");
    const double x = table.number(block, i, x_col);
    const CurveValue v = curve->curve.calcValueAndSlope(x);
    for (const auto& [column, col, value] :
         {std::make_tuple("y", y_col, v.value), std::make_tuple("dydx", d_col, v.slope)}) {
      Series& s = seriesFor(r, curve->group, "OpenSim 4.6 default", column);
      s.x_label = curve->x_label;
      s.x.push_back(x);
      s.reference.push_back(table.number(block, i, col));
      s.computed.push_back(value);
    }
  }
  for (Series& s : r.series)
    for (const Curve& k : curves)
      if (s.group == k.group) {
        const QuinticBezierCurve& curve = k.curve;
        const bool slope = s.column == "dydx";
        fillDenseCurve(s, [&curve, slope](double x) { return slope ? curve.calcDerivative(x) : curve.calcValue(x); });
      }
  return r;
}

// ---- activation ----------------------------------------------------------------------------

ActivationLaw lawFromWord(const Attributes& a, const std::string& word) {
  if (word == "paper2005") return ActivationLaw::Paper2005;
  if (word == "thelen2003") return ActivationLaw::Thelen2003;
  a.fail("law = \"" + word + "\" is not an activation law; allowed: paper2005, thelen2003");
}

ComputationResult computeActivationRates(const ValidationCase& c) {
  c.computation.allow({"kind", "activation_time_constant", "deactivation_time_constant"});
  const double tau_a = c.computation.requireNumber("activation_time_constant");
  const double tau_d = c.computation.requireNumber("deactivation_time_constant");
  if (!(tau_a > 0) || !(tau_d > 0)) c.computation.fail("time constants must be > 0");
  const ReferenceTable table = readReferenceTable(requireReferenceFile(c));
  const ReferenceBlock& block = table.findBlockWithColumn("quantity");
  const int q_col = table.requireColumn(block, "quantity"), v_col = table.requireColumn(block, "value");
  // the reference uses no minimum activation (a = 0 appears)
  const ActivationDynamics thelen(ActivationLaw::Thelen2003, tau_a, tau_d, 0.0);
  const ActivationDynamics paper(ActivationLaw::Paper2005, tau_a, tau_d, 0.0);
  ComputationResult r;
  r.x_label = "excitation minus activation u - a";
  r.x_unit = "1";
  r.columns = {{"value", "activation rate da/dt", "1/s"}};
  int skipped = 0;
  for (size_t i = 0; i < block.rows.size(); ++i) {
    const std::string& label = block.rows[i][static_cast<size_t>(q_col)];
    if (label.rfind("activation_dadt", 0) != 0) continue;
    const auto parameters = parseLabelParameters(label);
    const double a = requireLabelParameter(parameters, "a", label, table, block.row_lines[i]);
    const double u = requireLabelParameter(parameters, "u", label, table, block.row_lines[i]);
    const ActivationDynamics* law = nullptr;
    std::string name;
    if (label.find("thelen/opensim46") != std::string::npos) {
      law = &thelen;
      name = "Thelen 2003 / OpenSim 4.6";
    } else if (label.find("seed(He1991") != std::string::npos) {
      law = &paper;
      name = "paper Eq 4-5 (He 1991 / Winters 1995 form)";
    } else {
      ++skipped;  // Zajac 1989's law is not one myospace implements
      continue;
    }
    Series& s = seriesFor(r, "activation rate at (a, u)", name, "value");
    s.x.push_back(u - a);
    s.reference.push_back(table.number(block, i, v_col));
    s.computed.push_back(law->calcActivationRate(a, u));
  }
  if (skipped > 0)
    r.notes.push_back(std::to_string(skipped) + " rows of Zajac (1989)'s activation law skipped: myospace does not implement it");
  return r;
}

namespace {

// closed-form activation a(t) after an excitation step from a0 to u at t = 0, a_min = 0
double calcClosedFormActivation(ActivationLaw law, double tau_a, double tau_d, double a0, double u, double t) {
  if (law == ActivationLaw::Paper2005) {
    // paper Eq 5: tau constant on each branch, so a is an exponential
    const double tau = u >= a0 ? (tau_a - tau_d) * u + tau_d : tau_d;
    return u + (a0 - u) * std::exp(-t / tau);
  }
  if (u < a0) {
    // Thelen deactivation: da/dt = (u - a)(0.5 + 1.5 a) / tau_d separates into
    // ln[(0.5 + 1.5 a) / (a - u)] = ln[(0.5 + 1.5 a0) / (a0 - u)] + (0.5 + 1.5 u) t / tau_d,
    // explicit in a
    const double ratio = (0.5 + 1.5 * a0) / (a0 - u) * std::exp((0.5 + 1.5 * u) * t / tau_d);
    return (0.5 + ratio * u) / (ratio - 1.5);
  }
  // Thelen activation: da/dt = (u - a) / (tau_a (0.5 + 1.5 a)) separates into
  // t(a) = tau_a [-(0.5 + 1.5 u) ln((u - a) / (u - a0)) - 1.5 (a - a0)]; t(a) increases
  // from 0 at a0 to infinity at u: invert by bisection to rounding
  auto time_of = [&](double a) { return tau_a * (-(0.5 + 1.5 * u) * std::log((u - a) / (u - a0)) - 1.5 * (a - a0)); };
  double lo = a0, hi = u;
  for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) {
    const double mid = 0.5 * (lo + hi);
    (time_of(mid) < t ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

ComputationResult computeActivationStep(const ValidationCase& c) {
  const Attributes& a = c.computation;
  a.allow({"kind", "laws", "activation_time_constant", "deactivation_time_constant", "initial_activations",
           "excitations", "end_time", "output_interval", "relative_tolerance", "absolute_tolerance"});
  const double tau_a = a.requireNumber("activation_time_constant");
  const double tau_d = a.requireNumber("deactivation_time_constant");
  const std::vector<double> initial = a.requireNumbers("initial_activations");
  const std::vector<double> excitations = a.requireNumbers("excitations");
  const double end_time = a.requireNumber("end_time");
  const double interval = a.number("output_interval", end_time / 200);
  if (!(tau_a > 0) || !(tau_d > 0)) a.fail("time constants must be > 0");
  if (initial.size() != excitations.size())
    a.fail("initial_activations and excitations differ in count (" + std::to_string(initial.size()) + " and " +
           std::to_string(excitations.size()) + "): one step per pair");
  for (double v : initial)
    if (v <= 0 || v > 1) a.fail("initial_activations: " + detail::formatNumber(v) + " not in (0, 1]");
  for (double v : excitations)
    if (v <= 0 || v > 1) a.fail("excitations: " + detail::formatNumber(v) + " not in (0, 1]");
  if (!(end_time > 0) || !(interval > 0)) a.fail("end_time and output_interval must be > 0");
  const CvodeSettings settings = tightSettings(a, 1e-12);

  ComputationResult r;
  r.x_label = "time after the excitation step";
  r.x_unit = "s";
  r.columns = {{"activation", "activation a", "1"}};
  r.reference_label = "closed form";
  r.reference_markers = false;
  for (const std::string& word : a.words("laws", {"paper2005", "thelen2003"})) {
    const ActivationLaw law = lawFromWord(a, word);
    const ActivationDynamics dynamics(law, tau_a, tau_d, 0.0);
    const std::string group = law == ActivationLaw::Paper2005 ? "paper Eq 4-5" : "Thelen 2003 (OpenSim)";
    for (size_t k = 0; k < initial.size(); ++k) {
      const double a0 = initial[k], u = excitations[k];
      ScalarOde ode([&dynamics, u](double, double y) { return dynamics.calcActivationRate(y, u); });
      CvodeIntegrator integrator(ode, settings);
      Series& s = seriesFor(r, group, "a0 = " + detail::formatNumber(a0) + ", u = " + detail::formatNumber(u), "activation");
      const std::vector<double> times = CvodeIntegrator::makeUniformTimes(0.0, end_time, 1.0 / interval);
      VectorX y0(1);
      y0[0] = a0;
      integrator.integrate(0.0, y0, end_time, times, {}, [&](double t, const VectorX& y) {
        s.x.push_back(t);
        s.computed.push_back(y[0]);
        s.reference.push_back(calcClosedFormActivation(law, tau_a, tau_d, a0, u, t));
      });
    }
  }
  r.notes.push_back("CVODE (BDF, rtol " + detail::formatNumber(settings.relative_tolerance) + ", atol " +
                    detail::formatNumber(settings.absolute_tolerance) +
                    ") on da/dt of lib/muscle against the closed-form solution of the same law, a_min = 0");
  return r;
}

// ---- digitised experiments -------------------------------------------------------------------

ComputationResult computeDigitizedCurve(const ValidationCase& c) {
  const Attributes& a = c.computation;
  a.allow({"kind", "curve", "x_column", "y_column", "families", "optimal_sarcomere_length_um", "subject"});
  const std::string curve = a.requireWord("curve", {"active_force_length", "passive_force_length"});
  const std::string x_name = a.string("x_column", "x"), y_name = a.requireString("y_column");
  const bool sarcomere = a.has("optimal_sarcomere_length_um");
  const double optimal_sarcomere = a.number("optimal_sarcomere_length_um", 1.0);
  if (!(optimal_sarcomere > 0)) a.fail("optimal_sarcomere_length_um must be > 0");
  const ReferenceTable table = readReferenceTable(requireReferenceFile(c));
  const ReferenceBlock& block = table.findBlockWithColumn(y_name);
  const int x_col = table.requireColumn(block, x_name), y_col = table.requireColumn(block, y_name);

  ComputationResult r;
  r.x_label = "normalised fibre length l_M / l_M^o";
  r.x_unit = "1";
  const bool active = curve == "active_force_length";
  r.columns = {{y_name, active ? "active force-length multiplier f_L" : "passive force-length multiplier f_PE", "1"}};
  r.reference_label = a.string("subject", "experiment");
  r.shared_reference = true;
  for (const std::string& word : a.words("families", {"millard2012", "thelen2003"})) {
    MuscleParameters p;
    p.family = familyFromWord(a, word);
    const Musculotendon muscle(p, word);  // OpenSim defaults of the family
    auto model = [&muscle, active](double x) {
      return active ? muscle.calcActiveForceLength(x).value : muscle.calcPassiveForceLength(x).value;
    };
    Series& s = seriesFor(r, active ? "active force-length" : "passive force-length", familyTitle(p.family), y_name);
    for (size_t i = 0; i < block.rows.size(); ++i) {
      const double x = table.number(block, i, x_col) / optimal_sarcomere;
      s.x.push_back(x);
      s.reference.push_back(table.number(block, i, y_col));
      s.computed.push_back(model(x));
    }
    fillDenseCurve(s, model);
  }
  if (sarcomere)
    r.notes.push_back("x in the file is sarcomere length in um; normalised here by an optimal sarcomere length of " +
                      detail::formatNumber(optimal_sarcomere) +
                      " um (human fibres), so l_M / l_M^o = sarcomere length / " + detail::formatNumber(optimal_sarcomere) +
                      " um");
  r.notes.push_back("model curves with the family's OpenSim 4.6 default parameters; the experiments were not fitted");
  return r;
}

// ---- single-muscle static equilibrium ---------------------------------------------------------

namespace {

// the reference's model and tendon words as a family and tendon model
bool parseModelWords(const std::string& model, const std::string& tendon, MuscleFamily& family, TendonModel& tendon_model) {
  if (model == "thelen") family = MuscleFamily::Thelen2003;
  else if (model == "millard") family = MuscleFamily::Millard2012;
  else if (model == "degroote") family = MuscleFamily::DeGrooteFregly2016;
  else return false;
  if (tendon == "elastic") tendon_model = TendonModel::Elastic;
  else if (tendon == "rigid" || tendon == "stiff") tendon_model = TendonModel::Stiff;
  else return false;
  return true;
}

std::string modelGroup(MuscleFamily family, TendonModel tendon) {
  return std::string(familyTitle(family)) + (tendon == TendonModel::Elastic ? ", elastic tendon" : ", rigid tendon");
}

}  // namespace

ComputationResult computeStaticEquilibrium(const ValidationCase& c) {
  c.computation.allow({"kind"});
  const ReferenceTable table = readReferenceTable(requireReferenceFile(c));
  const ReferenceBlock& block = table.findBlockWithColumn("mt_length_m");
  const int model_col = table.requireColumn(block, "model"), tendon_col = table.requireColumn(block, "tendon"),
            a_col = table.requireColumn(block, "activation"), l_col = table.requireColumn(block, "mt_length_m");
  ComputationResult r;
  r.x_label = "musculotendon length l";
  r.x_unit = "m";
  r.columns = {{"tendon_force_N", "tendon force", "N"},
               {"fiber_length_m", "fibre length", "m"},
               {"pennation_rad", "pennation angle", "rad"},
               {"tendon_length_m", "tendon length", "m"},
               {"f_active_length", "active force-length multiplier f_L", "1"},
               {"f_passive", "passive force-length multiplier f_PE", "1"}};
  std::map<std::string, Musculotendon> muscles;
  for (size_t i = 0; i < block.rows.size(); ++i) {
    const std::string& model = block.rows[i][static_cast<size_t>(model_col)];
    const std::string& tendon = block.rows[i][static_cast<size_t>(tendon_col)];
    MuscleFamily family;
    TendonModel tendon_model;
    if (!parseModelWords(model, tendon, family, tendon_model))
      throw InputError(SourceLocation{table.file, block.row_lines[i]}.prefix() + "model \"" + model + "\", tendon \"" +
                       tendon + "\": expected thelen/millard/degroote and elastic/rigid");
    const std::string key = model + " " + tendon;
    if (!muscles.count(key)) muscles.emplace(key, Musculotendon(readCaseMuscle(c, family, tendon_model), key));
    const Musculotendon& m = muscles.at(key);
    const double activation = table.number(block, i, a_col), length = table.number(block, i, l_col);
    const EquilibriumResult e = calcEquilibriumFiberLength(m, activation, length);
    const ContractionInfo info = tendon_model == TendonModel::Elastic
                                     ? calcElasticTendonContraction(m, activation, length, 0.0, e.fiber_length)
                                     : calcStiffTendonContraction(m, activation, length, 0.0);
    const std::map<std::string, double> ours = {{"tendon_force_N", e.tendon_force},
                                                {"fiber_length_m", e.fiber_length},
                                                {"pennation_rad", info.pennation_angle},
                                                {"tendon_length_m", info.tendon_length},
                                                {"f_active_length", info.active_force_length},
                                                {"f_passive", info.passive_force_length}};
    for (const ColumnInfo& column : r.columns) {
      Series& s = seriesFor(r, modelGroup(family, tendon_model), "a = " + detail::formatNumber(activation), column.name);
      s.x.push_back(length);
      s.reference.push_back(table.number(block, i, table.requireColumn(block, column.name)));
      s.computed.push_back(ours.at(column.name));
    }
  }
  r.notes.push_back("static equilibrium (zero path speed, f_V = 1), as OpenSim's Model::equilibrateMuscles");
  return r;
}

// ---- sinusoidal stretch ----------------------------------------------------------------------

namespace {

// the stretch at constant activation: tendon force and fibre length at `times` (elastic
// tendon: the ODE (a, l_M) by CVODE from static equilibrium; rigid: algebraic)
void simulateStretch(const Musculotendon& m, double activation, const std::vector<double>& times,
                     const std::function<double(double)>& length, const std::function<double(double)>& speed,
                     const CvodeSettings& settings, Series& force, Series& fiber) {
  auto record = [&](double t, double tendon_force, double fiber_length) {
    force.x.push_back(t);
    force.computed.push_back(tendon_force);
    fiber.x.push_back(t);
    fiber.computed.push_back(fiber_length);
  };
  if (m.getTendonModel() == TendonModel::Stiff) {
    for (double t : times) {
      const ContractionInfo info = calcStiffTendonContraction(m, activation, length(t), speed(t));
      record(t, info.tendon_force, info.fiber_length);
    }
    return;
  }
  // initial fibre length by static equilibrium at the first time, as OpenSim's
  // equilibrateMuscles; the activation state starts at the excitation and stays there
  StretchedMuscle ode(m, activation, length, speed);
  VectorX y0(2);
  y0 << activation, calcEquilibriumFiberLength(m, activation, length(times.front())).fiber_length;
  CvodeIntegrator integrator(ode, settings);
  integrator.integrate(times.front(), y0, times.back(), times, {}, [&](double t, const VectorX& y) {
    const ContractionInfo info = calcElasticTendonContraction(m, y[0], length(t), speed(t), y[1]);
    record(t, info.tendon_force, y[1]);
  });
  if (force.x.size() != times.size())
    throw SimulationError("sinusoidal stretch " + m.getName() + ": integrator delivered " + std::to_string(force.x.size()) +
                          " of " + std::to_string(times.size()) + " outputs");
}

}  // namespace

ComputationResult computeSinusoidalStretch(const ValidationCase& c) {
  const Attributes& a = c.computation;
  a.allow({"kind", "amplitude", "frequency", "relative_tolerance", "absolute_tolerance"});
  const double amplitude = a.requireNumber("amplitude"), frequency = a.requireNumber("frequency");
  if (!(frequency > 0)) a.fail("frequency = " + detail::formatNumber(frequency) + " Hz; must be > 0");
  const CvodeSettings settings = tightSettings(a, 1e-13);
  const ReferenceTable table = readReferenceTable(requireReferenceFile(c));
  const ReferenceBlock& block = table.findBlockWithColumn("t_s");
  const int model_col = table.requireColumn(block, "model"), tendon_col = table.requireColumn(block, "tendon"),
            a_col = table.requireColumn(block, "activation"), t_col = table.requireColumn(block, "t_s");
  const std::string force_name = "tendon_force_N(Fiso=1)";
  const int force_col = table.requireColumn(block, force_name);
  const int fiber_col = table.requireColumn(block, "fiber_length_m");

  ComputationResult r;
  r.x_label = "time";
  r.x_unit = "s";
  r.reference_markers = false;
  r.reference_label = "OpenSim 4.6";
  r.columns = {{force_name, "tendon force (F_iso = 1 N)", "N"}, {"fiber_length_m", "fibre length", "m"}};
  // reference rows per (model, tendon, activation), in file order
  std::map<std::string, std::vector<size_t>> rows;
  std::vector<std::string> order;
  for (size_t i = 0; i < block.rows.size(); ++i) {
    const std::string key = block.rows[i][static_cast<size_t>(model_col)] + "|" + block.rows[i][static_cast<size_t>(tendon_col)] +
                            "|" + block.rows[i][static_cast<size_t>(a_col)];
    if (!rows.count(key)) order.push_back(key);
    rows[key].push_back(i);
  }
  for (const std::string& key : order) {
    const std::vector<size_t>& indices = rows.at(key);
    const size_t i0 = indices.front();
    const std::string& model = block.rows[i0][static_cast<size_t>(model_col)];
    const std::string& tendon = block.rows[i0][static_cast<size_t>(tendon_col)];
    MuscleFamily family;
    TendonModel tendon_model;
    if (!parseModelWords(model, tendon, family, tendon_model))
      throw InputError(SourceLocation{table.file, block.row_lines[i0]}.prefix() + "model \"" + model + "\", tendon \"" +
                       tendon + "\": expected thelen/millard/degroote and elastic/rigid");
    const MuscleParameters p = readCaseMuscle(c, family, tendon_model);
    const Musculotendon m(p, key);
    const double activation = table.number(block, i0, a_col);
    // l(t) = l0 + A sin(2 pi f t), l0 = l_M^o cos(alpha_o) + l_T^s (the benchmark's SOURCE.txt)
    const double l0 = p.optimal_fiber_length * std::cos(p.pennation_angle_at_optimal) + p.tendon_slack_length;
    const double omega = 2 * kPi * frequency;
    const std::function<double(double)> length = [=](double t) { return l0 + amplitude * std::sin(omega * t); };
    const std::function<double(double)> speed = [=](double t) { return amplitude * omega * std::cos(omega * t); };
    const std::string group = modelGroup(family, tendon_model);
    const std::string name = "a = " + detail::formatNumber(activation);
    seriesFor(r, group, name, force_name);
    seriesFor(r, group, name, "fiber_length_m");  // both exist now: the references below stay valid
    Series& force = seriesFor(r, group, name, force_name);
    Series& fiber = seriesFor(r, group, name, "fiber_length_m");
    // reference values at the reference times; ours at the same times
    std::vector<double> times;
    for (size_t i : indices) {
      times.push_back(table.number(block, i, t_col));
      force.reference.push_back(table.number(block, i, force_col));
      fiber.reference.push_back(table.number(block, i, fiber_col));
    }
    simulateStretch(m, activation, times, length, speed, settings, force, fiber);
  }
  r.notes.push_back("single-muscle ODE (a, l_M) of lib/muscle with the path length prescribed, integrated by CVODE (BDF, rtol " +
                    detail::formatNumber(settings.relative_tolerance) + ") from static equilibrium at t = 0");
  return r;
}

}  // namespace myospace::validate
