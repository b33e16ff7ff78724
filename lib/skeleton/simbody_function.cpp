#include "skeleton/simbody_function.h"

#include <utility>

#include "common/error.h"

namespace myospace {

SimbodyCouplerFunction::SimbodyCouplerFunction(Function function)
    : m_function(std::move(function)) {}

SimTK::Real SimbodyCouplerFunction::calcValue(const SimTK::Vector& x) const {
  MYO_ASSERT(x.size() == 2, "argument size");
  return x[1] - m_function.calcValue(x[0]);
}

SimTK::Real SimbodyCouplerFunction::calcDerivative(
    const SimTK::Array_<int>& derivative_components, const SimTK::Vector& x) const {
  const int order = static_cast<int>(derivative_components.size());
  MYO_DEMAND(order >= 1 && order <= 2, "Simbody asked for a derivative order we do not provide");
  // dc/dq_dependent = 1, and all its higher and mixed derivatives vanish
  for (int component : derivative_components)
    if (component == 1) return order == 1 ? 1.0 : 0.0;
  const FunctionValue value = m_function.calcDerivatives(x[0]);
  return order == 1 ? -value.d1 : -value.d2;
}

}  // namespace myospace
