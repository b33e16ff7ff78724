#pragma once
// Test helpers: locating the repository and ../shared/, and named tolerances.
//
// Tests that read ../shared/ call MYO_REQUIRE_SHARED(relative path). Where it is absent
// (a user's machine) the test passes with a visible warning; under CI=true it fails.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>

namespace myospace::test {

inline std::string sourceRoot() { return MYOSPACE_SOURCE_ROOT; }

/// Absolute path of a file in the repository.
inline std::string repoPath(const std::string& relative) { return sourceRoot() + "/" + relative; }

/// Absolute path of a file under ../shared/ (next to the repository root).
inline std::string sharedPath(const std::string& relative) {
  return sourceRoot() + "/../shared/" + relative;
}

inline bool fileExists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

inline bool runningInCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace myospace::test

/// Skips the rest of the test (with a visible warning) when ../shared/<rel> is absent;
/// fails instead under CI=true. Defines nothing; use sharedPath() for the path.
#define MYO_REQUIRE_SHARED(rel)                                                          \
  do {                                                                                   \
    const std::string myo_shared_path_ = ::myospace::test::sharedPath(rel);              \
    if (!::myospace::test::fileExists(myo_shared_path_)) {                               \
      if (::myospace::test::runningInCi())                                               \
        FAIL("required shared data missing under CI=true: " << myo_shared_path_);        \
      WARN("SKIPPED: shared data not found: " << myo_shared_path_);                      \
      return;                                                                            \
    }                                                                                    \
  } while (0)
