// Schutte1993Muscle (OpenSim 4.6: Schutte1993Muscle_Deprecated) as the Schutte1993 muscle
// family, against OpenSim 4.6 (validation/reference/generate_osim_schutte1993.py): at 360
// sampled states of Arnold2010's 90 Schutte muscles (musculotendon length and speed from
// OpenSim's paths, random activation, excitation and fibre length), the fibre velocity,
// tendon force and activation rate. The same equations in the same order of operations as
// OpenSim (muscle/schutte1993.h), so the tolerance is rounding: 1e-9 relative to
// max(|OpenSim|, scale), the scale 1 m/s, F_iso, 1/s; the spline, sqrt and asin calls
// differ from OpenSim's only in the last bits, which the quadratic root amplifies by at most
// ~1e3 near its branch point (measured worst: in the test output).

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <cmath>
#include <map>
#include <string>

#include "convert/osim_convert.h"
#include "io/model_xml.h"
#include "model/model.h"
#include "control/excitation_synthesis.h"
#include "muscle/contraction_dynamics.h"
#include "muscle/schutte1993.h"
#include "support/csv_table.h"
#include "model/model_compare.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

constexpr const char* kArnold = "models/opensim/Arnold2010/Arnold2010_pelvisFixed.osim";

double relativeError(double ours, double theirs, double scale) {
  return std::abs(ours - theirs) / std::max(std::abs(theirs), scale);
}

}  // namespace

TEST_CASE("Schutte1993's force-velocity law is what calcFiberVelocity inverts") {
  // F = A f_V(v~) + d v~ (schutte1993.h) for shortening and lengthening
  const double damping = 0.05, a = 0.7, f_l = 0.9;
  for (double v : {-0.9, -0.5, -0.1, -1e-3, 1e-3, 0.05, 0.3, 2.0}) {
    const double force = a * f_l * calcSchutte1993ForceVelocity(v).value + damping * v;
    CHECK(std::abs(calcSchutte1993NormFiberVelocity(damping, a, f_l, force) - v) < 1e-12);
  }
  CHECK(calcSchutte1993ForceVelocity(0.0).value == 1.0);
  CHECK(std::abs(calcSchutte1993ForceVelocity(-1.0).value) < 1e-15);
}

TEST_CASE("Schutte1993 muscles of Arnold2010 agree with OpenSim 4.6 (fibre velocity, tendon force, activation rate)") {
  MYO_REQUIRE_SHARED(kArnold);
  const ConvertOptions options;  // strict
  ConversionReport report;
  const ModelData data = convertOsim(test::sharedPath(kArnold), options, &report);
  for (const std::string& w : report.warnings) CHECK(w.find("Schutte") == std::string::npos);
  std::map<std::string, const Muscle*> muscles;
  int schutte = 0;
  for (const Muscle& m : data.muscles) {
    muscles[m.name] = &m;
    schutte += m.parameters.family == MuscleFamily::Schutte1993;
  }
  CHECK(schutte == 90);
  const test::CsvTable table = test::readCsv(test::repoPath("validation/reference/opensim46_schutte1993_arnold2010.csv"));
  REQUIRE(table.rows.size() == 360);
  const int c_name = table.column("muscle"), c_l = table.column("length"), c_ldot = table.column("lengthening_speed"),
            c_a = table.column("activation"), c_u = table.column("excitation"), c_lm = table.column("fiber_length"),
            c_v = table.column("fiber_velocity"), c_f = table.column("tendon_force"),
            c_adot = table.column("activation_rate");
  double worst_v = 0, worst_f = 0, worst_adot = 0;
  int taut = 0, shortening = 0, lengthening = 0;
  for (const std::vector<std::string>& row : table.rows) {
    INFO(row[c_name]);
    const Muscle* m = muscles.at(row[c_name]);
    REQUIRE(m->parameters.family == MuscleFamily::Schutte1993);
    const Musculotendon muscle(m->parameters, m->name);
    const double a = std::stod(row[c_a]), u = std::stod(row[c_u]);
    const ContractionInfo info = calcElasticTendonContraction(muscle, a, std::stod(row[c_l]), std::stod(row[c_ldot]),
                                                              std::stod(row[c_lm]));
    const double v = std::stod(row[c_v]), f = std::stod(row[c_f]), adot = std::stod(row[c_adot]);
    const double ev = relativeError(info.fiber_velocity, v, 1.0);
    const double ef = relativeError(info.tendon_force, f, m->parameters.max_isometric_force);
    const double ea = relativeError(muscle.getActivationDynamics().calcActivationRate(a, u), adot, 1.0);
    CHECK(ev < 1e-9);
    CHECK(ef < 1e-9);
    CHECK(ea < 1e-12);
    worst_v = std::max(worst_v, ev);
    worst_f = std::max(worst_f, ef);
    worst_adot = std::max(worst_adot, ea);
    taut += f > 0;
    shortening += v < 0;
    lengthening += v > 0;
  }
  // the samples reach both branches of the velocity law and slack and taut tendons
  CHECK(taut > 100);
  CHECK(shortening > 50);
  CHECK(lengthening > 50);
  WARN("Schutte1993 vs OpenSim 4.6, worst relative error: fibre velocity " << worst_v << ", tendon force "
                                                                           << worst_f << ", activation rate "
                                                                           << worst_adot);
}

TEST_CASE("Schutte1993 muscles round-trip through the native XML and bad values name the file and line") {
  MYO_REQUIRE_SHARED(kArnold);
  ConvertOptions options;
  options.lenient = true;
  const ModelData data = convertOsim(test::sharedPath(kArnold), options);
  const std::string text = modelDataToXml(data);
  CHECK(text.find("family=\"schutte1993\"") != std::string::npos);
  CHECK(text.find("<schutte1993 ") != std::string::npos);
  const ModelData read = parseModelDataXml(text, "arnold.xml");
  std::string difference;
  CHECK(sameModel(data, read, &difference));
  INFO(difference);
  // damping 0: calcFiberVelocity divides by it
  std::string bad = text;
  const std::string damping = "damping=\"0.05\"";
  const size_t at = bad.find(damping);
  REQUIRE(at != std::string::npos);
  bad.replace(at, damping.size(), "damping=\"0\"");
  REQUIRE_THROWS_WITH(parseModelXml(bad, "bad.xml"),
                      Contains("bad.xml:") && Contains("schutte1993 damping = 0"));
}

TEST_CASE("the Schutte1993 activation law: OpenSim's rates, and the controller's closed forms integrate it") {
  MuscleParameters p;
  p.family = MuscleFamily::Schutte1993;
  p.activation_law = ActivationLaw::Schutte1993;
  p.minimum_activation = 0;
  p.schutte.time_scale = 0.1;
  p.schutte.activation1 = 7.6;
  p.schutte.activation2 = 2.5;
  const ActivationDynamics dynamics(p);
  // computeActuation: (u - a)(activation1 u + activation2) / time_scale rising, (u - a) activation2 / time_scale falling
  CHECK(dynamics.calcActivationRate(0.2, 0.7) == (0.7 - 0.2) * (7.6 * 0.7 + 2.5) / 0.1);
  CHECK(dynamics.calcActivationRate(0.7, 0.2) == (0.2 - 0.7) * 2.5 / 0.1);
  // calcActivationAfter (exponential at constant u) against RK4 of the plant's rate
  const ActivationModel model = ActivationModel::of(p);
  for (const auto& [u, a0] : {std::pair<double, double>{0.9, 0.1}, {0.05, 0.8}, {0.5, 0.5}}) {
    const double period = 0.03;
    double a = a0;
    const int steps = 3000;
    const double h = period / steps;
    for (int k = 0; k < steps; ++k) {
      const double k1 = dynamics.calcActivationRate(a, u), k2 = dynamics.calcActivationRate(a + 0.5 * h * k1, u),
                   k3 = dynamics.calcActivationRate(a + 0.5 * h * k2, u), k4 = dynamics.calcActivationRate(a + h * k3, u);
      a += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    CHECK(std::abs(calcActivationAfter(model, u, a0, period) - a) < 1e-12);
    CHECK(std::abs(calcActivationRate(model, u, a0) - dynamics.calcActivationRate(a0, u)) <
          1e-12 * std::max(1.0, std::abs(dynamics.calcActivationRate(a0, u))));
    if (u != a0) {
      const ExcitationResult e = calcExcitation(model, a0, a, period);
      CHECK(std::abs(e.excitation - u) < 1e-9);
    }
  }
}

TEST_CASE("bad Schutte1993Muscle values in an .osim name the file, line, element and value") {
  MYO_REQUIRE_SHARED(kArnold);
  const std::string text = test::readFile(test::sharedPath(kArnold));
  ConvertOptions options;
  options.lenient = true;
  test::ScratchDirectory scratch("schutte");
  // addbrev_r's damping 0 (calcFiberVelocity divides by it): the muscle's line and the value
  {
    std::string bad = text;
    const size_t muscle = bad.find("<Schutte1993Muscle name=\"addbrev_r\">");
    REQUIRE(muscle != std::string::npos);
    const size_t damping = bad.find("<damping>", muscle);
    bad.replace(damping, bad.find("</damping>", damping) - damping, "<damping> 0 ");
    const std::string path = scratch.file("damping.osim");
    std::ofstream(path) << bad;
    const int line = 1 + static_cast<int>(std::count(bad.begin(), bad.begin() + static_cast<long>(muscle), '\n'));
    REQUIRE_THROWS_WITH(Model(convertOsim(path, options)),
                        Contains("damping.osim:" + std::to_string(line) + ": <muscle name=\"addbrev_r\">") &&
                            Contains("schutte1993 damping = 0; must be > 0"));
  }
  // a curve that is not a function
  {
    std::string bad = text;
    const size_t curve = bad.find("<NaturalCubicSpline", bad.find("<tendon_force_length_curve>"));
    bad.replace(curve, std::string("<NaturalCubicSpline").size(), "<Splinish");
    const size_t end = bad.find("</NaturalCubicSpline>", curve);
    bad.replace(end, std::string("</NaturalCubicSpline>").size(), "</Splinish>");
    const std::string path = scratch.file("curve.osim");
    std::ofstream(path) << bad;
    REQUIRE_THROWS_WITH(convertOsim(path, options), Contains("curve.osim:") && Contains("Splinish"));
  }
}
