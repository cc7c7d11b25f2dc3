#include "lti/time_response.hpp"

#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

namespace vmc {

namespace {
void checkArguments(double t_end_s, int samples) {
  if (!(t_end_s > 0.0)) throw std::invalid_argument("time response: t_end must be > 0");
  if (samples < 2) throw std::invalid_argument("time response: need at least 2 samples");
}
}  // namespace

TimeResponse impulseResponse(const StateSpace& sys, double t_end_s, int samples) {
  checkArguments(t_end_s, samples);
  const double dt = t_end_s / (samples - 1);
  TimeResponse r;
  if (sys.states() == 0) {  // a static gain: only the D delta(t) term, which samples cannot show
    for (int k = 0; k < samples; ++k) {
      r.t_s.push_back(k * dt);
      r.y.push_back(Eigen::MatrixXd::Zero(sys.outputs(), sys.inputs()));
    }
    return r;
  }
  const Eigen::MatrixXd step = (sys.A * dt).exp();
  Eigen::MatrixXd x = sys.B;  // an impulse puts the state at B instantly
  for (int k = 0; k < samples; ++k) {
    r.t_s.push_back(k * dt);
    r.y.push_back(sys.C * x);
    x = step * x;
  }
  return r;
}

TimeResponse stepResponse(const StateSpace& sys, double t_end_s, int samples) {
  checkArguments(t_end_s, samples);
  const double dt = t_end_s / (samples - 1);
  const int n = sys.states(), m = sys.inputs();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = sys.A * dt;
  augmented.topRightCorner(n, m) = sys.B * dt;
  const Eigen::MatrixXd phi = augmented.exp();
  const Eigen::MatrixXd ad = phi.topLeftCorner(n, n), bd = phi.topRightCorner(n, m);
  TimeResponse r;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, m);
  for (int k = 0; k < samples; ++k) {
    r.t_s.push_back(k * dt);
    r.y.push_back(sys.C * x + sys.D);
    x = ad * x + bd;
  }
  return r;
}

}  // namespace vmc
