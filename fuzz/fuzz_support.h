#pragma once
/// @file fuzz_support.h
/// What the libFuzzer targets share: the input written to a private scratch file (for the
/// readers that take a path), and the rule of every target: bad input may only end in an
/// InputError. Any other exception escapes and libFuzzer reports it as a crash, as it
/// does signals, sanitizer findings and timeouts.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/error.h"

namespace myospace::fuzz {

/// The scratch files handed out so far, removed when the process exits (libFuzzer ends a
/// timed run with exit()); tools/fuzz.sh also runs each target in its own scratch $TMPDIR.
inline std::vector<std::string>& scratchFiles() {
  static std::vector<std::string> files;
  return files;
}

/// A scratch path of this process ending in `suffix` (".osim", ".jnt", ...), in
/// $TMPDIR or /tmp; call once per suffix and keep the result.
inline std::string scratchPath(const std::string& suffix) {
  const char* dir = std::getenv("TMPDIR");
  const std::string path = std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/myospace_fuzz_" +
                           std::to_string(getpid()) + suffix;
  if (scratchFiles().empty())
    std::atexit([] {
      for (const std::string& f : scratchFiles()) std::remove(f.c_str());
    });
  scratchFiles().push_back(path);
  return path;
}

/// Writes the input to `path` (replacing it).
inline void writeInput(const std::string& path, const uint8_t* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();  // the harness itself failed: not a finding
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

/// Runs `body`, accepting an InputError as the reader's answer to bad input.
template <class Body>
int acceptInputErrors(Body&& body) {
  try {
    body();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace myospace::fuzz
