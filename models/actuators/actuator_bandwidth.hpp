#pragma once
// What an actuator model amounts to in the terms of the normalized SEA (eqs 6.2-6.3): its force
// bandwidth and the equivalent k_s, w_n, zeta_n, so that a physical SEA (Figure 6-1) or a user's
// transfer function can be compared with the thesis's parameters.

#include <cmath>

#include "models/actuators/actuator.hpp"

namespace vmc {

/// The -3 dB force bandwidth of G: the largest w with |G(jw)|^2 = 1/2, exactly, as the largest
/// positive root of |g_num(jw)|^2 - |den(jw)|^2 / 2, a polynomial in w^2. +inf when |G| never falls
/// to 1/sqrt(2) (the ideal source), 0 when |G(0)| is already below it.
double forceBandwidthRadS(const TransferFunction& G);

struct SeaEquivalent {
  double force_bandwidth_rad_s = 0.0;  ///< -3 dB of G (above)
  double force_bandwidth_hz = 0.0;     ///< the same / (2 pi)
  bool second_order = false;           ///< the shared denominator is of degree 2: w_n, zeta_n below apply
  double wn_rad_s = 0.0;               ///< sqrt(d0 / d2) of den = d2 s^2 + d1 s + d0 (eq 6.2's w_n)
  double zn = 0.0;                     ///< d1 / (2 w_n d2) (eq 6.2's zeta_n)
  double ks_n_per_m = NAN;             ///< -lim_{s->inf} Z(s): the spring the load sees at high frequency
                                       ///< (N/m or N m/rad); NaN when Z is not of relative degree 0 (a
                                       ///< damper to ground, B_s > 0; or Z = 0)
};

/// The quantities above for any actuator (G, Z); with B_s = 0 the physical SEA's w_n and zeta_n are
/// those of eq 6.2 with w_n^2 = k_s (1 + K_p) / M_m and 2 zeta_n w_n = k_s K_d / M_m.
SeaEquivalent seaEquivalent(const ActuatorModel& actuator);

}  // namespace vmc
