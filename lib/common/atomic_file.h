#pragma once
/// @file atomic_file.h
/// Output files that are either complete or absent: data goes to a temporary file next
/// to the target, which is renamed onto the target only by commit(). An AtomicOutputFile
/// destroyed without commit() (an exception, a failed run) removes its temporary file.

#include <cstdio>
#include <string>

namespace myospace {

class AtomicOutputFile {
 public:
  /// Opens "<path>.tmp-<pid>" for writing. @throws InputError if it cannot be created.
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

 private:
  std::string m_path, m_temp_path;
  std::FILE* m_file = nullptr;
  bool m_committed = false;
};

/// Writes `contents` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace myospace
