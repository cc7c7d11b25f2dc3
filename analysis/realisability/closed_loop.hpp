#pragma once
// State-space realisation of the closed loop of Figure 6-2 b), for poles, zeros and time responses.
//
// States  x = [theta; theta_dot; actuator states].  Each actuator i is realised once, in
// observable form over its own characteristic polynomial, with inputs (tau_d_i, theta_dot_i):
//   tau_i = G_i tau_d_i + Z_i(0) theta_i + [(Z_i - Z_i(0)) / s] theta_dot_i
// Feeding theta_dot rather than theta keeps an SEA with spring damping (Z improper by one
// degree, a damper to ground) realisable, and splitting off Z(0) adds no pole at s = 0.
// The result is minimal when the actuators' G and Z share their denominator (as every builder in
// models/actuators guarantees), so eig(A) are exactly the closed-loop poles: the roots of
// det(diag(den_i) (M s^2 + D s + K) + diag(num_G_i) VM - diag(num_Z_i)), the generalised
// characteristic polynomial of eq 8.9 (with +k_s, see linear_vmc_system.hpp).

#include "lti/state_space.hpp"
#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

/// CL': environment torque -> joint positions, with the actuators of the problem.
StateSpace actualClosedLoopSystem(const LinearVmcProblem& p);
/// CL: the same with perfect torque sources.
StateSpace desiredClosedLoopSystem(const LinearVmcProblem& p);

/// True when every pole has real part < -tol * max(1, |pole|).
bool isStable(const std::vector<Complex>& poles, double tol = 1e-10);

}  // namespace vmc
