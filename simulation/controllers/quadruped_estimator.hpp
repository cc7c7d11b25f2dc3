#pragma once
// What the trotting quadruped knows about its torso, from the sensors it has: joint encoders, an IMU
// (attitude quaternion and body-frame angular rate) and four foot switches. It has no global
// position or velocity sensor: the torso's velocity comes from the legs standing on the ground.
//
// Attitude: Z-Y-X Euler angles (yaw phi_z, pitch phi_y, roll phi_x) of R_WB = R_z R_y R_x, so that
// pitch > 0 is nose down, as in eqs (12)-(14) (gravity in {O_b} = R^T (0, 0, -M g)).
//
// Leg odometry: a foot standing still on the ground has zero world velocity. Its position in {O_b}
// is p = footPosition(q) (eq 1), so 0 = v_O + omega x p + J q_dot in {O_b}, i.e.
//   v_O = -(J q_dot + omega x p)          (per planted leg; averaged over the planted legs)
// with omega the gyro (body frame). A slipping or just-landed foot violates the assumption; the
// controller low-pass filters the average.

#include <array>
#include <optional>

#include <Eigen/Dense>

#include "models/mechanisms/quadruped_trot.hpp"
#include "simulation/controllers/controller.hpp"

namespace vmc {

struct TorsoAttitude {
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  ///< body to world
};

/// From the IMU quaternion (w, x, y, z), normalised here.
TorsoAttitude attitudeFromQuaternion(const Eigen::Vector4d& q_wxyz);

/// (roll, pitch, yaw) rates from the body-frame angular rate: omega_B = E(roll, pitch) d(angles)/dt
/// inverted (singular at pitch = +-pi/2, far outside a trot).
Eigen::Vector3d eulerRates(const TorsoAttitude& a, const Eigen::Vector3d& gyro_rad_s);

/// The legs' joint angles and rates from the sensors, in quadrupedJointNames() order (leg-major:
/// roll, pitch, knee).
Eigen::Vector3d legJoints(const Sensors& s, Leg leg);
Eigen::Vector3d legJointRates(const Sensors& s, Leg leg);

/// Torso velocity in {O_b} from one planted leg (see the header comment).
Eigen::Vector3d plantedLegVelocity(const QuadrupedGeometry& g, const Sensors& s, Leg leg);

/// The average over the legs marked planted; nullopt when none is.
std::optional<Eigen::Vector3d> legOdometry(const QuadrupedGeometry& g, const Sensors& s, const std::array<bool, 4>& planted);

/// A velocity in {O_b} expressed in the heading frame (world axes turned by the yaw only): R_z^T R_WB v.
Eigen::Vector3d headingFrame(const TorsoAttitude& a, const Eigen::Vector3d& v_body);

}  // namespace vmc
