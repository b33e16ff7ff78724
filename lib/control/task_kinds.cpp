#include "control/task_kinds.h"

#include <mutex>
#include <sstream>

namespace myospace {

TaskAttributes::TaskAttributes(const std::string& task_name, const std::map<std::string, std::string>& values,
                               const SourceLocation& source)
    : m_name(task_name), m_values(values), m_source(source) {}

std::vector<std::string> TaskAttributes::names() const {
  std::vector<std::string> out;
  for (const auto& [name, value] : m_values) out.push_back(name);
  return out;
}

void TaskAttributes::fail(const std::string& message) const {
  throw InputError(m_source, "<task name=\"" + m_name + "\">", message);
}

std::string TaskAttributes::string(const std::string& attribute, const std::string& default_value) const {
  const auto it = m_values.find(attribute);
  return it == m_values.end() ? default_value : it->second;
}

std::string TaskAttributes::requireString(const std::string& attribute) const {
  const auto it = m_values.find(attribute);
  if (it == m_values.end() || it->second.empty()) fail(attribute + " is required");
  return it->second;
}

Vec3 TaskAttributes::vec3(const std::string& attribute, const Vec3& default_value) const {
  if (!has(attribute)) return default_value;
  const std::string text = string(attribute, "");
  std::istringstream in(text);
  Vec3 v;
  std::string rest;
  if (!(in >> v[0] >> v[1] >> v[2]) || (in >> rest) || !v.allFinite())
    fail(attribute + " = \"" + text + "\": give three finite numbers separated by spaces");
  return v;
}

std::vector<int> TaskAttributes::axes(const std::string& attribute, const std::string& default_text) const {
  const std::string text = string(attribute, default_text);
  std::istringstream in(text);
  std::vector<int> axes;
  for (std::string word; in >> word;) {
    const int axis = word == "x" ? 0 : word == "y" ? 1 : word == "z" ? 2 : -1;
    if (axis < 0) fail(attribute + " = \"" + text + "\": \"" + word + "\" is not an axis; allowed: x, y, z");
    for (int a : axes)
      if (a == axis) fail(attribute + " = \"" + text + "\": axis " + word + " given twice");
    axes.push_back(axis);
  }
  if (axes.empty()) fail(attribute + " is empty; give 1 to 3 of x, y, z");
  return axes;
}

namespace {

struct Registry {
  std::mutex mutex;
  std::vector<std::unique_ptr<TaskKind>> kinds;  // never removed: pointers stay valid
};

TaskKind stationKind() {
  TaskKind k;
  k.word = "station";
  k.attributes = {"station", "body", "point", "axes"};
  k.description = "a body point's position along 1-3 ground axes (m): a named station, or body + point";
  k.make = [](const TaskAttributes& a, const Skeleton& skeleton) -> std::shared_ptr<const Task> {
    const Model& model = skeleton.model();
    const std::string station = a.string("station", ""), body_name = a.string("body", "");
    if (station.empty() == body_name.empty()) a.fail("a station task names exactly one of station or body");
    if (!station.empty() && a.has("point")) a.fail("point goes with body, not station");
    const std::vector<int> axes = a.axes("axes", "x y z");
    if (!station.empty()) {
      const int s = model.findStationIndex(station);
      if (s < 0) a.fail("station = \"" + station + "\" is not a station of the model");
      return std::make_shared<StationTask>(a.taskName(), skeleton, model.findBodyIndex(model.stations()[s].body),
                                           model.stations()[s].location, axes);
    }
    const int body = model.findBodyIndex(body_name);
    if (body < 0) a.fail("body = \"" + body_name + "\" is not a body of the model");
    return std::make_shared<StationTask>(a.taskName(), skeleton, body, a.vec3("point", Vec3::Zero()), axes);
  };
  return k;
}

TaskKind orientationKind() {
  TaskKind k;
  k.word = "orientation";
  k.attributes = {"body"};
  k.description = "a body's orientation in ground (rotation vector, rad)";
  k.make = [](const TaskAttributes& a, const Skeleton& skeleton) -> std::shared_ptr<const Task> {
    const std::string body_name = a.requireString("body");
    const int body = skeleton.model().findBodyIndex(body_name);
    if (body <= 0) a.fail("body = \"" + body_name + "\" is not a moving body of the model");
    return std::make_shared<OrientationTask>(a.taskName(), skeleton, body);
  };
  return k;
}

TaskKind centerOfMassKind() {
  TaskKind k;
  k.word = "center_of_mass";
  k.attributes = {"axes"};
  k.description = "the whole-body centre of mass along 1-3 ground axes (m): balance";
  k.make = [](const TaskAttributes& a, const Skeleton&) -> std::shared_ptr<const Task> {
    return std::make_shared<CenterOfMassTask>(a.taskName(), a.axes("axes", "x y z"));
  };
  return k;
}

TaskKind coordinateKind() {
  TaskKind k;
  k.word = "coordinate";
  k.attributes = {"coordinate"};
  k.description = "one coordinate's value (rad or m)";
  k.make = [](const TaskAttributes& a, const Skeleton& skeleton) -> std::shared_ptr<const Task> {
    const std::string name = a.requireString("coordinate");
    const int c = skeleton.model().findCoordinateIndex(name);
    if (c < 0) a.fail("coordinate = \"" + name + "\" is not a coordinate of the model");
    return std::make_shared<CoordinateTask>(a.taskName(), skeleton, c);
  };
  return k;
}

Registry& registry() {
  static Registry* r = [] {
    auto* made = new Registry;  // never destroyed
    for (TaskKind (*builtin)() : {stationKind, orientationKind, centerOfMassKind, coordinateKind})
      made->kinds.push_back(std::make_unique<TaskKind>(builtin()));
    return made;
  }();
  return *r;
}

}  // namespace

void registerTaskKind(TaskKind kind) {
  if (kind.word.empty()) throw InputError("a task kind needs a word");
  if (!kind.make) throw InputError("task kind \"" + kind.word + "\" has no factory");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& k : r.kinds)
    if (k->word == kind.word) throw InputError("task kind \"" + kind.word + "\" is already registered");
  r.kinds.push_back(std::make_unique<TaskKind>(std::move(kind)));
}

const TaskKind* findTaskKind(const std::string& word) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& k : r.kinds)
    if (k->word == word) return k.get();
  return nullptr;
}

std::string taskKindList() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::string list;
  for (const auto& k : r.kinds) list += (list.empty() ? "" : ", ") + k->word;
  return list;
}

std::shared_ptr<const Task> makeTask(const std::string& word, const TaskAttributes& attributes,
                                     const Skeleton& skeleton) {
  const TaskKind* kind = findTaskKind(word);
  if (!kind) attributes.fail("kind = \"" + word + "\" is not a task kind; allowed: " + taskKindList());
  for (const std::string& attribute : attributes.names()) {
    bool known = false;
    for (const std::string& a : kind->attributes) known = known || a == attribute;
    if (!known) {
      std::string allowed;
      for (const std::string& a : kind->attributes) allowed += (allowed.empty() ? "" : ", ") + a;
      attributes.fail(attribute + " does not apply to a task of kind " + word + " (its attributes: " +
                      (allowed.empty() ? std::string("none") : allowed) + ")");
    }
  }
  return kind->make(attributes, skeleton);
}

}  // namespace myospace
