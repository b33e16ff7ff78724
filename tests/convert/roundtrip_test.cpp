// A converted model written as native XML and read back is the same model, and simulating
// it gives the same trajectory as simulating the converted model directly.

#include <catch2/catch.hpp>

#include <cmath>

#include "convert/convert.h"
#include "io/model_xml.h"
#include "model/model_compare.h"
#include "sim/simulation.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

Trajectory simulate(const Model& model) {
  Scenario s;
  s.end_time = 0.2;
  s.integrator.relative_tolerance = 1e-6;
  s.integrator.absolute_tolerance = 1e-6;
  s.output.rate = 100;
  s.default_excitation = Signal::constant(0.5);
  Simulation simulation(model, s);
  Trajectory t = simulation.run();
  REQUIRE(t.complete);
  return t;
}

void checkRoundTrip(const std::vector<std::string>& files, const ConvertOptions& options) {
  const Model converted = loadModelFiles(files, options);
  const std::string text = modelToXml(converted);
  const Model back = parseModelXml(text, "roundtrip.xml");
  std::string difference;
  const bool same = sameModel(converted.data(), back.data(), &difference);
  INFO("first difference: " << difference);
  REQUIRE(same);
  // same model, same numbers: the two simulations agree to the last bit
  const Trajectory a = simulate(converted), b = simulate(back);
  REQUIRE(a.columns == b.columns);
  REQUIRE(a.values.size() == b.values.size());
  double worst = 0;
  for (size_t i = 0; i < a.values.size(); ++i) worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
  CHECK(worst == 0.0);
}

}  // namespace

TEST_CASE("A converted OpenSim model round-trips through the native format and simulates identically",
          "[convert][roundtrip]") {
  MYO_REQUIRE_SHARED("models/opensim/Leg6Dof9Musc/leg6dof9musc.osim");
  checkRoundTrip({test::sharedPath("models/opensim/Leg6Dof9Musc/leg6dof9musc.osim")}, {});
}

TEST_CASE("A converted SIMM model round-trips through the native format and simulates identically",
          "[convert][roundtrip]") {
  MYO_REQUIRE_SHARED("models/simm/s26/s26.jnt");
  ConvertOptions lenient;
  lenient.lenient = true;  // s26 needs it (docs/convert-simm.md): what is left out is the same both ways
  checkRoundTrip({test::sharedPath("models/simm/s26/s26.jnt"), test::sharedPath("models/simm/s26/s26.msl")},
                 lenient);
}
