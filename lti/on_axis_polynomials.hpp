#pragma once
// Real polynomials in s restricted to the imaginary axis, as polynomials in x = w^2.
//
// Write a(jw) = E_a(w^2) + j w O_a(w^2), E_a(x) = sum_k a_2k (-1)^k x^k, O_a(x) = sum_k a_(2k+1) (-1)^k x^k.
// Then |a(jw)|^2 = E_a^2 + x O_a^2 and Re[a(jw) conj(b(jw))] = E_a E_b + x O_a O_b exactly, so a
// squared gain |n/d|^2 or a real part Re(n/d) on the axis is a rational function of x, and its
// extrema are among x = 0, x -> infinity and the positive real roots of one polynomial,
// N' D - N D' (no frequency grid). Frequencies are scaled first (s = w_c sigma) so that the
// coefficients of interest sit near x = 1, where the companion-matrix roots are best conditioned.

#include <vector>

#include "lti/polynomial.hpp"

namespace vmc {

/// a(jw) evaluated in real arithmetic: a(jw) = E(w^2) + j w O(w^2), Horner on half the degree each.
struct AxisPolynomial {
  std::vector<double> even, odd;  ///< E and O, ascending in x = w^2
  AxisPolynomial() = default;
  explicit AxisPolynomial(const Polynomial& a);
  Complex at(double w_rad_s) const { return {horner(even, w_rad_s * w_rad_s), w_rad_s * horner(odd, w_rad_s * w_rad_s)}; }
  /// |a(jw)|^2 = E^2 + w^2 O^2.
  double squaredMagnitude(double w_rad_s) const { return std::norm(at(w_rad_s)); }

 private:
  static double horner(const std::vector<double>& c, double x) {
    double acc = 0.0;
    for (size_t k = c.size(); k-- > 0;) acc = acc * x + c[k];
    return acc;
  }
};

/// a(w_c sigma) as a polynomial in sigma.
Polynomial scaledArgument(const Polynomial& a, double w_c);
/// |a(jw)|^2 as a polynomial in x = w^2.
Polynomial squaredMagnitudeOnAxis(const Polynomial& a);
/// Re[a(jw) conj(b(jw))] as a polynomial in x = w^2.
Polynomial realPartOfProductOnAxis(const Polynomial& a, const Polynomial& b);

/// value with every coefficient that is round-off against scale's (|c_k| <= 64 eps scale_k) set to 0:
/// scale holds the sums of the absolute values of the terms that formed each coefficient.
Polynomial withoutRoundOff(const Polynomial& value, const Polynomial& scale);
/// |a_k| for every coefficient.
Polynomial absoluteCoefficients(const Polynomial& a);

/// The real roots of p in (0, infinity), sorted (a root counts as real when |Im| <= imag_tol |root|).
std::vector<double> positiveRealRoots(const Polynomial& p, double imag_tol = 1e-7);

/// The x > 0 where p changes sign, sorted: its real positive roots of odd multiplicity, without
/// eigenvalues. Each is bracketed between consecutive sign changes of p' (found the same way, down
/// to degree 1), where p is monotone, and refined by Newton's method kept inside the bracket, to
/// full precision. Roots of even multiplicity (p touches 0 without crossing) are not reported: an
/// extremum of n/d or a band edge of Re Y is a sign change, and a tangency is neither. In floating
/// point a tangency may dip below 0 by round-off; then both ends of the dip are reported, within
/// sqrt(eps) of the root, as the companion route reports a nearly real pair: the callers treat
/// every root as a candidate and read the function itself there. Replaces companion
/// eigenvalues where only these are wanted: those were a third of an analysis point's CPU.
std::vector<double> positiveSignChanges(const Polynomial& p);

/// Where n(x)/d(x) can have an interior extremum on x > 0: where n'd - nd' changes sign.
std::vector<double> stationaryPoints(const Polynomial& n, const Polynomial& d);

/// n/d and its limit as x -> 0+ (common factors x^k removed) and as x -> infinity.
double rationalAtZero(const Polynomial& n, const Polynomial& d);
double rationalAtInfinity(const Polynomial& n, const Polynomial& d);

}  // namespace vmc
