#pragma once
// A virtual component acting across a serial chain: the five steps of chapter 2 in one call.
//   ^O X = ^O_A R X (2.1),  ^O X_dot = ^O_A R J Theta_dot (2.3-2.4),  F = F(^O X, ^O X_dot, t) (2.8),
//   tau = ^O J^T F (2.7).

#include "virtual_models/components.hpp"
#include "virtual_models/serial_chain.hpp"

namespace vmc {

struct ComponentEvaluation {
  Eigen::VectorXd X_O, X_dot_O;  ///< displacement and velocity of {B} from {A}, in {O}
  Eigen::VectorXd force_O;       ///< the component's generalized force
  Eigen::VectorXd torques;       ///< joint torques that realise it (N m)
  double stored_energy_J = 0.0, dissipated_power_W = 0.0;
};

ComponentEvaluation evaluateComponent(const SerialChain& chain, const VirtualComponent& component,
                                      const Eigen::VectorXd& joint_velocity, double t_s);

}  // namespace vmc
