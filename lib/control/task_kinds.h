#pragma once
/// @file task_kinds.h
/// The task kinds: the seam through which a scenario's `<task kind="...">` becomes a Task
/// (control/task.h). A kind is its word, the attributes it reads (beyond name, kind,
/// priority, kx and kv, which every task has), and a factory that builds the Task from them
/// on a model's skeleton, checking every value and name. station, orientation,
/// center_of_mass and coordinate are registered here; a new kind is one Task class plus one
/// registerTaskKind() call, made before the scenario is simulated (docs/architecture.md,
/// "Extension seams").

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/error.h"
#include "control/task.h"
#include "model/model.h"

namespace myospace {

/// A task element's own attributes as written, with where it stands, and readers that
/// report a bad value as "file:line: <task name="...">: attribute = ...: why".
class TaskAttributes {
 public:
  TaskAttributes(const std::string& task_name, const std::map<std::string, std::string>& values,
                 const SourceLocation& source);
  const std::string& taskName() const { return m_name; }
  const SourceLocation& source() const { return m_source; }
  bool has(const std::string& attribute) const { return m_values.count(attribute) > 0; }
  /// The attributes given, in alphabetical order.
  std::vector<std::string> names() const;
  std::string string(const std::string& attribute, const std::string& default_value) const;
  std::string requireString(const std::string& attribute) const;
  /// Three numbers separated by spaces.
  Vec3 vec3(const std::string& attribute, const Vec3& default_value) const;
  /// Ground axes "x y z" (1-3 distinct words of x, y, z, in order) as 0, 1, 2.
  std::vector<int> axes(const std::string& attribute, const std::string& default_text) const;
  /// An InputError at the task element.
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string m_name;
  std::map<std::string, std::string> m_values;
  SourceLocation m_source;
};

/// One task kind.
struct TaskKind {
  std::string word;                     ///< e.g. "station"
  std::vector<std::string> attributes;  ///< the attributes it reads; any other is an error
  std::string description;              ///< one line, for docs and messages
  /// Builds the task from its attributes: names (stations, bodies, coordinates) are
  /// checked against the model; a bad one throws InputError via TaskAttributes::fail.
  std::function<std::shared_ptr<const Task>(const TaskAttributes& attributes, const Skeleton& skeleton)> make;
};

/// Adds a kind. Thread-safe. @throws InputError if the word is empty or taken, or make is empty.
void registerTaskKind(TaskKind kind);
/// The kind of a word, or null.
const TaskKind* findTaskKind(const std::string& word);
/// "station, orientation, center_of_mass, coordinate, ...": for messages.
std::string taskKindList();

/// The Task of a scenario task element: its kind's factory, after checking that the kind
/// exists and that every attribute is one the kind reads. @throws InputError at the element.
std::shared_ptr<const Task> makeTask(const std::string& kind, const TaskAttributes& attributes,
                                     const Skeleton& skeleton);

}  // namespace myospace
