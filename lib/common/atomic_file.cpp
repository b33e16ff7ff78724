#include "common/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <unistd.h>

#include "common/error.h"

namespace myospace {

AtomicOutputFile::AtomicOutputFile(std::string path)
    : m_path(std::move(path)),
      m_temp_path(m_path + ".tmp-" + std::to_string(static_cast<long>(::getpid()))) {
  m_file = std::fopen(m_temp_path.c_str(), "wb");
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

void writeFileAtomically(const std::string& path, const std::string& contents) {
  AtomicOutputFile file(path);
  file.write(contents);
  file.commit();
}

}  // namespace myospace
