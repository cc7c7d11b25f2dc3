#pragma once
// The project's compliant ground contact (replaces MuJoCo's contact solver in the CVODE engine).
//
// Per contact point (a sphere of radius r at a site):
//   gap            g = z - r - h(x, y)                       (m; < 0 means penetration d = -g)
//   normal force   f_n = max(0, k d + c d_dot)               never pulls
//   friction       f_t = -mu f_n v_t / sqrt(|v_t|^2 + v_reg^2)   regularized Coulomb
// Restitution e maps to damping through the linear spring-damper's coefficient of restitution:
//   zeta = -ln e / sqrt(pi^2 + ln^2 e),  c = 2 zeta sqrt(k m_ref)
// with m_ref the mass the contact is tuned for (for a robot, its mass over its feet).
// The ground is a height profile along x: a constant slope, steps (a height change at x_i) and ramps
// (a height change spread linearly over [x_i, x_i + L_i]); the normal follows the local gradient.
// A step's vertical face is not modelled: the height jumps and the normal stays vertical there.

#include <vector>

#include <Eigen/Dense>

namespace vmc {

struct GroundStep {
  double x_m = 0.0;       ///< where the step starts
  double rise_m = 0.0;    ///< height added for x >= x_m (negative: a step down)
};

struct GroundRamp {
  double x_m = 0.0;       ///< where the ramp starts
  double length_m = 1.0;  ///< horizontal length over which it rises (> 0)
  double rise_m = 0.0;    ///< height added at its end and beyond (negative: downhill)
};

struct GroundProfile {
  double slope_rad = 0.0;            ///< uphill along +x
  std::vector<GroundStep> steps;
  std::vector<GroundRamp> ramps;
  double height(double x_m) const;
  double gradient(double x_m) const;         ///< dh/dx (steps excluded: their faces are not modelled)
  Eigen::Vector3d normal(double x_m) const;  ///< unit, pointing out of the ground
  bool flat() const { return slope_rad == 0.0 && steps.empty() && ramps.empty(); }
};

/// Throws ParameterError naming the field for a non-finite value or a ramp of length <= 0.
void validate(const GroundProfile& g);

struct ContactParameters {
  double stiffness_n_per_m = 2.0e4;
  double restitution = 0.2;          ///< in (0, 1]
  double reference_mass_kg = 5.0;    ///< m_ref of the damping above
  double friction_coefficient = 0.8; ///< mu
  double slip_velocity_m_s = 0.001;  ///< v_reg: friction reaches 1/sqrt(2) of mu f_n at this slip speed (creep below it)
  double damping() const;            ///< c (N s/m)
};

/// Throws ParameterError naming the field for non-physical values.
void validate(const ContactParameters& p);

struct ContactForce {
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  ///< on the robot, world frame
  double normal_n = 0.0;
  double gap_m = 0.0;
  /// k d + c d_dot evaluated also out of contact (continuous in the state): where it crosses zero
  /// inside contact the normal force law kinks (lift-off); a root function for the integrator.
  double normal_law_n = 0.0;
  bool in_contact() const { return normal_n > 0.0; }
};

/// The force on one contact point at world position p (sphere centre) with velocity v.
ContactForce groundContactForce(const GroundProfile& ground, const ContactParameters& params, double radius_m,
                                const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s);

/// d f / d p and d f / d v of groundContactForce (3 x 3 each, zero out of contact): what makes the
/// dynamics stiff (the friction's slope mu f_n / v_reg at stick, the spring k and damper c), for
/// an implicit integrator's Newton matrix. With gap g = n.(p - ground) - r, f_n = -k g - c n.v,
/// u = v_t / rho, v_t = P v, P = I - n n^T, rho = sqrt(|v_t|^2 + v_reg^2), f = f_n (n - mu u):
///   d f / d p = -k (n - mu u) n^T
///   d f / d v = -c (n - mu u) n^T - mu f_n (I / rho - v_t v_t^T / rho^3) P
/// (a step's height jump has no derivative; the slope's normal is constant).
struct ContactJacobian {
  Eigen::Matrix3d d_position = Eigen::Matrix3d::Zero(), d_velocity = Eigen::Matrix3d::Zero();
};
ContactJacobian groundContactJacobian(const GroundProfile& ground, const ContactParameters& params, double radius_m,
                                      const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s);

}  // namespace vmc
