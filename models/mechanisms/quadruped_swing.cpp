#include "models/mechanisms/quadruped_swing.hpp"

namespace vmc {

// Eq 29 as printed. With T = T_f, D = x_T - x0 and the pieces
//   [0, T/4):      x = -4 xd0/T t^2 + xd0 t + x0
//   [T/4, 3T/4):   x = a t^3 + b t^2 + c t + d,
//                  a = (-4 T xd0 - 16 x_T + 16 x0)/T^3, b = (7 T xd0 + 24 x_T - 24 x0)/T^2,
//                  c = (-15 T xd0 - 36 x_T + 36 x0)/(4 T), d = (9 T xd0 + 16 x_T)/16
// the joins are: at T/4 both pieces give x0 and rate -xd0; at 3T/4 the cubic gives x_T at rate 0.
AxisReference swingHorizontal(double x0, double xd0, double x_T, double T, double t) {
  AxisReference r;
  if (t < 0.25 * T) {
    r.position = -4.0 * xd0 / T * t * t + xd0 * t + x0;
    r.velocity = -8.0 * xd0 / T * t + xd0;
  } else if (t < 0.75 * T) {
    const double a = (-4.0 * T * xd0 - 16.0 * x_T + 16.0 * x0) / (T * T * T);
    const double b = (7.0 * T * xd0 + 24.0 * x_T - 24.0 * x0) / (T * T);
    const double c = (-15.0 * T * xd0 - 36.0 * x_T + 36.0 * x0) / (4.0 * T);
    const double d = (9.0 * T * xd0 + 16.0 * x_T) / 16.0;
    r.position = ((a * t + b) * t + c) * t + d;
    r.velocity = (3.0 * a * t + 2.0 * b) * t + c;
  } else {
    r.position = x_T;
  }
  return r;
}

// Eq 30 as printed, with D = z0 - z_h (< 0 for an apex above the start):
//   [0, T/2):  z = 16 D/T^3 t^3 - 12 D/T^2 t^2 + z0      (rate 0 at 0 and T/2, z_h at T/2)
//   [T/2, ..): z = 4 D/T^2 t^2 - 4 D/T t + z0            (z_h at rate 0 at T/2, z0 at T, then below)
AxisReference swingVertical(double z0, double z_h, double T, double t) {
  const double D = z0 - z_h;
  AxisReference r;
  if (t < 0.5 * T) {
    r.position = (16.0 * D / T * t - 12.0 * D) / (T * T) * t * t + z0;
    r.velocity = (48.0 * D / T * t - 24.0 * D) / (T * T) * t;
  } else {
    r.position = 4.0 * D / (T * T) * t * t - 4.0 * D / T * t + z0;
    r.velocity = 8.0 * D / (T * T) * t - 4.0 * D / T;
  }
  return r;
}

void SwingTrajectory::reference(double t, Eigen::Vector3d* p, Eigen::Vector3d* v) const {
  const AxisReference x = swingHorizontal(start_m.x(), start_velocity_m_s.x(), target_m.x(), duration_s, t);
  const AxisReference y = swingHorizontal(start_m.y(), start_velocity_m_s.y(), target_m.y(), duration_s, t);
  const AxisReference z = swingVertical(start_m.z(), apex_z_m, duration_s, t);
  *p = Eigen::Vector3d(x.position, y.position, z.position);
  *v = Eigen::Vector3d(x.velocity, y.velocity, z.velocity);
}

Eigen::Vector2d footPlacement(const QuadrupedGeometry& g, Leg leg, double vx_command, double vy, double vy_command,
                              double stance_time, double k_vy) {
  const double x_T = vx_command * stance_time / 2.0;                              // eq 28
  const double y_T = vy * stance_time / 2.0 + k_vy * (vy - vy_command);           // eq 27
  return {legDelta(leg) * g.l + x_T, legLambda(leg) * g.w + y_T};
}

}  // namespace vmc
