#pragma once
// Problems shared by the realisability tests.

#include <random>

#include "models/linear/chapter8.hpp"

namespace vmc::testing {

/// A random n-joint problem: SPD mass, PSD damping and stiffness, SPD virtual stiffness and
/// damping, and a different normalized SEA on every joint.
inline LinearVmcProblem randomMimoProblem(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 2.0);
  const auto spd = [&](double scale) {
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = u(rng) - 1.1;
    return Eigen::MatrixXd(scale * (a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n)));
  };
  LinearVmcProblem p;
  p.robot = {spd(1.0), spd(0.1), spd(0.5)};
  p.virtual_model = {spd(50.0), spd(5.0)};
  for (int i = 0; i < n; ++i) p.actuators.push_back(seaNormalized(10.0 * u(rng), 30.0 * u(rng), 0.5 + 0.2 * u(rng)));
  p.validate();
  return p;
}

}  // namespace vmc::testing
