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

/// Two decoupled chapter-8 axes (the same 10 kg point mass), each with its own virtual model and SEA.
inline LinearVmcProblem decoupledChapterEightAxes(const Chapter8Parameters& first, const Chapter8Parameters& second) {
  const LinearVmcProblem a = chapter8Problem(first), b = chapter8Problem(second);
  LinearVmcProblem p;
  p.robot = {10.0 * Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 2)};
  p.virtual_model.stiffness = Eigen::Vector2d(a.virtual_model.stiffness(0, 0), b.virtual_model.stiffness(0, 0)).asDiagonal();
  p.virtual_model.damping = Eigen::Vector2d(a.virtual_model.damping(0, 0), b.virtual_model.damping(0, 0)).asDiagonal();
  p.actuators = {a.actuators[0], b.actuators[0]};
  return p;
}

}  // namespace vmc::testing
