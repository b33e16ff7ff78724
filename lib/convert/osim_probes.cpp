/// @file osim_probes.cpp
/// The .osim ProbeSet: Umberger2010MuscleMetabolicsProbe and
/// Bhargava2004MuscleMetabolicsProbe become native metabolics probes
/// (docs/convert-osim.md, "Probes"). Every property keeps OpenSim 4.6's default where the
/// file omits it (the classes' constructProperties, opensim-core
/// OpenSim/Simulation/Model/*MuscleMetabolicsProbe.cpp and Probe.cpp). Other probe classes,
/// and probe operations other than "value", are unrepresentable (error; lenient: left
/// out with a warning).

#include <cstring>

#include "convert/osim_reader.h"

namespace myospace::osim {
namespace {

const char* const kUmberger = "Umberger2010MuscleMetabolicsProbe";
const char* const kBhargava = "Bhargava2004MuscleMetabolicsProbe";

// OpenSim 3.x wrote the Probe's <isDisabled>; 4.x writes <enabled>
bool probeEnabled(const OsimNode& p) {
  if (p.has("enabled")) return p.flag("enabled", true);
  return !p.flag("isDisabled", false);
}

MetabolicMuscleParameters readMuscleParameters(const OsimNode& m, bool bhargava, Diagnostics& diag) {
  std::vector<const char*> known = {"specific_tension", "density", "ratio_slow_twitch_fibers",
                                    "use_provided_muscle_mass", "provided_muscle_mass"};
  if (bhargava)
    for (const char* k : {"activation_constant_slow_twitch", "activation_constant_fast_twitch",
                          "maintenance_constant_slow_twitch", "maintenance_constant_fast_twitch"})
      known.push_back(k);
  diag.checkChildren(m, known);
  MetabolicMuscleParameters p;
  p.source = m.where();
  p.muscle = m.name();
  if (p.muscle.empty()) m.fail("the muscle parameter has no name (it names the muscle)");
  p.specific_tension = m.number("specific_tension", p.specific_tension);
  p.density = m.number("density", p.density);
  p.ratio_slow_twitch_fibers = m.number("ratio_slow_twitch_fibers", p.ratio_slow_twitch_fibers);
  if (m.flag("use_provided_muscle_mass", false)) {
    // OpenSim's default is NaN: the probe is disabled without a mass
    if (!m.has("provided_muscle_mass"))
      m.fail("use_provided_muscle_mass = true but no <provided_muscle_mass> (kg) is given");
    p.provided_muscle_mass = m.requireNumber("provided_muscle_mass");
  }
  if (bhargava) {
    p.activation_constant_slow_twitch = m.number("activation_constant_slow_twitch", p.activation_constant_slow_twitch);
    p.activation_constant_fast_twitch = m.number("activation_constant_fast_twitch", p.activation_constant_fast_twitch);
    p.maintenance_constant_slow_twitch =
        m.number("maintenance_constant_slow_twitch", p.maintenance_constant_slow_twitch);
    p.maintenance_constant_fast_twitch =
        m.number("maintenance_constant_fast_twitch", p.maintenance_constant_fast_twitch);
  }
  return p;
}

}  // namespace

void OsimReader::readProbes(const OsimNode& model) {
  for (const OsimNode& o : model.objects("ProbeSet")) {
    const bool umberger = std::strcmp(o.tag(), kUmberger) == 0;
    const bool bhargava = std::strcmp(o.tag(), kBhargava) == 0;
    if (!umberger && !bhargava) {
      m_diag.unrepresentable(o, std::string("probe class ") + o.tag() + " is not represented (only " + kUmberger +
                                    " and " + kBhargava + ")");
      continue;
    }
    if (!probeEnabled(o)) {
      m_diag.note(o, "disabled (enabled = false): left out, as OpenSim computes nothing for it");
      continue;
    }
    const std::string set_tag = std::string(o.tag()) + "_MetabolicMuscleParameterSet";
    std::vector<const char*> known = {"enabled", "isDisabled", "probe_operation", "initial_conditions_for_integration",
                                      "gain", "shortening_rate_on", "basal_rate_on", "mechanical_work_rate_on",
                                      "enforce_minimum_heat_rate_per_muscle", "basal_coefficient", "basal_exponent",
                                      "muscle_effort_scaling_factor", "include_negative_mechanical_work",
                                      "forbid_negative_total_power", "report_total_metabolics_only", set_tag.c_str()};
    if (umberger)
      for (const char* k : {"activation_maintenance_rate_on", "aerobic_factor", "use_Bhargava_recruitment_model"})
        known.push_back(k);
    else
      for (const char* k : {"activation_rate_on", "maintenance_rate_on",
                            "normalized_fiber_length_dependence_on_maintenance_rate",
                            "use_force_dependent_shortening_prop_constant"})
        known.push_back(k);
    known.push_back("components");
    m_diag.checkChildren(o, known);
    if (const std::optional<OsimNode> components = o.child("components"))
      for (const OsimNode& c : components->children())
        m_diag.unrepresentable(c, "a component inside a probe is not represented");
    const std::string operation = o.string("probe_operation", "value");
    if (operation != "value") {
      m_diag.unrepresentable(o, "probe_operation = \"" + operation +
                                    "\" is not represented (only \"value\": the rates are outputs)");
      continue;
    }
    MetabolicsProbe p;
    p.source = o.where();
    p.name = o.name();
    if (p.name.empty()) o.fail("the probe has no name (it names its output columns)");
    p.kind = umberger ? MetabolicsModelKind::Umberger2010 : MetabolicsModelKind::Bhargava2004;
    p.gain = o.number("gain", p.gain);
    p.shortening_rate_on = o.flag("shortening_rate_on", p.shortening_rate_on);
    p.basal_rate_on = o.flag("basal_rate_on", p.basal_rate_on);
    p.mechanical_work_rate_on = o.flag("mechanical_work_rate_on", p.mechanical_work_rate_on);
    p.enforce_minimum_heat_rate_per_muscle =
        o.flag("enforce_minimum_heat_rate_per_muscle", p.enforce_minimum_heat_rate_per_muscle);
    p.basal_coefficient = o.number("basal_coefficient", p.basal_coefficient);
    p.basal_exponent = o.number("basal_exponent", p.basal_exponent);
    p.muscle_effort_scaling_factor = o.number("muscle_effort_scaling_factor", p.muscle_effort_scaling_factor);
    p.include_negative_mechanical_work = o.flag("include_negative_mechanical_work", p.include_negative_mechanical_work);
    p.forbid_negative_total_power = o.flag("forbid_negative_total_power", p.forbid_negative_total_power);
    p.report_total_metabolics_only = o.flag("report_total_metabolics_only", p.report_total_metabolics_only);
    if (umberger) {
      p.activation_maintenance_rate_on = o.flag("activation_maintenance_rate_on", p.activation_maintenance_rate_on);
      p.aerobic_factor = o.number("aerobic_factor", p.aerobic_factor);
      p.use_Bhargava_recruitment_model = o.flag("use_Bhargava_recruitment_model", p.use_Bhargava_recruitment_model);
    } else {
      p.activation_rate_on = o.flag("activation_rate_on", p.activation_rate_on);
      p.maintenance_rate_on = o.flag("maintenance_rate_on", p.maintenance_rate_on);
      p.use_force_dependent_shortening_prop_constant =
          o.flag("use_force_dependent_shortening_prop_constant", p.use_force_dependent_shortening_prop_constant);
      if (const std::optional<OsimNode> curve = o.child("normalized_fiber_length_dependence_on_maintenance_rate")) {
        const std::vector<OsimNode> functions = curve->children();
        if (functions.size() != 1 || std::strcmp(functions[0].tag(), "PiecewiseLinearFunction") != 0)
          curve->fail("must hold one PiecewiseLinearFunction (the property's OpenSim type)");
        const Function f = readFunctionProperty(*curve);
        p.maintenance_fiber_length_x = f.x();
        p.maintenance_fiber_length_y = f.y();
      }
    }
    bool complete = true;
    for (const OsimNode& m : o.objects(set_tag.c_str())) {
      if (m.tag() != std::string(o.tag()) + "_MetabolicMuscleParameter") {
        m_diag.unrepresentable(m, "unrecognised element in the muscle parameter set; lenient: the probe is left out");
        complete = false;
        continue;
      }
      MetabolicMuscleParameters mp = readMuscleParameters(m, bhargava, m_diag);
      bool found = false;
      for (const Muscle& muscle : m_data.muscles) found = found || muscle.name == mp.muscle;
      if (!found) {
        // OpenSim warns and disables the whole probe
        m_diag.unrepresentable(m, "\"" + mp.muscle + "\" is not a muscle of the converted model (OpenSim disables "
                                  "the probe); lenient: the probe is left out");
        complete = false;
        continue;
      }
      p.muscles.push_back(std::move(mp));
    }
    if (complete) m_data.probes.push_back(std::move(p));
  }
}

}  // namespace myospace::osim
