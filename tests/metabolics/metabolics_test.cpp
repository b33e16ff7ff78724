// Metabolics probes (lib/muscle/metabolics.h): closed-form terms of both models, the
// native XML (strict, round trip), the .osim ProbeSet importer, the run's output columns,
// and agreement with OpenSim 4.6's probes at sampled states of Gait10dof18musc
// (validation/reference/generate_osim_metabolics.py).

#include <cmath>
#include <fstream>
#include <map>

#include "convert/convert.h"
#include "io/model_xml.h"
#include "io/opensim_names.h"
#include "model/model_compare.h"
#include "sim/metabolics_outputs.h"
#include "sim/plant.h"
#include "sim/simulation.h"
#include "support/csv_table.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// F_iso 1000 N, l_M^o 0.1 m: the default mass is 1000 / 0.25e6 * 1059.7 * 0.1 = 0.42388 kg
MetabolicMuscleInput muscleAt(double excitation, double activation, double norm_length, double velocity,
                              double active_force, double passive_force, double f_l = 1.0) {
  MetabolicMuscleInput in;
  in.excitation = excitation;
  in.activation = activation;
  in.norm_fiber_length = norm_length;
  in.fiber_velocity = velocity;
  in.active_force_length = f_l;
  in.active_fiber_force = active_force;
  in.passive_fiber_force = passive_force;
  in.max_isometric_force = 1000;
  in.optimal_fiber_length = 0.1;
  in.max_contraction_velocity = 10;
  return in;
}

MetabolicsProbe onlyTerm(MetabolicsModelKind kind) {
  MetabolicsProbe p;
  p.kind = kind;
  p.activation_maintenance_rate_on = p.activation_rate_on = p.maintenance_rate_on = false;
  p.shortening_rate_on = p.basal_rate_on = p.mechanical_work_rate_on = false;
  p.forbid_negative_total_power = false;
  return p;
}

const char* const kArmModel = R"(<myospace_model version="1" name="arm">
  <bodies>
    <body name="link" mass="1.5" mass_center="0 -0.25 0" inertia="0.03 0.001 0.03"/>
  </bodies>
  <joints>
    <joint name="hinge" kind="pin" parent="ground" child="link">
      <coordinate name="angle" default_value="0.3"/>
    </joint>
  </joints>
  <muscles>
    <muscle name="flexor" family="millard2012" max_isometric_force="100" optimal_fiber_length="0.1"
            tendon_slack_length="0.2">
      <path>
        <fixed_point body="ground" location="0.05 0 0"/>
        <fixed_point body="link" location="0.02 -0.2 0"/>
      </path>
    </muscle>
    <muscle name="extensor" family="millard2012" max_isometric_force="100" optimal_fiber_length="0.1"
            tendon_slack_length="0.2">
      <path>
        <fixed_point body="ground" location="-0.05 0 0"/>
        <fixed_point body="link" location="-0.02 -0.2 0"/>
      </path>
    </muscle>
  </muscles>
PROBES
</myospace_model>
)";

std::string armModel(const std::string& probes) {
  std::string text = kArmModel;
  text.replace(text.find("PROBES"), 6, probes);
  return text;
}

const char* const kArmProbes = R"(  <probes>
    <umberger2010_metabolics name="umb" basal_rate_on="false" report_total_metabolics_only="false">
      <muscle name="flexor" ratio_slow_twitch_fibers="0.6"/>
      <muscle name="extensor" muscle_mass="0.05"/>
    </umberger2010_metabolics>
    <bhargava2004_metabolics name="bha" use_force_dependent_shortening_prop_constant="true" gain="2">
      <normalized_fiber_length_dependence_on_maintenance_rate x="0 1 2" y="0.5 1 0"/>
      <muscle name="flexor" activation_constant_fast_twitch="120"/>
    </bhargava2004_metabolics>
  </probes>)";

std::string errorOf(const std::string& text) {
  try {
    parseModelXml(text, "arm.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("metabolics: basal rate is basal_coefficient * body_mass^basal_exponent", "[metabolics]") {
  MetabolicsProbe p;
  CHECK(calcBasalMetabolicRate(p, 70.0) == Approx(1.2 * 70.0).epsilon(1e-15));
  p.basal_coefficient = 1.1;
  p.basal_exponent = 0.9;
  CHECK(calcBasalMetabolicRate(p, 70.0) == Approx(1.1 * std::pow(70.0, 0.9)).epsilon(1e-15));
  p.basal_rate_on = false;
  CHECK(calcBasalMetabolicRate(p, 70.0) == 0.0);
}

TEST_CASE("metabolics: muscle mass from F_iso, specific tension, density and l_opt", "[metabolics]") {
  MetabolicMuscleParameters m;
  CHECK(calcMetabolicMuscleMass(m, 1000, 0.1) == Approx(1000 / 0.25e6 * 1059.7 * 0.1).epsilon(1e-15));
  m.provided_muscle_mass = 0.7;
  CHECK(calcMetabolicMuscleMass(m, 1000, 0.1) == 0.7);
}

TEST_CASE("metabolics: Umberger2010 shortening heat of a fully excited muscle at a known velocity",
          "[metabolics]") {
  // u = a = 1, so A = 1 and (recruitment model) the slow-twitch ratio stays r = 0.5;
  // v = -0.2 m/s = -2 l_opt/s; alpha_S = 100 / (v_max / 2.5) = 25, alpha_F = 153 / v_max = 15.3:
  // S = 1.5 * (25 * 2 * 0.5 + 15.3 * 2 * 0.5) = 60.45 W/kg (Umberger 2003 Eq 4)
  MetabolicsProbe p = onlyTerm(MetabolicsModelKind::Umberger2010);
  p.shortening_rate_on = true;
  MetabolicMuscleParameters m;
  const double mass = calcMetabolicMuscleMass(m, 1000, 0.1);
  const MetabolicMuscleInput in = muscleAt(1, 1, 1.0, -0.2, 500, 0);
  CHECK(calcUmberger2010MetabolicRate(p, m, mass, in).total == Approx(60.45 * mass).epsilon(1e-14));
  // beyond optimal length the heat is scaled by f_L
  const MetabolicMuscleInput longer = muscleAt(1, 1, 1.2, -0.2, 500, 0, 0.8);
  CHECK(calcUmberger2010MetabolicRate(p, m, mass, longer).total == Approx(0.8 * 60.45 * mass).epsilon(1e-14));
  // lengthening: 4 alpha_S v~ A, 1.5 * 4 * 25 * 1 = 150 W/kg at +0.1 m/s
  CHECK(calcUmberger2010MetabolicRate(p, m, mass, muscleAt(1, 1, 1.0, 0.1, 500, 0)).total ==
        Approx(150 * mass).epsilon(1e-14));
  // all terms: AM = 1.5 * (128 * 0.5 + 25) = 133.5 W/kg; W = -f_A v = 100 W
  MetabolicsProbe all;
  all.basal_rate_on = false;
  const MetabolicMuscleRate r = calcUmberger2010MetabolicRate(all, m, mass, in);
  CHECK(r.activation_heat == Approx(133.5 * mass).epsilon(1e-14));
  CHECK(r.mechanical_work == Approx(100.0).epsilon(1e-14));
  CHECK(r.total == Approx((133.5 + 60.45) * mass + 100.0).epsilon(1e-14));
}

TEST_CASE("metabolics: Umberger2010 minimum heat rate of 1 W/kg", "[metabolics]") {
  MetabolicsProbe p;
  p.basal_rate_on = false;
  MetabolicMuscleParameters m;
  const double mass = calcMetabolicMuscleMass(m, 1000, 0.1);
  // u = a = 1e-6 isometric: AM ~ 1.5 * 153 * (1e-6)^0.6 << 1 W/kg
  const MetabolicMuscleRate r = calcUmberger2010MetabolicRate(p, m, mass, muscleAt(1e-6, 1e-6, 1.0, 0, 0, 0));
  CHECK(r.total == Approx(1.0 * mass).epsilon(1e-14));
  p.enforce_minimum_heat_rate_per_muscle = false;
  CHECK(calcUmberger2010MetabolicRate(p, m, mass, muscleAt(1e-6, 1e-6, 1.0, 0, 0, 0)).total < 0.1 * mass);
}

TEST_CASE("metabolics: Bhargava2004 terms in closed form", "[metabolics]") {
  MetabolicMuscleParameters m;
  const double mass = calcMetabolicMuscleMass(m, 1000, 0.1);
  // shortening: alpha = 0.25 (f_A + f_P) for v <= 0: 0.25 * 600 * 0.2 = 30 W
  MetabolicsProbe p = onlyTerm(MetabolicsModelKind::Bhargava2004);
  p.shortening_rate_on = true;
  CHECK(calcBhargava2004MetabolicRate(p, m, mass, muscleAt(1, 1, 1, -0.2, 500, 100)).total ==
        Approx(30.0).epsilon(1e-14));
  CHECK(calcBhargava2004MetabolicRate(p, m, mass, muscleAt(1, 1, 1, 0.2, 500, 100)).total == 0.0);
  // force-dependent: 0.16 a f_L F_iso + 0.18 F for v <= 0; 0.157 F for v > 0
  p.use_force_dependent_shortening_prop_constant = true;
  CHECK(calcBhargava2004MetabolicRate(p, m, mass, muscleAt(1, 0.5, 1, -0.2, 500, 100, 0.9)).total ==
        Approx((0.16 * 0.5 * 0.9 * 1000 + 0.18 * 600) * 0.2).epsilon(1e-14));
  CHECK(calcBhargava2004MetabolicRate(p, m, mass, muscleAt(1, 0.5, 1, 0.2, 500, 100)).total ==
        Approx(-0.157 * 600 * 0.2).epsilon(1e-14));
  // activation heat at u = 1: mass (40 r + 133 (1 - r)); maintenance at l~ = 1.5 (curve 0)
  MetabolicsProbe a = onlyTerm(MetabolicsModelKind::Bhargava2004);
  a.activation_rate_on = true;
  CHECK(calcBhargava2004MetabolicRate(a, m, mass, muscleAt(1, 1, 1, 0, 0, 0)).total ==
        Approx(mass * (40 * 0.5 + 133 * 0.5)).epsilon(1e-14));
  MetabolicsProbe mt = onlyTerm(MetabolicsModelKind::Bhargava2004);
  mt.maintenance_rate_on = true;
  CHECK(calcBhargava2004MetabolicRate(mt, m, mass, muscleAt(1, 1, 0.75, 0, 0, 0)).total ==
        Approx(mass * 0.75 * (74 * 0.5 + 111 * 0.5)).epsilon(1e-14));
  CHECK(calcBhargava2004MetabolicRate(mt, m, mass, muscleAt(1, 1, 1.5, 0, 0, 0)).total == 0.0);
  // forbid_negative_total_power: a strongly lengthening muscle's total is not negative
  MetabolicsProbe all;
  all.basal_rate_on = false;
  all.enforce_minimum_heat_rate_per_muscle = false;
  CHECK(calcBhargava2004MetabolicRate(all, m, mass, muscleAt(0.01, 0.01, 1, 1.0, 1000, 0)).total ==
        Approx(0.0).margin(1e-12));
}

TEST_CASE("metabolics: PiecewiseLinearFunction extrapolates with its end slopes", "[metabolics]") {
  const std::vector<double> x{0, 1, 2}, y{0, 2, 3};
  CHECK(evaluatePiecewiseLinear(x, y, 0.5) == 1.0);
  CHECK(evaluatePiecewiseLinear(x, y, 1.5) == 2.5);
  CHECK(evaluatePiecewiseLinear(x, y, -1) == -2.0);
  CHECK(evaluatePiecewiseLinear(x, y, 3) == 4.0);
}

TEST_CASE("metabolics: native XML reads, writes and reads back the same probes", "[metabolics]") {
  const Model model = parseModelXml(armModel(kArmProbes), "arm.xml");
  REQUIRE(model.probes().size() == 2);
  const MetabolicsProbe& u = model.probes()[0];
  CHECK(u.kind == MetabolicsModelKind::Umberger2010);
  CHECK_FALSE(u.basal_rate_on);
  CHECK(u.muscles[0].ratio_slow_twitch_fibers == 0.6);
  CHECK(u.muscles[1].provided_muscle_mass.value() == 0.05);
  const MetabolicsProbe& b = model.probes()[1];
  CHECK(b.kind == MetabolicsModelKind::Bhargava2004);
  CHECK(b.gain == 2);
  CHECK(b.maintenance_fiber_length_x == std::vector<double>{0, 1, 2});
  CHECK(b.muscles[0].activation_constant_fast_twitch == 120);
  CHECK(b.muscles[0].muscle == "flexor");
  const Model again = parseModelXml(modelToXml(model), "again.xml");
  std::string difference;
  CHECK(sameModel(model.data(), again.data(), &difference));
  CHECK(difference == "");
  // a changed value is a difference
  ModelData changed = again.data();
  changed.probes[1].muscles[0].density = 1000;
  CHECK_FALSE(sameModel(model.data(), changed, &difference));
  CHECK(difference.find("density") != std::string::npos);
}

TEST_CASE("metabolics: native XML is strict and names file:line", "[metabolics]") {
  auto withProbe = [](const std::string& probe) { return armModel("  <probes>\n" + probe + "\n  </probes>"); };
  CHECK(errorOf(withProbe(R"(<umberger2010_metabolics name="u" colour="red"/>)")).find("arm.xml:") == 0);
  CHECK(errorOf(withProbe(R"(<umberger2010_metabolics name="u" colour="red"/>)")).find("colour") != std::string::npos);
  // an option of the other model
  CHECK(errorOf(withProbe(R"(<bhargava2004_metabolics name="b" aerobic_factor="1"/>)")).find("aerobic_factor") !=
        std::string::npos);
  const std::string unknown = errorOf(withProbe(R"(<umberger2010_metabolics name="u">
      <muscle name="biceps"/></umberger2010_metabolics>)"));
  CHECK(unknown.find("arm.xml:") == 0);
  CHECK(unknown.find("\"biceps\" is not a muscle") != std::string::npos);
  const std::string ratio = errorOf(withProbe(R"(<umberger2010_metabolics name="u">
      <muscle name="flexor" ratio_slow_twitch_fibers="1.5"/></umberger2010_metabolics>)"));
  CHECK(ratio.find("ratio_slow_twitch_fibers = 1.5; must be in [0, 1]") != std::string::npos);
  CHECK(errorOf(withProbe(R"(<umberger2010_metabolics name="u">
      <muscle name="flexor" muscle_mass="-1"/></umberger2010_metabolics>)")).find("must be > 0") != std::string::npos);
  CHECK(errorOf(withProbe(R"(<umberger2010_metabolics name="u"/><bhargava2004_metabolics name="u"/>)"))
            .find("already defined") != std::string::npos);
  CHECK(errorOf(withProbe(R"(<umberger2010_metabolics name="u" gain="abc"/>)")).find("is not a number") !=
        std::string::npos);
  CHECK(errorOf(withProbe(R"(<bhargava2004_metabolics name="b">
      <normalized_fiber_length_dependence_on_maintenance_rate x="0 1 1" y="0 1 2"/></bhargava2004_metabolics>)"))
            .find("strictly increasing") != std::string::npos);
}

TEST_CASE("metabolics: a run writes the probe columns (W)", "[metabolics]") {
  const Model model = parseModelXml(armModel(kArmProbes), "arm.xml");
  Scenario s;
  s.end_time = 0.05;
  s.output.rate = 100;
  s.default_excitation = Signal::constant(0.4);
  Simulation sim(model, s);
  const Trajectory t = sim.run();
  REQUIRE(t.complete);
  REQUIRE(t.numRows() == 6);
  auto at = [&](const std::string& name) {
    const int c = t.findColumn(name);
    REQUIRE(c >= 0);
    return static_cast<size_t>(c);
  };
  const size_t total = at("umb.total_rate"), basal = at("umb.basal_rate"), flexor = at("umb.flexor.rate"),
               extensor = at("umb.extensor.rate"), bha = at("bha.total_rate");
  CHECK(t.findColumn("bha.flexor.rate") < 0);  // report_total_metabolics_only (the default)
  for (size_t r = 0; r < t.numRows(); ++r) {
    CHECK(t.at(r, basal) == 0.0);
    CHECK(t.at(r, total) == Approx(t.at(r, flexor) + t.at(r, extensor)).epsilon(1e-14));
    CHECK(t.at(r, flexor) > 0);
    CHECK(t.at(r, bha) > 2 * 1.2 * 1.5);  // gain 2 x (basal 1.2 W/kg of the 1.5 kg body + the muscle)
  }
}

TEST_CASE("metabolics: probe columns are outputs named as OpenSim labels them in a .sto", "[metabolics]") {
  const Model model = parseModelXml(armModel(kArmProbes), "arm.xml");
  const std::vector<std::string> names =
      openSimColumnNames(model, {"umb.total_rate", "umb.basal_rate", "umb.flexor.rate", "bha.total_rate"});
  CHECK(names == std::vector<std::string>{"umb_TOTAL", "umb_BASAL", "umb_flexor", "bha_TOTAL"});
  CHECK_FALSE(isOpenSimState(model, "umb.total_rate"));
  CHECK_FALSE(isOpenSimState(model, "umb.flexor.rate"));
}

namespace {

// subject01_metabolics.osim with validation/reference/opensim46_metabolics_extra_probes.xml
// inserted into its ProbeSet, as generate_osim_metabolics.py does
std::string withExtraProbes(const test::ScratchDirectory& dir) {
  std::string text = test::readFile(test::sharedPath("models/opensim/Gait10dof18musc/subject01_metabolics.osim"));
  const std::string extra = test::readFile(test::repoPath("validation/reference/opensim46_metabolics_extra_probes.xml"));
  const size_t at = text.find("<objects>", text.find("<ProbeSet name=\"probeset\">")) + std::string("<objects>").size();
  text.insert(at, "\n" + extra);
  const std::string path = dir.file("subject01_metabolics_extra_probes.osim");
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("metabolics: the .osim ProbeSet's Umberger2010 probe is read strictly", "[metabolics][shared]") {
  MYO_REQUIRE_SHARED("models/opensim/Gait10dof18musc/subject01_metabolics.osim");
  const ModelData d = convertOsim(test::sharedPath("models/opensim/Gait10dof18musc/subject01_metabolics.osim"));
  REQUIRE(d.probes.size() == 1);
  const MetabolicsProbe& p = d.probes[0];
  CHECK(p.name == "metabolics");
  CHECK(p.kind == MetabolicsModelKind::Umberger2010);
  CHECK_FALSE(p.basal_rate_on);
  CHECK_FALSE(p.report_total_metabolics_only);
  CHECK(p.aerobic_factor == 1.5);
  REQUIRE(p.muscles.size() == 18);
  CHECK(p.muscles[0].muscle == "hamstrings_r");
  CHECK(p.muscles[0].ratio_slow_twitch_fibers == 0.48999999999999999);
  CHECK_FALSE(p.muscles[0].provided_muscle_mass.has_value());
  // the native model keeps them
  const Model model(d);
  std::string difference;
  CHECK(sameModel(d, parseModelXml(modelToXml(model), "again.xml").data(), &difference));
  CHECK(difference == "");
}

TEST_CASE("metabolics: the importer's rules for disabled probes, operations and other probe classes",
          "[metabolics][shared]") {
  MYO_REQUIRE_SHARED("models/opensim/Gait10dof18musc/subject01_metabolics.osim");
  test::ScratchDirectory dir("metabolics_import");
  const std::string original =
      test::readFile(test::sharedPath("models/opensim/Gait10dof18musc/subject01_metabolics.osim"));
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string text = original;
    const size_t at = text.find(from, text.find("<ProbeSet"));
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    const std::string path = dir.file("variant.osim");
    std::ofstream(path) << text;
    return path;
  };
  ConvertOptions lenient;
  lenient.lenient = true;
  {  // disabled: left out with a note
    ConversionReport report;
    const ModelData d = convertOsim(variant("<enabled>true</enabled>", "<enabled>false</enabled>"), {}, &report);
    CHECK(d.probes.empty());
    bool noted = false;
    for (const std::string& n : report.notes) noted = noted || n.find("disabled") != std::string::npos;
    CHECK(noted);
  }
  {  // integrate: unrepresentable (the rates are the outputs)
    const std::string path = variant("<probe_operation>value", "<probe_operation>integrate");
    REQUIRE_THROWS_WITH(convertOsim(path), Catch::Contains("probe_operation = \"integrate\" is not represented"));
    ConversionReport report;
    CHECK(convertOsim(path, lenient, &report).probes.empty());
    CHECK(report.warnings.size() == 1);
  }
  {  // another probe class
    const std::string path = variant("<Umberger2010MuscleMetabolicsProbe name=\"metabolics\">",
                                     "<JointInternalPowerProbe name=\"power\"/><Umberger2010MuscleMetabolicsProbe "
                                     "name=\"metabolics\">");
    REQUIRE_THROWS_WITH(convertOsim(path), Catch::Contains("probe class JointInternalPowerProbe is not represented"));
  }
  {  // a muscle the model does not have: file:line of its parameter element
    const std::string path = variant("MetabolicMuscleParameter name=\"soleus_r\"",
                                     "MetabolicMuscleParameter name=\"soleus_x\"");
    REQUIRE_THROWS_WITH(convertOsim(path), Catch::Contains("variant.osim:") && Catch::Contains("\"soleus_x\" is not a muscle"));
  }
  {  // an out-of-range ratio: the Model's check, with file:line
    const std::string path = variant("<ratio_slow_twitch_fibers>0.48999999999999999<",
                                     "<ratio_slow_twitch_fibers>1.2<");
    const ModelData d = convertOsim(path);
    REQUIRE_THROWS_WITH(Model(d), Catch::Contains("variant.osim:") &&
                                      Catch::Contains("ratio_slow_twitch_fibers = 1.2; must be in [0, 1]"));
  }
}

TEST_CASE("metabolics: probe rates agree with OpenSim 4.6 at sampled states of Gait10dof18musc",
          "[metabolics][shared]") {
  MYO_REQUIRE_SHARED("models/opensim/Gait10dof18musc/subject01_metabolics.osim");
  test::ScratchDirectory dir("metabolics");
  const Model model(convertOsim(withExtraProbes(dir)));
  REQUIRE(model.probes().size() == 4);
  const test::CsvTable ref = test::readCsv(test::repoPath("validation/reference/opensim46_metabolics_gait10dof18musc.csv"));
  REQUIRE(ref.rows.size() == 30);
  MusculoskeletalPlant plant(model);
  const PlantLayout& L = plant.layout();
  const Skeleton& sk = plant.skeleton();
  const MetabolicsOutputs metabolics(model);
  std::map<std::string, double> worst;  // per probe: largest |ours - OpenSim| / (|OpenSim| + 1 W)
  std::map<std::string, double> worst_abs;  // per probe: largest |ours - OpenSim|, W
  // the branches the samples reach (muscle-instants)
  int shortening = 0, lengthening = 0, long_fibers = 0, short_fibers = 0, excitation_above = 0,
      excitation_below = 0, minimum_heat = 0, negative_power = 0;
  for (const std::vector<std::string>& row : ref.rows) {
    auto value = [&](const std::string& column) {
      const int c = ref.column(column);
      REQUIRE(c >= 0);
      return std::stod(row[static_cast<size_t>(c)]);
    };
    VectorX y = VectorX::Zero(L.size());
    for (int c = 0; c < model.numCoordinates(); ++c) {
      const std::string& name = model.coordinateNames()[c];
      y[L.q_begin() + sk.coordinateQIndex(c)] = value(name + ".q");
      y[L.u_begin() + sk.coordinateUIndex(c)] = value(name + ".u");
    }
    VectorX excitation(L.num_muscles);
    for (int i = 0; i < L.num_muscles; ++i) {
      const std::string& name = model.muscles()[static_cast<size_t>(i)].name;
      y[L.a_begin() + i] = value(name + ".activation");
      excitation[i] = value(name + ".excitation");
    }
    for (int k = 0; k < L.num_elastic; ++k)
      y[L.lm_begin() + k] = value(model.muscles()[static_cast<size_t>(plant.elasticMuscles()[k])].name + ".fiber_length");
    plant.setHeldExcitations(excitation);
    plant.evaluate(0.0, y);
    const MuscleSetOutputs& o = plant.muscleOutputs();
    for (int i = 0; i < L.num_muscles; ++i) {
      (o.fiber_velocity[i] <= 0 ? shortening : lengthening)++;
      (o.norm_fiber_length[i] > 1 ? long_fibers : short_fibers)++;
      (excitation[i] > o.activation[i] ? excitation_above : excitation_below)++;
    }
    const std::vector<MetabolicsProbeValues> values = metabolics.calc(o, plant.excitations());
    for (size_t p = 0; p < values.size(); ++p)
      for (size_t k = 0; k < values[p].muscles.size(); ++k) {
        const MetabolicMuscleRate& r = values[p].muscles[k];
        const double mass = metabolics.muscleMass(p, k);
        if (r.activation_heat + r.maintenance_heat + r.shortening_heat < 1.0 * mass * (1 + 1e-12)) ++minimum_heat;
        if (r.activation_heat + r.maintenance_heat + r.shortening_heat + r.mechanical_work < 1e-9 * mass) ++negative_power;
      }
    std::vector<double> ours;
    metabolics.append(plant.muscleOutputs(), plant.excitations(), ours);
    const std::vector<std::string>& columns = metabolics.columns();
    REQUIRE(ours.size() == columns.size());
    for (size_t c = 0; c < columns.size(); ++c) {
      const double theirs = value(columns[c]);
      const double error = std::abs(ours[c] - theirs) / (std::abs(theirs) + 1.0);
      const std::string probe = columns[c].substr(0, columns[c].find('.'));
      worst[probe] = std::max(worst[probe], error);
      worst_abs[probe] = std::max(worst_abs[probe], std::abs(ours[c] - theirs));
      INFO(columns[c] << ": ours " << ours[c] << " W, OpenSim " << theirs << " W");
      // Both evaluate the same formulas on the same states; what differs is the muscle
      // state they read: our Millard fibre velocity (damped equilibrium solved to ~1e-12)
      // and path lengths and speeds (OpenSim's within round-off). 1e-6 relative, with 1 W
      // as the unit below which absolute error counts.
      CHECK(error < 1e-6);
    }
  }
  for (const auto& [probe, error] : worst)
    WARN(probe << ": largest |ours - OpenSim| / (|OpenSim| + 1 W) = " << error << ", largest |ours - OpenSim| = "
               << worst_abs[probe] << " W");
  WARN("muscle-instants: shortening " << shortening << ", lengthening " << lengthening << "; l~ > 1 " << long_fibers
       << ", <= 1 " << short_fibers << "; u > a " << excitation_above << ", u <= a " << excitation_below
       << "; heat below 1 W/kg " << minimum_heat << ", heat + work <= 0 " << negative_power);
  // both sides of every branch on v, l~ and u - a
  CHECK(shortening > 0);
  CHECK(lengthening > 0);
  CHECK(long_fibers > 0);
  CHECK(short_fibers > 0);
  CHECK(excitation_above > 0);
  CHECK(excitation_below > 0);
}
