#include "lti/state_space.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "lti/eigenvalues.hpp"

namespace vmc {

using Eigen::MatrixXd;

void StateSpace::validate() const {
  const auto n = A.rows();
  if (A.cols() != n || B.rows() != n || C.cols() != n || D.rows() != C.rows() || D.cols() != B.cols())
    throw std::invalid_argument("StateSpace: matrix sizes do not fit (A " + std::to_string(A.rows()) + "x" +
                                std::to_string(A.cols()) + ", B " + std::to_string(B.rows()) + "x" +
                                std::to_string(B.cols()) + ", C " + std::to_string(C.rows()) + "x" +
                                std::to_string(C.cols()) + ", D " + std::to_string(D.rows()) + "x" +
                                std::to_string(D.cols()) + ")");
}

StateSpace StateSpace::gain(const MatrixXd& D) {
  return {MatrixXd(0, 0), MatrixXd(0, D.cols()), MatrixXd(D.rows(), 0), D};
}

StateSpace StateSpace::fromTransferFunction(const TransferFunction& tf) {
  return fromCommonDenominator({tf.num()}, tf.den());
}

StateSpace StateSpace::fromCommonDenominator(const std::vector<Polynomial>& nums, const Polynomial& den) {
  const int n = den.degree();
  const int m = static_cast<int>(nums.size());
  if (n < 0) throw std::invalid_argument("StateSpace: zero denominator");
  for (const Polynomial& num : nums)
    if (num.degree() > n) throw std::invalid_argument("StateSpace: improper transfer function has no realisation");
  const double lead = den.leading();
  StateSpace sys{MatrixXd::Zero(n, n), MatrixXd::Zero(n, m), MatrixXd::Zero(1, n), MatrixXd::Zero(1, m)};
  // Observable canonical form: x_{i}' = -a_i x_{n-1} + x_{i-1} + (b_i - a_i d) u, y = x_{n-1} + d u,
  // with a_i, b_i the coefficients of s^i after scaling the denominator to be monic.
  for (int i = 0; i < n; ++i) {
    sys.A(i, n - 1) = -den[i] / lead;
    if (i > 0) sys.A(i, i - 1) = 1.0;
  }
  if (n > 0) sys.C(0, n - 1) = 1.0;
  for (int k = 0; k < m; ++k) {
    const double d = nums[k][n] / lead;
    sys.D(0, k) = d;
    for (int i = 0; i < n; ++i) sys.B(i, k) = nums[k][i] / lead - den[i] / lead * d;
  }
  return sys;
}

std::vector<Complex> StateSpace::poles() const {
  return accurateEigenvalues(A);
}

std::vector<Complex> StateSpace::zeros() const {
  if (inputs() != outputs()) throw std::invalid_argument("StateSpace::zeros: only square systems are supported");
  const int n = states(), m = inputs();
  if (n == 0) return {};
  MatrixXd pencil_a(n + m, n + m), pencil_b = MatrixXd::Zero(n + m, n + m);
  pencil_a << A, B, C, D;
  pencil_b.topLeftCorner(n, n).setIdentity();
  const GeneralizedEigenvalues pencil = generalizedEigenvalues(pencil_a, pencil_b);
  const Eigen::VectorXcd& alphas = pencil.alphas;
  const Eigen::VectorXd& betas = pencil.betas;
  std::vector<Complex> result;
  const double scale = std::max(1.0, pencil_a.norm());
  for (int i = 0; i < alphas.size(); ++i)
    if (std::abs(betas[i]) > 1e-10 * std::abs(alphas[i]) && std::abs(betas[i]) > 1e-14 * scale)
      result.push_back(alphas[i] / betas[i]);
  return result;
}

Eigen::MatrixXcd StateSpace::evaluate(Complex s) const {
  const Eigen::MatrixXcd d = D.cast<Complex>();
  if (states() == 0) return d;
  Eigen::MatrixXcd resolvent = s * Eigen::MatrixXcd::Identity(states(), states()) - A.cast<Complex>();
  return C.cast<Complex>() * resolvent.partialPivLu().solve(B.cast<Complex>()) + d;
}

StateSpace series(const StateSpace& first, const StateSpace& second) {
  const int n1 = first.states(), n2 = second.states();
  StateSpace sys;
  sys.A = MatrixXd::Zero(n1 + n2, n1 + n2);
  sys.A.topLeftCorner(n1, n1) = first.A;
  sys.A.bottomRightCorner(n2, n2) = second.A;
  sys.A.bottomLeftCorner(n2, n1) = second.B * first.C;
  sys.B = MatrixXd(n1 + n2, first.inputs());
  sys.B << first.B, second.B * first.D;
  sys.C = MatrixXd(second.outputs(), n1 + n2);
  sys.C << second.D * first.C, second.C;
  sys.D = second.D * first.D;
  return sys;
}

StateSpace parallel(const StateSpace& a, const StateSpace& b) {
  const int n1 = a.states(), n2 = b.states();
  StateSpace sys;
  sys.A = MatrixXd::Zero(n1 + n2, n1 + n2);
  sys.A.topLeftCorner(n1, n1) = a.A;
  sys.A.bottomRightCorner(n2, n2) = b.A;
  sys.B = MatrixXd(n1 + n2, a.inputs());
  sys.B << a.B, b.B;
  sys.C = MatrixXd(a.outputs(), n1 + n2);
  sys.C << a.C, b.C;
  sys.D = a.D + b.D;
  return sys;
}

StateSpace append(const StateSpace& a, const StateSpace& b) {
  const int n1 = a.states(), n2 = b.states();
  StateSpace sys;
  sys.A = MatrixXd::Zero(n1 + n2, n1 + n2);
  sys.A.topLeftCorner(n1, n1) = a.A;
  sys.A.bottomRightCorner(n2, n2) = b.A;
  sys.B = MatrixXd::Zero(n1 + n2, a.inputs() + b.inputs());
  sys.B.topLeftCorner(n1, a.inputs()) = a.B;
  sys.B.bottomRightCorner(n2, b.inputs()) = b.B;
  sys.C = MatrixXd::Zero(a.outputs() + b.outputs(), n1 + n2);
  sys.C.topLeftCorner(a.outputs(), n1) = a.C;
  sys.C.bottomRightCorner(b.outputs(), n2) = b.C;
  sys.D = MatrixXd::Zero(a.outputs() + b.outputs(), a.inputs() + b.inputs());
  sys.D.topLeftCorner(a.outputs(), a.inputs()) = a.D;
  sys.D.bottomRightCorner(b.outputs(), b.inputs()) = b.D;
  return sys;
}

StateSpace feedback(const StateSpace& forward, const StateSpace& back) {
  // u_f = u - y_b, u_b = y_f.  With E = (I + D_f D_b)^-1:  y_f = E (C_f x_f + D_f u - D_f C_b x_b).
  const int n1 = forward.states(), n2 = back.states();
  const int p = forward.outputs();
  const MatrixXd I = MatrixXd::Identity(p, p);
  const auto lu = (I + forward.D * back.D).fullPivLu();
  if (!lu.isInvertible()) throw std::invalid_argument("feedback: I + D_forward D_back is singular (algebraic loop)");
  const MatrixXd E = lu.inverse();
  const MatrixXd yx1 = E * forward.C, yx2 = -E * forward.D * back.C, yu = E * forward.D;
  StateSpace sys;
  sys.A = MatrixXd::Zero(n1 + n2, n1 + n2);
  // x_f' = A_f x_f + B_f (u - C_b x_b - D_b y_f)
  sys.A.topLeftCorner(n1, n1) = forward.A - forward.B * back.D * yx1;
  sys.A.topRightCorner(n1, n2) = -forward.B * back.C - forward.B * back.D * yx2;
  // x_b' = A_b x_b + B_b y_f
  sys.A.bottomLeftCorner(n2, n1) = back.B * yx1;
  sys.A.bottomRightCorner(n2, n2) = back.A + back.B * yx2;
  sys.B = MatrixXd(n1 + n2, forward.inputs());
  sys.B << forward.B - forward.B * back.D * yu, back.B * yu;
  sys.C = MatrixXd(p, n1 + n2);
  sys.C << yx1, yx2;
  sys.D = yu;
  return sys;
}

StateSpace inverse(const StateSpace& sys) {
  if (sys.D.rows() != sys.D.cols()) throw std::invalid_argument("inverse: D must be square");
  const auto lu = sys.D.fullPivLu();
  if (!lu.isInvertible()) throw std::invalid_argument("inverse: D is singular, the inverse is improper");
  const MatrixXd Dinv = lu.inverse();
  return {sys.A - sys.B * Dinv * sys.C, sys.B * Dinv, -Dinv * sys.C, Dinv};
}

}  // namespace vmc
