#include "io/output_format.h"

#include <mutex>

#include "common/error.h"
#include "io/opensim_names.h"

namespace myospace {
namespace {

struct Registry {
  std::mutex mutex;
  // formats are never removed, so pointers into the deque stay valid
  std::vector<std::unique_ptr<OutputFormat>> formats;
};

bool endsWith(const std::string& s, const std::string& suffix) {
  return !suffix.empty() && s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

OutputFormat csvFormat() {
  OutputFormat f;
  f.word = "csv";
  f.extension = ".csv";
  f.description = "comma-separated values: time, then our <element>.<quantity> columns";
  f.make_sink = [](const OutputTarget& t) { return std::make_unique<CsvTrajectoryWriter>(t.path); };
  return f;
}

// OpenSim storage. For a model's run: OpenSim 4 names, the states in the file and the other
// columns in <name>_outputs.sto beside it (OpenSimStoWriter); without a model (a trajectory
// held in memory), one file with our column names.
OutputFormat stoFormat() {
  OutputFormat f;
  f.word = "sto";
  f.extension = ".sto";
  f.description = "OpenSim storage with OpenSim 4 column names: the states in the file, the other columns in "
                  "<name>_outputs.sto beside it";
  f.files = [](const std::string& path) { return std::vector<std::string>{path, openSimOutputsPath(path)}; };
  f.make_sink = [](const OutputTarget& t) -> std::unique_ptr<TrajectorySink> {
    if (t.model) return std::make_unique<OpenSimStoWriter>(*t.model, t.path, openSimOutputsPath(t.path), t.name);
    return std::make_unique<StoTrajectoryWriter>(t.path, t.name);
  };
  return f;
}

Registry& registry() {
  static Registry* r = [] {
    auto* made = new Registry;  // never destroyed: formats may be used during static destruction
    made->formats.push_back(std::make_unique<OutputFormat>(csvFormat()));
    made->formats.push_back(std::make_unique<OutputFormat>(stoFormat()));
    return made;
  }();
  return *r;
}

}  // namespace

void registerOutputFormat(OutputFormat format) {
  bool word_ok = !format.word.empty();
  for (char c : format.word) word_ok = word_ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'));
  if (!word_ok) throw InputError("output format word \"" + format.word + "\": must be lower-case letters and digits");
  if (!format.make_sink) throw InputError("output format \"" + format.word + "\" has no sink factory");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& f : r.formats)
    if (f->word == format.word) throw InputError("output format \"" + format.word + "\" is already registered");
  r.formats.push_back(std::make_unique<OutputFormat>(std::move(format)));
}

const OutputFormat* findOutputFormat(const std::string& word) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& f : r.formats)
    if (f->word == word) return f.get();
  return nullptr;
}

const OutputFormat* outputFormatForFile(const std::string& path) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& f : r.formats)
    if (endsWith(path, f->extension)) return f.get();
  return nullptr;
}

std::vector<std::string> outputFormatWords() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> words;
  for (const auto& f : r.formats) words.push_back(f->word);
  return words;
}

std::string outputFormatList() {
  std::string list;
  for (const std::string& w : outputFormatWords()) list += (list.empty() ? "" : ", ") + w;
  return list;
}

std::vector<std::string> outputFilesOf(const OutputFormat& format, const std::string& path) {
  return format.files ? format.files(path) : std::vector<std::string>{path};
}

}  // namespace myospace
