#include "simulation/controllers/quadruped_estimator.hpp"

#include <algorithm>
#include <cmath>

namespace vmc {

TorsoAttitude attitudeFromQuaternion(const Eigen::Vector4d& q) {
  TorsoAttitude a;
  a.R_WB = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
  const Eigen::Matrix3d& R = a.R_WB;
  // R = R_z(yaw) R_y(pitch) R_x(roll): R(2,0) = -sin(pitch), R(2,1) = cos(pitch) sin(roll), ...
  a.pitch_rad = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  a.roll_rad = std::atan2(R(2, 1), R(2, 2));
  a.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  return a;
}

// omega_B = (roll' - sin(p) yaw', cos(r) pitch' + sin(r) cos(p) yaw', -sin(r) pitch' + cos(r) cos(p) yaw').
Eigen::Vector3d eulerRates(const TorsoAttitude& a, const Eigen::Vector3d& w) {
  const double sr = std::sin(a.roll_rad), cr = std::cos(a.roll_rad), cp = std::cos(a.pitch_rad), tp = std::tan(a.pitch_rad);
  return {w.x() + sr * tp * w.y() + cr * tp * w.z(), cr * w.y() - sr * w.z(), (sr * w.y() + cr * w.z()) / cp};
}

Eigen::Vector3d legJoints(const Sensors& s, Leg leg) { return s.joint_angles_rad.segment<3>(3 * static_cast<int>(leg)); }
Eigen::Vector3d legJointRates(const Sensors& s, Leg leg) { return s.joint_rates_rad_s.segment<3>(3 * static_cast<int>(leg)); }

Eigen::Vector3d plantedLegVelocity(const QuadrupedGeometry& g, const Sensors& s, Leg leg) {
  const Eigen::Vector3d q = legJoints(s, leg);
  const Eigen::Vector3d p = footPosition(g, leg, q);
  return -(legJacobian(g, leg, q) * legJointRates(s, leg) + s.body_gyro_rad_s.cross(p));
}

std::optional<Eigen::Vector3d> legOdometry(const QuadrupedGeometry& g, const Sensors& s, const std::array<bool, 4>& planted) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int i = 0; i < 4; ++i)
    if (planted[i]) sum += plantedLegVelocity(g, s, static_cast<Leg>(i)), ++n;
  if (n == 0) return std::nullopt;
  return sum / n;
}

Eigen::Vector3d headingFrame(const TorsoAttitude& a, const Eigen::Vector3d& v_body) {
  return Eigen::AngleAxisd(-a.yaw_rad, Eigen::Vector3d::UnitZ()) * (a.R_WB * v_body);
}

}  // namespace vmc
