#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace myospace {

std::string SourceLocation::prefix() const {
  if (file.empty() && line <= 0) return "";
  if (line <= 0) return file + ": ";
  return file + ":" + std::to_string(line) + ": ";
}

namespace {
// The leading "file:line: " of a message: the first ":<digits>: " after a non-empty
// file name on the first line. `detail` is the rest; false (nothing set) when absent.
bool splitLocationPrefix(const std::string& message, SourceLocation& where, std::string& detail) {
  const size_t line_end = std::min(message.find('\n'), message.size());
  for (size_t colon = message.find(':'); colon != std::string::npos && colon < line_end;
       colon = message.find(':', colon + 1)) {
    size_t k = colon + 1;
    while (k < line_end && message[k] >= '0' && message[k] <= '9') ++k;
    const size_t digits = k - colon - 1;
    if (colon == 0 || digits == 0 || digits > 9 || message.compare(k, 2, ": ") != 0) continue;
    const int line = std::atoi(message.substr(colon + 1, digits).c_str());
    if (line <= 0) continue;
    where.file = message.substr(0, colon);
    where.line = line;
    detail = message.substr(k + 2);
    return true;
  }
  return false;
}
}  // namespace

InputError::InputError(const std::string& message) : std::runtime_error(message) {
  if (!splitLocationPrefix(message, m_location, m_detail)) m_detail = message;
}

InputError::InputError(const SourceLocation& where, const std::string& element,
                       const std::string& message)
    : std::runtime_error(where.prefix() + (element.empty() ? "" : element + ": ") + message),
      m_location(where),
      m_detail((element.empty() ? "" : element + ": ") + message) {}

namespace detail {

void failDemand(const char* condition, const char* file, int line, const char* message) {
  std::fprintf(stderr, "myospace internal error: %s:%d: MYO_DEMAND(%s) failed: %s\n", file, line,
               condition, message);
  std::abort();
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace detail
}  // namespace myospace
