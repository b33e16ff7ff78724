#include "common/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/error.h"

namespace myospace {

void requireReadableInputFile(const std::string& path, const char* what, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError(std::string("the ") + what + " path is empty");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    throw InputError(path + ": cannot open " + what + ": " + (ec ? ec.message() : std::string("no such file")));
  if (fs::is_directory(status)) throw InputError(path + ": cannot read " + what + ": it is a directory");
  if (!fs::is_regular_file(status))
    throw InputError(path + ": cannot read " + what + ": not a regular file (a FIFO, socket or device)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(path + ": " + what + " is " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(max_bytes) + " allowed");
}

std::string readInputFile(const std::string& path, const char* what, std::uintmax_t max_bytes) {
  requireReadableInputFile(path, what, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what + ": " + std::strerror(errno));
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read " + what + ": " + std::strerror(errno));
  return contents.str();
}

}  // namespace myospace
