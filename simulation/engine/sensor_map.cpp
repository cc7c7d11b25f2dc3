#include "simulation/engine/sensor_map.hpp"

#include <stdexcept>

namespace vmc {

SensorMap SensorMap::of(const RobotModel& model, const std::vector<std::string>& joints, const std::string& pitch_joint,
                        const std::string& attitude_joint, double threshold_n) {
  SensorMap s;
  for (const std::string& j : joints) {
    s.joint_qpos.push_back(model.qposAddress(j));
    s.joint_dof.push_back(model.dofAddress(j));
  }
  if (!pitch_joint.empty()) {
    s.pitch_qpos = model.qposAddress(pitch_joint);
    s.pitch_dof = model.dofAddress(pitch_joint);
  }
  if (!attitude_joint.empty()) {
    if (model.mj()->jnt_type[model.jointId(attitude_joint)] != mjJNT_FREE)
      throw std::invalid_argument("attitude joint '" + attitude_joint + "' is not a free joint");
    s.attitude_qpos = model.qposAddress(attitude_joint) + 3;  // after the position
    s.attitude_dof = model.dofAddress(attitude_joint) + 3;
  }
  s.contact_switch_threshold_n = threshold_n;
  return s;
}

Sensors SensorMap::read(const mjData* d, double t_s, const std::vector<ContactForce>& contacts) const {
  Sensors s;
  s.t_s = t_s;
  const int n = static_cast<int>(joint_qpos.size());
  s.joint_angles_rad.resize(n);
  s.joint_rates_rad_s.resize(n);
  for (int i = 0; i < n; ++i) {
    s.joint_angles_rad(i) = d->qpos[joint_qpos[i]];
    s.joint_rates_rad_s(i) = d->qvel[joint_dof[i]];
  }
  if (pitch_qpos >= 0) {
    s.body_pitch_rad = d->qpos[pitch_qpos];
    s.body_pitch_rate_rad_s = d->qvel[pitch_dof];
  }
  if (attitude_qpos >= 0) {
    s.body_attitude = Eigen::Map<const Eigen::Vector4d>(d->qpos + attitude_qpos);
    s.body_gyro_rad_s = Eigen::Map<const Eigen::Vector3d>(d->qvel + attitude_dof);
  }
  for (const auto& c : contacts) s.foot_contact.push_back(c.normal_n > contact_switch_threshold_n);
  return s;
}

}  // namespace vmc
