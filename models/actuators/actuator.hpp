#pragma once
// Linear actuator models for the realisability analysis (thesis chapter 6).
//
// Every actuator is the pair (G, Z) of Figure 6-2 b):  tau = G(s) tau_d + Z(s) theta,
// where tau_d is the desired joint torque, theta the joint (load) position, and tau the torque
// actually applied to the robot. With this sign convention (the one of eq 6.3 and 7.4) a
// spring-like output impedance is negative: an SEA at high frequency is its spring to ground,
// Z -> -k_s, so the robot feels VM' = G VM - Z -> +k_s, a restoring spring.
// G and Z come from one block diagram and share its characteristic polynomial; the builders keep
// that denominator identical in both so that VM' and the closed loop stay at the true order.

#include <string>

#include "lti/transfer_function.hpp"

namespace vmc {

struct ActuatorModel {
  std::string name;
  TransferFunction G;  ///< desired torque -> actual torque (dimensionless)
  TransferFunction Z;  ///< load position -> actual torque (N/m or N m/rad), sign as above

  /// 1 - G as (den - num) / den: exact where G -> 1 (low frequency), where evaluating 1 - G(s)
  /// in floating point would cancel catastrophically.
  TransferFunction gainDefect() const { return {G.den() - G.num(), G.den()}; }

  /// G = g_num / den and Z = z_num / den over one denominator: the shared one when G and Z have it
  /// (as every builder here guarantees), else the product of the two.
  struct CommonDenominator {
    Polynomial den, g_num, z_num;
  };
  CommonDenominator commonDenominator() const;
};

/// Normalized SEA of eqs 6.2-6.3:
///   G = (2 zeta_n w_n s + w_n^2) / (s^2 + 2 zeta_n w_n s + w_n^2)
///   Z = -k_s s^2 / (s^2 + 2 zeta_n w_n s + w_n^2)
ActuatorModel seaNormalized(double spring_stiffness_ks, double w_n_rad_s, double zeta_n);

/// Physical SEA of Figure 6-1 (SI units; for a rotary joint read kg as kg m^2 and N as N m).
struct SeaPhysicalParameters {
  double motor_mass_kg = 0.0;               ///< M_m (or motor inertia reflected through the gearing)
  double spring_stiffness_n_per_m = 0.0;    ///< k_s
  double spring_damping_n_s_per_m = 0.0;    ///< B_s, damping in parallel with the spring
  double compensator_kp = 0.0;              ///< K_c(s) = K_p + K_d s acting on the force error
  double compensator_kd_s = 0.0;
};

/// Derivation (our re-derivation of Figure 6-1; the thesis prints only the normalized result):
///   spring force on the load  F_l = K(s)(x_m - x_l),  K(s) = k_s + B_s s
///   motor                     M_m s^2 x_m = F_m - F_l
///   motor command             F_m = F_d + K_c(s)(F_d - F_l)   (feedforward plus PD on the error)
/// eliminating x_m:   F_l = G F_d + Z x_l  with
///   G = K (1 + K_c) / (M_m s^2 + K (1 + K_c)),   Z = -K M_m s^2 / (M_m s^2 + K (1 + K_c)).
/// With B_s = 0 this is eqs 6.2-6.3 with w_n^2 = k_s (1 + K_p) / M_m and 2 zeta_n w_n = k_s K_d / M_m.
/// With B_s > 0, Z is improper (a damper B_s M_m / (M_m + B_s K_d) to ground at high frequency).
ActuatorModel seaPhysical(const SeaPhysicalParameters& p);

/// The physical parameters (B_s = 0) whose SEA equals seaNormalized(k_s, w_n, zeta_n) for a motor mass M_m.
SeaPhysicalParameters seaPhysicalFromNormalized(double spring_stiffness_ks, double w_n_rad_s, double zeta_n,
                                                double motor_mass_kg);

/// A perfect torque source: G = 1, Z = 0.
ActuatorModel idealTorqueSource();

/// A generic torque source with first-order force bandwidth: G = w_b / (s + w_b), Z = 0.
ActuatorModel bandlimitedTorqueSource(double bandwidth_rad_s);

}  // namespace vmc
