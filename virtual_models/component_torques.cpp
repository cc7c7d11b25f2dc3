#include "virtual_models/component_torques.hpp"

#include <stdexcept>

namespace vmc {

ComponentEvaluation evaluateComponent(const SerialChain& chain, const VirtualComponent& component,
                                      const Eigen::VectorXd& joint_velocity, double t) {
  if (component.dimension() != chain.X.size())
    throw std::invalid_argument("evaluateComponent: component of dimension " + std::to_string(component.dimension()) +
                                " on a chain with " + std::to_string(chain.X.size()) + " generalized coordinates");
  ComponentEvaluation e;
  e.X_O = chain.R_OA * chain.X;
  e.X_dot_O = chain.jacobianInO() * joint_velocity;
  e.force_O = component.force(e.X_O, e.X_dot_O, t);
  e.torques = jointTorques(chain, e.force_O);
  e.stored_energy_J = component.storedEnergy(e.X_O, t);
  e.dissipated_power_W = component.dissipatedPower(e.X_O, e.X_dot_O, t);
  return e;
}

}  // namespace vmc
