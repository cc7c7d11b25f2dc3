#include "lti/polynomial.hpp"

#include "lti/eigenvalues.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vmc {

Polynomial::Polynomial(std::initializer_list<double> ascending) : coeffs_(ascending) { trim(); }

Polynomial::Polynomial(std::vector<double> ascending) : coeffs_(std::move(ascending)) { trim(); }

Polynomial Polynomial::fromRoots(const std::vector<Complex>& roots) {
  std::vector<Complex> c{1.0};
  for (const Complex& r : roots) {
    std::vector<Complex> next(c.size() + 1, 0.0);
    for (size_t k = 0; k < c.size(); ++k) {
      next[k + 1] += c[k];
      next[k] -= r * c[k];
    }
    c = std::move(next);
  }
  std::vector<double> real(c.size());
  for (size_t k = 0; k < c.size(); ++k) real[k] = c[k].real();
  return Polynomial(std::move(real));
}

void Polynomial::trim() {
  while (!coeffs_.empty() && coeffs_.back() == 0.0) coeffs_.pop_back();
}

double Polynomial::operator[](int k) const {
  return (k >= 0 && k < static_cast<int>(coeffs_.size())) ? coeffs_[k] : 0.0;
}

Complex Polynomial::operator()(Complex s) const {
  Complex acc = 0.0;
  for (auto it = coeffs_.rbegin(); it != coeffs_.rend(); ++it) acc = acc * s + *it;
  return acc;
}

double Polynomial::operator()(double s) const {
  double acc = 0.0;
  for (auto it = coeffs_.rbegin(); it != coeffs_.rend(); ++it) acc = acc * s + *it;
  return acc;
}

Polynomial Polynomial::derivative() const {
  std::vector<double> d;
  for (size_t k = 1; k < coeffs_.size(); ++k) d.push_back(static_cast<double>(k) * coeffs_[k]);
  return Polynomial(std::move(d));
}

std::vector<Complex> Polynomial::roots() const {
  const int n = degree();
  if (n < 1) return {};
  // Roots at s = 0 are split off exactly: the companion matrix would only give them to ~eps^(1/m).
  int zeros = 0;
  while (coeffs_[zeros] == 0.0) ++zeros;
  std::vector<Complex> result(zeros, Complex(0.0, 0.0));
  const int m = n - zeros;
  if (m == 0) return result;
  const std::vector<double> reduced(coeffs_.begin() + zeros, coeffs_.end());
  if (m == 1) {
    result.emplace_back(-reduced[0] / reduced[1], 0.0);
    return result;
  }
  if (m == 2) {  // the quadratic formula without cancellation: q = -(b + sign(b) sqrt(b^2 - 4ac)) / 2
    const double a = reduced[2], b = reduced[1], c = reduced[0];
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      result.emplace_back(q / a, 0.0);
      result.emplace_back(c / q, 0.0);
    } else {
      const Complex root(-b / (2.0 * a), std::sqrt(-disc) / (2.0 * a));
      result.push_back(root);
      result.push_back(std::conj(root));
    }
    return result;
  }
  // The companion matrix, balanced, then Newton on the polynomial itself (eigenvalues.hpp).
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(m, m);
  for (int i = 1; i < m; ++i) companion(i, i - 1) = 1.0;
  for (int i = 0; i < m; ++i) companion(i, m - 1) = -reduced[i] / reduced[m];
  const Polynomial deflated(reduced);
  const std::vector<Complex> polished = polishEach(
      balancedEigenvalues(companion), [&deflated](Complex e, double guard) { return polishRoot(deflated, e, guard); });
  result.insert(result.end(), polished.begin(), polished.end());
  return result;
}

Polynomial Polynomial::operator-() const {
  Polynomial p = *this;
  for (double& c : p.coeffs_) c = -c;
  return p;
}

Polynomial& Polynomial::operator+=(const Polynomial& other) {
  if (other.coeffs_.size() > coeffs_.size()) coeffs_.resize(other.coeffs_.size(), 0.0);
  for (size_t k = 0; k < other.coeffs_.size(); ++k) coeffs_[k] += other.coeffs_[k];
  trim();
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& other) { return *this += -other; }

Polynomial& Polynomial::operator*=(const Polynomial& other) {
  if (isZero() || other.isZero()) {
    coeffs_.clear();
    return *this;
  }
  std::vector<double> product(coeffs_.size() + other.coeffs_.size() - 1, 0.0);
  for (size_t i = 0; i < coeffs_.size(); ++i)
    for (size_t j = 0; j < other.coeffs_.size(); ++j) product[i + j] += coeffs_[i] * other.coeffs_[j];
  coeffs_ = std::move(product);
  trim();
  return *this;
}

Polynomial& Polynomial::operator*=(double factor) {
  for (double& c : coeffs_) c *= factor;
  trim();
  return *this;
}

void Polynomial::divide(const Polynomial& divisor, Polynomial& quotient, Polynomial& remainder) const {
  if (divisor.isZero()) throw std::invalid_argument("Polynomial::divide: division by the zero polynomial");
  const int nd = divisor.degree();
  std::vector<double> rem = coeffs_;
  const int nq = degree() - nd;
  std::vector<double> q(std::max(nq + 1, 0), 0.0);
  for (int k = nq; k >= 0; --k) {
    const double factor = rem[k + nd] / divisor.leading();
    q[k] = factor;
    for (int j = 0; j <= nd; ++j) rem[k + j] -= factor * divisor[j];
    rem[k + nd] = 0.0;  // exact by construction; avoids round-off residue raising the degree
  }
  rem.resize(std::max(std::min<int>(nd, static_cast<int>(rem.size())), 0));
  quotient = Polynomial(std::move(q));
  remainder = Polynomial(std::move(rem));
}

double Polynomial::maxAbsCoefficient() const {
  double m = 0.0;
  for (double c : coeffs_) m = std::max(m, std::abs(c));
  return m;
}

bool Polynomial::approxEqual(const Polynomial& other, double rel_tol) const {
  const double scale = std::max({maxAbsCoefficient(), other.maxAbsCoefficient(), 1e-300});
  const int n = std::max(degree(), other.degree());
  for (int k = 0; k <= n; ++k)
    if (std::abs((*this)[k] - other[k]) > rel_tol * scale) return false;
  return true;
}

Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
Polynomial operator*(Polynomial a, const Polynomial& b) { return a *= b; }
Polynomial operator*(double k, Polynomial p) { return p *= k; }
bool operator==(const Polynomial& a, const Polynomial& b) { return a.coefficients() == b.coefficients(); }

}  // namespace vmc
