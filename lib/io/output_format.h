#pragma once
/// @file output_format.h
/// The output formats: the seam through which a simulation's rows reach a file. Each
/// format is a word (the scenario's `<output format="...">`, `myospace run --format`), the
/// file extension that implies it, the files it writes, and a factory for its
/// TrajectorySink (io/trajectory.h), which the simulation streams rows into. csv and sto
/// are registered here; a new format is one sink class plus one registerOutputFormat() call,
/// made before the scenario is read (docs/architecture.md, "Extension seams").

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/trajectory.h"
#include "model/model.h"

namespace myospace {

/// What a format's sink is made for.
struct OutputTarget {
  std::string path;              ///< the file the user named (the first of OutputFormat::files)
  std::string name;              ///< the scenario's name, for file headers
  const Model* model = nullptr;  ///< the model simulated (names that depend on it), or null
};

/// One output format.
struct OutputFormat {
  std::string word;         ///< e.g. "csv": lower-case letters and digits
  std::string extension;    ///< e.g. ".csv": a file so named implies the format; may be empty
  std::string description;  ///< one line, for --help
  /// Every file the sink writes for a target path, the path itself first (the CLI refuses
  /// any of them that is one of the run's inputs). Empty function: just the path.
  std::function<std::vector<std::string>(const std::string& path)> files;
  /// The sink. May throw InputError (a file that cannot be created).
  std::function<std::unique_ptr<TrajectorySink>(const OutputTarget& target)> make_sink;
};

/// Adds a format. Thread-safe. @throws InputError if the word is empty, not [a-z0-9]+,
/// already registered, or make_sink is empty.
void registerOutputFormat(OutputFormat format);
/// The format of a word, or null.
const OutputFormat* findOutputFormat(const std::string& word);
/// The format whose extension ends `path`, or null.
const OutputFormat* outputFormatForFile(const std::string& path);
/// The registered words, in registration order (csv, sto first).
std::vector<std::string> outputFormatWords();
/// "csv, sto, ...": for messages.
std::string outputFormatList();
/// The files a format writes for `path` (OutputFormat::files, or just the path).
std::vector<std::string> outputFilesOf(const OutputFormat& format, const std::string& path);

}  // namespace myospace
