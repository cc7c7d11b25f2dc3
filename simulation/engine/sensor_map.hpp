#pragma once
// Where a robot's sensors read their values in MuJoCo's state: encoders on the actuated joints,
// the boom's pitch potentiometer (planar robots), the attitude and gyro of a free base, and the
// foot switches. One reader for both engines, so a controller sees the same sensors on either.

#include <string>
#include <vector>

#include "simulation/controllers/controller.hpp"
#include "simulation/engine/ground_contact.hpp"
#include "simulation/engine/robot_model.hpp"

namespace vmc {

struct SensorMap {
  std::vector<int> joint_qpos, joint_dof;  ///< per actuated joint
  int pitch_qpos = -1, pitch_dof = -1;     ///< boom hinge (-1: none)
  int attitude_qpos = -1, attitude_dof = -1;  ///< quaternion and angular velocity of a free joint (-1: none)
  double contact_switch_threshold_n = 1.0;

  /// Throws naming the joint when it is absent, or when the attitude joint is not a free joint.
  static SensorMap of(const RobotModel& model, const std::vector<std::string>& joints, const std::string& pitch_joint,
                      const std::string& attitude_joint, double contact_switch_threshold_n);
  /// The sensors at the state held in d; switches closed where a contact's normal force exceeds the threshold.
  Sensors read(const mjData* d, double t_s, const std::vector<ContactForce>& contacts) const;
};

}  // namespace vmc
