/// @file model_probes.cpp
/// Validation and comparison of metabolics probes (model_probes.h).

#include "model/model_probes.h"

#include <cmath>
#include <set>

namespace myospace {
namespace {

std::string quote(const std::string& s) { return "\"" + s + "\""; }
std::string num(double v) { return detail::formatNumber(v); }

std::string probeElement(const MetabolicsProbe& p) {
  return std::string("<") + metabolicsModelWord(p.kind) + "_metabolics name=" + quote(p.name) + ">";
}

void requireFinite(const SourceLocation& w, const std::string& e, const char* field, double v) {
  if (!std::isfinite(v)) throw InputError(w, e, std::string(field) + " = " + num(v) + ": must be finite");
}

}  // namespace

void checkMetabolicsProbes(const ModelData& data) {
  std::set<std::string> muscles, probes;
  for (const Muscle& m : data.muscles) muscles.insert(m.name);
  for (const MetabolicsProbe& p : data.probes) {
    const std::string e = probeElement(p);
    if (p.name.empty()) throw InputError(p.source, e, "name is empty");
    if (!probes.insert(p.name).second) throw InputError(p.source, e, "a probe with this name is already defined");
    requireFinite(p.source, e, "basal_coefficient", p.basal_coefficient);
    requireFinite(p.source, e, "basal_exponent", p.basal_exponent);
    requireFinite(p.source, e, "muscle_effort_scaling_factor", p.muscle_effort_scaling_factor);
    requireFinite(p.source, e, "gain", p.gain);
    requireFinite(p.source, e, "aerobic_factor", p.aerobic_factor);
    const std::vector<double>&x = p.maintenance_fiber_length_x, &y = p.maintenance_fiber_length_y;
    if (x.size() < 2 || x.size() != y.size())
      throw InputError(p.source, e,
                       "normalized_fiber_length_dependence_on_maintenance_rate has " + std::to_string(x.size()) +
                           " x and " + std::to_string(y.size()) + " y values; needs the same number, at least 2");
    for (size_t i = 0; i < x.size(); ++i) {
      requireFinite(p.source, e, "normalized_fiber_length_dependence_on_maintenance_rate x", x[i]);
      requireFinite(p.source, e, "normalized_fiber_length_dependence_on_maintenance_rate y", y[i]);
      if (i > 0 && !(x[i] > x[i - 1]))
        throw InputError(p.source, e,
                         "normalized_fiber_length_dependence_on_maintenance_rate x must be strictly increasing (" +
                             num(x[i - 1]) + " then " + num(x[i]) + ")");
    }
    std::set<std::string> seen;
    for (const MetabolicMuscleParameters& m : p.muscles) {
      const SourceLocation& w = m.source.line > 0 || !m.source.file.empty() ? m.source : p.source;
      const std::string me = "<muscle name=" + quote(m.muscle) + "> of probe " + quote(p.name);
      if (!muscles.count(m.muscle)) throw InputError(w, me, "name = " + quote(m.muscle) + " is not a muscle of the model");
      if (!seen.insert(m.muscle).second) throw InputError(w, me, "the muscle is already listed in this probe");
      requireFinite(w, me, "specific_tension", m.specific_tension);
      requireFinite(w, me, "density", m.density);
      if (!(m.specific_tension > 0))
        throw InputError(w, me, "specific_tension = " + num(m.specific_tension) + " Pa; must be > 0");
      if (!(m.density > 0)) throw InputError(w, me, "density = " + num(m.density) + " kg/m^3; must be > 0");
      if (!(m.ratio_slow_twitch_fibers >= 0 && m.ratio_slow_twitch_fibers <= 1))
        throw InputError(w, me, "ratio_slow_twitch_fibers = " + num(m.ratio_slow_twitch_fibers) + "; must be in [0, 1]");
      if (m.provided_muscle_mass && !(std::isfinite(*m.provided_muscle_mass) && *m.provided_muscle_mass > 0))
        throw InputError(w, me, "muscle_mass = " + num(*m.provided_muscle_mass) + " kg; must be > 0");
      requireFinite(w, me, "activation_constant_slow_twitch", m.activation_constant_slow_twitch);
      requireFinite(w, me, "activation_constant_fast_twitch", m.activation_constant_fast_twitch);
      requireFinite(w, me, "maintenance_constant_slow_twitch", m.maintenance_constant_slow_twitch);
      requireFinite(w, me, "maintenance_constant_fast_twitch", m.maintenance_constant_fast_twitch);
    }
  }
}

bool sameMetabolicsProbes(const std::vector<MetabolicsProbe>& a, const std::vector<MetabolicsProbe>& b,
                          std::string* difference) {
  std::string d;
  auto number = [&](const std::string& w, double x, double y) {
    if (d.empty() && !(x == y) && !(x != x && y != y)) d = w + ": " + num(x) + " vs " + num(y);
  };
  auto flag = [&](const std::string& w, bool x, bool y) {
    if (d.empty() && x != y) d = w + ": " + (x ? "true" : "false") + " vs " + (y ? "true" : "false");
  };
  auto text = [&](const std::string& w, const std::string& x, const std::string& y) {
    if (d.empty() && x != y) d = w + ": \"" + x + "\" vs \"" + y + "\"";
  };
  auto list = [&](const std::string& w, const std::vector<double>& x, const std::vector<double>& y) {
    number(w + " (count)", static_cast<double>(x.size()), static_cast<double>(y.size()));
    for (size_t i = 0; i < x.size() && i < y.size(); ++i) number(w + "[" + std::to_string(i) + "]", x[i], y[i]);
  };
  number("probes (count)", static_cast<double>(a.size()), static_cast<double>(b.size()));
  for (size_t i = 0; i < a.size() && i < b.size() && d.empty(); ++i) {
    const MetabolicsProbe &p = a[i], &q = b[i];
    const std::string w = "probes[" + std::to_string(i) + "] " + quote(p.name);
    text(w + ".name", p.name, q.name);
    text(w + ".kind", metabolicsModelWord(p.kind), metabolicsModelWord(q.kind));
#define MYO_PROBE_FLAG(f) flag(w + "." #f, p.f, q.f)
#define MYO_PROBE_NUMBER(f) number(w + "." #f, p.f, q.f)
    MYO_PROBE_FLAG(shortening_rate_on);
    MYO_PROBE_FLAG(basal_rate_on);
    MYO_PROBE_FLAG(mechanical_work_rate_on);
    MYO_PROBE_FLAG(enforce_minimum_heat_rate_per_muscle);
    MYO_PROBE_NUMBER(basal_coefficient);
    MYO_PROBE_NUMBER(basal_exponent);
    MYO_PROBE_NUMBER(muscle_effort_scaling_factor);
    MYO_PROBE_FLAG(include_negative_mechanical_work);
    MYO_PROBE_FLAG(forbid_negative_total_power);
    MYO_PROBE_FLAG(report_total_metabolics_only);
    MYO_PROBE_NUMBER(gain);
    MYO_PROBE_FLAG(activation_maintenance_rate_on);
    MYO_PROBE_NUMBER(aerobic_factor);
    MYO_PROBE_FLAG(use_Bhargava_recruitment_model);
    MYO_PROBE_FLAG(activation_rate_on);
    MYO_PROBE_FLAG(maintenance_rate_on);
    MYO_PROBE_FLAG(use_force_dependent_shortening_prop_constant);
#undef MYO_PROBE_FLAG
#undef MYO_PROBE_NUMBER
    list(w + ".maintenance_fiber_length_x", p.maintenance_fiber_length_x, q.maintenance_fiber_length_x);
    list(w + ".maintenance_fiber_length_y", p.maintenance_fiber_length_y, q.maintenance_fiber_length_y);
    number(w + ".muscles (count)", static_cast<double>(p.muscles.size()), static_cast<double>(q.muscles.size()));
    for (size_t k = 0; k < p.muscles.size() && k < q.muscles.size() && d.empty(); ++k) {
      const MetabolicMuscleParameters &x = p.muscles[k], &y = q.muscles[k];
      const std::string v = w + ".muscles[" + std::to_string(k) + "] " + quote(x.muscle);
      text(v + ".muscle", x.muscle, y.muscle);
      number(v + ".specific_tension", x.specific_tension, y.specific_tension);
      number(v + ".density", x.density, y.density);
      number(v + ".ratio_slow_twitch_fibers", x.ratio_slow_twitch_fibers, y.ratio_slow_twitch_fibers);
      flag(v + ".muscle_mass given", x.provided_muscle_mass.has_value(), y.provided_muscle_mass.has_value());
      if (x.provided_muscle_mass && y.provided_muscle_mass)
        number(v + ".muscle_mass", *x.provided_muscle_mass, *y.provided_muscle_mass);
      number(v + ".activation_constant_slow_twitch", x.activation_constant_slow_twitch, y.activation_constant_slow_twitch);
      number(v + ".activation_constant_fast_twitch", x.activation_constant_fast_twitch, y.activation_constant_fast_twitch);
      number(v + ".maintenance_constant_slow_twitch", x.maintenance_constant_slow_twitch,
             y.maintenance_constant_slow_twitch);
      number(v + ".maintenance_constant_fast_twitch", x.maintenance_constant_fast_twitch,
             y.maintenance_constant_fast_twitch);
    }
  }
  if (!d.empty() && difference) *difference = d;
  return d.empty();
}

}  // namespace myospace
