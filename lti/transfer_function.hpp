#pragma once
// SISO rational transfer functions num(s)/den(s) with real coefficients.
//
// Arithmetic keeps denominators exact where it can: adding two functions whose denominators are
// equal (to round-off) adds numerators over the shared denominator instead of multiplying the
// denominators, and feedback() uses the closed form n1 d2 / (d1 d2 + n1 n2). That is what keeps
// VM' = G VM - Z (7.4) at the actuator's order instead of squaring its denominator.

#include <vector>

#include "lti/polynomial.hpp"

namespace vmc {

class TransferFunction {
 public:
  TransferFunction() : num_{0.0}, den_{1.0} {}
  TransferFunction(Polynomial num, Polynomial den);
  /// A static gain k.
  static TransferFunction gain(double k) { return {Polynomial{k}, Polynomial{1.0}}; }
  /// The differentiator s (improper: allowed, e.g. for a damper b s).
  static TransferFunction s() { return {Polynomial::s(), Polynomial{1.0}}; }

  const Polynomial& num() const { return num_; }
  const Polynomial& den() const { return den_; }

  Complex operator()(Complex s) const { return num_(s) / den_(s); }
  Complex atFrequency(double w_rad_s) const { return (*this)(Complex(0.0, w_rad_s)); }
  /// Value at s = 0 (infinite values come out as +-inf).
  double dcGain() const { return num_[0] / den_[0]; }

  std::vector<Complex> poles() const { return den_.roots(); }
  std::vector<Complex> zeros() const { return num_.roots(); }
  /// deg(den) - deg(num); negative for an improper function such as b s + k.
  int relativeDegree() const { return den_.degree() - num_.degree(); }
  bool isProper() const { return relativeDegree() >= 0; }

  /// Divide numerator and denominator by the denominator's leading coefficient.
  TransferFunction normalized() const;
  /// Cancel pole/zero pairs closer than tol (relative to the root magnitude, absolute near 0).
  /// The default 1e-6 is loose on purpose: a double root comes out of the companion matrix only
  /// to ~sqrt(eps) = 1e-8 (a critically damped actuator has exactly (s + w_n)^2), so a tighter
  /// tolerance would leave repeated common factors in place.
  TransferFunction minimalRealization(double tol = 1e-6) const;

  TransferFunction inverse() const;
  TransferFunction operator-() const { return {-num_, den_}; }

 private:
  Polynomial num_;
  Polynomial den_;
};

TransferFunction operator+(const TransferFunction& a, const TransferFunction& b);
TransferFunction operator-(const TransferFunction& a, const TransferFunction& b);
TransferFunction operator*(const TransferFunction& a, const TransferFunction& b);
TransferFunction operator/(const TransferFunction& a, const TransferFunction& b);
TransferFunction operator*(double k, const TransferFunction& a);

/// Negative feedback: forward / (1 + forward * back) = n1 d2 / (d1 d2 + n1 n2).
TransferFunction feedback(const TransferFunction& forward, const TransferFunction& back);

}  // namespace vmc
