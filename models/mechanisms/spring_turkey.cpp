#include "models/mechanisms/spring_turkey.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace vmc {

// Why the map of the header holds. In the simulator a link's absolute angle phi (clockwise, from
// straight down) points the link down along (-sin phi, -cos phi): the thigh at phi_1 = pitch + hip,
// the shin at phi_2 = phi_1 + knee. Eq 3.1 points the tibia from the foot up along
// (-sin a, cos a) and the femur from the knee up along (-sin(a + k), cos(a + k)), so its angles are
// counter-clockwise from straight up. Up along a link whose down direction is phi is
// (sin phi, cos phi) = (-sin(-phi), cos(-phi)):
//   a = -phi_2 = -(pitch + hip + knee),   a + k = -phi_1   =>   k = knee.
// The body's counter-clockwise angle is -pitch = -phi_1 + hip = a + k + hip, so h = hip, and
// theta = -(a + k + h) = pitch.

Eigen::Vector3d thesisLegAngles(const SpringTurkeyLegJoints& q) {
  return thesisLegAnglesJacobian() * Eigen::Vector3d(q.pitch_rad, q.hip_rad, q.knee_rad);
}

Eigen::Matrix3d thesisLegAnglesJacobian() {
  Eigen::Matrix3d m;
  m << -1.0, -1.0, -1.0,  // theta_a
      0.0, 0.0, 1.0,      // theta_k
      0.0, 1.0, 0.0;      // theta_h
  return m;
}

SerialChain springTurkeyLegChain(const SpringTurkeyGeometry& g, double pitch_rad, double hip_rad, double knee_rad) {
  return singleLegChain(g.planarLeg(), thesisLegAngles({pitch_rad, hip_rad, knee_rad}));
}

Eigen::Vector2d springTurkeyFootFromHip(const SpringTurkeyGeometry& g, const SpringTurkeyLegJoints& q) {
  return -springTurkeyLegChain(g, q.pitch_rad, q.hip_rad, q.knee_rad).X.head<2>();
}

Eigen::Matrix<double, 2, 3> springTurkeyFootJacobian(const SpringTurkeyGeometry& g, const SpringTurkeyLegJoints& q) {
  const SerialChain c = springTurkeyLegChain(g, q.pitch_rad, q.hip_rad, q.knee_rad);
  return -c.J.topRows<2>() * thesisLegAnglesJacobian();
}

namespace {

double wrapToPi(double angle_rad) {
  const double wrapped = std::remainder(angle_rad, 2.0 * M_PI);
  return wrapped <= -M_PI ? wrapped + 2.0 * M_PI : wrapped;
}

std::string metres(double v) { return std::to_string(v) + " m"; }

/// The knee angle for a hip-foot distance, or a named SingularConfiguration where none exists.
double kneeForReach(const PlanarLegGeometry& leg, double reach_m) {
  const double l1 = leg.tibia_m, l2 = leg.femur_m, tol = 1e-12 * (l1 + l2);
  if (reach_m > l1 + l2 + tol)
    throw SingularConfiguration("foot out of reach (|foot - hip| = " + metres(reach_m) +
                                " > thigh + shin = " + metres(l1 + l2) + ")");
  if (reach_m < tol) throw SingularConfiguration("foot at the hip (hip angle undefined)");
  if (reach_m < std::abs(l1 - l2) - tol)
    throw SingularConfiguration("foot too close to the hip (|foot - hip| = " + metres(reach_m) +
                                " < |thigh - shin| = " + metres(std::abs(l1 - l2)) + ")");
  const double cos_knee = (reach_m * reach_m - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  return std::acos(std::clamp(cos_knee, -1.0, 1.0));  // >= 0: the knee-forward branch
}

}  // namespace

SpringTurkeyHipKnee springTurkeyLegInverseKinematics(const SpringTurkeyGeometry& g, double pitch_rad,
                                                     const Eigen::Vector2d& foot_from_hip_m) {
  // Solve eq 3.1 for (theta_a, theta_k) given X(0:1) = hip - foot, then map back to the joints.
  const PlanarLegGeometry leg = g.planarLeg();
  const double x = -foot_from_hip_m(0), z = -foot_from_hip_m(1);
  const double knee = kneeForReach(leg, std::hypot(x, z));
  // (z, -x) = L1 (cos a, sin a) + L2 (cos(a + k), sin(a + k)) = rotation by a of (L1 + L2 cos k, L2 sin k).
  const double ankle =
      std::atan2(-x, z) - std::atan2(leg.femur_m * std::sin(knee), leg.tibia_m + leg.femur_m * std::cos(knee));
  // theta_a = -(pitch + hip + knee)  =>  hip = -theta_a - pitch - knee.
  return {wrapToPi(-ankle - pitch_rad - knee), knee};
}

}  // namespace vmc
