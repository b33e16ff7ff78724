#include "view/view_page.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/error.h"
#include "view/viewer_assets.h"

namespace myospace {
namespace {

std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path + ": cannot open (the viewer inlines Debian's three.js: apt-get install libjs-three, "
                            "or set MYOSPACE_THREE_JS_DIR to a directory with three.min.js and examples/js/)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// inline script text must not close its <script> element early
std::string scriptSafe(std::string js) {
  for (size_t at = 0; (at = js.find("</script", at)) != std::string::npos; at += 2) js.replace(at, 2, "<\\/");
  return js;
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string page(const std::string& title, const std::string& data_script) {
  std::string out;
  out.reserve(1 << 20);
  out += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>";
  out += htmlEscape(title);
  out += "</title>\n<style>\n";
  out += viewerStyle();
  out += "</style>\n</head><body>\n";
  out += kViewerBodyHtml;
  out += "\n<script>\n";
  out += scriptSafe(loadThreeJs());
  out += "\n</script>\n<script>\n";
  out += data_script;
  out += "\n</script>\n<script>\n";
  out += scriptSafe(viewerScript());
  out += "\n</script>\n</body></html>\n";
  return out;
}

}  // namespace

const std::string& viewerScript() {
  static const std::string s = kViewerScript;
  return s;
}
const std::string& viewerStyle() {
  static const std::string s = kViewerStyle;
  return s;
}

std::string loadThreeJs() {
  std::string three = kThreeJsPath, orbit = kOrbitControlsPath;
  if (const char* dir = std::getenv("MYOSPACE_THREE_JS_DIR"); dir && *dir) {
    three = std::string(dir) + "/three.min.js";
    orbit = std::string(dir) + "/examples/js/controls/OrbitControls.js";
  }
  return readWhole(three) + "\n" + readWhole(orbit);
}

std::vector<std::string> choosePlotColumns(const Table& table, const std::vector<std::string>& requested) {
  std::vector<std::string> out;
  if (!requested.empty()) {
    for (const std::string& name : requested) {
      if (table.findColumn(name) >= 0) {
        out.push_back(name);
        continue;
      }
      // name the columns that share its first part, to help with a typo
      std::string hint;
      const std::string head = name.substr(0, name.find('.'));
      for (const std::string& c : table.columns)
        if (c.compare(0, head.size(), head) == 0 && hint.size() < 300) hint += (hint.empty() ? "" : ", ") + c;
      throw InputError(table.file + ": --plot column \"" + name + "\" is not a column of the trajectory" +
                       (hint.empty() ? std::string() : " (columns starting with \"" + head + "\": " + hint + ")"));
    }
    return out;
  }
  for (const std::string& c : table.columns)
    if (endsWith(c, ".error")) out.push_back(c);
  std::vector<std::pair<double, std::string>> peaks;
  for (size_t k = 0; k < table.columns.size(); ++k)
    if (endsWith(table.columns[k], ".activation")) {
      double peak = 0;
      for (double v : table.data[k]) peak = std::max(peak, v);
      peaks.push_back({-peak, table.columns[k]});
    }
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t k = 0; k < peaks.size() && k < 3; ++k) out.push_back(peaks[k].second);
  if (out.empty())
    for (const std::string& c : table.columns)
      if (endsWith(c, ".q") && out.size() < 3) out.push_back(c);
  return out;
}

std::string renderRecordedView(ViewScene& scene, const Table& table, const RecordedViewOptions& options) {
  const Model& model = scene.model();
  const int time_column = table.findColumn("time");
  if (time_column < 0) throw InputError(table.file + ": no \"time\" column (a myospace run trajectory has one)");
  if (table.numRows() == 0) throw InputError(table.file + ": no rows to view");
  const std::vector<double>& time = table.data[static_cast<size_t>(time_column)];
  // columns for the model
  std::vector<int> q_column(static_cast<size_t>(model.numCoordinates()), -1);
  for (int c = 0; c < model.numCoordinates(); ++c) q_column[static_cast<size_t>(c)] = table.findColumn(model.coordinateNames()[c] + ".q");
  int found = 0;
  for (int k : q_column) found += k >= 0;
  if (model.numCoordinates() > 0 && found == 0)
    throw InputError(table.file + ": no \"<coordinate>.q\" column of model \"" + model.name() + "\" (columns: " +
                     table.columns[std::min<size_t>(1, table.columns.size() - 1)] + ", ...): is it this model's trajectory?");
  std::vector<int> a_column;
  for (const Muscle& m : model.muscles()) a_column.push_back(table.findColumn(m.name + ".activation"));
  const std::vector<ViewTask>& tasks = scene.tasks();
  const char* axis_names[3] = {"x", "y", "z"};
  std::vector<std::array<int, 3>> target_column;
  for (const ViewTask& t : tasks) {
    std::array<int, 3> cols{-1, -1, -1};
    for (int a = 0; a < 3; ++a) cols[static_cast<size_t>(a)] = table.findColumn(t.name + ".target_" + axis_names[a]);
    target_column.push_back(cols);
  }
  std::vector<double> defaults;
  for (int c = 0; c < model.numCoordinates(); ++c) defaults.push_back(model.coordinate(c).default_value);

  // rows to draw: at most max_rate per second (the first and last always)
  std::vector<size_t> rows;
  const double min_gap = options.max_rate > 0 ? 1.0 / options.max_rate : 0.0;
  for (size_t r = 0; r < time.size(); ++r)
    if (rows.empty() || time[r] - time[rows.back()] >= min_gap * (1 - 1e-9) || r + 1 == time.size()) rows.push_back(r);

  std::string frames = "[";
  std::vector<double> values = defaults;
  for (size_t n = 0; n < rows.size(); ++n) {
    const size_t r = rows[n];
    for (size_t c = 0; c < values.size(); ++c) values[c] = q_column[c] >= 0 ? table.data[static_cast<size_t>(q_column[c])][r] : defaults[c];
    ViewInstant instant;
    instant.time = time[r];
    instant.q = scene.positionsFromCoordinates(values);
    for (int k : a_column) instant.activation.push_back(k >= 0 ? table.data[static_cast<size_t>(k)][r] : 0.0);
    for (size_t t = 0; t < tasks.size(); ++t) {
      const ViewTask& task = tasks[t];
      Vec3 target = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      if (task.axes.empty()) {  // not a point: nothing drawn (null)
        instant.targets.push_back(target);
        continue;
      }
      bool any = false;
      for (int a = 0; a < 3; ++a)
        if (target_column[t][static_cast<size_t>(a)] >= 0) {
          target[a] = table.data[static_cast<size_t>(target_column[t][static_cast<size_t>(a)])][r];
          any = true;
        }
      if (any && task.body >= 0) {
        const Vec3 at = scene.pointPosition(instant.q, task.body, task.point);
        for (int a = 0; a < 3; ++a)
          if (!std::isfinite(target[a])) target[a] = at[a];
      }
      if (any)
        for (int a = 0; a < 3; ++a)
          if (!std::isfinite(target[a])) target[a] = 0;
      instant.targets.push_back(target);
    }
    if (options.scenario)
      for (const ExternalForce& f : options.scenario->forces) {
        if (!(instant.time >= f.start && instant.time < f.end)) continue;
        ViewInstant::Force vf;
        vf.name = f.name;
        std::string body = f.body;
        vf.point = f.point;
        if (!f.station.empty()) {
          const int s = model.findStationIndex(f.station);
          if (s < 0) continue;
          body = model.stations()[static_cast<size_t>(s)].body;
          vf.point = model.stations()[static_cast<size_t>(s)].location;
        }
        vf.body = model.findBodyIndex(body);
        if (vf.body < 0) continue;
        vf.force = Vec3(f.fx.calcValue(instant.time), f.fy.calcValue(instant.time), f.fz.calcValue(instant.time));
        instant.forces.push_back(vf);
      }
    if (n) frames += ",\n";
    frames += scene.frameJson(instant);
  }
  frames += "]";

  const std::vector<std::string> plot = choosePlotColumns(table, options.plot_columns);
  std::string plots = "[";
  for (size_t p = 0; p < plot.size(); ++p) {
    const int k = table.findColumn(plot[p]);
    if (p) plots += ',';
    plots += "{\"name\":";
    appendJsonString(plots, plot[p]);
    plots += ",\"t\":[";
    for (size_t n = 0; n < rows.size(); ++n) {
      if (n) plots += ',';
      appendJsonNumber(plots, time[rows[n]], 5);
    }
    plots += "],\"v\":[";
    for (size_t n = 0; n < rows.size(); ++n) {
      if (n) plots += ',';
      const double v = table.data[static_cast<size_t>(k)][rows[n]];
      // 5 significant digits
      const double magnitude = std::abs(v) > 0 ? std::floor(std::log10(std::abs(v))) : 0;
      appendJsonNumber(plots, v, static_cast<int>(std::clamp(4 - magnitude, 0.0, 12.0)));
    }
    plots += "]}";
  }
  plots += "]";

  std::string data = "window.MYO_VIEW = {\"mode\":\"recorded\",\"title\":";
  appendJsonString(data, options.title);
  data += ",\n\"scene\":" + scene.sceneJson() + ",\n\"plots\":" + plots + ",\n\"frames\":" + frames + "};";
  return page(options.title, data);
}

std::string renderLiveView(const std::string& title) {
  std::string data = "window.MYO_VIEW = {\"mode\":\"live\",\"title\":";
  appendJsonString(data, title);
  data += "};";
  return page(title, data);
}

}  // namespace myospace
