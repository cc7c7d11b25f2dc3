#include "analysis/realisability/actuator_demand.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

#include "lti/state_space.hpp"

namespace vmc {

namespace {

/// The three responses to x_ref over one denominator (ascending powers of s).
struct DemandTransfer {
  Polynomial den;
  Polynomial torque, deflection, motor_speed;
};

DemandTransfer demandTransfer(const SisoPolynomials& poly, const std::optional<SeaSpring>& spring) {
  const double k_v = poly.vm[0];
  const Polynomial gk = k_v * poly.g_num;
  const Polynomial s = Polynomial::s();
  if (!spring)  // rigid: x_m = x
    return {poly.actual, poly.robot * gk, Polynomial{0.0}, s * gk};
  const Polynomial spring_k{spring->stiffness_n_per_m, spring->damping_n_s_per_m};
  return {poly.actual * spring_k, poly.robot * gk * spring_k, poly.robot * gk, s * gk * (spring_k + poly.robot)};
}

/// Step response y(t) of every output at one time (exact: the augmented matrix exponential).
Eigen::VectorXd stepAt(const StateSpace& sys, double t_s) {
  const int n = sys.states();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 1, n + 1);
  augmented.topLeftCorner(n, n) = sys.A * t_s;
  augmented.topRightCorner(n, 1) = sys.B * t_s;
  const Eigen::MatrixXd phi = augmented.exp();
  return sys.C * phi.topRightCorner(n, 1) + sys.D.col(0);
}

/// max |y_i(t)| near t_k by golden-section search on [t_k - dt, t_k + dt] (the sampled peak's bracket).
double refinePeak(const StateSpace& sys, int output, double t_k, double dt, double sampled_peak) {
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = std::max(0.0, t_k - dt), hi = t_k + dt;
  const auto f = [&](double t) { return std::abs(stepAt(sys, t)(output)); };
  double c = hi - phi * (hi - lo), d = lo + phi * (hi - lo), fc = f(c), fd = f(d);
  for (int i = 0; i < 60 && hi - lo > 1e-12 * std::max(hi, 1e-300); ++i) {
    if (fc > fd) hi = d, d = c, fd = fc, c = hi - phi * (hi - lo), fc = f(c);
    else lo = c, c = d, fc = fd, d = lo + phi * (hi - lo), fd = f(d);
  }
  return std::max({sampled_peak, fc, fd});
}

/// max_t |y(t)| of the step response of num / den.
double stepPeak(const Polynomial& num, const Polynomial& den) {
  if (num.degree() < 0 || (num.degree() == 0 && num[0] == 0.0)) return 0.0;
  const StateSpace sys = StateSpace::fromCommonDenominator({num}, den);
  const std::vector<Complex> poles = sys.poles();
  // Ten of the slowest decay times (lightly damped poles count as decaying at 1 % of |p|), sampled
  // at a quarter of the fastest pole's time constant, at most 200 000 samples.
  double slowest = HUGE_VAL, fastest = 0.0;
  for (const Complex& p : poles) {
    slowest = std::min(slowest, std::max(std::abs(p.real()), 0.01 * std::abs(p)));
    fastest = std::max(fastest, std::abs(p));
  }
  const int outputs = sys.outputs();
  std::vector<double> peaks(outputs, 0.0);
  for (int i = 0; i < outputs; ++i) peaks[i] = std::abs(sys.D(i, 0));  // the value at t = 0+
  if (poles.empty() || !(slowest > 0.0)) return peaks[0];
  const double t_end = 10.0 / slowest;
  const int samples = static_cast<int>(std::clamp(std::ceil(t_end * fastest * 4.0), 200.0, 200000.0));
  const double dt = t_end / (samples - 1);
  const int n = sys.states();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 1, n + 1);
  augmented.topLeftCorner(n, n) = sys.A * dt;
  augmented.topRightCorner(n, 1) = sys.B * dt;
  const Eigen::MatrixXd phi = augmented.exp();
  const Eigen::MatrixXd ad = phi.topLeftCorner(n, n);
  const Eigen::VectorXd bd = phi.topRightCorner(n, 1);
  std::vector<int> at(outputs, 0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd y = sys.C * x + sys.D.col(0);
    for (int i = 0; i < outputs; ++i)
      if (std::abs(y(i)) > peaks[i]) peaks[i] = std::abs(y(i)), at[i] = k;
    x = ad * x + bd;
  }
  for (int i = 0; i < outputs; ++i)
    if (at[i] > 0) peaks[i] = refinePeak(sys, i, at[i] * dt, dt, peaks[i]);
  return peaks[0];
}

}  // namespace

ActuatorDemand actuatorDemand(const SisoPolynomials& poly, const std::optional<SeaSpring>& spring,
                              const SetPointReference& reference) {
  if (spring && !(spring->stiffness_n_per_m > 0.0 && spring->damping_n_s_per_m >= 0.0))
    throw std::invalid_argument("actuatorDemand: the spring needs k_s > 0 and B_s >= 0");
  const DemandTransfer tf = demandTransfer(poly, spring);
  const double a = std::abs(reference.amplitude);
  std::vector<double> peaks;
  if (reference.signal == SetPointReference::Signal::kSine) {
    const Complex jw(0.0, reference.frequency_rad_s);
    const Complex den = tf.den(jw);
    peaks = {std::abs(tf.torque(jw) / den), std::abs(tf.deflection(jw) / den), std::abs(tf.motor_speed(jw) / den)};
  } else {
    peaks = {stepPeak(tf.torque, tf.den), stepPeak(tf.deflection, tf.den), stepPeak(tf.motor_speed, tf.den)};
  }
  return {a * peaks[0], a * peaks[1], a * peaks[2]};
}

}  // namespace vmc
