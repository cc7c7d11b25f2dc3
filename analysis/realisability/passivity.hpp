#pragma once
// Passivity of the closed loop as the environment sees it (section 7.3), derived rather than
// copied: the printed (7.7) adds j w CL'^T(-j w) where the Hermitian part needs it subtracted, and
// (7.8) has the phase band's sign flipped.
//
// The port the environment sees maps torque tau_env to joint position theta (CL'); power flows as
// tau_env . theta_dot, so the port admittance is Y(s) = s CL'(s). The port is passive iff Y is
// positive real: CL' stable (no poles in Re s >= 0 beyond the pole-free case handled here) and
//   H(w) = Y(jw) + Y(jw)^H >= 0  for all w >= 0     (corrected 7.7; 7.9 restricts to w <= w_env)
// SISO: Re[j w CL'(j w)] >= 0  <=>  -180 deg <= phase CL'(j w) <= 0 deg  (corrected 7.8).
// For a point mass (R = 1/(M s^2)) this is Im VM'(j w) >= 0: the realised virtual model must
// dissipate at every frequency, the mass itself being lossless.

#include <utility>
#include <vector>

#include "analysis/realisability/frequency_search.hpp"

namespace vmc {

struct PassivityResult {
  bool pass = false;
  bool stable = false;                 ///< CL' has all poles in the open left half plane
  double min_eig = 0.0;                ///< min over the searched band of lambda_min(H(w))
  double min_eig_w_rad_s = 0.0;
  double w_env_rad_s = 0.0;            ///< upper end of the band checked (+inf: all w)
  double tolerance = 0.0;              ///< passive where lambda_min(H) / (2 sigma_max(Y)) >= -tolerance
  /// rad/s; +inf as upper end: still active as w -> infinity (SISO: exact; MIMO: active at the
  /// end of the search range, three decades above the fastest root).
  std::vector<std::pair<double, double>> fail_bands;
};

/// w_env = +inf checks every frequency (7.7); a finite w_env checks w <= w_env (7.9).
/// Fail bands: one joint, exactly, from the positive real roots of the numerator of Re Y(jw)
/// (a polynomial in w); several joints, on the pole-seeded refined grid of frequency_search.hpp.
PassivityResult passivityTest(const LinearVmcProblem& p, double w_env_rad_s);

/// lambda_min of the Hermitian part of Y(jw) = jw CL'(jw).
double hermitianPartMinEigenvalue(const LinearVmcProblem& p, double w_rad_s);
/// The same divided by 2 sigma_max(Y): the cosine of the phase of Y in SISO; scale-free.
double normalizedHermitianMinEigenvalue(const LinearVmcProblem& p, double w_rad_s);
/// A continuous passivity margin for one joint (for optimisers, whose constraints must be
/// continuous): >= 0 exactly when Re Y(jw) >= 0 at every w, crossing 0 continuously at the
/// boundary even where a fail band enters from w = infinity. Stability of CL' is not part of it
/// (combine with the largest real pole). Throws std::invalid_argument for several joints.
double passivityMargin(const LinearVmcProblem& p);

}  // namespace vmc
