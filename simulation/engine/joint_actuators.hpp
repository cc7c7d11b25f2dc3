#pragma once
// Actuators in the loop, one per actuated joint: the nonlinear-simulation counterpart of the
// linear actuator models of thesis chapter 6 (models/actuators/actuator.hpp).
//
//  ideal        tau = sat(tau_d)
//  bandlimited  d tau / dt = w_b (sat(tau_d) - tau)                       G = w_b / (s + w_b), Z = 0
//  sea          the physical SEA of Figure 6-1 (B_s = 0) with the PD force compensator of
//               seaPhysical():  F_l = k_s (x_m - theta),  M_m x_m'' = F_m - F_l,
//               F_m = F_d + K_p (F_d - F_l) + K_d d/dt (F_d - F_l).
//               States x_m and w = M_m x_m' - K_d F_d. With w the derivative of the (held, jumping)
//               command never has to be formed:  w' = (1 + K_p)(F_d - F_l) - K_d k_s (x_m' - theta'),
//               x_m' = (w + K_d F_d) / M_m. This realises exactly the G(s), Z(s) that
//               seaPhysical(seaPhysicalFromNormalized(k_s, w_n, zeta_n, M_m)) reports (tested).
//
// Limits: sat() clips the command to +-torque_limit, and a linear torque-speed curve removes
// torque in the direction of motion above half the velocity limit (zero at the limit):
//   tau_max(v) = torque_limit * clamp(2 (1 - |v| / v_max), 0, 1)  when tau_d and v share a sign.

#include <limits>
#include <string>

#include "models/actuators/actuator.hpp"

namespace vmc {

enum class ActuatorKind { kIdeal, kSea, kBandlimited };

/// "ideal" | "sea" | "bandlimited"; throws ParameterError naming `field` otherwise.
ActuatorKind parseActuatorKind(const std::string& field, const std::string& text);
std::string actuatorKindName(ActuatorKind k);

struct JointActuatorSpec {
  std::string joint;
  ActuatorKind kind = ActuatorKind::kIdeal;
  double torque_limit_n_m = std::numeric_limits<double>::infinity();
  double velocity_limit_rad_s = std::numeric_limits<double>::infinity();
  // SEA, as eqs 6.2-6.3 plus the motor inertia that makes the physical states.
  double sea_spring_n_m_per_rad = 150.0;
  double sea_natural_frequency_rad_s = 2.0 * 3.14159265358979 * 20.0;
  double sea_damping_ratio = 0.7;
  double sea_motor_inertia_kg_m2 = 0.05;
  // Bandlimited torque source.
  double bandwidth_rad_s = 2.0 * 3.14159265358979 * 20.0;

  int stateCount() const;
  ActuatorModel linearModel() const;  ///< the (G, Z) the analysis reports for this actuator
};

void validate(const JointActuatorSpec& spec);

/// The command after the torque limit and the torque-speed curve; `saturated` set when clipped.
double limitedCommand(const JointActuatorSpec& spec, double tau_d, double joint_rate, bool* saturated);

/// Torque on the joint from the actuator's states (for ideal: the limited command itself).
double actuatorTorque(const JointActuatorSpec& spec, const double* state, double command, double theta);

/// d state / dt.
void actuatorDerivative(const JointActuatorSpec& spec, const double* state, double command, double theta,
                        double theta_dot, double* state_dot);

/// States at rest holding `tau` with the joint at theta, moving at theta_dot.
void actuatorInitialState(const JointActuatorSpec& spec, double tau, double theta, double theta_dot, double* state);

/// Energy stored in the actuator (SEA spring + motor kinetic energy) and power the motor delivers.
double actuatorStoredEnergy(const JointActuatorSpec& spec, const double* state, double command, double theta);
double motorPower(const JointActuatorSpec& spec, const double* state, double command, double theta, double theta_dot);

}  // namespace vmc
