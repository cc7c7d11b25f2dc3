#include "analysis/realisability/small_gain.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "lti/frequency_response.hpp"
#include "lti/hinf_norm.hpp"
#include "lti/on_axis_polynomials.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "analysis/realisability/prepared_problem.hpp"

namespace vmc {

double loopGain(const LinearVmcProblem& p, double w) { return maxSingularValue(loopTransfer(p, Complex(0.0, w))); }

double inverseErrorGain(const LinearVmcProblem& p, double w) {
  return 1.0 / maxSingularValue(multiplicativeError(p, Complex(0.0, w)));
}

namespace {

struct Peak {
  double value, w_rad_s;
};

/// sup_w |T(jw) E(jw)| for one joint, exactly (see the header).
Peak sisoPeak(const PreparedProblem& pp) {
  const SisoPolynomials& poly = pp.siso();
  if (poly.error_num.isZero()) return {0.0, 0.0};  // E = 0: a perfect actuator
  // A pole of T E on the axis: a root of a or of r + v there that the numerator does not cancel.
  const auto termScale = [](const Polynomial& q, double w) {
    double sum = 0.0, power = 1.0;
    for (double c : q.coefficients()) sum += std::abs(c) * power, power *= w;
    return sum;
  };
  for (const Polynomial* den : {&poly.actuator_den, &poly.desired})
    for (const Complex& root : den->roots()) {
      const double w = std::abs(root.imag());
      if (std::abs(root.real()) > 1e-12 * std::abs(root)) continue;
      if (std::abs(poly.error_num(Complex(0.0, w))) > 1e-10 * termScale(poly.error_num, w)) return {HUGE_VAL, w};
    }
  const double w_c = pp.characteristicFrequency();
  const Polynomial n = squaredMagnitudeOnAxis(scaledArgument(poly.error_num, w_c));
  const Polynomial d = squaredMagnitudeOnAxis(scaledArgument(poly.actuator_den * poly.desired, w_c));
  Peak best{std::sqrt(std::max(rationalAtZero(n, d), 0.0)), 0.0};
  const double at_infinity = std::sqrt(std::max(rationalAtInfinity(n, d), 0.0));
  if (at_infinity > best.value) best = {at_infinity, HUGE_VAL};
  for (double x : stationaryPoints(n, d)) {
    const double w = w_c * std::sqrt(x);
    const SisoResponses r = evaluateSiso(poly, Complex(0.0, w));
    const double value = std::abs(r.T * r.E);
    if (value > best.value) best = {value, w};
  }
  return best;
}

/// The grid route (frequency_search.hpp): any number of joints. A frequency where I + VM R is
/// singular is a pole of T on the axis, where the product is infinite.
Peak gridPeak(const PreparedProblem& pp) {
  const LinearVmcProblem& p = pp.problem();
  const auto product = [&p](double w) {
    const Complex s(0.0, w);
    try {
      return maxSingularValue(loopTransfer(p, s)) * maxSingularValue(multiplicativeError(p, s));
    } catch (const std::domain_error&) {
      return HUGE_VAL;
    }
  };
  const Extremum worst = maximize(product, pp.searchGrid());
  return {worst.value, worst.w_rad_s};
}

using Eigen::MatrixXd;

/// T = -VM CL (7.2 with CL = R (I + VM R)^-1): CL's realisation with output -(K_v theta + B_v theta_dot).
StateSpace loopSystem(const LinearVmcProblem& p) {
  StateSpace t = desiredClosedLoopSystem(p);
  const int n = p.joints();
  t.C = MatrixXd::Zero(n, t.states());
  t.C.leftCols(n) = -p.virtual_model.stiffness;
  t.C.middleCols(n, n) = -p.virtual_model.damping;
  return t;
}

/// One SISO transfer function num/den (proper) as a state space.
StateSpace realise(const Polynomial& num, const Polynomial& den) { return StateSpace::fromCommonDenominator({num}, den); }

/// E = (I - G) + Z VM^-1 (7.1) as a state space, when B_v is invertible (VM^-1 = (s I + B_v^-1 K_v)^-1 B_v^-1)
/// and each Z_i is proper or improper by one degree (Z_i = q0 + q1 s + r/a, an SEA with spring damping).
std::optional<StateSpace> errorSystem(const LinearVmcProblem& p) {
  const int n = p.joints();
  const Eigen::FullPivLU<MatrixXd> bv(p.virtual_model.damping);
  if (!bv.isInvertible()) return std::nullopt;
  const MatrixXd bv_inv = bv.inverse();
  const StateSpace vm_inverse{-bv_inv * p.virtual_model.stiffness, bv_inv, MatrixXd::Identity(n, n), MatrixXd::Zero(n, n)};
  StateSpace defect = StateSpace::gain(MatrixXd::Zero(0, 0)), impedance = defect;
  MatrixXd q1 = MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const auto common = p.actuators[i].commonDenominator();
    Polynomial quotient, remainder;
    common.z_num.divide(common.den, quotient, remainder);
    if (quotient.degree() > 1) return std::nullopt;
    q1(i, i) = quotient[1];
    defect = append(defect, realise(common.den - common.g_num, common.den));
    impedance = append(impedance, realise(remainder + Polynomial{quotient[0]} * common.den, common.den));
  }
  // Z VM^-1 = (Q0 + R/A) VM^-1 + Q1 s VM^-1, and s (sI - A_v)^-1 B_v = A_v (sI - A_v)^-1 B_v + B_v.
  const StateSpace s_vm_inverse{vm_inverse.A, vm_inverse.B, q1 * vm_inverse.A, q1 * vm_inverse.B};
  return parallel(defect, parallel(series(vm_inverse, impedance), s_vm_inverse));
}

/// I_k (x) sys (identity_first: k copies of sys side by side) or sys (x) I_k.
StateSpace kronWithIdentity(const StateSpace& sys, int k, bool identity_first) {
  const auto kron = [k, identity_first](const MatrixXd& m) {
    MatrixXd out = MatrixXd::Zero(m.rows() * k, m.cols() * k);
    if (identity_first) {
      for (int d = 0; d < k; ++d) out.block(d * m.rows(), d * m.cols(), m.rows(), m.cols()) = m;
    } else {
      for (int i = 0; i < m.rows(); ++i)
        for (int j = 0; j < m.cols(); ++j) out.block(i * k, j * k, k, k) = m(i, j) * MatrixXd::Identity(k, k);
    }
    return out;
  };
  return {kron(sys.A), kron(sys.B), kron(sys.C), kron(sys.D)};
}

constexpr int kLargestKroneckerStates = 120;

/// sup_w sigma_max(T) sigma_max(E) = || (T (x) I)(I (x) E) ||_inf (see the header), or nothing when
/// E has no realisation of the supported form or the product system is too large.
std::optional<Peak> kroneckerPeak(const PreparedProblem& pp) {
  const LinearVmcProblem& p = pp.problem();
  const std::optional<StateSpace> e = errorSystem(p);
  if (!e) return std::nullopt;
  const StateSpace t = loopSystem(p);
  const int n = p.joints();
  if (t.states() * n + e->states() * n > kLargestKroneckerStates) return std::nullopt;
  const PeakGain g = peakGain(series(kronWithIdentity(*e, n, true), kronWithIdentity(t, n, false)));
  return Peak{g.gain, g.w_rad_s};
}

}  // namespace

SmallGainResult smallGainTest(const PreparedProblem& pp) {
  SmallGainResult r;
  r.t_stable = isStable(pp.desiredPoles());
  r.applicable = r.t_stable;
  Peak peak{};
  if (pp.isSiso()) {
    peak = sisoPeak(pp);
    r.method = "rational";
  } else if (const std::optional<Peak> exact = kroneckerPeak(pp)) {
    peak = *exact;
    r.method = "hamiltonian";
  } else {
    peak = gridPeak(pp);
    r.method = "grid";
  }
  r.margin = peak.value > 0.0 ? 1.0 / peak.value : std::numeric_limits<double>::infinity();
  r.worst_w_rad_s = peak.w_rad_s;
  r.pass = r.t_stable && r.margin > 1.0;
  return r;
}

SmallGainResult smallGainTest(const LinearVmcProblem& p) { return smallGainTest(PreparedProblem(p)); }

}  // namespace vmc
