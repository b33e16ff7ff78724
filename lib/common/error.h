#pragma once
/// @file error.h
/// The two error types of myospace and the programmer-error checks.
///
/// InputError is for anything a user can get wrong (model and scenario files, CLI
/// arguments, parameter values); its message names the file, line, element and bad
/// value. SimulationError is for numerical failure (an integrator flag, an equilibrium
/// solve that does not converge); its message names the time, the component and values.
/// Bugs are never thrown: MYO_ASSERT (debug builds) and MYO_DEMAND (always) abort.

#include <stdexcept>
#include <string>

namespace myospace {

/// Where a model or scenario element came from: file and 1-based line (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;

  /// "file:line: " (or "file: " when the line is unknown, "" when both are).
  std::string prefix() const;
};

/// Bad user input. what() is the full, user-facing message.
class InputError : public std::runtime_error {
 public:
  /// A message that may begin with a location, "file:line: " (SourceLocation::prefix());
  /// that prefix, when present, is what location() and detail() split off.
  explicit InputError(const std::string& message);
  /// Builds "file:line: <element name="x">: message".
  InputError(const SourceLocation& where, const std::string& element, const std::string& message);

  /// Where the bad input is: the file and 1-based line, when known (file empty and line 0
  /// when the message names none; the file alone when the line is unknown and the error
  /// was built from a SourceLocation).
  const SourceLocation& location() const { return m_location; }
  /// The message without the location prefix: "<element name="x">: what is wrong".
  const std::string& detail() const { return m_detail; }

 private:
  SourceLocation m_location;
  std::string m_detail;
};

/// Numerical failure during a computation on valid input.
class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& message) : std::runtime_error(message) {}
};

namespace detail {
[[noreturn]] void failDemand(const char* condition, const char* file, int line, const char* message);
/// Formats a double with enough digits to round-trip (%.17g trimmed).
std::string formatNumber(double value);
}  // namespace detail

}  // namespace myospace

/// Always-on check of a programmer invariant; aborts with condition, file and line.
#define MYO_DEMAND(cond, msg)                                               \
  do {                                                                      \
    if (!(cond)) ::myospace::detail::failDemand(#cond, __FILE__, __LINE__, msg); \
  } while (0)

#ifdef MYO_DEBUG_CHECKS
#define MYO_ASSERT(cond, msg) MYO_DEMAND(cond, msg)
#else
#define MYO_ASSERT(cond, msg) \
  do {                        \
  } while (0)
#endif
