#include "models/linear/linear_vmc_problem.hpp"

#include <string>

#include "models/parameter_error.hpp"

namespace vmc {

void LinearVmcProblem::validate() const {
  const int n = joints();
  if (n < 1) throw ParameterError("robot.mass", "must be a non-empty square matrix");
  const auto check_square = [n](const Eigen::MatrixXd& m, const std::string& field) {
    if (m.rows() != n || m.cols() != n)
      throw ParameterError(field, "must be " + std::to_string(n) + "x" + std::to_string(n) + ", got " +
                                      std::to_string(m.rows()) + "x" + std::to_string(m.cols()));
    if (!m.allFinite()) throw ParameterError(field, "contains a non-finite entry");
  };
  check_square(robot.mass, "robot.mass");
  check_square(robot.damping, "robot.damping");
  check_square(robot.stiffness, "robot.stiffness");
  check_square(virtual_model.stiffness, "virtual_model.stiffness");
  check_square(virtual_model.damping, "virtual_model.damping");
  if ((robot.mass - robot.mass.transpose()).norm() > 1e-12 * robot.mass.norm())
    throw ParameterError("robot.mass", "must be symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(robot.mass);
  if (!(eig.eigenvalues().minCoeff() > 0.0))
    throw ParameterError("robot.mass", eig.eigenvalues().minCoeff(), "smallest eigenvalue must be > 0 (kg)");
  if (static_cast<int>(actuators.size()) != n)
    throw ParameterError("actuators", "need one actuator per joint (" + std::to_string(n) + "), got " +
                                          std::to_string(actuators.size()));
}

LinearVmcProblem LinearVmcProblem::withIdealActuators() const {
  LinearVmcProblem ideal = *this;
  for (ActuatorModel& a : ideal.actuators) a = idealTorqueSource();
  return ideal;
}

}  // namespace vmc
