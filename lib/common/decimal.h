#pragma once
/// @file decimal.h
/// The number syntax of every input format here: decimal, as in "-1.5e-3" (an optional
/// sign, digits with at most one point, at least one digit, an optional exponent). strtod
/// alone would also take hexadecimal ("0x1p3"), "inf", "nan" and "infinity", which the
/// formats do not allow.

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace myospace {

/// The largest magnitude any number of the input formats may have (SI units): 1e12. No
/// physical quantity of a musculoskeletal model or scenario comes near it (a contact
/// stiffness is ~1e8 N/m^2, a tendon's ~1e9 Pa), and below it products of a few inputs
/// stay far from overflow (1e12^3 = 1e36), so an absurd value such as 1e308 is refused
/// where it is read instead of turning into inf or NaN in a run.
constexpr double kMaxInputMagnitude = 1e12;

/// Whether [begin, end) is one decimal number in the syntax above.
inline bool isDecimalNumberText(const char* begin, const char* end) {
  const char* p = begin;
  auto digit = [&] { return p < end && std::isdigit(static_cast<unsigned char>(*p)); };
  if (p < end && (*p == '+' || *p == '-')) ++p;
  bool digits = false;
  while (digit()) ++p, digits = true;
  if (p < end && *p == '.') {
    ++p;
    while (digit()) ++p, digits = true;
  }
  if (!digits) return false;
  if (p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    if (p < end && (*p == '+' || *p == '-')) ++p;
    if (!digit()) return false;
    while (digit()) ++p;
  }
  return p == end;
}

/// Parses `text` whole as a finite decimal number. False for any other text, for a value
/// that overflows a double, and for hexadecimal, inf and nan.
inline bool parseDecimal(const std::string& text, double& value) {
  if (!isDecimalNumberText(text.data(), text.data() + text.size())) return false;
  errno = 0;
  char* stop = nullptr;
  value = std::strtod(text.c_str(), &stop);
  return stop == text.c_str() + text.size() && std::isfinite(value) && !(errno == ERANGE && std::fabs(value) > 1);
}

}  // namespace myospace
