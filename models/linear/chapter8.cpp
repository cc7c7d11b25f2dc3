#include "models/linear/chapter8.hpp"

#include <string>

#include "models/parameter_error.hpp"

namespace vmc {

LinearVirtualModel chapter8VirtualModel(const Chapter8Parameters& p) {
  requirePositive("mr", p.mr, "robot mass, kg");
  requirePositive("wv", p.wv, "desired natural frequency, rad/s");
  requireNonNegative("zv", p.zv, "desired damping ratio");
  LinearVirtualModel vm;
  vm.stiffness = Eigen::MatrixXd::Constant(1, 1, p.mr * p.wv * p.wv);
  vm.damping = Eigen::MatrixXd::Constant(1, 1, 2.0 * p.zv * p.wv * p.mr);
  return vm;
}

LinearRobot pointMassRobot(double mass_kg) {
  requirePositive("mr", mass_kg, "robot mass, kg");
  return {Eigen::MatrixXd::Constant(1, 1, mass_kg), Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Zero(1, 1)};
}

LinearVmcProblem chapter8Problem(const Chapter8Parameters& p) {
  LinearVmcProblem problem{pointMassRobot(p.mr), chapter8VirtualModel(p), {seaNormalized(p.ks, p.wn, p.zn)}};
  problem.validate();
  return problem;
}

}  // namespace vmc
