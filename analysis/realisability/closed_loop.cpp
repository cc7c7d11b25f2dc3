#include "analysis/realisability/closed_loop.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vmc {

using Eigen::MatrixXd;

namespace {

/// One actuator as a 2-input state space: inputs (tau_d, theta_dot), output the part of tau that
/// is not Z(0) theta.
StateSpace realiseActuator(const ActuatorModel& a, double& z_at_zero) {
  const auto [den, g_num, z_num] = a.commonDenominator();
  z_at_zero = z_num[0] / den[0];
  // (Z - Z(0)) / s has numerator (z_num - Z(0) den) / s: its constant term is zero by construction.
  const Polynomial shifted = z_num - z_at_zero * den;
  std::vector<double> divided;
  for (int k = 1; k <= shifted.degree(); ++k) divided.push_back(shifted[k]);
  const Polynomial z_over_s(std::move(divided));
  if (g_num.degree() > den.degree() || z_over_s.degree() > den.degree())
    throw std::invalid_argument("actuator '" + a.name + "': G or Z/s is improper, no state-space realisation");
  return StateSpace::fromCommonDenominator({g_num, z_over_s}, den);
}

StateSpace closedLoop(const LinearVmcProblem& p) {
  p.validate();
  const int n = p.joints();
  std::vector<StateSpace> acts;
  std::vector<double> z0(n);
  int na = 0;
  for (int i = 0; i < n; ++i) {
    acts.push_back(realiseActuator(p.actuators[i], z0[i]));
    na += acts.back().states();
  }
  // Stack the actuators: xa' = Aa xa + Bg tau_d + Bz v,  tau = Ca xa + Dg tau_d + Dz v + Z0 theta.
  MatrixXd Aa = MatrixXd::Zero(na, na), Bg = MatrixXd::Zero(na, n), Bz = MatrixXd::Zero(na, n);
  MatrixXd Ca = MatrixXd::Zero(n, na), Dg = MatrixXd::Zero(n, n), Dz = MatrixXd::Zero(n, n), Z0 = MatrixXd::Zero(n, n);
  for (int i = 0, off = 0; i < n; ++i) {
    const StateSpace& a = acts[i];
    const int k = a.states();
    Aa.block(off, off, k, k) = a.A;
    Bg.block(off, i, k, 1) = a.B.col(0);
    Bz.block(off, i, k, 1) = a.B.col(1);
    Ca.block(i, off, 1, k) = a.C;
    Dg(i, i) = a.D(0, 0);
    Dz(i, i) = a.D(0, 1);
    Z0(i, i) = z0[i];
    off += k;
  }
  const MatrixXd& Kv = p.virtual_model.stiffness;
  const MatrixXd& Bv = p.virtual_model.damping;
  const MatrixXd Minv = p.robot.mass.inverse();
  // tau_d = -(Kv theta + Bv v)  =>  tau = Ca xa + (Z0 - Dg Kv) theta + (Dz - Dg Bv) v
  const MatrixXd tau_theta = Z0 - Dg * Kv, tau_v = Dz - Dg * Bv;
  StateSpace sys;
  const int ns = 2 * n + na;
  sys.A = MatrixXd::Zero(ns, ns);
  sys.A.block(0, n, n, n).setIdentity();
  sys.A.block(n, 0, n, n) = Minv * (tau_theta - p.robot.stiffness);
  sys.A.block(n, n, n, n) = Minv * (tau_v - p.robot.damping);
  sys.A.block(n, 2 * n, n, na) = Minv * Ca;
  sys.A.block(2 * n, 0, na, n) = -Bg * Kv;
  sys.A.block(2 * n, n, na, n) = Bz - Bg * Bv;
  sys.A.block(2 * n, 2 * n, na, na) = Aa;
  sys.B = MatrixXd::Zero(ns, n);
  sys.B.block(n, 0, n, n) = Minv;
  sys.C = MatrixXd::Zero(n, ns);
  sys.C.block(0, 0, n, n).setIdentity();
  sys.D = MatrixXd::Zero(n, n);
  return sys;
}

}  // namespace

StateSpace actualClosedLoopSystem(const LinearVmcProblem& p) { return closedLoop(p); }

StateSpace desiredClosedLoopSystem(const LinearVmcProblem& p) { return closedLoop(p.withIdealActuators()); }

bool isStable(const std::vector<Complex>& poles, double tol) {
  for (const Complex& pole : poles)
    if (!(pole.real() < -tol * std::max(1.0, std::abs(pole)))) return false;
  return true;
}

}  // namespace vmc
