// The Python module myospace (its compiled part, myospace._myospace): models (read or
// converted, inspected, moment arms), scenarios, runs and their trajectories as NumPy
// arrays. The pure-Python part (python/myospace/__init__.py) wraps these with path
// handling, warnings and pandas; docs/python.md is the user's guide.
//
// Errors: myospace::InputError becomes myospace.InputError (file, line, message);
// myospace::SimulationError, and a run that stops early, myospace.SimulationError with
// the rows up to the failure in its `trajectory`. Runs release the GIL; the progress
// callback (and a Ctrl-C check) take it back once per output row.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/error.h"
#include "convert/convert.h"
#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "io/trajectory.h"
#include "model/model.h"
#include "model/scenario.h"
#include "sim/simulation.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"

namespace py = pybind11;
using namespace myospace;

namespace {

// what writeModelXml (io/model_xml.cpp) puts before modelToXml(): the file's text
const std::string kXmlDeclaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

// ---------------------------------------------------------------------------------
// errors

py::object errorClass(const char* name) { return py::module_::import("myospace._errors").attr(name); }

[[noreturn]] void raisePython(const py::object& cls, const py::object& instance) {
  PyErr_SetObject(cls.ptr(), instance.ptr());
  throw py::error_already_set();
}

py::object inputErrorObject(const InputError& e) {
  const SourceLocation& where = e.location();
  return errorClass("InputError")(std::string(e.what()),
                                  where.file.empty() ? py::object(py::none()) : py::object(py::str(where.file)),
                                  where.line > 0 ? py::object(py::int_(where.line)) : py::object(py::none()),
                                  e.detail());
}

[[noreturn]] void raiseSimulationError(const std::string& message, Trajectory trajectory) {
  const py::object cls = errorClass("SimulationError");
  raisePython(cls, cls(message, py::cast(std::move(trajectory))));
}

// ---------------------------------------------------------------------------------
// arrays

// A read-only NumPy view of `data` kept alive by `owner` (the Python object holding it).
py::array readOnlyView(const double* data, std::vector<py::ssize_t> shape, py::handle owner) {
  std::vector<py::ssize_t> strides(shape.size(), sizeof(double));
  for (int i = static_cast<int>(shape.size()) - 2; i >= 0; --i) strides[i] = strides[i + 1] * shape[i + 1];
  py::array a(py::dtype::of<double>(), shape, strides, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array_t<double> vec3(const Vec3& v) {
  py::array_t<double> a(3);
  auto m = a.mutable_unchecked<1>();
  for (int i = 0; i < 3; ++i) m(i) = v[i];
  return a;
}

py::array_t<double> matrix(const MatrixX& x) {
  py::array_t<double> a({static_cast<py::ssize_t>(x.rows()), static_cast<py::ssize_t>(x.cols())});
  auto m = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < x.rows(); ++i)
    for (py::ssize_t j = 0; j < x.cols(); ++j) m(i, j) = x(i, j);
  return a;
}

// ---------------------------------------------------------------------------------
// model

// A model and what its conversion reported.
struct LoadedModel {
  Model model;
  std::vector<std::string> warnings, notes;
};

struct CoordinateInfo {
  Coordinate coordinate;
  std::string joint;
};

const char* motionWord(MotionType motion) {
  switch (motion) {
    case MotionType::Rotational: return "rotational";
    case MotionType::Translational: return "translational";
    case MotionType::Coupled: return "coupled";
  }
  return "?";
}

ConvertOptions convertOptions(bool lenient, bool ignore_wrapping) {
  ConvertOptions options;
  options.lenient = lenient;
  options.ignore_wrapping = ignore_wrapping;
  return options;
}

LoadedModel loadModel(const std::vector<std::string>& files, bool lenient, bool ignore_wrapping) {
  ConversionReport report;
  Model model = loadModelFiles(files, convertOptions(lenient, ignore_wrapping), &report);
  return LoadedModel{std::move(model), std::move(report.warnings), std::move(report.notes)};
}

// The model a scenario names, as the command line loads it (tools/model_loading.cpp): a
// model file that cannot be opened is the scenario's error, at the <model> line.
LoadedModel loadScenarioModel(const Scenario& scenario, bool ignore_wrapping) {
  std::vector<std::string> files{scenario.model_file};
  if (!scenario.model_muscle_file.empty()) files.push_back(scenario.model_muscle_file);
  try {
    return loadModel(files, scenario.model_lenient, ignore_wrapping || scenario.model_ignore_wrapping);
  } catch (const InputError& e) {
    const std::string message = e.what();
    if (!scenario.model_source.file.empty() &&
        (message.find("cannot open") != std::string::npos || message.find("cannot read model") != std::string::npos))
      throw InputError(scenario.model_source, "<model file=\"" + files.front() + "\">", message);
    throw;
  }
}

std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The default pose with `at` (coordinate -> value) applied, as `inspect --at`.
VectorX poseWithSettings(const Model& model, const Skeleton& skeleton, const std::map<std::string, double>& at) {
  VectorX q = skeleton.defaultQ();
  for (const auto& [name, value] : at) {
    const std::string setting = "at[\"" + name + "\"] = " + numberText(value);
    const int index = model.findCoordinateIndex(name);
    if (index < 0) throw InputError(setting + ": the model has no coordinate \"" + name + "\"");
    if (!std::isfinite(value)) throw InputError(setting + ": not a finite number");
    const int qi = skeleton.coordinateQIndex(index);
    if (qi < 0) throw InputError(setting + ": \"" + name + "\" is not a scalar coordinate");
    const Coordinate& c = model.coordinate(index);
    if (value < c.range_min || value > c.range_max)
      throw InputError(setting + ": outside the range [" + numberText(c.range_min) + ", " + numberText(c.range_max) +
                       "] of \"" + name + "\" (" + c.source.prefix() + "<coordinate name=\"" + name + "\">)");
    q[qi] = value;
  }
  return q;
}

struct MomentArms {
  std::string coordinate;
  std::vector<double> values;
  std::vector<std::string> muscles;
  MatrixX lengths, moment_arms;
};

// `inspect --moment-arms` (tools/model_loading.cpp writeMomentArmTable) without the CSV.
MomentArms momentArms(const Model& model, const std::string& coordinate_name, int points,
                      const std::map<std::string, double>& at) {
  const int coordinate = model.findCoordinateIndex(coordinate_name);
  if (coordinate < 0)
    throw InputError("moment_arms(\"" + coordinate_name + "\"): the model has no coordinate of that name");
  if (points < 0 || points == 1)
    throw InputError("moment_arms(\"" + coordinate_name + "\", points=" + std::to_string(points) +
                     "): points must be 0 (1 degree or 1 mm steps) or at least 2");
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const VectorX q = poseWithSettings(model, skeleton, at);
  const Coordinate& c = model.coordinate(coordinate);
  const double step = c.motion == MotionType::Translational ? 1e-3 : kPi / 180;
  const int n = points > 0 ? points
                           : std::max(11, static_cast<int>(std::floor((c.range_max - c.range_min) / step + 1e-9)) + 1);
  std::vector<double> values(n);
  for (int i = 0; i < n; ++i) values[i] = c.range_min + (c.range_max - c.range_min) * i / (n - 1);
  const MomentArmSweep sweep = calcMomentArmSweep(skeleton, paths, coordinate, q, values);
  MomentArms result;
  result.coordinate = coordinate_name;
  result.values = sweep.values;
  for (int m : sweep.muscles) result.muscles.push_back(model.muscles()[m].name);
  result.lengths = sweep.lengths;
  result.moment_arms = sweep.moment_arms;
  return result;
}

// ---------------------------------------------------------------------------------
// runs

py::dict statisticsDict(const RunStatistics& s) {
  py::dict d;
  d["steps"] = s.steps;
  d["rhs_evaluations"] = s.rhs_evaluations;
  d["jacobian_evaluations"] = s.jacobian_evaluations;
  d["jacobian_rhs_evaluations"] = s.jacobian_rhs_evaluations;
  d["newton_iterations"] = s.newton_iterations;
  d["newton_convergence_failures"] = s.newton_convergence_failures;
  d["error_test_failures"] = s.error_test_failures;
  d["restarts"] = s.restarts;
  d["wall_seconds"] = s.wall_seconds;
  d["simulated_seconds"] = s.simulated_seconds;
  d["skeleton_seconds"] = s.skeleton_seconds;
  d["paths_seconds"] = s.paths_seconds;
  d["muscles_seconds"] = s.muscles_seconds;
  d["jacobian_seconds"] = s.jacobian_seconds;
  d["output_seconds"] = s.output_seconds;
  d["posture_gradient_seconds"] = s.posture_gradient_seconds;
  d["operational_space_seconds"] = s.operational_space_seconds;
  d["activation_solve_seconds"] = s.activation_solve_seconds;
  d["excitation_seconds"] = s.excitation_seconds;
  d["summary"] = s.summary();
  d["profile"] = s.profile();
  return d;
}

// Runs with the GIL released. The rows go to a recorder, so a run that stops early (a
// numerical failure, a SimulationError, an exception from `progress`) keeps them.
Trajectory runSimulation(Simulation& simulation, const py::object& progress) {
  TrajectoryRecorder recorder;
  const bool has_progress = !progress.is_none();
  ProgressCallback callback = [&progress, has_progress](double t, double t_end, double wall) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C
    if (has_progress) progress(t, t_end, wall);
  };
  bool failed = false;
  std::string failure;
  {
    py::gil_scoped_release release;
    try {
      simulation.run(recorder, callback);
    } catch (const SimulationError& e) {
      failed = true;
      failure = e.what();
    }
  }
  Trajectory& trajectory = recorder.trajectory();
  if (failed) {
    trajectory.complete = false;
    trajectory.failure = failure;
  }
  if (!trajectory.complete) {
    const std::string message = trajectory.failure;  // before the trajectory moves
    raiseSimulationError(message, std::move(trajectory));
  }
  return std::move(trajectory);
}

// A simulation with the model it runs (the Python objects stay alive through keep_alive).
struct PySimulation {
  PySimulation(const Model& model, const Scenario& scenario) : simulation(model, scenario) {}
  Simulation simulation;
  bool ran = false;
};

}  // namespace

PYBIND11_MODULE(_myospace, m) {
  m.doc() = "myospace: muscle-driven simulation of human motion (compiled part; see the myospace package)";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const py::object instance = inputErrorObject(e);
      PyErr_SetObject(errorClass("InputError").ptr(), instance.ptr());
    } catch (const SimulationError& e) {
      const py::object cls = errorClass("SimulationError");
      const py::object instance = cls(std::string(e.what()), py::none());
      PyErr_SetObject(cls.ptr(), instance.ptr());
    }
  });

  py::class_<SourceLocation>(m, "SourceLocation")
      .def_property_readonly("file", [](const SourceLocation& s) { return s.file; })
      .def_property_readonly("line", [](const SourceLocation& s) { return s.line; })
      .def("__repr__", [](const SourceLocation& s) { return "<SourceLocation " + s.prefix() + ">"; });

  py::class_<Body>(m, "Body", "A rigid body (SI units, body frame).")
      .def_property_readonly("name", [](const Body& b) { return b.name; })
      .def_property_readonly("mass", [](const Body& b) { return b.mass; })
      .def_property_readonly("mass_center", [](const Body& b) { return vec3(b.mass_center); })
      .def_property_readonly("inertia_moments", [](const Body& b) { return vec3(b.inertia_moments); })
      .def_property_readonly("inertia_products", [](const Body& b) { return vec3(b.inertia_products); })
      .def_property_readonly("source", [](const Body& b) { return b.source; })
      .def("__repr__", [](const Body& b) { return "<Body " + b.name + " mass " + numberText(b.mass) + " kg>"; });

  py::class_<CoordinateInfo>(m, "Coordinate", "A generalized coordinate (rad or m).")
      .def_property_readonly("name", [](const CoordinateInfo& c) { return c.coordinate.name; })
      .def_property_readonly("joint", [](const CoordinateInfo& c) { return c.joint; })
      .def_property_readonly("motion", [](const CoordinateInfo& c) { return motionWord(c.coordinate.motion); })
      .def_property_readonly("default_value", [](const CoordinateInfo& c) { return c.coordinate.default_value; })
      .def_property_readonly("default_speed", [](const CoordinateInfo& c) { return c.coordinate.default_speed; })
      .def_property_readonly("range", [](const CoordinateInfo& c) {
        return std::make_pair(c.coordinate.range_min, c.coordinate.range_max);
      })
      .def_property_readonly("clamped", [](const CoordinateInfo& c) { return c.coordinate.clamped; })
      .def_property_readonly("locked", [](const CoordinateInfo& c) { return c.coordinate.locked; })
      .def_property_readonly("source", [](const CoordinateInfo& c) { return c.coordinate.source; })
      .def("__repr__", [](const CoordinateInfo& c) {
        return "<Coordinate " + c.coordinate.name + " (" + motionWord(c.coordinate.motion) + ") of joint " + c.joint +
               " range [" + numberText(c.coordinate.range_min) + ", " + numberText(c.coordinate.range_max) + "]>";
      });

  py::class_<Muscle>(m, "Muscle", "A muscle: parameters (SI units) and path.")
      .def_property_readonly("name", [](const Muscle& x) { return x.name; })
      .def_property_readonly("family", [](const Muscle& x) { return std::string(x.parameters.family.word()); })
      .def_property_readonly("tendon", [](const Muscle& x) {
        return x.parameters.tendon == TendonModel::Elastic ? "elastic" : "stiff";
      })
      .def_property_readonly("max_isometric_force", [](const Muscle& x) { return x.parameters.max_isometric_force; })
      .def_property_readonly("optimal_fiber_length", [](const Muscle& x) { return x.parameters.optimal_fiber_length; })
      .def_property_readonly("tendon_slack_length", [](const Muscle& x) { return x.parameters.tendon_slack_length; })
      .def_property_readonly("pennation_angle_at_optimal",
                             [](const Muscle& x) { return x.parameters.pennation_angle_at_optimal; })
      .def_property_readonly("applies_force", [](const Muscle& x) { return x.applies_force; })
      .def_property_readonly("path_bodies", [](const Muscle& x) {
        std::vector<std::string> bodies;
        for (const PathPoint& p : x.path.points) bodies.push_back(p.body);
        return bodies;
      }, "the body of each path point, origin first")
      .def_property_readonly("wraps", [](const Muscle& x) {
        std::vector<std::string> wraps;
        for (const PathWrap& w : x.path.wraps) wraps.push_back(w.wrap_object);
        return wraps;
      })
      .def_property_readonly("source", [](const Muscle& x) { return x.source; })
      .def("__repr__", [](const Muscle& x) {
        return "<Muscle " + x.name + " " + std::string(x.parameters.family.word()) + " F_iso " +
               numberText(x.parameters.max_isometric_force) + " N>";
      });

  py::class_<MomentArms>(m, "MomentArms",
                         "Muscle lengths and moment arms over a sweep of one coordinate "
                         "(`myospace inspect --moment-arms`).")
      .def_property_readonly("coordinate", [](const MomentArms& a) { return a.coordinate; })
      .def_property_readonly("values", [](const MomentArms& a) {
        return py::array_t<double>(static_cast<py::ssize_t>(a.values.size()), a.values.data());
      }, "the swept coordinate values (rad or m), shape (n,)")
      .def_property_readonly("muscles", [](const MomentArms& a) { return a.muscles; },
                             "the muscles crossing the coordinate, in model order")
      .def_property_readonly("lengths", [](const MomentArms& a) { return matrix(a.lengths); },
                             "m, shape (n, len(muscles))")
      .def_property_readonly("moment_arms", [](const MomentArms& a) { return matrix(a.moment_arms); },
                             "m (or 1 for a translational coordinate), -dl/dq, shape (n, len(muscles))")
      .def("__repr__", [](const MomentArms& a) {
        return "<MomentArms over " + a.coordinate + ": " + std::to_string(a.values.size()) + " values, " +
               std::to_string(a.muscles.size()) + " muscles>";
      });

  py::class_<LoadedModel>(m, "Model", "A validated, immutable model (myospace.load_model).")
      .def_property_readonly("name", [](const LoadedModel& x) { return x.model.name(); })
      .def_property_readonly("file", [](const LoadedModel& x) { return x.model.data().source.file; })
      .def_property_readonly("gravity", [](const LoadedModel& x) { return vec3(x.model.data().gravity); })
      .def_property_readonly("bodies", [](const LoadedModel& x) { return x.model.bodies(); },
                             "the bodies, not including ground")
      .def_property_readonly("coordinates", [](const LoadedModel& x) {
        std::vector<CoordinateInfo> list;
        for (const Joint& j : x.model.joints())
          for (const Coordinate& c : j.coordinates) list.push_back({c, j.name});
        return list;
      }, "every coordinate, joint by joint")
      .def_property_readonly("muscles", [](const LoadedModel& x) { return x.model.muscles(); })
      .def_property_readonly("body_names", [](const LoadedModel& x) {
        std::vector<std::string> names;
        for (const Body& b : x.model.bodies()) names.push_back(b.name);
        return names;
      })
      .def_property_readonly("joint_names", [](const LoadedModel& x) {
        std::vector<std::string> names;
        for (const Joint& j : x.model.joints()) names.push_back(j.name);
        return names;
      })
      .def_property_readonly("coordinate_names", [](const LoadedModel& x) { return x.model.coordinateNames(); })
      .def_property_readonly("muscle_names", [](const LoadedModel& x) {
        std::vector<std::string> names;
        for (const Muscle& mu : x.model.muscles()) names.push_back(mu.name);
        return names;
      })
      .def_property_readonly("station_names", [](const LoadedModel& x) {
        std::vector<std::string> names;
        for (const Station& s : x.model.stations()) names.push_back(s.name);
        return names;
      })
      .def_property_readonly("warnings", [](const LoadedModel& x) { return x.warnings; },
                             "what the conversion left out (lenient), \"file:line: <element>: why\"")
      .def_property_readonly("notes", [](const LoadedModel& x) { return x.notes; })
      .def("_moment_arms",
           [](const LoadedModel& x, const std::string& coordinate, int points,
              const std::map<std::string, double>& at) {
             py::gil_scoped_release release;
             return momentArms(x.model, coordinate, points, at);
           },
           py::arg("coordinate"), py::arg("points") = 0, py::arg("at") = std::map<std::string, double>{})
      .def("to_xml", [](const LoadedModel& x) { return kXmlDeclaration + modelToXml(x.model); },
           "the model as native XML text (docs/model-format.md), what writeModelXml writes")
      .def("__repr__", [](const LoadedModel& x) {
        const ModelData& d = x.model.data();
        return "<Model " + (d.name.empty() ? std::string("(unnamed)") : d.name) + " from " + d.source.file + ": " +
               std::to_string(d.bodies.size()) + " bodies, " + std::to_string(x.model.numCoordinates()) +
               " coordinates, " + std::to_string(d.muscles.size()) + " muscles>";
      });

  py::class_<Scenario>(m, "Scenario", "A scenario read from XML (myospace.load_scenario).")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("file", [](const Scenario& s) { return s.source.file; })
      .def_property_readonly("model_file", [](const Scenario& s) { return s.model_file; })
      .def_property_readonly("model_muscle_file", [](const Scenario& s) { return s.model_muscle_file; })
      .def_property_readonly("start_time", [](const Scenario& s) { return s.start_time; })
      .def_property_readonly("end_time", [](const Scenario& s) { return s.end_time; })
      .def_property_readonly("output_rate", [](const Scenario& s) { return s.output.rate; })
      .def_property_readonly("output_file", [](const Scenario& s) { return s.output.file; })
      .def("__repr__", [](const Scenario& s) {
        return "<Scenario " + s.name + " (" + s.source.file + "): " + numberText(s.start_time) + " to " +
               numberText(s.end_time) + " s, model " + s.model_file + ">";
      });

  py::class_<Trajectory>(m, "Trajectory", "A simulated trajectory: time and named columns (SI units).")
      .def_property_readonly("columns", [](const Trajectory& t) { return t.columns; },
                             "the column names, not including \"time\"")
      .def_property_readonly("header", [](const Trajectory& t) {
        std::vector<std::string> h{"time"};
        h.insert(h.end(), t.columns.begin(), t.columns.end());
        return h;
      }, "\"time\" then the column names: the CSV header")
      .def_property_readonly("times", [](py::object self) {
        const Trajectory& t = self.cast<const Trajectory&>();
        return readOnlyView(t.times.data(), {static_cast<py::ssize_t>(t.times.size())}, self);
      }, "s, shape (rows,), read-only")
      .def_property_readonly("values", [](py::object self) {
        const Trajectory& t = self.cast<const Trajectory&>();
        return readOnlyView(t.values.data(),
                            {static_cast<py::ssize_t>(t.times.size()), static_cast<py::ssize_t>(t.columns.size())},
                            self);
      }, "shape (rows, len(columns)), row-major, read-only")
      .def_property_readonly("complete", [](const Trajectory& t) { return t.complete; })
      .def_property_readonly("failure", [](const Trajectory& t) { return t.failure; })
      .def("__len__", [](const Trajectory& t) { return t.numRows(); })
      .def("write", [](const Trajectory& t, const std::string& path, const std::string& format,
                       const std::string& name) { writeTrajectory(t, path, format, name); },
           py::arg("path"), py::arg("format") = "csv", py::arg("name") = "",
           "Writes the trajectory atomically: csv as `myospace run` writes it, or sto with these "
           "column names (not the OpenSim names of `run --format sto`).");

  py::class_<PySimulation>(m, "Simulation", "A scenario set up on a model, ready to run.")
      .def(py::init([](const LoadedModel& model, const Scenario& scenario) {
             py::gil_scoped_release release;  // builds the plant
             return new PySimulation(model.model, scenario);
           }),
           py::arg("model"), py::arg("scenario"))
      .def("run",
           [](PySimulation& s, py::object progress) {
             if (s.ran)
               throw std::runtime_error("Simulation.run(): this simulation has run already; make a new Simulation");
             s.ran = true;
             return runSimulation(s.simulation, progress);
           },
           py::arg("progress") = py::none(),
           "Runs the scenario (the GIL released) and returns its Trajectory; raises SimulationError, "
           "with the rows up to the failure, when the run stops early.")
      .def_property_readonly("statistics", [](const PySimulation& s) { return statisticsDict(s.simulation.statistics()); },
                             "the integrator's counters of the run (a dict; \"summary\" is the CLI's line)");

  m.def("_load_model", &loadModel, py::arg("files"), py::arg("lenient") = false, py::arg("ignore_wrapping") = false,
        py::call_guard<py::gil_scoped_release>());
  m.def("_load_scenario", &readScenarioXml, py::arg("path"), py::call_guard<py::gil_scoped_release>());
  m.def("_scenario_model", &loadScenarioModel, py::arg("scenario"), py::arg("ignore_wrapping") = false,
        py::call_guard<py::gil_scoped_release>());
  m.def("_convert", [](const std::vector<std::string>& files, bool lenient, bool ignore_wrapping) {
    std::string xml;
    ConversionReport report;
    {
      py::gil_scoped_release release;
      const Model model = loadModelFiles(files, convertOptions(lenient, ignore_wrapping), &report);
      xml = kXmlDeclaration + modelToXml(model);
    }
    return py::make_tuple(xml, report.warnings, report.notes);
  }, py::arg("files"), py::arg("lenient") = false, py::arg("ignore_wrapping") = false);
  m.attr("model_xml_version") = kModelXmlVersion;
}
