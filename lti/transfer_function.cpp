#include "lti/transfer_function.hpp"

#include <cmath>
#include <stdexcept>

namespace vmc {

TransferFunction::TransferFunction(Polynomial num, Polynomial den) : num_(std::move(num)), den_(std::move(den)) {
  if (den_.isZero()) throw std::invalid_argument("TransferFunction: zero denominator");
}

TransferFunction TransferFunction::normalized() const {
  const double lead = den_.leading();
  return {(1.0 / lead) * num_, (1.0 / lead) * den_};
}

TransferFunction TransferFunction::minimalRealization(double tol) const {
  std::vector<Complex> z = zeros();
  std::vector<Complex> p = poles();
  std::vector<bool> zero_used(z.size(), false);
  std::vector<Complex> kept_poles;
  for (const Complex& pole : p) {
    bool cancelled = false;
    for (size_t i = 0; i < z.size() && !cancelled; ++i) {
      if (zero_used[i]) continue;
      const double scale = std::max(1.0, std::abs(pole));
      if (std::abs(pole - z[i]) <= tol * scale) {
        zero_used[i] = true;
        cancelled = true;
      }
    }
    if (!cancelled) kept_poles.push_back(pole);
  }
  std::vector<Complex> kept_zeros;
  for (size_t i = 0; i < z.size(); ++i)
    if (!zero_used[i]) kept_zeros.push_back(z[i]);
  if (kept_poles.size() == p.size()) return *this;
  // Preserve the high-frequency gain: leading coefficients are unchanged by removing monic factors.
  const double gain = num_.leading() / den_.leading();
  return {gain * Polynomial::fromRoots(kept_zeros), Polynomial::fromRoots(kept_poles)};
}

TransferFunction TransferFunction::inverse() const {
  if (num_.isZero()) throw std::invalid_argument("TransferFunction::inverse: the function is identically zero");
  return {den_, num_};
}

TransferFunction operator+(const TransferFunction& a, const TransferFunction& b) {
  if (a.den().approxEqual(b.den(), 1e-14)) return {a.num() + b.num(), a.den()};
  if (b.den().degree() == 0) return {a.num() + (1.0 / b.den()[0]) * (b.num() * a.den()), a.den()};
  if (a.den().degree() == 0) return {b.num() + (1.0 / a.den()[0]) * (a.num() * b.den()), b.den()};
  return {a.num() * b.den() + b.num() * a.den(), a.den() * b.den()};
}

TransferFunction operator-(const TransferFunction& a, const TransferFunction& b) { return a + (-b); }

TransferFunction operator*(const TransferFunction& a, const TransferFunction& b) {
  return {a.num() * b.num(), a.den() * b.den()};
}

TransferFunction operator/(const TransferFunction& a, const TransferFunction& b) { return a * b.inverse(); }

TransferFunction operator*(double k, const TransferFunction& a) { return {k * a.num(), a.den()}; }

TransferFunction feedback(const TransferFunction& forward, const TransferFunction& back) {
  return {forward.num() * back.den(), forward.den() * back.den() + forward.num() * back.num()};
}

}  // namespace vmc
