#pragma once
// Impulse and step responses of state-space models, exact at the sample instants
// (zero-order-hold discretisation by the matrix exponential of the augmented [A B; 0 0]).

#include <vector>

#include <Eigen/Dense>

#include "lti/state_space.hpp"

namespace vmc {

struct TimeResponse {
  std::vector<double> t_s;
  /// y[k] is outputs x inputs: column j is the response to an impulse / step on input j.
  std::vector<Eigen::MatrixXd> y;
};

/// y(t) = C e^{At} B for t > 0 (the D delta(t) term is not representable on samples and is left out).
TimeResponse impulseResponse(const StateSpace& sys, double t_end_s, int samples);
/// Response to a unit step on each input from rest.
TimeResponse stepResponse(const StateSpace& sys, double t_end_s, int samples);

}  // namespace vmc
