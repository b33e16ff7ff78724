#include "tools/model_loading.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "io/model_xml.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"

namespace myospace::tools {
Model loadModel(const std::vector<std::string>& files, const ConvertOptions& options,
                const SourceLocation& named_at) {
  ConversionReport report;
  try {
    Model model = loadModelFiles(files, options, &report);
    for (const std::string& w : report.warnings) std::fprintf(stderr, "myospace: warning: %s\n", w.c_str());
    return model;
  } catch (const InputError& e) {
    if (named_at.file.empty()) throw;
    // a model file that cannot be opened is the scenario's error: name its line too
    const std::string message = e.what();
    if (message.find("cannot open") != std::string::npos || message.find("cannot read model") != std::string::npos)
      throw InputError(named_at, "<model file=\"" + files.front() + "\">", message);
    throw;
  }
}

Model loadScenarioModel(const Scenario& scenario, bool ignore_wrapping) {
  std::vector<std::string> files{scenario.model_file};
  if (!scenario.model_muscle_file.empty()) files.push_back(scenario.model_muscle_file);
  ConvertOptions options;
  options.lenient = scenario.model_lenient;
  options.ignore_wrapping = ignore_wrapping || scenario.model_ignore_wrapping;
  return loadModel(files, options, scenario.model_source);
}

namespace {

// The default pose with --at coord=value settings applied.
VectorX poseWithSettings(const Model& model, const Skeleton& skeleton, const std::vector<std::string>& at) {
  VectorX q = skeleton.defaultQ();
  // --at coord=value pins other coordinates
  for (const std::string& setting : at) {
    const auto eq = setting.find('=');
    if (eq == std::string::npos)
      throw InputError("--at " + setting + ": expected coord=value");
    const std::string name = setting.substr(0, eq), text = setting.substr(eq + 1);
    const int index = model.findCoordinateIndex(name);
    if (index < 0) throw InputError("--at " + setting + ": the model has no coordinate \"" + name + "\"");
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(value))
      throw InputError("--at " + setting + ": \"" + text + "\" is not a finite number");
    const int qi = skeleton.coordinateQIndex(index);
    if (qi < 0) throw InputError("--at " + setting + ": \"" + name + "\" is not a scalar coordinate");
    const Coordinate& c = model.coordinate(index);
    if (value < c.range_min || value > c.range_max) {
      std::ostringstream range;
      range << "[" << c.range_min << ", " << c.range_max << "]";
      throw InputError("--at " + setting + ": " + text + " is outside the range " + range.str() + " of \"" + name +
                       "\" (" + c.source.prefix() + "<coordinate name=\"" + name + "\">)");
    }
    q[qi] = value;
  }
  return q;
}

const char* wrapStatusWord(WrapStatus status) {
  switch (status) {
    case WrapStatus::NoWrap: return "no contact";
    case WrapStatus::InsideRadius: return "an end point inside: no wrap";
    case WrapStatus::Wrapped: return "wraps";
    case WrapStatus::MandatoryWrap: return "wraps (the straight line cuts the surface)";
  }
  return "?";
}

}  // namespace

int writePathReport(const Model& model, const std::string& muscle_name, const std::vector<std::string>& at,
                    std::ostream& out) {
  const int muscle = model.findMuscleIndex(muscle_name);
  if (muscle < 0) throw InputError("--path " + muscle_name + ": the model has no muscle of that name");
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  skeleton.setState(poseWithSettings(model, skeleton, at), VectorX::Zero(skeleton.nu()));
  paths.updatePositions();
  const Muscle& m = model.muscles()[muscle];
  char line[256];
  out << "path of " << m.name << " (ground frame, m):\n";
  int active = 0;
  for (int k = 0; k < paths.getNumPathNodes(muscle); ++k) {
    const Vec3& p = paths.getPathNode(muscle, k);
    const int w = paths.getPathNodeWrap(muscle, k);
    std::string what;
    if (w >= 0) {
      const bool first = k + 1 < paths.getNumPathNodes(muscle) && paths.getPathNodeWrap(muscle, k + 1) == w;
      what = std::string(first ? "tangent point 1" : "tangent point 2") + " on " + m.path.wraps[w].wrap_object;
    } else {
      const PathPoint& point = m.path.points[paths.getActivePointIndex(muscle, active++)];
      what = (point.name.empty() ? std::string("point") : point.name) + " on " + point.body;
    }
    std::snprintf(line, sizeof line, "  %2d  %-44s % .6f % .6f % .6f\n", k, what.c_str(), p.x(), p.y(), p.z());
    out << line;
  }
  std::snprintf(line, sizeof line, "length %.9f m\n", paths.getLengths()[muscle]);
  out << line;
  for (size_t w = 0; w < m.path.wraps.size(); ++w) {
    const WrapGeometry& g = paths.getWrapGeometry(muscle, static_cast<int>(w));
    out << "  wrap " << m.path.wraps[w].wrap_object << ": " << wrapStatusWord(g.status);
    if (g.wraps()) {
      std::snprintf(line, sizeof line, ", arc %.6f m", g.arc_length);
      out << line;
    }
    out << "\n";
  }
  return 0;
}

int writeMomentArmTable(const Model& model, const std::string& coordinate_name,
                        const std::vector<std::string>& at, int points, const std::string& output) {
  const int coordinate = model.findCoordinateIndex(coordinate_name);
  if (coordinate < 0)
    throw InputError("--moment-arms " + coordinate_name + ": the model has no coordinate of that name");
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const VectorX q = poseWithSettings(model, skeleton, at);
  const Coordinate& c = model.coordinate(coordinate);
  const double step = c.motion == MotionType::Translational ? 1e-3 : kPi / 180;
  int n = points > 0 ? points
                     : std::max(11, static_cast<int>(std::floor((c.range_max - c.range_min) / step + 1e-9)) + 1);
  if (n < 2) n = 2;
  std::vector<double> values(n);
  for (int i = 0; i < n; ++i)
    values[i] = c.range_min + (c.range_max - c.range_min) * i / (n - 1);
  const MomentArmSweep sweep = calcMomentArmSweep(skeleton, paths, coordinate, q, values);

  std::ostringstream csv;
  csv.precision(10);
  csv << coordinate_name;
  for (int m : sweep.muscles) {
    const std::string& name = model.muscles()[m].name;
    csv << "," << name << ".length," << name << ".moment_arm";
  }
  csv << "\n";
  for (int i = 0; i < n; ++i) {
    csv << sweep.values[i];
    for (size_t k = 0; k < sweep.muscles.size(); ++k)
      csv << "," << sweep.lengths(i, k) << "," << sweep.moment_arms(i, k);
    csv << "\n";
  }
  if (output.empty() || output == "-")
    std::cout << csv.str();
  else
    writeFileAtomically(output, csv.str());
  if (sweep.muscles.empty())
    std::cerr << "myospace: note: no muscle crosses " << coordinate_name << "\n";
  return 0;
}

}  // namespace myospace::tools
