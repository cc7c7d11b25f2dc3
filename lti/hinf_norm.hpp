#pragma once
// The peak gain sup_w sigma_max(G(jw)) (the H-infinity norm of a stable G, its L-infinity norm in
// general) by the Boyd-Balakrishnan (1990) / Bruinsma-Steinbuch (1990) iteration, the algorithm
// of SLICOT AB13DD and MATLAB's norm(sys, inf) / getPeakGain:
//   for gamma > sigma_max(D), gamma is a singular value of G(jw) iff jw is an eigenvalue of the
//   Hamiltonian  H(gamma) = [ A + B R^-1 D^T C          B R^-1 B^T
//                            -C^T (I + D R^-1 D^T) C   -(A + B R^-1 D^T C)^T ],  R = gamma^2 I - D^T D.
// Start from a lower bound gamma_lb (sigma_max at w = 0, infinity and at each pole's natural
// frequency); take gamma = (1 + 2 tol) gamma_lb; the imaginary eigenvalues j w_1 < ... < j w_k of
// H(gamma) bracket the intervals where sigma_max > gamma; the new lower bound is the largest
// sigma_max at their midpoints. None: gamma_lb is the peak to within tol. Quadratic convergence.

#include "lti/state_space.hpp"

namespace vmc {

struct PeakGain {
  double gain = 0.0;     ///< sup_w sigma_max(G(jw)); +inf with a pole on the imaginary axis
  double w_rad_s = 0.0;  ///< a frequency where it is attained (to the iteration's accuracy); +inf: at w -> infinity
  int iterations = 0;
};

/// rel_tol: the relative accuracy of the gain.
PeakGain peakGain(const StateSpace& sys, double rel_tol = 1e-10);

}  // namespace vmc
