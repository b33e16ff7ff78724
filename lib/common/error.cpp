#include "common/error.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace myospace {

std::string SourceLocation::prefix() const {
  if (file.empty() && line <= 0) return "";
  if (line <= 0) return file + ": ";
  return file + ":" + std::to_string(line) + ": ";
}

InputError::InputError(const SourceLocation& where, const std::string& element,
                       const std::string& message)
    : std::runtime_error(where.prefix() + (element.empty() ? "" : element + ": ") + message) {}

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
