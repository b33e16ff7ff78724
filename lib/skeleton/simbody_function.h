#pragma once
/// @file simbody_function.h
/// Private to lib/skeleton: the SimTK::Function of a coordinate coupler constraint around
/// a myospace::Function. Simbody asks it for the value and for partial derivatives of
/// order 1 and 2.

#include <Simbody.h>

#include "common/function.h"

namespace myospace {

/// Coupler constraint function of (x0, x1) = (q_independent, q_dependent):
/// c = q_dependent - f(q_independent), held at 0 (OpenSim CoordinateCouplerConstraint).
class SimbodyCouplerFunction : public SimTK::Function {
 public:
  explicit SimbodyCouplerFunction(Function function);

  SimTK::Real calcValue(const SimTK::Vector& x) const override;
  SimTK::Real calcDerivative(const SimTK::Array_<int>& derivative_components,
                             const SimTK::Vector& x) const override;
  int getArgumentSize() const override { return 2; }
  int getMaxDerivativeOrder() const override { return 2; }
  SimTK::Function* clone() const override { return new SimbodyCouplerFunction(*this); }

 private:
  Function m_function;
};

}  // namespace myospace
