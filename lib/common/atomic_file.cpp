#include "common/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include "common/error.h"

namespace myospace {

namespace {

// ---- temporaries of this process, removed on SIGINT, SIGTERM and SIGHUP ----
// The handler may only call async-signal-safe functions: it unlinks the names in a fixed
// table (filled and cleared outside the handler under a flag) and re-raises the signal
// with its default action, so the exit status still says "killed by signal N".
constexpr int kMaxLiveTemporaries = 64;
constexpr size_t kMaxTemporaryPath = 4096;
char g_live[kMaxLiveTemporaries][kMaxTemporaryPath];
volatile std::sig_atomic_t g_live_used[kMaxLiveTemporaries];

extern "C" void removeTemporariesAndReraise(int signal_number) {
  for (int i = 0; i < kMaxLiveTemporaries; ++i)
    if (g_live_used[i]) ::unlink(g_live[i]);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

void installSignalCleanup() {
  static const bool installed = [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      // a handler the embedding program set is kept: it owns its signals
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) std::signal(sig, removeTemporariesAndReraise);
    }
    return true;
  }();
  (void)installed;
}

int registerLive(const std::string& temp_path) {
  installSignalCleanup();
  if (temp_path.size() >= kMaxTemporaryPath) return -1;
  for (int i = 0; i < kMaxLiveTemporaries; ++i) {
    if (g_live_used[i]) continue;
    std::memcpy(g_live[i], temp_path.c_str(), temp_path.size() + 1);
    g_live_used[i] = 1;
    return i;
  }
  return -1;  // more than 64 open at once: these are left to the stale-temporary cleanup
}

void unregisterLive(int slot) {
  if (slot >= 0) g_live_used[slot] = 0;
}

std::string hostName() {
  char name[256] = {0};
  if (::gethostname(name, sizeof name - 1) != 0) return "host";
  std::string host(name);
  for (char& c : host)
    if (c == '/' || c == '-') c = '_';
  return host;
}

// A temporary of `path` left by a run of this host that was killed (SIGKILL, a power cut
// of the process): "<name>.tmp-<host>-<pid>-<n>" whose process no longer exists. Removed
// when the next writer of the same target starts. Temporaries of other hosts (a shared
// file system) and of live processes are never touched.
void removeStaleTemporaries(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".tmp-" + hostName() + "-";
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const size_t dash = rest.find('-');
    if (dash == std::string::npos || dash == 0) continue;
    char* stop = nullptr;
    const long pid = std::strtol(rest.c_str(), &stop, 10);
    if (stop != rest.c_str() + dash || pid <= 0 || pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    fs::remove(it->path(), ec);
  }
}

// Creates "<path>.tmp-<host>-<pid>-<n>" exclusively (O_EXCL), n counting up in the process, so
// two writers (two processes, or two files of one run aimed at one directory) never share
// a temporary; a name left by a killed run is skipped. Mode 0666 less the umask, as fopen.
// `readable`: opened for reading back too.
std::FILE* openUniqueTemporary(const std::string& path, std::string& temp_path, bool readable = false) {
  static std::atomic<unsigned long> counter{0};
  const std::string stem = path + ".tmp-" + hostName() + "-" + std::to_string(static_cast<long>(::getpid())) + "-";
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
  removeStaleTemporaries(m_path);
  m_file = openUniqueTemporary(m_path, m_temp_path);
  if (m_file == nullptr)
    throw InputError(m_path + ": cannot write output file: " + std::strerror(errno));
  m_signal_slot = registerLive(m_temp_path);
}

AtomicOutputFile::~AtomicOutputFile() {
  if (m_file != nullptr) std::fclose(m_file);
  if (!m_committed) std::remove(m_temp_path.c_str());
  unregisterLive(m_signal_slot);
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
  unregisterLive(m_signal_slot);
  m_signal_slot = -1;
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
