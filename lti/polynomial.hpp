#pragma once
// Real-coefficient polynomials in one variable (s), stored in ascending powers.

#include <complex>
#include <initializer_list>
#include <vector>

#include <Eigen/Dense>

namespace vmc {

using Complex = std::complex<double>;
using ComplexVector = Eigen::VectorXcd;

/// p(s) = c[0] + c[1] s + ... + c[n] s^n. Trailing (highest-power) zeros are trimmed,
/// so degree() is exact; the zero polynomial has degree -1 (no coefficients stored).
class Polynomial {
 public:
  Polynomial() = default;
  /// Coefficients in ascending powers of s: {c0, c1, c2} is c0 + c1 s + c2 s^2.
  Polynomial(std::initializer_list<double> ascending);
  explicit Polynomial(std::vector<double> ascending);
  /// The monic polynomial with the given roots (complex roots must come in conjugate pairs).
  static Polynomial fromRoots(const std::vector<Complex>& roots);
  static Polynomial constant(double c) { return Polynomial{c}; }
  static Polynomial s() { return Polynomial{0.0, 1.0}; }

  int degree() const { return static_cast<int>(coeffs_.size()) - 1; }
  bool isZero() const { return coeffs_.empty(); }
  /// Coefficient of s^k (0 beyond the degree).
  double operator[](int k) const;
  double leading() const { return coeffs_.empty() ? 0.0 : coeffs_.back(); }
  const std::vector<double>& coefficients() const { return coeffs_; }

  /// Horner evaluation at a complex point.
  Complex operator()(Complex s) const;
  double operator()(double s) const;

  Polynomial derivative() const;
  /// All roots, as eigenvalues of the companion matrix (balanced by Eigen's solver).
  std::vector<Complex> roots() const;

  Polynomial operator-() const;
  Polynomial& operator+=(const Polynomial& other);
  Polynomial& operator-=(const Polynomial& other);
  Polynomial& operator*=(const Polynomial& other);
  Polynomial& operator*=(double factor);

  /// Euclidean division: *this = quotient * divisor + remainder, deg(remainder) < deg(divisor).
  void divide(const Polynomial& divisor, Polynomial& quotient, Polynomial& remainder) const;

  /// Largest |coefficient|; a scale for relative tolerances.
  double maxAbsCoefficient() const;
  /// Coefficients equal to within rel_tol of the larger coefficient magnitude.
  bool approxEqual(const Polynomial& other, double rel_tol = 1e-12) const;

 private:
  void trim();
  std::vector<double> coeffs_;
};

Polynomial operator+(Polynomial a, const Polynomial& b);
Polynomial operator-(Polynomial a, const Polynomial& b);
Polynomial operator*(Polynomial a, const Polynomial& b);
Polynomial operator*(double k, Polynomial p);
bool operator==(const Polynomial& a, const Polynomial& b);

}  // namespace vmc
