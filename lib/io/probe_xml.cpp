/// @file probe_xml.cpp
/// Native XML for metabolics probes (see probe_xml.h, docs/model-format.md "Probes").

#include "io/probe_xml.h"

#include <string>

namespace myospace {
namespace {

std::string num(double v) { return detail::formatNumber(v); }
std::string list(const std::vector<double>& values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : " ") + num(v);
  return out;
}

const char* const kCurveTag = "normalized_fiber_length_dependence_on_maintenance_rate";

MetabolicMuscleParameters readMuscle(const xml::Element& e, MetabolicsModelKind kind) {
  if (kind == MetabolicsModelKind::Umberger2010)
    e.allowAttributes({"name", "specific_tension", "density", "ratio_slow_twitch_fibers", "muscle_mass"});
  else
    e.allowAttributes({"name", "specific_tension", "density", "ratio_slow_twitch_fibers", "muscle_mass",
                       "activation_constant_slow_twitch", "activation_constant_fast_twitch",
                       "maintenance_constant_slow_twitch", "maintenance_constant_fast_twitch"});
  e.children({});
  MetabolicMuscleParameters m;
  m.source = e.where();
  m.muscle = e.requireString("name");
  m.specific_tension = e.number("specific_tension", m.specific_tension);
  m.density = e.number("density", m.density);
  m.ratio_slow_twitch_fibers = e.number("ratio_slow_twitch_fibers", m.ratio_slow_twitch_fibers);
  if (e.has("muscle_mass")) m.provided_muscle_mass = e.requireNumber("muscle_mass");
  m.activation_constant_slow_twitch = e.number("activation_constant_slow_twitch", m.activation_constant_slow_twitch);
  m.activation_constant_fast_twitch = e.number("activation_constant_fast_twitch", m.activation_constant_fast_twitch);
  m.maintenance_constant_slow_twitch = e.number("maintenance_constant_slow_twitch", m.maintenance_constant_slow_twitch);
  m.maintenance_constant_fast_twitch = e.number("maintenance_constant_fast_twitch", m.maintenance_constant_fast_twitch);
  return m;
}

MetabolicsProbe readProbe(const xml::Element& e) {
  MetabolicsProbe p;
  p.source = e.where();
  p.kind = std::string(e.tag()) == "umberger2010_metabolics" ? MetabolicsModelKind::Umberger2010
                                                             : MetabolicsModelKind::Bhargava2004;
  const bool umberger = p.kind == MetabolicsModelKind::Umberger2010;
  if (umberger)
    e.allowAttributes({"name", "activation_maintenance_rate_on", "shortening_rate_on", "basal_rate_on",
                       "mechanical_work_rate_on", "enforce_minimum_heat_rate_per_muscle", "aerobic_factor",
                       "basal_coefficient", "basal_exponent", "muscle_effort_scaling_factor",
                       "use_Bhargava_recruitment_model", "include_negative_mechanical_work",
                       "forbid_negative_total_power", "report_total_metabolics_only", "gain"});
  else
    e.allowAttributes({"name", "activation_rate_on", "maintenance_rate_on", "shortening_rate_on", "basal_rate_on",
                       "mechanical_work_rate_on", "enforce_minimum_heat_rate_per_muscle",
                       "use_force_dependent_shortening_prop_constant", "basal_coefficient", "basal_exponent",
                       "muscle_effort_scaling_factor", "include_negative_mechanical_work",
                       "forbid_negative_total_power", "report_total_metabolics_only", "gain"});
  p.name = e.requireString("name");
  p.shortening_rate_on = e.boolean("shortening_rate_on", p.shortening_rate_on);
  p.basal_rate_on = e.boolean("basal_rate_on", p.basal_rate_on);
  p.mechanical_work_rate_on = e.boolean("mechanical_work_rate_on", p.mechanical_work_rate_on);
  p.enforce_minimum_heat_rate_per_muscle =
      e.boolean("enforce_minimum_heat_rate_per_muscle", p.enforce_minimum_heat_rate_per_muscle);
  p.basal_coefficient = e.number("basal_coefficient", p.basal_coefficient);
  p.basal_exponent = e.number("basal_exponent", p.basal_exponent);
  p.muscle_effort_scaling_factor = e.number("muscle_effort_scaling_factor", p.muscle_effort_scaling_factor);
  p.include_negative_mechanical_work = e.boolean("include_negative_mechanical_work", p.include_negative_mechanical_work);
  p.forbid_negative_total_power = e.boolean("forbid_negative_total_power", p.forbid_negative_total_power);
  p.report_total_metabolics_only = e.boolean("report_total_metabolics_only", p.report_total_metabolics_only);
  p.gain = e.number("gain", p.gain);
  p.activation_maintenance_rate_on = e.boolean("activation_maintenance_rate_on", p.activation_maintenance_rate_on);
  p.aerobic_factor = e.number("aerobic_factor", p.aerobic_factor);
  p.use_Bhargava_recruitment_model = e.boolean("use_Bhargava_recruitment_model", p.use_Bhargava_recruitment_model);
  p.activation_rate_on = e.boolean("activation_rate_on", p.activation_rate_on);
  p.maintenance_rate_on = e.boolean("maintenance_rate_on", p.maintenance_rate_on);
  p.use_force_dependent_shortening_prop_constant =
      e.boolean("use_force_dependent_shortening_prop_constant", p.use_force_dependent_shortening_prop_constant);
  const std::vector<xml::Element> children =
      umberger ? e.children({"muscle"}) : e.children({"muscle", kCurveTag});
  bool curve_seen = false;
  for (const xml::Element& c : children) {
    if (std::string(c.tag()) == "muscle") {
      p.muscles.push_back(readMuscle(c, p.kind));
      continue;
    }
    if (curve_seen) c.fail("given twice in this probe");
    curve_seen = true;
    c.allowAttributes({"x", "y"});
    c.children({});
    p.maintenance_fiber_length_x = c.requireNumbers("x");
    p.maintenance_fiber_length_y = c.requireNumbers("y");
    if (p.maintenance_fiber_length_x.size() != p.maintenance_fiber_length_y.size() ||
        p.maintenance_fiber_length_x.size() < 2)
      c.fail("x has " + std::to_string(p.maintenance_fiber_length_x.size()) + " values and y " +
             std::to_string(p.maintenance_fiber_length_y.size()) + "; they need the same number, at least 2");
  }
  return p;
}

}  // namespace

void readProbes(const xml::Element& probes, std::vector<MetabolicsProbe>& out) {
  probes.allowAttributes({});
  for (const xml::Element& e : probes.children({"umberger2010_metabolics", "bhargava2004_metabolics"}))
    out.push_back(readProbe(e));
}

void writeProbes(tinyxml2::XMLPrinter& printer, const std::vector<MetabolicsProbe>& probes) {
  if (probes.empty()) return;
  auto flag = [&](const char* name, bool v) { printer.PushAttribute(name, v ? "true" : "false"); };
  auto number = [&](const char* name, double v) { printer.PushAttribute(name, num(v).c_str()); };
  printer.OpenElement("probes");
  for (const MetabolicsProbe& p : probes) {
    const bool umberger = p.kind == MetabolicsModelKind::Umberger2010;
    printer.OpenElement(umberger ? "umberger2010_metabolics" : "bhargava2004_metabolics");
    printer.PushAttribute("name", p.name.c_str());
    if (umberger) {
      flag("activation_maintenance_rate_on", p.activation_maintenance_rate_on);
    } else {
      flag("activation_rate_on", p.activation_rate_on);
      flag("maintenance_rate_on", p.maintenance_rate_on);
    }
    flag("shortening_rate_on", p.shortening_rate_on);
    flag("basal_rate_on", p.basal_rate_on);
    flag("mechanical_work_rate_on", p.mechanical_work_rate_on);
    flag("enforce_minimum_heat_rate_per_muscle", p.enforce_minimum_heat_rate_per_muscle);
    if (umberger) {
      number("aerobic_factor", p.aerobic_factor);
      flag("use_Bhargava_recruitment_model", p.use_Bhargava_recruitment_model);
    } else {
      flag("use_force_dependent_shortening_prop_constant", p.use_force_dependent_shortening_prop_constant);
    }
    number("basal_coefficient", p.basal_coefficient);
    number("basal_exponent", p.basal_exponent);
    number("muscle_effort_scaling_factor", p.muscle_effort_scaling_factor);
    flag("include_negative_mechanical_work", p.include_negative_mechanical_work);
    flag("forbid_negative_total_power", p.forbid_negative_total_power);
    flag("report_total_metabolics_only", p.report_total_metabolics_only);
    number("gain", p.gain);
    if (!umberger) {
      printer.OpenElement(kCurveTag);
      printer.PushAttribute("x", list(p.maintenance_fiber_length_x).c_str());
      printer.PushAttribute("y", list(p.maintenance_fiber_length_y).c_str());
      printer.CloseElement();
    }
    for (const MetabolicMuscleParameters& m : p.muscles) {
      printer.OpenElement("muscle");
      printer.PushAttribute("name", m.muscle.c_str());
      number("specific_tension", m.specific_tension);
      number("density", m.density);
      number("ratio_slow_twitch_fibers", m.ratio_slow_twitch_fibers);
      if (m.provided_muscle_mass) number("muscle_mass", *m.provided_muscle_mass);
      if (!umberger) {
        number("activation_constant_slow_twitch", m.activation_constant_slow_twitch);
        number("activation_constant_fast_twitch", m.activation_constant_fast_twitch);
        number("maintenance_constant_slow_twitch", m.maintenance_constant_slow_twitch);
        number("maintenance_constant_fast_twitch", m.maintenance_constant_fast_twitch);
      }
      printer.CloseElement();
    }
    printer.CloseElement();
  }
  printer.CloseElement();
}

}  // namespace myospace
