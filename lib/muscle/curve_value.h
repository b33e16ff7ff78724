#pragma once
/// @file curve_value.h
/// The value of a one-dimensional constitutive curve together with its slope.

namespace myospace {

/// y(x) and dy/dx at one point of a curve. Units are those of the curve (the curves of
/// lib/muscle are dimensionless: normalised force over normalised length or velocity).
struct CurveValue {
  double value = 0.0;  ///< y(x)
  double slope = 0.0;  ///< dy/dx
};

}  // namespace myospace
