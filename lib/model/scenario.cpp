#include "model/scenario.h"

#include <algorithm>
#include <cmath>

namespace myospace {

std::string checkIntegratorMethod(const IntegratorSettings& s) {
  if (s.method != "bdf" && s.method != "ros2")
    return "method = \"" + s.method + "\" is not an integration method; allowed: bdf, ros2";
  if (s.method == "ros2" && s.jacobian == "dense")
    return "jacobian = \"dense\" is CVODE's own difference quotient; method = \"ros2\" uses the structured "
           "Jacobian (jacobian = \"grouped\")";
  return std::string();
}

double Signal::calcValue(double t) const {
  switch (kind) {
    case Kind::Constant:
      return value;
    case Kind::Step:
      return t < time ? before : after;
    case Kind::Sine:
      return offset + amplitude * std::sin(2 * kPi * frequency * t + phase);
    case Kind::PiecewiseLinear:
    case Kind::Table: {
      MYO_DEMAND(!times.empty() && times.size() == values.size(), "signal without samples");
      if (t <= times.front()) return values.front();
      if (t >= times.back()) return values.back();
      // binary search for the segment [times[i], times[i+1]] holding t
      const auto upper = std::upper_bound(times.begin(), times.end(), t);
      const size_t i = static_cast<size_t>(upper - times.begin()) - 1;
      const double span = times[i + 1] - times[i];
      const double s = span > 0 ? (t - times[i]) / span : 1.0;
      return values[i] + s * (values[i + 1] - values[i]);
    }
  }
  return 0;
}

std::vector<double> Signal::breakpoints() const {
  switch (kind) {
    case Kind::Step:
      return {time};
    case Kind::PiecewiseLinear:
    case Kind::Table:
      return times;
    case Kind::Constant:
    case Kind::Sine:
      return {};
  }
  return {};
}

}  // namespace myospace
