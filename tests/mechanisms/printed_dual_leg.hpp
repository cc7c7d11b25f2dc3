#pragma once
// The thesis's printed eq 3.15 (dual-leg force split), shared by the tests that compare with it.

#include <Eigen/Dense>

namespace vmc::testing {

/// Eq 3.15 with A..D of eq 3.9 and E = CB - AD of eq 3.16: leg forces = M [f_x; f_z; f_theta].
inline Eigen::Matrix<double, 6, 3> printedEq315(double A, double B, double C, double D) {
  const double E = C * B - A * D;
  Eigen::Matrix<double, 6, 3> m;
  m << C * B / E, D * B / E, -(B + D) / (2 * E),  //
      -C * A / E, -A * D / E, (C + A) / (2 * E),  //
      0, 0, 0.5,                                  //
      -A * D / E, -D * B / E, (B + D) / (2 * E),  //
      C * A / E, C * B / E, -(C + A) / (2 * E),   //
      0, 0, 0.5;
  return m;
}

}  // namespace vmc::testing
