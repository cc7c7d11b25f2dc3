#pragma once
// The plant a simulation integrates: rigid-body dynamics (MuJoCo), the actuators' own states,
// the ground contact, and the sensors a controller reads (the Drake-style System; the state
// vector is its Context).
//
// State vector y = [ offset (nv) | qvel (nv) | actuator states | 3 energy integrals ]
//   offset: tangent-space displacement from an anchor configuration (configuration.hpp)
//   integrals: virtual-damper dissipation, actuator work on the robot, contact work (J) - the
//   terms of the chapter-5 energy audit, integrated to the integrator's accuracy.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "simulation/controllers/controller.hpp"
#include "simulation/engine/ground_contact.hpp"
#include "simulation/engine/joint_actuators.hpp"
#include "simulation/engine/robot_model.hpp"
#include "simulation/engine/sensor_map.hpp"

namespace vmc {

/// A force and torque on a body from outside the robot, as a function of time: a push, a pendulum's
/// impact. World frame, acting at the body's centre of mass (MuJoCo's xfrc_applied convention).
/// The engines evaluate it at the dynamics' own times and do not stop at its kinks: give a
/// continuous function (a half-sine pulse), or expect the integrator to work harder at a jump.
struct ExternalWrench {
  std::string body;
  std::function<Eigen::Matrix<double, 6, 1>(double t_s)> wrench;  ///< (force N, torque N m)
};

struct RobotSetup {
  std::shared_ptr<const RobotModel> model;
  std::vector<JointActuatorSpec> actuators;  ///< one per Controller::actuatedJoints(), same order
  std::vector<std::string> contact_sites;
  GroundProfile ground;
  ContactParameters contact;
  std::string pitch_joint;                   ///< boom hinge read as the pitch sensor ("" = none)
  std::string attitude_joint;                ///< free joint read by the attitude sensor ("" = none)
  double contact_switch_threshold_n = 1.0;
  std::vector<ExternalWrench> external_wrenches;
};

/// Pairs each actuator with the controller's joint of the same index (an empty joint name takes
/// it), then validates it. Throws std::invalid_argument when the counts or names disagree, and
/// ParameterError for an invalid actuator. Both engines call it.
void matchActuatorsToController(std::vector<JointActuatorSpec>& actuators, const Controller& controller);

/// Adds J^T w of an external wrench (world frame, at the body's centre of mass) to a generalized
/// force, for the kinematics held in data; returns its power at the velocity qvel (W). `scratch`
/// (resized to nv) holds J^T w, so that a caller on the right-hand-side path allocates nothing.
double externalWrenchForce(RobotData& data, int body, const Eigen::Matrix<double, 6, 1>& wrench, const Eigen::VectorXd& qvel,
                           Eigen::VectorXd& generalized_force, Eigen::VectorXd& scratch);

/// Everything about one instant that a trace records.
struct PlantSnapshot {
  Sensors sensors;
  Command command;
  Eigen::VectorXd qpos, qvel, qacc;
  Eigen::VectorXd limited_torque, applied_torque;  ///< per actuator
  std::vector<bool> saturated;
  std::vector<ContactForce> contacts;
  double kinetic_j = 0.0, gravity_potential_j = 0.0, actuator_energy_j = 0.0;
  double actuator_power_w = 0.0, motor_power_w = 0.0, contact_power_w = 0.0;
  double external_power_w = 0.0;  ///< of RobotSetup::external_wrenches
};

class RobotSystem {
 public:
  RobotSystem(RobotSetup setup, Controller& controller);

  int stateSize() const { return integrals_ + kIntegrals; }
  int rootCount() const { return 2 * static_cast<int>(contacts_.size()); }
  const RobotSetup& setup() const { return setup_; }
  const RobotModel& model() const { return *setup_.model; }
  Controller& controller() { return controller_; }
  static constexpr int kIntegrals = 3;
  int integralIndex() const { return integrals_; }

  /// y for a configuration and velocity, actuators at rest holding `torque` (empty: zero);
  /// makes qpos the anchor.
  Eigen::VectorXd initialState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel, const Eigen::VectorXd& torque);
  /// Moves the anchor to the current configuration and returns the equivalent y (offset 0).
  Eigen::VectorXd recentre(const Eigen::VectorXd& y);

  Eigen::VectorXd qpos(const Eigen::VectorXd& y) const;
  /// True when a rotational offset has grown past 0.5 rad: time to recentre (J_r^-1 is singular
  /// at 2 pi and its series loses accuracy long before).
  bool offsetLarge(const Eigen::VectorXd& y) const;

  using ConstState = Eigen::Ref<const Eigen::VectorXd>;
  /// dy/dt into ydot (stateSize()). held: the sampled controller's command (zero-order hold);
  /// nullptr: evaluate the controller now (continuous control). Returns false with `failure` set
  /// on a bad state. With a held command nothing is allocated: the integrator's hot path.
  bool derivatives(double t, ConstState y, const Command* held, Eigen::Ref<Eigen::VectorXd> ydot, std::string* failure);
  /// d(ydot)/dy for an implicit method's Newton matrix at the cost of nv + 1 right-hand sides
  /// instead of stateSize(): the configuration columns by forward differences, the others in
  /// closed form, where the stiffness is (the rigid body's own velocity terms, Coriolis at rates
  /// of 1-10 1/s, are left out):
  ///   d offset' / d qvel = J_r^-1(offset)                       (configuration.hpp)
  ///   d qacc / d (qvel, x) = M^-1 [ K_v | B ],  K_v = sum_c J_c^T (df_c/dv) J_c,  B = d tau_act / d x
  ///   d x' / d (theta', x)                                      (actuators by differences)
  ///   the energy integrals' rows: d(f.v)/dqvel = (f^T + v^T df/dv) J_c, d(tau theta')/d theta' = tau
  /// (ground_contact.hpp gives df/dv). The held command enters as in derivatives() (sampled
  /// control: no controller feedback). Accuracy is the error test's, never the Jacobian's.
  ///
  /// kClosedForm: the configuration columns in closed form too, from the contacts' springs
  /// (J_c^T (df_c/dp) J_c) and the actuators' joint-angle dependence (a series spring) alone,
  /// gravity, the rigid body's own and the friction's d J_c / dq q' left out: one kinematics pass
  /// instead of nv + 1 right-hand sides. Not a Newton-quality Jacobian; for a W-method, whose
  /// order holds with any W (rosenbrock_integrator.hpp).
  enum class ConfigurationColumns { kDifferences, kClosedForm };
  void stiffJacobian(double t, ConstState y, const Command& held, Eigen::Ref<Eigen::MatrixXd> jacobian,
                     ConfigurationColumns configuration = ConfigurationColumns::kDifferences);
  /// Per contact point: the gap, and the normal law k d + c d' (both continuous in y), into g
  /// (rootCount()). Allocates nothing.
  void roots(double t, ConstState y, Eigen::Ref<Eigen::VectorXd> g);

  Sensors sensors(double t, ConstState y);
  PlantSnapshot snapshot(double t, const Eigen::VectorXd& y, const Command* held);
  /// Chapter 5: V = 1/2 qd^T H qd + gravity potential + virtual energies + actuator energies.
  double lyapunov(double t, const Eigen::VectorXd& y, const Command* held);
  /// The same from a snapshot already evaluated at that state (held: the command it was taken with).
  double lyapunov(const PlantSnapshot& p, const Command* held) const;
  /// dV/dt along the flow: central difference of V along (1, dy/dt), step ~ 1e-6 s.
  double lyapunovRate(double t, const Eigen::VectorXd& y, const Command* held);
  /// The largest inertia actuated joint i can feel, with every other joint locked: H_ii at y (kg m^2,
  /// or kg for a slide). Contacts and free joints only lower it (down to 1 / (H^-1)_ii).
  double jointInertia(int actuator_index, ConstState y);
  /// Contact mode bits (which points are pressing), for the Jacobian cache.
  long contactMode(double t, ConstState y);

 private:
  /// MuJoCo's position and velocity stages at y (qpos = anchor (+) offset into scratch_qpos_);
  /// dynamics = false: positions, velocities and Jacobians only (RobotData::setState).
  void setKinematics(ConstState y, bool dynamics = true);
  /// Contact forces into contact_forces_ (after setKinematics); with generalized force and power
  /// accumulated into `force` / returned when force is given.
  double computeContactForces(const Eigen::VectorXd& qvel, Eigen::VectorXd* force);
  /// Adds J^T w of every external wrench at time t to `force` (after setKinematics; no
  /// allocation); returns their power at qvel (W).
  double applyExternalWrenches(double t, const Eigen::VectorXd& qvel, Eigen::VectorXd& force);
  std::vector<ContactForce> contactForces();
  PlantSnapshot evaluate(double t, const Eigen::VectorXd& y, const Command* held);

  RobotSetup setup_;
  Controller& controller_;
  RobotData data_;
  std::vector<ContactPointSpec> contacts_;
  std::vector<int> actuator_dof_, actuator_qpos_, actuator_state_, wrench_body_;
  SensorMap sensor_map_;
  int nv_ = 0, integrals_ = 0;
  Eigen::VectorXd anchor_;
  // Scratch for the allocation-free right-hand side.
  Eigen::VectorXd scratch_qpos_, scratch_qvel_, scratch_force_, scratch_wrench_force_;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> scratch_jacobian_;
  std::vector<ContactForce> contact_forces_;
};

}  // namespace vmc
