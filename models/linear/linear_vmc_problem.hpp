#pragma once
// A linear robot, a linear virtual model and one actuator per joint: the plant of Figure 6-2.

#include <vector>

#include <Eigen/Dense>

#include "models/actuators/actuator.hpp"
#include "models/linear/joint_units.hpp"

namespace vmc {

/// R(s) = (M s^2 + D s + K)^-1: joint torques (N m or N) -> joint positions (rad or m).
struct LinearRobot {
  Eigen::MatrixXd mass;       ///< M, symmetric positive definite (kg or kg m^2)
  Eigen::MatrixXd damping;    ///< D (N s/m)
  Eigen::MatrixXd stiffness;  ///< K (N/m)
  int joints() const { return static_cast<int>(mass.rows()); }
};

/// VM(s) = K_v + B_v s (eq 8.1 generalised): positions -> torques, tau_d = -VM theta.
struct LinearVirtualModel {
  Eigen::MatrixXd stiffness;  ///< K_v (N/m)
  Eigen::MatrixXd damping;    ///< B_v (N s/m)
};

struct LinearVmcProblem {
  LinearRobot robot;
  LinearVirtualModel virtual_model;
  std::vector<ActuatorModel> actuators;  ///< one per joint, acting on that joint alone (G, Z diagonal)
  std::vector<JointKind> joint_kinds;    ///< one per joint (units only; empty: every joint linear)

  int joints() const { return robot.joints(); }
  /// Throws ParameterError naming the first inconsistent field (sizes, definiteness).
  void validate() const;
  /// The same robot and virtual model with perfect torque sources: the desired system of Fig 6-2 a).
  LinearVmcProblem withIdealActuators() const;
};

}  // namespace vmc
