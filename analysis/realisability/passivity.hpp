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
//
// Band edges, exactly, for any number of joints: the eigenvalues of H(w) can change sign only
// where det H(w) = 0, i.e. at the imaginary-axis zeros of Phi(s) = Y(s) + Y(-s)^T. With CL' =
// (A, B, C, 0) and C B = 0 (B drives velocities, C reads positions), Y = (A, B, C A, 0), and
//   Phi = ( [A 0; 0 -A^T], [B; -(C A)^T], [C A, B^T], D + D^T = 0 ),
// whose zeros are the finite generalised eigenvalues of the Rosenbrock pencil of Phi: the
// Hamiltonian test (MATLAB isPassive, for D + D^T singular in its pencil form). One joint: the same
// edges are the positive real roots of the numerator of Re Y(jw), a polynomial in w. Between
// consecutive edges the sign of lambda_min(H) is read at one frequency, so a spurious candidate
// edge changes nothing; a band that reaches w -> 0 is reported from 0, one still active as
// w -> infinity up to +inf.

#include <utility>
#include <vector>

#include "analysis/realisability/frequency_search.hpp"

namespace vmc {

class PreparedProblem;

struct PassivityResult {
  bool pass = false;
  bool stable = false;                 ///< CL' has all poles in the open left half plane
  double min_eig = 0.0;                ///< min over the band checked of lambda_min(H(w))
  double min_eig_w_rad_s = 0.0;
  double w_env_rad_s = 0.0;            ///< upper end of the band checked (+inf: all w)
  double tolerance = 0.0;              ///< passive where lambda_min(H) / (2 sigma_max(Y)) >= -tolerance
  /// rad/s, exact edges (see above); 0 as lower end: the band reaches w -> 0; +inf as upper end:
  /// still active as w -> infinity.
  std::vector<std::pair<double, double>> fail_bands;
  /// Where the port is passive, min_eig is usually 0 approached as w -> 0 or w -> infinity (every
  /// Y = s CL' has H -> 0 there), which says nothing about how close it comes inside the band. So the
  /// smallest lambda_min(H) over the bounded search range (prepared_problem.hpp: two decades below the
  /// slowest root to three above the fastest, clipped to w_env) is reported too, with where it is.
  double bounded_min_eig = 0.0;
  double bounded_min_eig_w_rad_s = 0.0;
  double bounded_lo_rad_s = 0.0, bounded_hi_rad_s = 0.0;  ///< that range
  /// The infimum over all w is approached as w -> infinity (min_eig_w = +inf, or the bounded minimum
  /// sits at the range's upper end with w_env infinite).
  bool infimum_at_infinity = false;
};

/// w_env = +inf checks every frequency (7.7); a finite w_env checks w <= w_env (7.9).
/// min_eig: one joint exactly (a rational function of w^2, like small_gain.hpp); several joints on
/// the pole-seeded grid of frequency_search.hpp, polished.
PassivityResult passivityTest(const PreparedProblem& p, double w_env_rad_s);
PassivityResult passivityTest(const LinearVmcProblem& p, double w_env_rad_s);

/// lambda_min of the Hermitian part of Y(jw) = jw CL'(jw).
double hermitianPartMinEigenvalue(const LinearVmcProblem& p, double w_rad_s);
/// The same divided by 2 sigma_max(Y): the cosine of the phase of Y in SISO; scale-free.
double normalizedHermitianMinEigenvalue(const LinearVmcProblem& p, double w_rad_s);

/// A continuous passivity index in frequency for any number of joints (in the spirit of MATLAB's
/// getPassiveIndex, input sense, made scale-free and weighted so that it does not vanish at
/// w = 0 and w -> infinity, where every Y = s CL' has H = 0):
///   index = min_w  [lambda_min(H(w)) / (2 sigma_max(Y(jw)))] (w/w_c + w_c/w)^3,
/// w_c the characteristic frequency of the problem. The cube undoes the roll-off of the
/// normalised Hermitian part up to w^-3 (the chapter-8 point mass on an SEA rolls off as w^-3 at
/// high frequency and as w at DC), so the index is O(1) inside the passive region instead of
/// vanishing there; an end that rolls off more slowly only grows in magnitude, keeping its sign.
/// >= 0 exactly when H(w) >= 0 at every w (its sign is taken from the exact bands above),
/// continuous in the parameters; minimised on the pole-seeded grid with golden-section
/// polishing. Stability is not part of it.
double passivityIndex(const PreparedProblem& p);
/// The same with the fail bands over all w already known (passivityTest with w_env = +inf).
double passivityIndex(const PreparedProblem& p, const std::vector<std::pair<double, double>>& fail_bands);

/// The frequency-domain margin of one joint: the least value of the normalised numerator of
/// Re Y(jw) over the compactified frequency axis (see passivity.cpp); for several joints,
/// passivityIndex. >= 0 exactly when Re Y(jw) >= 0 (H(w) >= 0) at every w, crossing 0
/// continuously at the boundary even where a fail band enters from w = infinity.
double frequencyPassivityMargin(const PreparedProblem& p);

/// What an optimiser constrains (>= 0): min(frequencyPassivityMargin, stabilityMargin of the poles
/// of CL'), or their sum where both are negative (the frequency term saturates at -1; the sum keeps
/// a slope towards stability, and equals the min wherever one term is 0). The second term is -max Re(p) / max |p| (prepared_problem.hpp): positive while CL' is
/// stable and crossing 0 continuously as a pole crosses the axis, so the margin stays continuous
/// through the loss of stability instead of jumping. >= 0 iff the port is passive (marginal
/// stability at 0).
double passivityMargin(const PreparedProblem& p);
double passivityMargin(const LinearVmcProblem& p);

}  // namespace vmc
