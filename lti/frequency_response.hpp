#pragma once
// Frequency responses on grids, and their singular values (lti/singular_values.hpp).
//
// A state-space response C (jw I - A)^-1 B + D is evaluated through the Hessenberg form
// A = Q H Q^T, computed once: each frequency then costs one O(n^2) Hessenberg solve per input
// instead of an O(n^3) LU, and stays accurate where evaluating high-order coefficient
// polynomials would not (Laub 1981).

#include <vector>

#include <Eigen/Dense>

#include "lti/singular_values.hpp"
#include "lti/state_space.hpp"
#include "lti/transfer_function.hpp"

namespace vmc {

/// n points from w_lo to w_hi (rad/s), evenly spaced in log10(w); both ends included.
std::vector<double> logspace(double w_lo_rad_s, double w_hi_rad_s, int n);

class FrequencyResponseEvaluator {
 public:
  explicit FrequencyResponseEvaluator(const StateSpace& sys);
  /// G(jw), outputs x inputs.
  Eigen::MatrixXcd at(double w_rad_s) const;
  /// G(s) at any complex point s.
  Eigen::MatrixXcd atPoint(Complex s) const;
  /// The same into a caller's matrix (no allocation once `out` has the right size).
  void atPoint(Complex s, Eigen::MatrixXcd& out) const;

 private:
  Eigen::MatrixXcd minus_hessenberg_;  // -H, so that s I - H is a copy and a diagonal shift
  Eigen::MatrixXcd b_in_basis_;  // Q^T B
  Eigen::MatrixXcd c_in_basis_;  // C Q
  Eigen::MatrixXcd d_;
};

/// Responses at every grid frequency, stacked as Octave's freqresp array: column k holds G(j w_k)
/// (outputs x inputs, column-major). Where A's eigenvectors are well conditioned, through the modal
/// form (the grid as complex matrix products), each point checked against a round-off bound and
/// recomputed by the Hessenberg solve where the bound is not far below ||G||; otherwise every point
/// by the Hessenberg solve.
Eigen::MatrixXcd frequencyResponseStacked(const StateSpace& sys, const std::vector<double>& w_rad_s);
/// The same, one matrix per frequency.
std::vector<Eigen::MatrixXcd> frequencyResponse(const StateSpace& sys, const std::vector<double>& w_rad_s);
std::vector<Complex> frequencyResponse(const TransferFunction& tf, const std::vector<double>& w_rad_s);

/// All singular values of the response at every grid frequency, largest first (python-control's
/// and Octave's `sigma`): column k for w_k.
Eigen::MatrixXd sigma(const StateSpace& sys, const std::vector<double>& w_rad_s);

/// Magnitude in dB and phase in degrees, phase unwrapped along the grid.
struct Bode {
  std::vector<double> w_rad_s, magnitude_db, phase_deg;
};
Bode bode(const std::vector<double>& w_rad_s, const std::vector<Complex>& response);

}  // namespace vmc
