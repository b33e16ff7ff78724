#pragma once
// Temporary files of tests: a unique directory under the system's temporary directory,
// removed with everything in it when the directory object goes away. Unique names (not
// fixed ones such as /tmp/myospace_test.osim) let two test runs share a machine, and the
// removal leaves nothing behind even when a check fails (Catch2 ends a failed test case
// normally, so destructors run; only a crash leaves the directory).

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace myospace::test {

class ScratchDirectory {
 public:
  /// A new directory <temp>/myospace_<stem>_XXXXXX (mkdtemp: unique, mode 0700).
  explicit ScratchDirectory(const std::string& stem = "test") {
    std::string pattern = (std::filesystem::temp_directory_path() / ("myospace_" + stem + "_XXXXXX")).string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    m_path = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;  // a destructor must not throw; a leftover is then visible in /tmp
    std::filesystem::remove_all(m_path, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  const std::string& path() const { return m_path; }
  /// path()/name.
  std::string file(const std::string& name) const { return m_path + "/" + name; }

 private:
  std::string m_path;
};

/// One scratch directory for the whole test program, created on first use and removed
/// when the program exits: for helpers that hand out paths rather than own them.
inline const ScratchDirectory& programScratchDirectory() {
  static const ScratchDirectory directory("test_program");
  return directory;
}

}  // namespace myospace::test
