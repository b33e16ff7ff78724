#include "common/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "common/error.h"

namespace myospace {

namespace {

// Creates "<path>.tmp-<pid>-<n>" exclusively (O_EXCL), n counting up in the process, so
// two writers (two processes, or two files of one run aimed at one directory) never share
// a temporary; a name left by a killed run is skipped. Mode 0666 less the umask, as fopen.
// `readable`: opened for reading back too.
std::FILE* openUniqueTemporary(const std::string& path, std::string& temp_path, bool readable = false) {
  static std::atomic<unsigned long> counter{0};
  const std::string stem = path + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-";
  constexpr int kMaxAttempts = 1000;  // only names left over by killed runs are skipped
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    temp_path = stem + std::to_string(counter++);
    const int fd = ::open(temp_path.c_str(), (readable ? O_RDWR : O_WRONLY) | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno == EEXIST) continue;
    if (fd < 0) break;
    std::FILE* file = ::fdopen(fd, readable ? "w+b" : "wb");
    if (file == nullptr) {
      const int error = errno;
      ::close(fd);
      std::remove(temp_path.c_str());
      errno = error;
    }
    return file;
  }
  return nullptr;
}

}  // namespace

AtomicOutputFile::AtomicOutputFile(std::string path) : m_path(std::move(path)) {
  m_file = openUniqueTemporary(m_path, m_temp_path);
  if (m_file == nullptr)
    throw InputError(m_path + ": cannot write output file: " + std::strerror(errno));
}

AtomicOutputFile::~AtomicOutputFile() {
  if (m_file != nullptr) std::fclose(m_file);
  if (!m_committed) std::remove(m_temp_path.c_str());
}

void AtomicOutputFile::write(const std::string& text) {
  MYO_DEMAND(m_file != nullptr, "write after commit");
  if (std::fwrite(text.data(), 1, text.size(), m_file) != text.size())
    throw InputError(m_path + ": write failed: " + std::strerror(errno));
}

void AtomicOutputFile::commit() {
  MYO_DEMAND(m_file != nullptr, "commit twice");
  const bool flushed = std::fflush(m_file) == 0 && !std::ferror(m_file);
  const bool closed = std::fclose(m_file) == 0;
  m_file = nullptr;
  if (!flushed || !closed) throw InputError(m_path + ": write failed: " + std::strerror(errno));
  if (std::rename(m_temp_path.c_str(), m_path.c_str()) != 0)
    throw InputError(m_path + ": cannot move output into place: " + std::strerror(errno));
  m_committed = true;
}

std::FILE* openScratchFile(const std::string& near_path) {
  std::string scratch_path;
  std::FILE* file = openUniqueTemporary(near_path + ".scratch", scratch_path, true);
  if (file == nullptr) throw InputError(near_path + ": cannot create a scratch file: " + std::strerror(errno));
  std::remove(scratch_path.c_str());
  return file;
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  AtomicOutputFile file(path);
  file.write(contents);
  file.commit();
}

}  // namespace myospace
