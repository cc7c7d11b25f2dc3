#pragma once
// Continuous-time MIMO state-space models  x' = A x + B u,  y = C x + D u.

#include <vector>

#include <Eigen/Dense>

#include "lti/transfer_function.hpp"

namespace vmc {

struct StateSpace {
  Eigen::MatrixXd A, B, C, D;

  int states() const { return static_cast<int>(A.rows()); }
  int inputs() const { return static_cast<int>(B.cols()); }
  int outputs() const { return static_cast<int>(C.rows()); }

  /// Throws std::invalid_argument when the four matrices do not fit together.
  void validate() const;
  /// A static gain matrix (no states).
  static StateSpace gain(const Eigen::MatrixXd& D);
  /// Observable canonical realisation of a proper SISO transfer function.
  static StateSpace fromTransferFunction(const TransferFunction& tf);
  /// Observable canonical realisation of  y = sum_k (num_k / den) u_k  (shared denominator, proper).
  static StateSpace fromCommonDenominator(const std::vector<Polynomial>& nums, const Polynomial& den);

  /// Eigenvalues of A.
  std::vector<Complex> poles() const;
  /// Invariant zeros of a square system: finite generalized eigenvalues of the Rosenbrock pencil.
  std::vector<Complex> zeros() const;
  /// C (sI - A)^-1 B + D at one point, by a dense LU solve (see FrequencyResponse for grids).
  Eigen::MatrixXcd evaluate(Complex s) const;
};

/// y = second(first(u)).
StateSpace series(const StateSpace& first, const StateSpace& second);
/// y = a(u) + b(u).
StateSpace parallel(const StateSpace& a, const StateSpace& b);
/// Negative feedback: y = forward(u - back(y)).  Needs I + D_f D_b invertible.
StateSpace feedback(const StateSpace& forward, const StateSpace& back);
/// The inverse system u = G^-1 y; needs D square and invertible.
StateSpace inverse(const StateSpace& sys);
/// Inputs and outputs stacked: diag(a, b).
StateSpace append(const StateSpace& a, const StateSpace& b);

}  // namespace vmc
