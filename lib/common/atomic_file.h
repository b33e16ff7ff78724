#pragma once
/// @file atomic_file.h
/// Output files that are either complete or absent: data goes to a temporary file next
/// to the target, which is renamed onto the target only by commit(). An AtomicOutputFile
/// destroyed without commit() (an exception, a failed run) removes its temporary file; so
/// does SIGINT, SIGTERM or SIGHUP (a handler installed on first use where the program has
/// none; it re-raises the signal). A temporary left by a process of this host that was
/// killed outright (SIGKILL) is removed by the next writer of the same target.

#include <cstdio>
#include <string>

namespace myospace {

class AtomicOutputFile {
 public:
  /// Removes stale temporaries of `path` (their process is gone), then opens a new
  /// temporary "<path>.tmp-<host>-<pid>-<n>" (a name no other writer holds) for writing.
  /// @throws InputError if it cannot be created.
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  /// The stdio stream to write to (valid until commit()).
  std::FILE* stream() { return m_file; }
  void write(const std::string& text);
  /// Flushes, closes and renames onto the target. @throws InputError on I/O failure.
  void commit();
  const std::string& path() const { return m_path; }
  /// The temporary written until commit().
  const std::string& temporaryPath() const { return m_temp_path; }

 private:
  std::string m_path, m_temp_path;
  std::FILE* m_file = nullptr;
  bool m_committed = false;
  int m_signal_slot = -1;  // in the table of temporaries removed on SIGINT/SIGTERM/SIGHUP
};

/// A scratch file for data too large for memory, on the file system of `near_path` (not
/// /tmp, which may be memory): created next to it and unlinked at once, so it has no name
/// and nothing is left even when the process is killed. The caller fcloses it.
/// @throws InputError if it cannot be created.
std::FILE* openScratchFile(const std::string& near_path);

/// Writes `contents` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace myospace
