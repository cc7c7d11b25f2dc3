#pragma once
// The chapter-4 foot (thesis section 3.3, eqs 3.18-3.24) in the simulator's coordinates
// (models/robots/foot.xml). Pure Eigen: the controller's own model, no simulator include.
//
// Sign conventions (those of eqs 3.18-3.21, which the MJCF model reproduces exactly):
//   theta_t, theta_a  toe and ankle joints, counter-clockwise seen with x forward (right), z up.
//                     theta_t = 0: toe and foot links in line; theta_a = 0: upper link folded back
//                     along the foot link (the singular "fully extended ankle", det = L1 L2 sin theta_a);
//                     upright upper link on a flat foot is theta_a = -pi/2.
//   theta_f           the toe frame {A} from the world {O}, CLOCKWISE (R_OA of eq 3.20 turns +x_A
//                     toward -z); it is MuJoCo's root_pitch about +y. {A} sits at the toe joint with
//                     +x_A from the toe joint to the toe tip.
//   theta_b           body angle of the substitution after eq 3.24, theta_f = theta_b + theta_t + theta_a:
//                     clockwise, zero with the upper link pointing back (-x), pi/2 upright. The
//                     upper link's own pitch (clockwise from upright, as MuJoCo's) is theta_b - pi/2.
// MuJoCo qpos = (x_A, z_A, theta_f, theta_t, theta_a): the toe joint's world position (m), then the
// thesis angles themselves (the ankle hinge has ref = -pi/2 so that qpos is theta_a, not an offset).

#include <Eigen/Dense>

#include "models/mechanisms/planar_legs.hpp"

namespace vmc {

/// The MJCF model's numbers beyond eq 3.18's two links.
struct FootModelGeometry {
  FootGeometry links{0.1, 0.3};     ///< L1 toe joint to ankle, L2 ankle to top {B} (m)
  double toe_length_m = 0.05;       ///< toe joint to toe tip
  double contact_radius_m = 0.005;  ///< of the toe_tip, ball and heel contact sites
};

/// qpos indices of models/robots/foot.xml.
enum FootQpos : int { kFootRootX = 0, kFootRootZ = 1, kFootPitch = 2, kFootToe = 3, kFootAnkle = 4, kFootNq = 5 };

struct FootAngles {
  double toe_rad = 0.0;    ///< theta_t
  double ankle_rad = 0.0;  ///< theta_a
  double foot_rad = 0.0;   ///< theta_f
  Eigen::Vector2d toeAnkle() const { return {toe_rad, ankle_rad}; }
  /// theta_b = theta_f - theta_t - theta_a (the substitution after eq 3.24).
  double body_rad() const { return foot_rad - toe_rad - ankle_rad; }
};

/// (theta_t, theta_a, theta_f) from the simulator's qpos (size kFootNq; throws std::invalid_argument otherwise).
FootAngles footAnglesFromQpos(const Eigen::VectorXd& qpos);

/// Eq 3.21: top of the upper link ({B}) minus the toe joint ({A}), world (x, z) in m.
Eigen::Vector2d footTopFromToeJoint(const FootGeometry& g, const FootAngles& q);

/// Eq 3.22: d(top - toe joint)/d(theta_t, theta_a) in world coordinates at fixed theta_f (m/rad).
Eigen::Matrix2d footTopJacobianInWorld(const FootGeometry& g, const FootAngles& q);

}  // namespace vmc
