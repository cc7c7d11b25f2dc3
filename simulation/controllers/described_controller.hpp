#pragma once
// The controller a ControllerDescription describes (controller_description.hpp), on any MJCF robot.
//
// It keeps the built-in controllers' rule: it sees only Sensors. Its kinematics come from its own
// copy of the robot's model (its own MuJoCo model and data), fed with the sensed joint angles and
// rates, the boom pitch or the IMU's attitude and gyro; every joint no sensor reads stays at the
// model's qpos0 with zero rate, and a component whose displacement would depend on such a joint
// is refused when the controller is built. Per component, each evaluation:
//   X = mean_i X_i,  X_i = displacement of {B} from {A_i} (controller_description.hpp),
//   X_dot = mean_i J_i q_dot,  F = F(X, X_dot, t)  (eq 2.8: SpringDamper, PolynomialSpringDamper,
//   ConstantForce, VirtualMass of virtual_models/components.hpp),
//   f_i from the parallel distribution of section 2.6 (virtual_models/parallel_distribution.hpp)
//   with N_i = the rows of J_i^T of the unactuated joints path i crosses and the equal-torque
//   design constraints; one path: f = F, or with natural constraints f^b = -(N^b)^-1 N^a f^a (2.15)
//   on the free axes,
//   tau = sum_i J_i^T f_i on the actuated joints (eq 2.7).

#include <memory>
#include <string>
#include <vector>

#include "simulation/controllers/controller.hpp"
#include "simulation/controllers/controller_description.hpp"
#include "simulation/engine/robot_model.hpp"
#include "virtual_models/components.hpp"

namespace vmc {

class DescribedController : public Controller {
 public:
  /// Resolves every name against the model and checks the description; throws ParameterError
  /// naming the key as the user wrote it (description's `where` + key).
  DescribedController(std::shared_ptr<const RobotModel> model, ControllerDescription description);
  ~DescribedController() override;

  std::vector<std::string> actuatedJoints() const override;  ///< [[actuator]] joints, then the encoder-only joints
  std::vector<std::string> diagnosticNames() const override;
  Command evaluate(const Sensors& sensors) const override;
  bool update(const Sensors& sensors) override;
  int discreteState() const override { return state_; }
  std::string discreteStateName(int state) const override;

  /// Throws ParameterError naming free_axes or equal_torques when a component's force cannot be
  /// split over its paths at these sensor readings (a run calls it with its initial state).
  void requireResolvable(const Sensors& sensors) const;
  /// What a transition's `quantity` may name: "joint.J" (rad), "joint_rate.J" (rad/s), "pitch",
  /// "pitch_rate", "component.C.AXIS" (the component's displacement X along AXIS, m or rad),
  /// "component_rate.C.AXIS" (its rate X_dot, m/s or rad/s).
  std::vector<std::string> quantityNames() const;
  /// A sensed quantity now; throws ParameterError for an unknown name.
  double quantity(const std::string& name, const Sensors& sensors) const;
  const ControllerDescription& description() const { return d_; }

 private:
  struct Frame {
    int kind = 0;  ///< 0 world, 1 body, 2 site
    int id = -1;
  };
  struct Component;
  struct Measured;

  void resolveSensors();     ///< names of joints, encoders, pitch, IMU, switches -> indices (throws naming the key)
  void resolveComponents();  ///< frames, free axes, equal torques, force laws
  void resolveStates();      ///< states' components and joints, transitions' states, switches, quantities
  void loadSensors(const Sensors& s) const;            ///< the controller's own data at the sensed state
  Measured measure(const Component& c) const;          ///< X, X_dot and the path Jacobians (after loadSensors)
  Eigen::VectorXd pathForces(const Component& c, const Measured& m, const Eigen::VectorXd& F) const;
  void checkSensed(const Component& c) const;          ///< X must not depend on an unsensed joint
  Command evaluateIn(int state, const Sensors& s) const;
  bool conditionsHold(const TransitionDescription& t, const Sensors& s) const;

  std::shared_ptr<const RobotModel> model_;
  ControllerDescription d_;
  std::unique_ptr<RobotData> data_;  ///< mutable scratch: evaluate() is const but fills it
  std::vector<std::unique_ptr<Component>> components_;
  std::vector<int> joint_qpos_, joint_dof_;  ///< per actuatedJoints()
  std::vector<bool> actuated_dof_;           ///< nv: an actuator drives it
  std::vector<bool> sensed_dof_;             ///< nv: a sensor reads it
  int pitch_qpos_ = -1, pitch_dof_ = -1, attitude_qpos_ = -1, attitude_dof_ = -1;
  std::vector<std::vector<bool>> state_active_;  ///< per state, per component
  std::vector<std::vector<int>> state_zero_, state_hold_;  ///< per state, actuatedJoints() indices
  std::vector<std::vector<int>> transition_contacts_, transition_no_contacts_;
  int state_ = 0;
  double state_entered_s_ = 0.0, last_update_s_ = 0.0;
  Eigen::VectorXd held_torque_;
};

}  // namespace vmc
