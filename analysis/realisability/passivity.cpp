#include "analysis/realisability/passivity.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "analysis/lti/frequency_response.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace {
Eigen::VectorXd hermitianPartEigenvalues(const LinearVmcProblem& p, double w) {
  const Eigen::MatrixXcd y = portAdmittance(p, Complex(0.0, w));
  const Eigen::MatrixXcd h = y + y.adjoint();
  if (h.size() == 1) return Eigen::VectorXd::Constant(1, h(0, 0).real());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(h, Eigen::EigenvaluesOnly).eigenvalues();
}
}  // namespace

double hermitianPartMinEigenvalue(const LinearVmcProblem& p, double w) {
  return hermitianPartEigenvalues(p, w).minCoeff();
}

double normalizedHermitianMinEigenvalue(const LinearVmcProblem& p, double w) {
  const Eigen::MatrixXcd y = portAdmittance(p, Complex(0.0, w));
  const double size = 2.0 * maxSingularValue(y);
  return size > 0.0 ? hermitianPartMinEigenvalue(p, w) / size : 0.0;
}

namespace {

using ComplexPolynomial = std::vector<Complex>;  // ascending powers of w

/// A(jw) for a real polynomial A(s), as a polynomial in w: coefficient a_k j^k (conjugated: (-j)^k).
ComplexPolynomial onImaginaryAxis(const Polynomial& a, bool conjugate) {
  ComplexPolynomial c(std::max(a.degree() + 1, 0));
  const Complex j(0.0, conjugate ? -1.0 : 1.0);
  Complex power = 1.0;
  for (int k = 0; k <= a.degree(); ++k, power *= j) c[k] = a[k] * power;
  return c;
}

ComplexPolynomial multiply(const ComplexPolynomial& a, const ComplexPolynomial& b) {
  if (a.empty() || b.empty()) return {};
  ComplexPolynomial c(a.size() + b.size() - 1, 0.0);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t k = 0; k < b.size(); ++k) c[i + k] += a[i] * b[k];
  return c;
}

/// For one joint, CL' = Da / P with P = (M s^2 + D s + K) Da + N_G (K_v + B_v s) - N_Z (the
/// corrected characteristic polynomial of 8.9), so Re Y(jw) = Re[jw Da(jw) conj(P(jw))] / |P(jw)|^2.
/// Returns the numerator, a real polynomial in w whose positive roots are the only places where
/// the SISO port can change between passive and active.
std::vector<double> realPartNumeratorCoefficients(const LinearVmcProblem& p) {
  const ActuatorModel& a = p.actuators[0];
  const auto [da, ng, nz] = a.commonDenominator();
  const Polynomial robot{p.robot.stiffness(0, 0), p.robot.damping(0, 0), p.robot.mass(0, 0)};
  const Polynomial vm{p.virtual_model.stiffness(0, 0), p.virtual_model.damping(0, 0)};
  const Polynomial characteristic = robot * da + ng * vm - nz;
  const ComplexPolynomial jw_da = multiply({0.0, Complex(0.0, 1.0)}, onImaginaryAxis(da, false));
  const ComplexPolynomial product = multiply(jw_da, onImaginaryAxis(characteristic, true));
  // Untrimmed: the length is the nominal degree + 1, so that a leading coefficient that happens to
  // cancel to exactly 0.0 (a passivity boundary) stays a coefficient rather than lowering the degree.
  std::vector<double> real(product.size());
  for (size_t k = 0; k < product.size(); ++k) real[k] = product[k].real();
  return real;
}

Polynomial realPartNumerator(const LinearVmcProblem& p) { return Polynomial(realPartNumeratorCoefficients(p)); }

/// The positive real roots of the numerator, sorted: candidate band edges, exact to root accuracy.
std::vector<double> positiveRealRoots(const Polynomial& poly) {
  std::vector<double> edges;
  for (const Complex& r : poly.roots())
    if (r.real() > 0.0 && std::abs(r.imag()) <= 1e-7 * std::abs(r)) edges.push_back(r.real());
  std::sort(edges.begin(), edges.end());
  return edges;
}

constexpr double kRoundOff = 1e-12;  ///< normalized lambda_min above -kRoundOff counts as >= 0

/// SISO bands from the sign of Re Y between consecutive candidate edges (signs read pointwise,
/// so a spurious root of a round-off-level numerator changes nothing).
std::vector<std::pair<double, double>> exactSisoBands(const LinearVmcProblem& p) {
  const std::vector<double> edges = positiveRealRoots(realPartNumerator(p));
  std::vector<double> bounds{0.0};
  bounds.insert(bounds.end(), edges.begin(), edges.end());
  bounds.push_back(HUGE_VAL);
  std::vector<std::pair<double, double>> bands;
  for (size_t i = 0; i + 1 < bounds.size(); ++i) {
    const double lo = bounds[i], hi = bounds[i + 1];
    const double probe = (lo == 0.0) ? (std::isinf(hi) ? 1.0 : hi / 2.0) : (std::isinf(hi) ? 2.0 * lo : std::sqrt(lo * hi));
    if (normalizedHermitianMinEigenvalue(p, probe) >= -kRoundOff) continue;
    if (!bands.empty() && bands.back().second == lo) bands.back().second = hi;  // a double root inside a band
    else bands.emplace_back(lo, hi);
  }
  return bands;
}

std::vector<std::pair<double, double>> clipTo(std::vector<std::pair<double, double>> bands, double w_max) {
  std::vector<std::pair<double, double>> clipped;
  for (auto [lo, hi] : bands)
    if (lo < w_max) clipped.emplace_back(lo, std::min(hi, w_max));
  return clipped;
}

/// Degree of the numerator of Re Y for this problem's structure, not its values: a leading
/// coefficient that vanishes at a passivity boundary must stay a coefficient (else the margin
/// would jump there), while one that vanishes for every parameter value (real parts that cancel
/// identically) must go. The larger trimmed degree at these values and at perturbed ones
/// separates the two.
int structuralDegree(const LinearVmcProblem& p) {
  const auto trimmedDegree = [](const std::vector<double>& c) {
    double scale = 0.0;
    for (double x : c) scale = std::max(scale, std::abs(x));
    int d = static_cast<int>(c.size()) - 1;
    while (d > 0 && std::abs(c[d]) <= 1e-12 * scale) --d;
    return d;
  };
  LinearVmcProblem perturbed = p;
  perturbed.virtual_model.stiffness *= 1.37;
  perturbed.virtual_model.damping *= 0.71;
  perturbed.robot.mass *= 1.13;
  perturbed.robot.damping *= 0.89;
  return std::max(trimmedDegree(realPartNumeratorCoefficients(p)), trimmedDegree(realPartNumeratorCoefficients(perturbed)));
}

/// min over [0, 1] of a real polynomial: endpoints and the real roots of its derivative inside.
double minOnUnitInterval(const Polynomial& q) {
  double m = std::min(q(0.0), q(1.0));
  for (const Complex& r : q.derivative().roots())
    if (std::abs(r.imag()) <= 1e-9 && r.real() > 0.0 && r.real() < 1.0) m = std::min(m, q(r.real()));
  return m;
}

}  // namespace

double passivityMargin(const LinearVmcProblem& p) {
  if (p.joints() != 1) throw std::invalid_argument("passivity margin: defined for one joint only so far");
  // Re Y(jw) |P(jw)|^2 = N(w), even in w. With x = (w / w_c)^2, N = Q(x); the margin is the least
  // value of Q on x in [0, 1] and of its reversal y^n Q(1/y) on y in [0, 1] (i.e. x >= 1), with
  // Q's coefficients normalised and its exact factors x^k at DC removed (a port lossless at DC is
  // not a failure). Continuous in the parameters, and >= 0 exactly when Re Y >= 0 for all w: at
  // y = 0 it is Q's leading coefficient, which is what changes sign when a fail band enters from
  // w = infinity (the chapter-8 boundary).
  const std::vector<Complex> roots = characteristicRoots(p);
  double lo = HUGE_VAL, hi = 0.0;
  for (const Complex& r : roots)
    if (std::abs(r) > 1e-12) lo = std::min(lo, std::abs(r)), hi = std::max(hi, std::abs(r));
  const double w_c = hi > 0.0 ? std::sqrt(lo * hi) : 1.0;
  const std::vector<double> n = realPartNumeratorCoefficients(p);  // even in w: odd entries are round-off
  std::vector<double> q;
  for (int k = 0; 2 * k <= structuralDegree(p); ++k) q.push_back(n[2 * k] * std::pow(w_c, 2.0 * k));
  double scale = 0.0;
  for (double c : q) scale = std::max(scale, std::abs(c));
  if (scale == 0.0) return 0.0;  // lossless at every frequency
  for (double& c : q) c /= scale;
  size_t first = 0;
  while (first + 1 < q.size() && std::abs(q[first]) < 1e-12) ++first;
  const std::vector<double> kept(q.begin() + static_cast<long>(first), q.end());
  // The reversal keeps Q's structural leading coefficient as its constant term, even at 0.0.
  const Polynomial forward(kept), reversed(std::vector<double>(kept.rbegin(), kept.rend()));
  const double at_infinity = kept.back();  // y = 0
  return std::min({minOnUnitInterval(forward), minOnUnitInterval(reversed), at_infinity});
}

PassivityResult passivityTest(const LinearVmcProblem& p, double w_env) {
  requirePositive("wenv", w_env == HUGE_VAL ? 1.0 : w_env, "environment roll-off frequency, rad/s");
  const std::vector<Complex> roots = characteristicRoots(p);
  FrequencyRange range = defaultSearchRange(roots);
  range.hi_rad_s = std::min(range.hi_rad_s, w_env);
  range.lo_rad_s = std::min(range.lo_rad_s, range.hi_rad_s * 1e-3);
  const std::vector<double> grid = searchGrid(range, roots);

  PassivityResult r;
  r.w_env_rad_s = w_env;
  r.stable = isStable(actualClosedLoopSystem(p).poles());
  r.tolerance = kRoundOff;
  const FrequencyFunction lambda_min = [&p](double w) { return hermitianPartMinEigenvalue(p, w); };
  const Extremum lowest = minimize(lambda_min, grid);
  r.min_eig = lowest.value;
  r.min_eig_w_rad_s = lowest.w_rad_s;
  if (p.joints() == 1) {
    r.fail_bands = clipTo(exactSisoBands(p), w_env);
  } else {
    // lambda_min(H) / (2 sigma_max(Y)) has the sign of lambda_min(H) but no units: Y rolls off by
    // decades, where an absolute tolerance would hide a genuine loss of passivity.
    const FrequencyFunction normalized = [&p](double w) { return normalizedHermitianMinEigenvalue(p, w); };
    r.fail_bands = bandsBelow(normalized, grid, -kRoundOff);
    if (!r.fail_bands.empty() && r.fail_bands.back().second >= grid.back() && w_env == HUGE_VAL)
      r.fail_bands.back().second = HUGE_VAL;  // still active at the end of the search: open-ended
  }
  r.pass = r.stable && r.fail_bands.empty();
  return r;
}

}  // namespace vmc
