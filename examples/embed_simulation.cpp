// Embedding myospace: load a model, build a scenario in code (no XML), run it, and read
// the trajectory and the integrator's counters from memory.
//
// Build: part of the myospace CMake project (target example_embed_simulation), or on its
//        own against an installed myospace (examples/CMakeLists.txt, docs/cpp-api.md).
// Run:   example_embed_simulation [MODEL.xml]   (default: data/models/planar_arm.xml)
//
// Only the public headers below are used; none of them exposes Simbody or SUNDIALS.

#include <cstdio>
#include <exception>
#include <string>

#include "io/model_xml.h"
#include "model/scenario.h"
#include "sim/simulation.h"

int main(int argc, char** argv) {
  const std::string model_path = argc > 1 ? argv[1] : MYOSPACE_SOURCE_ROOT "/data/models/planar_arm.xml";
  try {
    const myospace::Model model = myospace::readModelXml(model_path);

    // half a second: every muscle at a low tone, the elbow flexor stepping up at 0.1 s
    myospace::Scenario scenario;
    scenario.end_time = 0.5;
    scenario.integrator.relative_tolerance = 1e-6;
    scenario.output.rate = 100;
    scenario.default_excitation = myospace::Signal::constant(0.05);
    myospace::Signal step;
    step.kind = myospace::Signal::Kind::Step;
    step.time = 0.1;
    step.before = 0.05;
    step.after = 0.8;
    scenario.excitations["m3_elbow_flexor"] = step;
    scenario.initial_values["elbow"] = 1.0;  // rad

    myospace::Simulation simulation(model, scenario);
    const myospace::Trajectory trajectory = simulation.run();
    if (!trajectory.complete) {
      std::fprintf(stderr, "simulation failed: %s\n", trajectory.failure.c_str());
      return 1;
    }

    const auto elbow = trajectory.column("elbow.q");
    const auto force = trajectory.column("m3_elbow_flexor.tendon_force");
    std::printf("%zu rows, %zu columns\n", trajectory.numRows(), trajectory.columns.size() + 1);
    std::printf("elbow angle: %.4f rad at t = 0, %.4f rad at t = %.2f s\n", elbow.front(), elbow.back(),
                trajectory.times.back());
    std::printf("elbow flexor tendon force at the end: %.1f N\n", force.back());
    std::printf("integrator: %s\n", simulation.statistics().summary().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
