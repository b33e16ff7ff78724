#pragma once
/// @file simbody_function.h
/// Private to lib/skeleton: SimTK::Function wrappers around myospace::Function, for
/// function-based mobilizers (custom joints) and coordinate coupler constraints.
/// Simbody asks these for the value and for partial derivatives of order 1 and 2.

#include <Simbody.h>

#include "model/function.h"

namespace myospace {

/// y = f(x) of one coordinate (argument size 1), or the constant f(0) (argument size 0),
/// for one spatial axis of a custom joint (OpenSim TransformAxis; a constant axis has no
/// coordinate and takes no argument, as Simbody's FunctionBased mobilizer requires).
class SimbodyAxisFunction : public SimTK::Function {
 public:
  /// @param argument_size 1 (y = f(q)) or 0 (y = f(0), constant).
  SimbodyAxisFunction(Function function, int argument_size);

  SimTK::Real calcValue(const SimTK::Vector& x) const override;
  SimTK::Real calcDerivative(const SimTK::Array_<int>& derivative_components,
                             const SimTK::Vector& x) const override;
  int getArgumentSize() const override { return m_argument_size; }
  int getMaxDerivativeOrder() const override { return 2; }
  SimTK::Function* clone() const override { return new SimbodyAxisFunction(*this); }

 private:
  Function m_function;
  int m_argument_size;
};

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
