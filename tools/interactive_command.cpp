// myospace interactive SCENARIO [--port N]: runs the scenario paced to the wall clock and
// streams it to the viewer page it serves on 127.0.0.1 (docs/viewer.md); the page drags
// task targets, pushes bodies, pauses, resumes and resets. Ctrl-C stops it.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>

#include "common/error.h"
#include "io/scenario_xml.h"
#include "sim/simulation.h"
#include "tools/commands.h"
#include "tools/model_loading.h"
#include "view/json_message.h"
#include "view/view_page.h"
#include "view/view_scene.h"
#include "view/websocket.h"

namespace myospace::tools {
namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void onStopSignal(int) { g_stop = 1; }

struct InteractiveOptions {
  std::string scenario_path;
  int port = 8765;
  bool ignore_wrapping = false;
  std::vector<std::string> plot;
};

constexpr double kMaxPushForce = 1e4;     // N: more is no push a hand gives
constexpr double kMaxWindow = 10;         // s: longest push or goal move
constexpr double kFramePeriod = 0.02;     // s of simulated time per streamed frame (about)
constexpr double kMaxLag = 0.25;          // s: a run slower than real time stops catching up beyond this

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

class Session {
 public:
  Session(const Model& model, const Scenario& scenario, ViewScene& scene, const std::vector<std::string>& plot)
      : m_model(model), m_scenario(scenario), m_scene(scene), m_requested_plot(plot) {
    start();
  }

  void start() {
    m_sim = std::make_unique<Simulation>(m_model, m_scenario);
    m_sim->begin();
    const double period = m_sim->controlPeriod();
    m_frame = period > 0 ? std::max(1.0, std::round(kFramePeriod / period)) * period : kFramePeriod;
    m_steps = 0;
    m_pushes = 0;
    const std::vector<std::string>& columns = m_sim->columns();
    auto find = [&](const std::string& name) {
      for (size_t k = 0; k < columns.size(); ++k)
        if (columns[k] == name) return static_cast<int>(k);
      return -1;
    };
    m_activation.clear();
    for (const Muscle& m : m_model.muscles()) m_activation.push_back(find(m.name + ".activation"));
    m_target.clear();
    for (const ViewTask& t : m_scene.tasks())
      m_target.push_back({find(t.name + ".target_x"), find(t.name + ".target_y"), find(t.name + ".target_z")});
    m_plot.clear();
    m_plot_names.clear();
    if (!m_requested_plot.empty()) {
      for (const std::string& p : m_requested_plot) {
        const int k = find(p);
        if (k < 0) throw InputError("--plot column \"" + p + "\" is not an output of scenario \"" + m_scenario.name + "\"");
        m_plot.push_back(k);
        m_plot_names.push_back(p);
      }
    } else {
      int activations = 0;
      for (size_t k = 0; k < columns.size(); ++k)
        if (endsWith(columns[k], ".error") || (endsWith(columns[k], ".activation") && activations++ < 3)) {
          m_plot.push_back(static_cast<int>(k));
          m_plot_names.push_back(columns[k]);
        }
    }
  }

  double time() const { return m_sim->time(); }
  double framePeriod() const { return m_frame; }

  /// Advances one frame. @throws SimulationError.
  void step() {
    ++m_steps;
    m_sim->advanceTo(m_scenario.start_time + static_cast<double>(m_steps) * m_frame);
  }

  std::string sceneMessage(bool paused) const {
    std::string out = "{\"type\":\"scene\",\"scene\":" + m_scene.sceneJson() + ",\"plots\":[";
    for (size_t k = 0; k < m_plot_names.size(); ++k) {
      if (k) out += ',';
      appendJsonString(out, m_plot_names[k]);
    }
    out += std::string("],\"paused\":") + (paused ? "true" : "false") + "}";
    return out;
  }

  std::string frameMessage(double rtf, bool paused) {
    m_sim->currentRow(m_row);
    ViewInstant instant;
    instant.time = m_sim->time();
    instant.q = m_sim->currentPositions();
    for (int k : m_activation) instant.activation.push_back(k >= 0 ? m_row[static_cast<size_t>(k)] : 0.0);
    const std::vector<ViewTask>& tasks = m_scene.tasks();
    for (size_t t = 0; t < tasks.size(); ++t) {
      Vec3 target = Vec3::Constant(std::nan(""));
      bool any = false;
      for (int a = 0; a < 3; ++a)
        if (m_target[t][static_cast<size_t>(a)] >= 0) {
          target[a] = m_row[static_cast<size_t>(m_target[t][static_cast<size_t>(a)])];
          any = true;
        }
      if (any && tasks[t].body >= 0) {
        const Vec3 at = m_scene.pointPosition(instant.q, tasks[t].body, tasks[t].point);
        for (int a = 0; a < 3; ++a)
          if (!std::isfinite(target[a])) target[a] = at[a];
      }
      if (any)
        for (int a = 0; a < 3; ++a)
          if (!std::isfinite(target[a])) target[a] = 0;
      instant.targets.push_back(target);
    }
    for (const Simulation::AppliedForce& f : m_sim->currentForces()) {
      ViewInstant::Force v;
      v.body = f.body;
      v.point = f.point;
      v.force = f.force;
      v.name = f.name;
      instant.forces.push_back(v);
    }
    std::string out = "{\"type\":\"frame\",\"frame\":" + m_scene.frameJson(instant) + ",\"rtf\":";
    appendJsonNumber(out, rtf, 3);
    out += std::string(",\"paused\":") + (paused ? "true" : "false") + ",\"p\":[";
    for (size_t k = 0; k < m_plot.size(); ++k) {
      if (k) out += ',';
      const double v = m_row[static_cast<size_t>(m_plot[k])];
      appendJsonNumber(out, v, 6);
    }
    out += "]}";
    return out;
  }

  /// Applies a target or push message; what it did, for the page.
  /// @throws InputError for a bad message.
  std::string apply(const std::string& type, const JsonObject& m) {
    auto number = [&](const char* key, double fallback, bool required) {
      const auto it = m.find(key);
      if (it == m.end()) {
        if (required) throw InputError(std::string("\"") + type + "\" message: no \"" + key + "\"");
        return fallback;
      }
      if (it->second.kind != JsonValue::Kind::Number)
        throw InputError(std::string("\"") + type + "\" message: \"" + key + "\" must be a number");
      return it->second.number;
    };
    auto text = [&](const char* key) {
      const auto it = m.find(key);
      if (it == m.end() || it->second.kind != JsonValue::Kind::String)
        throw InputError(std::string("\"") + type + "\" message: \"" + key + "\" must be a string");
      return it->second.string;
    };
    auto vector3 = [&](const char* key, bool required) {
      const auto it = m.find(key);
      if (it == m.end()) {
        if (required) throw InputError(std::string("\"") + type + "\" message: no \"" + key + "\"");
        return Vec3(Vec3::Zero());
      }
      if (it->second.kind != JsonValue::Kind::NumberArray || it->second.numbers.size() != 3)
        throw InputError(std::string("\"") + type + "\" message: \"" + key + "\" must be an array of 3 numbers");
      return Vec3(it->second.numbers[0], it->second.numbers[1], it->second.numbers[2]);
    };
    if (type == "target") {
      const std::string task = text("task");
      const double duration = number("duration", 0.3, false);
      if (!(duration >= 0 && duration <= kMaxWindow))
        throw InputError("\"target\" message: duration = " + detail::formatNumber(duration) + " s; must be in [0, 10]");
      const std::vector<ViewTask>& tasks = m_scene.tasks();
      const auto t = std::find_if(tasks.begin(), tasks.end(), [&](const ViewTask& v) { return v.name == task; });
      if (t == tasks.end()) {
        std::string names;
        for (const ViewTask& v : tasks) names += (names.empty() ? "" : ", ") + v.name;
        throw InputError("\"target\" message: no task \"" + task + "\" in scenario \"" + m_scenario.name + "\" (tasks: " +
                         (names.empty() ? std::string("none") : names) + ")");
      }
      std::vector<double> value;
      if (!t->axes.empty() && m.find("value") == m.end()) {
        // a station or centre-of-mass task: x, y, z in ground, the task's axes taken
        const char* names[3] = {"x", "y", "z"};
        for (int axis : t->axes) value.push_back(number(names[axis], 0, true));
      } else {
        const auto it = m.find("value");
        if (it == m.end() || it->second.kind != JsonValue::Kind::NumberArray)
          throw InputError("\"target\" message: task \"" + task + "\" takes \"value\": an array of its coordinates");
        value = it->second.numbers;
      }
      m_sim->setTaskGoal(task, value, duration);
      return "";
    }
    if (type == "push") {
      const std::string body = text("body");
      const int b = m_model.findBodyIndex(body);
      if (b <= 0) throw InputError("\"push\" message: \"" + body + "\" is not a moving body of the model");
      const Vec3 force = vector3("force", true);
      const Vec3 point = vector3("point", false);
      const double duration = number("duration", 0.1, false);
      if (!(force.norm() <= kMaxPushForce))
        throw InputError("\"push\" message: |force| = " + detail::formatNumber(force.norm()) + " N; at most 1e4 N");
      if (!(point.norm() <= 10)) throw InputError("\"push\" message: point is more than 10 m from the body's origin");
      if (!(duration > 0 && duration <= kMaxWindow))
        throw InputError("\"push\" message: duration = " + detail::formatNumber(duration) + " s; must be in (0, 10]");
      ExternalForce f;
      f.name = "push " + std::to_string(++m_pushes);
      f.body = body;
      f.point = point;
      f.fx = Signal::constant(force[0]);
      f.fy = Signal::constant(force[1]);
      f.fz = Signal::constant(force[2]);
      f.start = m_sim->time();
      f.end = f.start + duration;
      m_sim->addExternalForce(f);
      return "pushing " + body + " for " + detail::formatNumber(duration) + " s";
    }
    throw InputError("unknown message type \"" + type + "\" (target, push, pause, resume, reset)");
  }

 private:
  const Model& m_model;
  const Scenario& m_scenario;
  ViewScene& m_scene;
  std::vector<std::string> m_requested_plot;
  std::unique_ptr<Simulation> m_sim;
  double m_frame = kFramePeriod;
  long m_steps = 0;
  int m_pushes = 0;
  std::vector<int> m_activation, m_plot;
  std::vector<std::string> m_plot_names;
  std::vector<std::array<int, 3>> m_target;
  std::vector<double> m_row;
};

std::string errorMessage(const std::string& text) {
  std::string out = "{\"type\":\"error\",\"message\":";
  appendJsonString(out, text);
  return out + "}";
}

std::string statusMessage(bool paused, const std::string& text) {
  std::string out = std::string("{\"type\":\"status\",\"paused\":") + (paused ? "true" : "false") + ",\"message\":";
  appendJsonString(out, text);
  return out + "}";
}

int runInteractive(const InteractiveOptions& o) {
  const Scenario scenario = readScenarioXml(o.scenario_path);
  const Model model = loadScenarioModel(scenario, o.ignore_wrapping);
  ViewScene scene(model, scenario.controller.tasks);
  Session session(model, scenario, scene, o.plot);
  const std::string page = renderLiveView(scenario.name + " - myospace interactive");
  std::unique_ptr<WebSocketServer> server;
  try {
    server = std::make_unique<WebSocketServer>(o.port, page);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("--port ") + std::to_string(o.port) + ": " + e.what());
  }
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: poll() returns at once
  struct sigaction old_int {}, old_term {};
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);
  g_stop = 0;

  std::printf("myospace interactive: http://127.0.0.1:%d/ (scenario %s; Ctrl-C stops)\n", server->port(),
              scenario.name.c_str());
  std::fflush(stdout);

  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  auto wall = [&] { return std::chrono::duration<double>(clock::now() - wall_start).count(); };
  bool paused = false;
  double wall_origin = wall(), sim_origin = session.time();
  std::deque<std::pair<double, double>> history;  // (wall, sim) of recent frames
  double rtf = 0;
  auto restartClock = [&] {
    wall_origin = wall();
    sim_origin = session.time();
    history.clear();
    rtf = 0;
  };
  auto broadcastFrame = [&] { server->broadcast(session.frameMessage(rtf, paused)); };

  while (!g_stop) {
    const double now = wall();
    const double due = sim_origin + (now - wall_origin);  // where the simulation should be
    if (!paused && session.time() + session.framePeriod() <= due + 1e-9) {
      try {
        session.step();
      } catch (const SimulationError& e) {
        paused = true;
        std::fprintf(stderr, "myospace: simulation failed: %s (paused; reset to start over)\n", e.what());
        server->broadcast(errorMessage(std::string("simulation failed: ") + e.what() + " (reset to start over)"));
        server->broadcast(statusMessage(true, "failed"));
      }
      const double after = wall();
      history.push_back({after, session.time()});
      while (history.size() > 2 && history.back().first - history.front().first > 1.0) history.pop_front();
      if (history.size() >= 2 && history.back().first > history.front().first)
        rtf = (history.back().second - history.front().second) / (history.back().first - history.front().first);
      if (session.time() < sim_origin + (after - wall_origin) - kMaxLag) {
        // slower than real time: go on from here rather than catch up in a burst
        wall_origin = after;
        sim_origin = session.time();
      }
      broadcastFrame();
    }
    const double wait = paused ? 0.05 : std::clamp(session.time() + session.framePeriod() - due, 0.0, 0.05);
    const std::vector<WebSocketServer::Message> messages = server->poll(static_cast<int>(std::lround(wait * 1000)));
    for (int client : server->takeNewClients()) {
      server->send(client, session.sceneMessage(paused));
      server->send(client, session.frameMessage(rtf, paused));
    }
    for (const WebSocketServer::Message& message : messages) {
      try {
        const JsonObject m = parseFlatJsonObject(message.text);
        const auto type_it = m.find("type");
        if (type_it == m.end() || type_it->second.kind != JsonValue::Kind::String)
          throw InputError("message: no \"type\" string (target, push, pause, resume, reset)");
        const std::string& type = type_it->second.string;
        if (type == "pause") {
          paused = true;
          server->broadcast(statusMessage(true, "paused"));
          broadcastFrame();
        } else if (type == "resume") {
          paused = false;
          restartClock();
          server->broadcast(statusMessage(false, "running"));
        } else if (type == "reset") {
          session.start();
          restartClock();
          server->broadcast(statusMessage(paused, "reset to t = " + detail::formatNumber(session.time()) + " s"));
          broadcastFrame();
        } else {
          const std::string said = session.apply(type, m);
          if (!said.empty()) server->send(message.client, statusMessage(paused, said));
        }
      } catch (const InputError& e) {
        std::fprintf(stderr, "myospace: refused a message from the page: %s\n", e.what());
        server->send(message.client, errorMessage(std::string("refused: ") + e.what()));
      }
    }
  }
  server->closeAll(200);
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  std::fprintf(stderr, "myospace: stopped at t = %.3f s\n", session.time());
  return 0;
}

}  // namespace

void registerInteractiveCommand(CLI::App& app, std::function<int()>& action) {
  auto options = std::make_shared<InteractiveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "interactive", "Run a scenario paced to the wall clock and stream it to a viewer page served on 127.0.0.1: "
                     "drag task targets, push bodies, pause, reset (docs/viewer.md). Ctrl-C stops.");
  cmd->add_option("scenario", options->scenario_path, "Scenario file (.xml)")->required();
  cmd->add_option("--port", options->port, "TCP port on 127.0.0.1 (default 8765; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--plot", options->plot, "Output columns to plot, comma separated (default: task errors, three activations)")
      ->delimiter(',');
  cmd->add_flag("--ignore-wrapping", options->ignore_wrapping, "Drop the model's wrap objects (straight paths)");
  cmd->callback([&action, options] { action = [options] { return runInteractive(*options); }; });
}

}  // namespace myospace::tools
