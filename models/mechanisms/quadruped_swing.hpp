#pragma once
// Swing phase of the trot (Zhang et al. 2016, section 4.1): where a swing foot lands (eqs 27-28)
// and the path it follows there (eqs 29-30), in the body frame {O_b} of quadruped_trot.hpp.
//
// Eq 29 (x; y "is planned the same way"): from lift-off (x0, rate xd0) a parabola over [0, T_f/4)
// that pulls the foot slightly back and returns it to x0 moving at -xd0; a cubic over
// [T_f/4, 3T_f/4) to the landing coordinate x_T, arriving at rest; x_T after that.
// Eq 30 (z): a cubic over [0, T_f/2) from z0 (at rest) to the apex z_h (at rest), then a parabola
// through z0 at T_f that keeps descending vertically after it ("until the foot touches down":
// Figure 4's D1, D2, D3).
// Both are continuous in position and velocity at every boundary (derived in quadruped_swing.cpp,
// checked by tests/mechanisms/quadruped_swing_test.cpp); the printed coefficients are correct.
//
// Eqs 27-28 give the landing point relative to the leg's hip (the roll joint, (delta l, lambda w) in
// {O_b}: a foot landing there, straight under it, is the neutral stance):
//   y_T = v_y T_s / 2 + k_vy (v_y - v_yd)     (27, Raibert's foot placement for the lateral speed)
//   x_T = v_xd T_s / 2                        (28, forward speed is the support phase's job)

#include <Eigen/Dense>

#include "models/mechanisms/quadruped_trot.hpp"

namespace vmc {

/// A coordinate of the reference and its rate.
struct AxisReference {
  double position = 0.0;  ///< m
  double velocity = 0.0;  ///< m/s
};

/// Eq 29 for one horizontal axis at time t >= 0 since lift-off (t beyond 3 T_f / 4: held at x_T).
AxisReference swingHorizontal(double x0_m, double xd0_m_s, double x_T_m, double T_f_s, double t_s);

/// Eq 30 at time t >= 0 since lift-off (beyond T_f it keeps descending on the same parabola).
AxisReference swingVertical(double z0_m, double z_h_m, double T_f_s, double t_s);

/// One swing: where it started, where it lands, how high and how long. All in {O_b}.
struct SwingTrajectory {
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();             ///< foot at lift-off (x0, y0, z0)
  Eigen::Vector3d start_velocity_m_s = Eigen::Vector3d::Zero();  ///< its rate (xd0, yd0; z unused)
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();            ///< (x_T, y_T), eqs 27-28 plus the hip
  double apex_z_m = -0.5;                                        ///< z_h
  double duration_s = 0.5;                                       ///< T_f

  /// The foot's reference position and velocity at time t since lift-off.
  void reference(double t_s, Eigen::Vector3d* position_m, Eigen::Vector3d* velocity_m_s) const;
};

/// Eqs 27-28: the landing point (x_T, y_T) of `leg` in {O_b}, i.e. the hip's (delta l, lambda w) plus
/// (v_xd T_s / 2, v_y T_s / 2 + k_vy (v_y - v_yd)). v_y is the measured lateral speed (m/s).
Eigen::Vector2d footPlacement(const QuadrupedGeometry& g, Leg leg, double vx_command_m_s, double vy_m_s,
                              double vy_command_m_s, double stance_time_s, double k_vy_s);

}  // namespace vmc
