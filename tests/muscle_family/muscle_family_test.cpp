// A muscle family defined here, in test code, through the seam alone (muscle_family.h):
// no library file names it. If this file compiles and passes, one file suffices to add a
// family: its XML word and parameter element, its checks, its curves and its traits.
//
// The family, "test_linear", has closed forms simple enough to check by hand:
//   f_L(l~) = exp(-((l~ - 1) / w)^2)           f_PE(l~) = k_P (l~ - 1)^2 for l~ > 1, else 0
//   f_T(l~_T) = k_T (l~_T - 1) for l~_T > 1     f_V(v~) = 1 + s v~,   damping beta
// so the elastic-tendon fibre velocity solving a f_L f_V(v~) + beta v~ = f_T / cos(alpha) - f_PE
// is v~ = (f_T / cos(alpha) - f_PE - a f_L) / (a f_L s + beta).

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <tuple>

#include "io/model_xml.h"
#include "model/model_compare.h"
#include "muscle/contraction_dynamics.h"
#include "muscle/equilibrium.h"
#include "muscle/muscle_family.h"
#include "muscle/muscle_set.h"
#include "sim/simulation.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

const MuscleFamily kLinear("test_linear");

struct LinearParameters final : FamilyParameters {
  double width = 0.5;             // w
  double passive_stiffness = 4;   // k_P
  double tendon_stiffness = 35;   // k_T
  double fv_slope = 2;            // s
  double damping = 0.1;           // beta
  bool equals(const FamilyParameters& other) const override {
    const LinearParameters* o = dynamic_cast<const LinearParameters*>(&other);
    return o && o->width == width && o->passive_stiffness == passive_stiffness &&
           o->tendon_stiffness == tendon_stiffness && o->fv_slope == fv_slope && o->damping == damping;
  }
};

const LinearParameters& blockOf(const MuscleParameters& p) {
  static const LinearParameters kDefaults;
  const LinearParameters* b = familyParametersAs<LinearParameters>(p);
  return b ? *b : kDefaults;
}

class LinearCurves final : public MuscleCurves {
 public:
  explicit LinearCurves(const LinearParameters& p) : m_p(p) {}
  CurveValue activeForceLength(double l) const override {
    const double x = (l - 1) / m_p.width, g = std::exp(-x * x);
    return {g, -2 * x / m_p.width * g};
  }
  CurveValue passiveForceLength(double l) const override {
    if (l <= 1) return {0, 0};
    return {m_p.passive_stiffness * (l - 1) * (l - 1), 2 * m_p.passive_stiffness * (l - 1)};
  }
  CurveValue tendonForceLength(double l) const override {
    if (l <= 1) return {0, 0};
    return {m_p.tendon_stiffness * (l - 1), m_p.tendon_stiffness};
  }
  CurveValue forceVelocity(double v, double) const override { return {1 + m_p.fv_slope * v, m_p.fv_slope}; }
  DampedVelocity solveNormFiberVelocity(double a, double fal, double target) const override {
    const double v = (target - a * fal) / (a * fal * m_p.fv_slope + m_p.damping);
    return {v, 1 + m_p.fv_slope * v};
  }

 private:
  LinearParameters m_p;
};

class LinearFamily final : public MuscleFamilyDefinition {
 public:
  MuscleFamily family() const override { return kLinear; }
  std::string title() const override { return "Test linear"; }
  const char* parameterElement() const override { return "test_linear"; }
  std::vector<std::string> parameterAttributes() const override {
    return {"width", "passive_stiffness", "tendon_stiffness", "fv_slope", "damping"};
  }
  void readParameters(const ParameterSource& e, MuscleParameters& p) const override {
    auto block = std::make_shared<LinearParameters>(blockOf(p));
    if (e.has("width")) block->width = e.number("width");
    if (e.has("passive_stiffness")) block->passive_stiffness = e.number("passive_stiffness");
    if (e.has("tendon_stiffness")) block->tendon_stiffness = e.number("tendon_stiffness");
    if (e.has("fv_slope")) block->fv_slope = e.number("fv_slope");
    if (e.has("damping")) block->damping = e.number("damping");
    p.family_parameters = block;
  }
  void writeParameters(const MuscleParameters& p, ParameterSink& sink) const override {
    const LinearParameters* b = familyParametersAs<LinearParameters>(p);
    if (!b) return;  // defaults: no element
    sink.number("width", b->width);
    sink.number("passive_stiffness", b->passive_stiffness);
    sink.number("tendon_stiffness", b->tendon_stiffness);
    sink.number("fv_slope", b->fv_slope);
    sink.number("damping", b->damping);
  }
  void validate(const MuscleParameters& p, const ParameterReport& r) const override {
    if (!(p.family == kLinear)) return;
    const LinearParameters& b = blockOf(p);
    r.requirePositive("test_linear width", b.width);
    r.requirePositive("test_linear passive_stiffness", b.passive_stiffness);
    r.requirePositive("test_linear tendon_stiffness", b.tendon_stiffness);
    r.requirePositive("test_linear fv_slope", b.fv_slope);
    r.requirePositive("test_linear damping", b.damping);
  }
  bool invertsForceVelocity(const MuscleParameters&) const override { return false; }  // damped
  double fiberDamping(const MuscleParameters& p) const override { return blockOf(p).damping; }
  double minimumFiberLengthFloor(const MuscleParameters& p) const override { return 0.1 * p.optimal_fiber_length; }
  double tendonStrainAtOneNormForce(const MuscleParameters& p) const override { return 1 / blockOf(p).tendon_stiffness; }
  std::shared_ptr<const MuscleCurves> makeCurves(const MuscleParameters& p) const override {
    return std::make_shared<const LinearCurves>(blockOf(p));
  }
};

// registered once per process, by the first test that needs it
const MuscleFamilyDefinition& linearFamily() {
  static const MuscleFamilyDefinition& family = registerMuscleFamily(std::make_unique<LinearFamily>());
  return family;
}

// a block on a slider between two test_linear muscles (origins at x = -0.3 and 0.3 m, both
// inserted on the block): l = 0.3 + x and 0.3 - x, l_M^o 0.1 m, l_T^s 0.2 m
std::string sliderXml(const std::string& left_block) {
  return R"(<myospace_model version="1" name="linear_slider">
  <gravity value="0 0 0"/>
  <bodies><body name="block" mass="1" mass_center="0 0 0" inertia="0.01 0.01 0.01"/></bodies>
  <joints>
    <joint name="slide" kind="slider" parent="ground" child="block">
      <coordinate name="x" motion="translational" default_value="0" range="-0.1 0.1"/>
    </joint>
  </joints>
  <muscles>
    <muscle name="left" family="test_linear" max_isometric_force="500" optimal_fiber_length="0.1" tendon_slack_length="0.2">
      )" + left_block + R"(
      <path>
        <fixed_point body="ground" location="-0.3 0 0"/>
        <fixed_point body="block" location="0 0 0"/>
      </path>
    </muscle>
    <muscle name="right" family="test_linear" max_isometric_force="500" optimal_fiber_length="0.1" tendon_slack_length="0.2">
      <path>
        <fixed_point body="ground" location="0.3 0 0"/>
        <fixed_point body="block" location="0 0 0"/>
      </path>
    </muscle>
  </muscles>
</myospace_model>)";
}

const char* const kLeftBlock =
    R"(<test_linear width="0.6" passive_stiffness="3" tendon_stiffness="40" fv_slope="1.5" damping="0.05"/>)";

std::string rejection(const std::string& text) {
  try {
    parseModelXml(text, "linear.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

MuscleParameters linearMuscle() {
  MuscleParameters p;
  p.family = kLinear;
  p.max_isometric_force = 500;
  p.optimal_fiber_length = 0.1;
  p.tendon_slack_length = 0.2;
  p.pennation_angle_at_optimal = 0.2;
  auto block = std::make_shared<LinearParameters>();
  block->width = 0.6;
  block->tendon_stiffness = 40;
  p.family_parameters = block;
  return p;
}

}  // namespace

TEST_CASE("A family registered from test code is found by its word, after the built-in ones", "[muscle_family]") {
  const MuscleFamilyDefinition& family = linearFamily();
  CHECK(findMuscleFamily("test_linear") == &family);
  CHECK(&muscleFamilyDefinition(kLinear) == &family);
  CHECK(muscleFamilyWords() == "thelen2003, millard2012, degroote_fregly2016, schutte1993, test_linear");
  CHECK(findMuscleFamily("test_nonexistent") == nullptr);
  // the words compare as words, wherever the string lives
  const std::string word = "test_linear";
  CHECK(MuscleFamily(word.c_str()) == kLinear);
  CHECK(MuscleFamily::Thelen2003 != kLinear);
}

TEST_CASE("The new family's element is read, checked by the Model and written back", "[muscle_family]") {
  linearFamily();
  const Model model = parseModelXml(sliderXml(kLeftBlock), "linear.xml");
  const MuscleParameters& left = model.muscles()[0].parameters;
  const MuscleParameters& right = model.muscles()[1].parameters;
  CHECK(left.family == kLinear);
  const LinearParameters* b = familyParametersAs<LinearParameters>(left);
  REQUIRE(b != nullptr);
  CHECK(b->width == 0.6);
  CHECK(b->passive_stiffness == 3);
  CHECK(b->tendon_stiffness == 40);
  CHECK(b->fv_slope == 1.5);
  CHECK(b->damping == 0.05);
  CHECK(right.family_parameters == nullptr);  // no element: the family's defaults
  // written back: the left muscle's element, none for the right one; read again, the same model
  const std::string xml = modelToXml(model);
  CHECK_THAT(xml, Contains(R"(<test_linear width="0.6" passive_stiffness="3" tendon_stiffness="40" fv_slope="1.5" damping="0.05"/>)"));
  CHECK(xml.find("<test_linear") == xml.rfind("<test_linear"));
  const Model again = parseModelXml(xml, "again.xml");
  std::string difference;
  CHECK(sameModel(model.data(), again.data(), &difference));
  INFO(difference);
  // a different block is a difference
  const Model other = parseModelXml(sliderXml(R"(<test_linear width="0.7"/>)"), "other.xml");
  CHECK_FALSE(sameModel(model.data(), other.data(), &difference));
  CHECK(difference == R"(muscles[0] "left".family_parameters: "one block" vs "a different block")");
}

TEST_CASE("Bad values of the new family are refused with file, line, element and value", "[muscle_family]") {
  linearFamily();
  // the family's own check, reported by the Model at the muscle
  CHECK(rejection(sliderXml(R"(<test_linear tendon_stiffness="-1"/>)")) ==
        R"(linear.xml:10: <muscle name="left">: test_linear tendon_stiffness = -1; must be > 0)");
  // the reader's checks of the family's element
  CHECK(rejection(sliderXml(R"(<test_linear width="wide"/>)")) ==
        R"(linear.xml:11: <test_linear>: width = "wide" is not a number)");
  CHECK_THAT(rejection(sliderXml(R"(<test_linear stiffness="1"/>)")),
             Contains(R"(linear.xml:11: <test_linear>: unknown attribute "stiffness")"));
  // the family's element on a muscle of another family
  std::string thelen = sliderXml(R"(<test_linear width="0.6"/>)");
  thelen.replace(thelen.find(R"(family="test_linear")"), 20, R"(family="thelen2003")");
  CHECK(rejection(thelen) ==
        "linear.xml:11: <test_linear>: <test_linear> belongs to family test_linear, but this muscle has family = thelen2003");
  // the new word is listed among the allowed ones
  std::string unknown = sliderXml("");
  unknown.replace(unknown.find(R"(family="test_linear")"), 20, R"(family="test_other")");
  CHECK_THAT(rejection(unknown), Contains("allowed: thelen2003, millard2012, degroote_fregly2016, schutte1993, test_linear"));
}

TEST_CASE("The generic contraction runs the new family's curves and fibre-velocity law", "[muscle_family]") {
  linearFamily();
  const MuscleParameters p = linearMuscle();
  const Musculotendon m(p, "linear");
  CHECK(&m.getFamilyDefinition() == &linearFamily());
  CHECK(m.getFiberDamping() == 0.1);
  CHECK(m.getMaxFiberVelocity() == 10 * 0.1);  // the default normaliser v_max l_M^o
  const double a = 0.4, l = 0.31, l_dot = 0.05, l_m = 0.105;
  const ContractionInfo c = calcElasticTendonContraction(m, a, l, l_dot, l_m);
  // the closed forms of the file doc, at constant muscle width h = l_M^o sin(alpha_o)
  const double sin_alpha = 0.1 * std::sin(0.2) / l_m, cos_alpha = std::sqrt(1 - sin_alpha * sin_alpha);
  const double l_t = l - l_m * cos_alpha, lt_norm = l_t / 0.2, l_norm = l_m / 0.1;
  const double fl = std::exp(-std::pow((l_norm - 1) / 0.6, 2)), fpe = 4 * (l_norm - 1) * (l_norm - 1);
  const double ft = 40 * (lt_norm - 1);
  const double v = (ft / cos_alpha - fpe - a * fl) / (a * fl * 2 + 0.1);
  // tolerances: a few roundings of O(1) quantities, amplified at most by 1 / (a f_L s + beta) ~ 1.1
  CHECK(c.cos_pennation == Approx(cos_alpha).epsilon(1e-15));
  CHECK(c.active_force_length == Approx(fl).epsilon(1e-14));
  CHECK(c.passive_force_length == Approx(fpe).epsilon(1e-14));
  CHECK(c.tendon_force == Approx(500 * ft).epsilon(1e-13));
  CHECK(c.norm_fiber_velocity == Approx(v).epsilon(1e-13));
  CHECK(c.fiber_velocity == Approx(v * 1.0).epsilon(1e-13));
  CHECK(c.force_velocity == Approx(1 + 2 * v).epsilon(1e-13));
  CHECK(c.damping_force == Approx(500 * 0.1 * v).epsilon(1e-13));
  // the force balance that defines the velocity (paper Eq 7)
  CHECK(c.fiber_force_along_tendon == Approx(c.tendon_force).epsilon(1e-12));
}

TEST_CASE("The generic equilibrium and a MuscleSet take the new family as any other", "[muscle_family]") {
  linearFamily();
  const MuscleParameters p = linearMuscle();
  const Musculotendon m(p, "linear");
  const double a = 0.5, l = 0.3;
  const EquilibriumResult e = calcEquilibriumFiberLength(m, a, l);
  REQUIRE_FALSE(e.at_lower_bound);
  // static balance: F_iso (a f_L + f_PE) cos(alpha) = F_iso k_T (l_T / l_T^s - 1)
  const ContractionInfo c = calcElasticTendonContraction(m, a, l, 0.0, e.fiber_length);
  CHECK(c.norm_fiber_velocity == Approx(0).margin(1e-12));  // the root solve's tolerance, ~1e-15 m
  CHECK(c.tendon_force == Approx(e.tendon_force).epsilon(1e-12));
  // a MuscleSet with a built-in muscle beside it evaluates each through its own family
  MuscleParameters thelen;
  const MuscleSet set({p, thelen}, {"linear", "thelen"});
  CHECK(&set.getMuscle(0).getFamilyDefinition() == &linearFamily());
  CHECK(set.getMuscle(1).getFamily() == MuscleFamily::Thelen2003);
  CHECK(&set.getMuscle(0).getCurves() != &set.getMuscle(1).getCurves());
}

TEST_CASE("A whole simulation runs muscles of the new family", "[muscle_family][simulation]") {
  linearFamily();
  const Model model = parseModelXml(sliderXml(kLeftBlock), "linear.xml");
  Scenario s;
  s.end_time = 0.2;
  s.output.rate = 100;
  s.default_excitation = Signal::constant(0.3);
  Simulation simulation(model, s);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  REQUIRE(t.numRows() == 21u);
  // every row: each muscle's tendon force is its tendon curve at the path and fibre
  // lengths (unpennated, so l_T = l - l_M), the path l = 0.3 +- x of the slider
  const std::vector<double> x = t.column("x.q");
  for (const auto& [name, sign, k_t] : {std::tuple<const char*, double, double>{"left", 1.0, 40.0}, {"right", -1.0, 35.0}}) {
    const std::vector<double> l_m = t.column(std::string(name) + ".fiber_length");
    const std::vector<double> f_t = t.column(std::string(name) + ".tendon_force");
    for (size_t r = 0; r < t.numRows(); ++r) {
      INFO(name << " row " << r);
      const double strain = (0.3 + sign * x[r] - l_m[r]) / 0.2 - 1;
      // the same numbers through the same closed form: a few roundings (forces ~100 N)
      CHECK(f_t[r] == Approx(500 * k_t * std::max(strain, 0.0)).epsilon(1e-12).margin(1e-10));
      CHECK(std::isfinite(x[r]));
    }
  }
}
