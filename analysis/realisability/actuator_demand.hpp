#pragma once
// What a virtual model asks of its actuator: the peak actuator torque, SEA spring deflection and
// motor speed of one joint in response to a stated reference of the virtual set point. These are
// continuous outputs an optimiser can constrain ("the knee never asks for more than 18 N m").
//
// The reference enters through the virtual spring only, tau_d = k_v (x_ref - x) - b_v dx/dt (a set
// point, not a trajectory: the damper acts on the joint velocity, so a step asks for no impulse).
// With the polynomials of prepared_problem.hpp (G = g/a, Z = z/a, 1/R = r, P = r a + g v - z) and
// no environment force, eliminating tau = G tau_d + Z x and r x = tau gives
//   x / x_ref     = g k_v / P
//   tau / x_ref   = r g k_v / P                       (the torque the actuator applies)
//   (x_m - x)/x_ref = r g k_v / (P K),  K = k_s + B_s s  (spring force tau = K (x_m - x), Figure 6-1)
//   dx_m/dt / x_ref = s g k_v (K + r) / (P K)
// A rigid actuator (ideal, bandlimited) has no spring: deflection 0 and x_m = x.
//
// Step: the exact response of the realisation of these transfer functions (matrix exponential,
// time_response.hpp), sampled at <= 1/4 of the fastest pole's time constant over ten of the slowest
// decay times, and each peak refined by golden-section search between its neighbouring samples.
// For an unstable CL' the peaks grow with that finite horizon (continuous in the parameters, but
// constrain stability alongside). Sine: the steady-state amplitude A |H(j w)| (exact).

#include <optional>

#include "analysis/realisability/prepared_problem.hpp"

namespace vmc {

struct SetPointReference {
  enum class Signal { kStep, kSine };
  Signal signal = Signal::kStep;
  double amplitude = 0.0;        ///< of the virtual set point x_ref (m, or rad for a rotary joint)
  double frequency_rad_s = 0.0;  ///< kSine only
};

/// The SEA's spring, K(s) = k_s + B_s s.
struct SeaSpring {
  double stiffness_n_per_m = 0.0;
  double damping_n_s_per_m = 0.0;
};

struct ActuatorDemand {
  double peak_torque = 0.0;             ///< max_t |tau(t)|: N (or N m)
  double peak_spring_deflection = 0.0;  ///< max_t |x_m - x|: m (or rad); 0 without a spring
  double peak_motor_speed = 0.0;        ///< max_t |dx_m/dt|: m/s (or rad/s, on the joint side of any gearing)
};

/// One joint (poly of a SISO PreparedProblem); spring empty for a rigid actuator.
ActuatorDemand actuatorDemand(const SisoPolynomials& poly, const std::optional<SeaSpring>& spring,
                              const SetPointReference& reference);

}  // namespace vmc
