#pragma once
// Large-force bandwidth of a series elastic actuator (Robinson, "Design and analysis of series
// elasticity in closed-loop actuator force control", MIT PhD thesis 2000, ch. 3): the highest
// frequency at which the actuator can produce a force of amplitude F against a fixed load before
// the motor's force saturates. It is a property of the hardware (M_m, k_s, B_s, F_sat), independent
// of the force controller: with the load fixed (x_l = 0) the spring force is F = K(s) x_m with
// K(s) = k_s + B_s s, and the motor must supply F_m = (M_m s^2 + K(s)) x_m, so at s = j w
//   |F_m| / |F| = |k_s - M_m w^2 + j B_s w| / |k_s + j B_s w|.
// Setting |F_m| = F_sat and u = w^2 (rho = F_sat / F) gives the quadratic (derived here; with
// B_s = 0 it is Robinson's w = sqrt(k_s (1 + F_sat/F) / M_m))
//   M_m^2 u^2 - (2 k_s M_m + (rho^2 - 1) B_s^2) u + k_s^2 (1 - rho^2) = 0,
// whose largest root is the answer. Above it the required motor force exceeds F_sat for good.

namespace vmc {

/// rad/s; 0 when no frequency reaches the force (F > F_sat and a damper too strong for the
/// spring-mass resonance to make up the difference). Throws std::invalid_argument unless
/// M_m, k_s, F_sat, F > 0 and B_s >= 0.
double largeForceBandwidth(double motor_mass_kg, double spring_stiffness_n_per_m, double spring_damping_n_s_per_m,
                           double motor_force_limit_n, double force_amplitude_n);

}  // namespace vmc
