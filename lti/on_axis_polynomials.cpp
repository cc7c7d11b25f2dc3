#include "lti/on_axis_polynomials.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

namespace {
/// p without its factor x^k (roots at 0, not positive): the same signs on x > 0, and p(0) != 0.
Polynomial withoutRootsAtZero(const Polynomial& p) {
  const std::vector<double>& c = p.coefficients();
  size_t first = 0;
  while (first < c.size() && c[first] == 0.0) ++first;
  return Polynomial(std::vector<double>(c.begin() + static_cast<long>(first), c.end()));
}

int signAt(const Polynomial& p, double x) {
  const double v = std::isinf(x) ? p.leading() : p(x);  // at infinity, the leading coefficient's sign
  return (v > 0.0) - (v < 0.0);
}

/// The root of p inside (lo, hi), where p is monotone and changes sign (hi may be infinite).
double rootInMonotoneBracket(const Polynomial& p, double lo, double hi) {
  const int sign_lo = signAt(p, lo);
  if (std::isinf(hi)) {  // a finite upper end: p keeps its sign at infinity, so double until it shows
    hi = std::max(2.0 * lo, 1.0);
    while (signAt(p, hi) == sign_lo && hi < 1e300) hi *= 2.0;
  }
  // Newton from the bracket's middle in log(x) (the brackets span decades), bisecting whenever a step
  // would leave the bracket; the bracket shrinks at every evaluation.
  const std::vector<double>& c = p.coefficients();
  double x = lo > 0.0 ? std::sqrt(lo * hi) : 0.5 * hi;
  for (int it = 0; it < 200; ++it) {
    double value = 0.0, slope = 0.0;  // p(x) and p'(x) in one Horner pass
    for (size_t k = c.size(); k-- > 0;) slope = slope * x + value, value = value * x + c[k];
    const int sign = (value > 0.0) - (value < 0.0);
    if (sign == 0) return x;
    (sign == sign_lo ? lo : hi) = x;
    double next = slope != 0.0 ? x - value / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = lo > 0.0 && hi / lo > 4.0 ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
    if (std::abs(next - x) <= 4.0 * std::numeric_limits<double>::epsilon() * x || hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi)
      return next;
    x = next;
  }
  return x;
}

/// Sign changes of p in (0, infinity), ascending; p(0) != 0.
std::vector<double> signChanges(const Polynomial& p) {
  if (p.degree() < 1) return {};
  if (p.degree() == 1) {
    const double x = -p[0] / p[1];
    return x > 0.0 ? std::vector<double>{x} : std::vector<double>{};
  }
  // p' may vanish at 0; its sign changes on x > 0 still split (0, inf) into pieces where p is monotone.
  std::vector<double> bounds{0.0};
  for (double x : signChanges(withoutRootsAtZero(p.derivative()))) bounds.push_back(x);
  bounds.push_back(std::numeric_limits<double>::infinity());
  std::vector<double> roots;
  for (size_t i = 0; i + 1 < bounds.size(); ++i) {
    const double lo = bounds[i], hi = bounds[i + 1];
    const int sign_lo = signAt(p, lo), sign_hi = signAt(p, hi);
    if (sign_lo == 0) {  // exactly 0 where p' changes sign: a multiple root, reported as a candidate
      roots.push_back(lo);
      continue;
    }
    if (sign_lo * sign_hi < 0) roots.push_back(rootInMonotoneBracket(p, lo, hi));
  }
  return roots;
}
}  // namespace

std::vector<double> positiveSignChanges(const Polynomial& p) { return signChanges(withoutRootsAtZero(p)); }

std::vector<double> stationaryPoints(const Polynomial& n, const Polynomial& d) {
  // n'd - nd' cancels in its leading coefficient whenever deg n = deg d (exactly, in exact
  // arithmetic): a round-off residue there would be a spurious huge root that also spoils the
  // others. Each coefficient that is round-off against the terms that formed it is set to zero.
  const Polynomial nd = n.derivative(), dd = d.derivative();
  const Polynomial scale = absoluteCoefficients(nd) * absoluteCoefficients(d) + absoluteCoefficients(n) * absoluteCoefficients(dd);
  return positiveSignChanges(withoutRoundOff(nd * d - n * dd, scale));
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
