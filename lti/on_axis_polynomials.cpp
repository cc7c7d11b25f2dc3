#include "lti/on_axis_polynomials.hpp"

#include <algorithm>
#include <cmath>

namespace vmc {

namespace {
/// E_a (odd = false) or O_a (odd = true) of the header.
Polynomial axisPart(const Polynomial& a, bool odd) {
  std::vector<double> c;
  for (int k = odd ? 1 : 0, i = 0; k <= a.degree(); k += 2, ++i) c.push_back((i % 2 == 0 ? 1.0 : -1.0) * a[k]);
  return Polynomial(std::move(c));
}
}  // namespace

AxisPolynomial::AxisPolynomial(const Polynomial& a) {
  for (int k = 0; k <= a.degree(); ++k) (k % 2 == 0 ? even : odd).push_back(((k / 2) % 2 == 0 ? 1.0 : -1.0) * a[k]);
}

Polynomial scaledArgument(const Polynomial& a, double w_c) {
  std::vector<double> c(a.coefficients());
  double power = 1.0;
  for (double& x : c) x *= power, power *= w_c;
  return Polynomial(std::move(c));
}

Polynomial squaredMagnitudeOnAxis(const Polynomial& a) { return realPartOfProductOnAxis(a, a); }

Polynomial withoutRoundOff(const Polynomial& value, const Polynomial& scale) {
  std::vector<double> c(value.coefficients());
  for (size_t k = 0; k < c.size(); ++k)
    if (std::abs(c[k]) <= 64.0 * 2.2e-16 * scale[static_cast<int>(k)]) c[k] = 0.0;
  return Polynomial(std::move(c));
}

Polynomial absoluteCoefficients(const Polynomial& a) {
  std::vector<double> c(a.coefficients());
  for (double& x : c) x = std::abs(x);
  return Polynomial(std::move(c));
}

Polynomial realPartOfProductOnAxis(const Polynomial& a, const Polynomial& b) {
  // Terms cancel here (a point mass's leading coefficients cancel identically): what is round-off
  // against the terms that formed it is set to zero, else it would be a spurious huge root.
  const Polynomial ea = axisPart(a, false), eb = axisPart(b, false), oa = axisPart(a, true), ob = axisPart(b, true);
  const Polynomial scale = absoluteCoefficients(ea) * absoluteCoefficients(eb) +
                           Polynomial::s() * (absoluteCoefficients(oa) * absoluteCoefficients(ob));
  return withoutRoundOff(ea * eb + Polynomial::s() * (oa * ob), scale);
}

std::vector<double> positiveRealRoots(const Polynomial& p, double imag_tol) {
  std::vector<double> out;
  for (const Complex& r : p.roots())
    if (r.real() > 0.0 && std::abs(r.imag()) <= imag_tol * std::abs(r)) out.push_back(r.real());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<double> stationaryPoints(const Polynomial& n, const Polynomial& d) {
  // n'd - nd' cancels in its leading coefficient whenever deg n = deg d (exactly, in exact
  // arithmetic): a round-off residue there would be a spurious huge root that also spoils the
  // others. Each coefficient that is round-off against the terms that formed it is set to zero.
  const Polynomial nd = n.derivative(), dd = d.derivative();
  const Polynomial scale = absoluteCoefficients(nd) * absoluteCoefficients(d) + absoluteCoefficients(n) * absoluteCoefficients(dd);
  return positiveRealRoots(withoutRoundOff(nd * d - n * dd, scale));
}

double rationalAtZero(const Polynomial& n, const Polynomial& d) {
  if (n.isZero()) return 0.0;
  int k = 0;
  while (n[k] == 0.0 && d[k] == 0.0) ++k;
  if (d[k] == 0.0) return n[k] > 0.0 ? HUGE_VAL : -HUGE_VAL;
  return n[k] / d[k];
}

double rationalAtInfinity(const Polynomial& n, const Polynomial& d) {
  if (n.isZero() || n.degree() < d.degree()) return 0.0;
  if (n.degree() > d.degree()) return n.leading() * d.leading() > 0.0 ? HUGE_VAL : -HUGE_VAL;
  return n.leading() / d.leading();
}

}  // namespace vmc
