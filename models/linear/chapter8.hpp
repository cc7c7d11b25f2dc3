#pragma once
// The thesis's chapter 8 example: a point mass M_r under a virtual spring-damper, driven by an SEA.

#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

/// Defaults are the values listed under eq 8.9 and used in Figure 8-1.
struct Chapter8Parameters {
  double ks = 10.0;     ///< SEA spring stiffness k_s (N/m)
  double wn = 30.0;     ///< SEA force bandwidth w_n (rad/s)
  double zn = 0.7071;   ///< SEA damping ratio zeta_n
  double mr = 10.0;     ///< robot mass M_r (kg), R = 1 / (M_r s^2)  (8.2)
  double zv = 0.7071;   ///< desired damping ratio zeta_v
  double wv = 5.0;      ///< desired natural frequency w_v (rad/s)
};

/// k_v = M_r w_v^2 and b_v = 2 zeta_v w_v M_r, so that CL = 1 / (M_r (s^2 + 2 zeta_v w_v s + w_v^2))  (8.3).
LinearVirtualModel chapter8VirtualModel(const Chapter8Parameters& p);
LinearRobot pointMassRobot(double mass_kg);
/// The full problem with the normalized SEA of eqs 8.4-8.5.
LinearVmcProblem chapter8Problem(const Chapter8Parameters& p);

}  // namespace vmc
