#pragma once
// What a virtual model controller sees and produces in a simulation (the Drake-style split: the
// controller is a system with its own discrete state; the engine owns time and the plant).
//
// A controller uses only what a robot has: joint angles and rates from encoders, the body pitch
// from the boom (planar robots) or the attitude and gyro (3-D robots), and foot contact switches.
// It computes its kinematics in closed form (models/mechanisms) or from its own copy of the model
// fed by the sensors (described_controller.hpp), never from the simulator.

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace vmc {

struct Sensors {
  double t_s = 0.0;
  Eigen::VectorXd joint_angles_rad;     ///< actuated joints, in Controller::actuatedJoints() order
  Eigen::VectorXd joint_rates_rad_s;
  double body_pitch_rad = 0.0;          ///< boom potentiometer (planar robots; 0 if none)
  double body_pitch_rate_rad_s = 0.0;
  Eigen::Vector4d body_attitude = Eigen::Vector4d(1, 0, 0, 0);  ///< unit quaternion (w, x, y, z), 3-D robots
  Eigen::Vector3d body_gyro_rad_s = Eigen::Vector3d::Zero();      ///< body-frame angular rate
  std::vector<bool> foot_contact;       ///< one switch per contact point (normal force above threshold)
};

struct Command {
  Eigen::VectorXd torque_n_m;           ///< desired joint torques tau_d (N m, or N for slides)
  std::vector<double> diagnostics;      ///< values for Controller::diagnosticNames()
  /// Chapter 5 bookkeeping: energy stored in the virtual springs and in the potentials of the
  /// constant virtual forces, and the power the virtual dampers dissipate (sum X'^T b(X') >= 0).
  double virtual_energy_j = 0.0;
  double virtual_dissipation_w = 0.0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::vector<std::string> actuatedJoints() const = 0;
  /// Names of Command::diagnostics: virtual forces ("F_z_n"), set points ("z_set_m"), ...
  virtual std::vector<std::string> diagnosticNames() const { return {}; }
  /// A pure function of the sensors and the current discrete state (safe inside an ODE
  /// right-hand side, which may be evaluated at trial states).
  virtual Command evaluate(const Sensors& sensors) const = 0;
  /// Advances the discrete state (state machine) at a sample time. Returns true when it changed:
  /// the torques then jump and the integrator restarts.
  virtual bool update(const Sensors&) { return false; }
  virtual int discreteState() const { return 0; }
  virtual std::string discreteStateName(int state) const { return std::to_string(state); }
};

}  // namespace vmc
