#include "analysis/realisability/passivity.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "lti/frequency_response.hpp"
#include "lti/on_axis_polynomials.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "analysis/realisability/prepared_problem.hpp"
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

constexpr double kRoundOff = 1e-12;  ///< normalized lambda_min above -kRoundOff counts as >= 0

/// Y(jw) = jw CL'(jw) of one joint, by scalar arithmetic.
Complex sisoAdmittance(const SisoPolynomials& poly, double w) { return sisoPortAdmittance(poly, w); }

/// lambda_min(H) / (2 sigma_max(Y)) at w for any number of joints; a frequency where the loop is
/// singular (a pole of CL' on the axis) counts as not passive.
double normalizedAt(const PreparedProblem& pp, double w) {
  if (pp.isSiso()) {
    return sisoNormalizedHermitianPart(pp.siso(), w);
  }
  try {
    return normalizedHermitianMinEigenvalue(pp.problem(), w);
  } catch (const std::domain_error&) {
    return -1.0;
  }
}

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

/// For one joint, CL' = a / P with P the corrected characteristic polynomial of 8.9 (prepared_problem.hpp),
/// so Re Y(jw) = Re[jw a(jw) conj(P(jw))] / |P(jw)|^2. Returns the numerator, a real polynomial in
/// w whose positive roots are the only places where the SISO port can change between passive and active.
std::vector<double> realPartNumeratorCoefficients(const SisoPolynomials& poly) {
  const ComplexPolynomial jw_da = multiply({0.0, Complex(0.0, 1.0)}, onImaginaryAxis(poly.actuator_den, false));
  const ComplexPolynomial product = multiply(jw_da, onImaginaryAxis(poly.actual, true));
  // Untrimmed: the length is the nominal degree + 1, so that a leading coefficient that happens to
  // cancel to exactly 0.0 (a passivity boundary) stays a coefficient rather than lowering the degree.
  std::vector<double> real(product.size());
  for (size_t k = 0; k < product.size(); ++k) real[k] = product[k].real();
  return real;
}

/// Bands where the sign read between consecutive candidate edges is negative (reads pointwise, so a
/// spurious candidate changes nothing). w_probe is used when there is no edge at all.
std::vector<std::pair<double, double>> bandsBetweenEdges(const std::vector<double>& edges, double w_probe,
                                                         const std::function<double(double)>& normalized) {
  std::vector<double> bounds{0.0};
  bounds.insert(bounds.end(), edges.begin(), edges.end());
  bounds.push_back(HUGE_VAL);
  std::vector<std::pair<double, double>> bands;
  for (size_t i = 0; i + 1 < bounds.size(); ++i) {
    const double lo = bounds[i], hi = bounds[i + 1];
    const double probe =
        (lo == 0.0) ? (std::isinf(hi) ? w_probe : hi / 2.0) : (std::isinf(hi) ? 2.0 * lo : std::sqrt(lo * hi));
    if (normalized(probe) >= -kRoundOff) continue;
    if (!bands.empty() && bands.back().second == lo) bands.back().second = hi;  // a double root inside a band
    else bands.emplace_back(lo, hi);
  }
  return bands;
}

std::vector<std::pair<double, double>> exactSisoBands(const PreparedProblem& pp) {
  const std::vector<double> edges = positiveSignChanges(Polynomial(realPartNumeratorCoefficients(pp.siso())));
  return bandsBetweenEdges(edges, pp.characteristicFrequency(), [&pp](double w) { return normalizedAt(pp, w); });
}

/// The imaginary-axis zeros of Phi = Y(s) + Y(-s)^T (header), w > 0, each refined by bisection on
/// the sign of lambda_min where it changes sign there.
std::vector<double> hamiltonianEdges(const PreparedProblem& pp) {
  const StateSpace cl = actualClosedLoopSystem(pp.problem());
  const int n = cl.states();
  const Eigen::MatrixXd cy = cl.C * cl.A;  // Y = s CL' = (A, B, C A, C B) and C B = 0
  StateSpace phi;
  phi.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  phi.A.topLeftCorner(n, n) = cl.A;
  phi.A.bottomRightCorner(n, n) = -cl.A.transpose();
  phi.B = Eigen::MatrixXd(2 * n, cl.inputs());
  phi.B << cl.B, -cy.transpose();
  phi.C = Eigen::MatrixXd(cl.outputs(), 2 * n);
  phi.C << cy, cl.B.transpose();
  phi.D = Eigen::MatrixXd::Zero(cl.outputs(), cl.inputs());
  const double w_floor = 1e-9 * pp.characteristicFrequency();
  std::vector<double> edges;
  for (const Complex& z : phi.zeros()) {
    const double w = std::abs(z.imag());
    if (w > w_floor && std::abs(z.real()) <= 1e-6 * std::abs(z)) edges.push_back(w);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end(), [](double a, double b) { return b - a <= 1e-10 * b; }),
              edges.end());
  const auto f = [&pp](double w) { return normalizedAt(pp, w); };
  for (double& edge : edges) {
    double a = edge * (1.0 - 1e-6), b = edge * (1.0 + 1e-6);
    double fa = f(a);
    if ((fa < 0.0) == (f(b) < 0.0)) continue;  // not a sign change of lambda_min: leave it
    for (int it = 0; it < 60 && b - a > 1e-14 * b; ++it) {
      const double mid = std::sqrt(a * b), fm = f(mid);
      if ((fm < 0.0) == (fa < 0.0)) a = mid, fa = fm;
      else b = mid;
    }
    edge = std::sqrt(a * b);
  }
  return edges;
}

std::vector<std::pair<double, double>> failBands(const PreparedProblem& pp) {
  if (pp.isSiso()) return exactSisoBands(pp);
  const auto normalized = [&pp](double w) { return normalizedAt(pp, w); };
  try {
    return bandsBetweenEdges(hamiltonianEdges(pp), pp.characteristicFrequency(), normalized);
  } catch (const std::runtime_error&) {
    // The pencil's QZ did not converge (Eigen's, in a build without LAPACK): the pole-seeded grid.
    std::vector<std::pair<double, double>> bands = bandsBelow(normalized, pp.searchGrid(), -kRoundOff);
    if (!bands.empty() && bands.back().second >= pp.searchGrid().back()) bands.back().second = HUGE_VAL;
    return bands;
  }
}

std::vector<std::pair<double, double>> clipTo(std::vector<std::pair<double, double>> bands, double w_max) {
  std::vector<std::pair<double, double>> clipped;
  for (auto [lo, hi] : bands)
    if (lo < w_max) clipped.emplace_back(lo, std::min(hi, w_max));
  return clipped;
}

/// 2 Re Y(jw) of one joint as an exact rational function of x = w^2 (on_axis_polynomials.hpp):
/// 2 Re Y = 2 N(x) / |P|^2(x), with the stationary points found once, so that its minimum over
/// any range is exact: the range's ends (w = 0 and w = infinity as limits) and the stationary
/// points inside are the only candidates.
class SisoHermitianPart {
 public:
  explicit SisoHermitianPart(const PreparedProblem& pp)
      : poly_(pp.siso()),
        numerator_(realPartOfProductOnAxis(scaledArgument(Polynomial::s() * poly_.actuator_den, pp.characteristicFrequency()),
                                           scaledArgument(poly_.actual, pp.characteristicFrequency()))),
        denominator_(squaredMagnitudeOnAxis(scaledArgument(poly_.actual, pp.characteristicFrequency()))) {
    // The scaled polynomials are the same functions of w: Re Y(jw) = numerator(x) / denominator(x) exactly.
    for (double x : stationaryPoints(numerator_, denominator_)) stationary_w_.push_back(pp.characteristicFrequency() * std::sqrt(x));
  }

  Extremum minimum(double lo, double hi) const {
    Extremum best{lo, at(lo)};
    const auto consider = [&best](double w, double value) {
      if (value < best.value) best = {w, value};
    };
    for (double w : stationary_w_)
      if (w >= lo && w <= hi) consider(w, at(w));
    consider(hi, at(hi));
    return best;
  }

 private:
  double at(double w) const {
    if (w == 0.0) return 2.0 * rationalAtZero(numerator_, denominator_);
    if (std::isinf(w)) return 2.0 * rationalAtInfinity(numerator_, denominator_);
    const double value = 2.0 * sisoAdmittance(poly_, w).real();
    return std::isfinite(value) ? value : -HUGE_VAL;  // a pole of CL' on the axis
  }

  const SisoPolynomials& poly_;
  Polynomial numerator_, denominator_;
  std::vector<double> stationary_w_;
};

/// The bounded search range of the grid test: the problem's, clipped to w_env (three decades kept).
FrequencyRange boundedRange(const PreparedProblem& pp, double w_env) {
  if (std::isinf(w_env)) return pp.searchRange();
  FrequencyRange range = pp.searchRange();
  range.hi_rad_s = std::min(range.hi_rad_s, w_env);
  range.lo_rad_s = std::min(range.lo_rad_s, range.hi_rad_s * 1e-3);
  return range;
}

/// min of lambda_min(H) over boundedRange on the pole-seeded grid, polished.
Extremum gridMinEigenvalue(const PreparedProblem& pp, double w_env) {
  const std::vector<double> grid =
      std::isinf(w_env) ? pp.searchGrid() : searchGrid(boundedRange(pp, w_env), pp.characteristicRoots());
  const LinearVmcProblem& p = pp.problem();
  return minimize(
      [&p](double w) {
        try {
          return hermitianPartMinEigenvalue(p, w);
        } catch (const std::domain_error&) {
          return -HUGE_VAL;
        }
      },
      grid);
}

/// Degree of the numerator of Re Y for this problem's structure, not its values: a leading
/// coefficient that vanishes at a passivity boundary must stay a coefficient (else the margin
/// would jump there), while one that vanishes for every parameter value (real parts that cancel
/// identically) must go. The larger trimmed degree at these values and at perturbed ones
/// separates the two.
int structuralDegree(const SisoPolynomials& poly, const LinearVmcProblem& p) {
  const auto trimmedDegree = [](const std::vector<double>& c) {
    double scale = 0.0;
    for (double x : c) scale = std::max(scale, std::abs(x));
    int d = static_cast<int>(c.size()) - 1;
    while (d > 0 && std::abs(c[d]) <= 1e-12 * scale) --d;
    return d;
  };
  // The same actuator; robot and virtual model perturbed (the characteristic polynomial r a + g v - z).
  SisoPolynomials perturbed = poly;
  perturbed.robot = Polynomial{p.robot.stiffness(0, 0), 0.89 * p.robot.damping(0, 0), 1.13 * p.robot.mass(0, 0)};
  perturbed.vm = Polynomial{1.37 * p.virtual_model.stiffness(0, 0), 0.71 * p.virtual_model.damping(0, 0)};
  perturbed.actual = perturbed.robot * poly.actuator_den + poly.g_num * perturbed.vm - poly.z_num;
  return std::max(trimmedDegree(realPartNumeratorCoefficients(poly)), trimmedDegree(realPartNumeratorCoefficients(perturbed)));
}

/// min over [0, 1] of a real polynomial: endpoints and the sign changes of its derivative inside.
double minOnUnitInterval(const Polynomial& q) {
  double m = std::min(q(0.0), q(1.0));
  for (double x : positiveSignChanges(q.derivative()))
    if (x < 1.0) m = std::min(m, q(x));
  return m;
}

double sisoFrequencyMargin(const PreparedProblem& pp) {
  // Re Y(jw) |P(jw)|^2 = N(w), even in w. With x = (w / w_c)^2, N = Q(x); the margin is the least
  // value of Q on x in [0, 1] and of its reversal y^n Q(1/y) on y in [0, 1] (i.e. x >= 1), with
  // Q's coefficients normalised and its exact factors x^k at DC removed (a port lossless at DC is
  // not a failure). Continuous in the parameters, and >= 0 exactly when Re Y >= 0 for all w: at
  // y = 0 it is Q's leading coefficient, which is what changes sign when a fail band enters from
  // w = infinity (the chapter-8 boundary).
  const double w_c = pp.characteristicFrequency();
  const std::vector<double> n = realPartNumeratorCoefficients(pp.siso());  // even in w: odd entries are round-off
  std::vector<double> q;
  const int degree = structuralDegree(pp.siso(), pp.problem());
  for (int k = 0; 2 * k <= degree; ++k) q.push_back(n[2 * k] * std::pow(w_c, 2.0 * k));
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

}  // namespace

double passivityIndex(const PreparedProblem& pp) { return passivityIndex(pp, failBands(pp)); }

double passivityIndex(const PreparedProblem& pp, const std::vector<std::pair<double, double>>& fail_bands) {
  const double w_c = pp.characteristicFrequency();
  const auto weighted = [&pp, w_c](double w) {
    const double weight = w / w_c + w_c / w;
    return normalizedAt(pp, w) * weight * weight * weight;
  };
  double index = minimize(weighted, pp.searchGrid()).value;
  // The sign is the exact test's: every fail band contributes its most negative probe.
  for (const auto& [lo, hi] : fail_bands) {
    const double probe = lo == 0.0 ? (std::isinf(hi) ? w_c : hi / 2.0) : (std::isinf(hi) ? 2.0 * lo : std::sqrt(lo * hi));
    index = std::min(index, weighted(probe));
  }
  return index;
}

double frequencyPassivityMargin(const PreparedProblem& pp) {
  return pp.isSiso() ? sisoFrequencyMargin(pp) : passivityIndex(pp);
}

double passivityMargin(const PreparedProblem& pp) {
  const double frequency = frequencyPassivityMargin(pp), stability = stabilityMargin(pp.actualPoles());
  // Where both fail the sum, not the min: the normalised frequency margin saturates at -1 over
  // whole regions of unstable gains (issue 12: COBYLA started there saw a flat -1 and stopped
  // infeasible), while the stability margin keeps saying how far the poles are. min and sum agree
  // wherever one term is 0, so the margin stays continuous, and it is >= 0 iff both are.
  return frequency < 0.0 && stability < 0.0 ? frequency + stability : std::min(frequency, stability);
}

double passivityMargin(const LinearVmcProblem& p) { return passivityMargin(PreparedProblem(p)); }

PassivityResult passivityTest(const PreparedProblem& pp, double w_env) {
  requirePositive("wenv", w_env == HUGE_VAL ? 1.0 : w_env, "environment roll-off frequency, rad/s");
  PassivityResult r;
  r.w_env_rad_s = w_env;
  r.stable = isStable(pp.actualPoles());
  r.tolerance = kRoundOff;
  const FrequencyRange range = boundedRange(pp, w_env);
  const std::optional<SisoHermitianPart> siso = pp.isSiso() ? std::optional<SisoHermitianPart>(pp) : std::nullopt;
  const Extremum lowest = siso ? siso->minimum(0.0, w_env) : gridMinEigenvalue(pp, w_env);
  r.min_eig = lowest.value;
  r.min_eig_w_rad_s = lowest.w_rad_s;
  r.fail_bands = clipTo(failBands(pp), w_env);
  r.pass = r.stable && r.fail_bands.empty();
  // Several joints: the grid minimum above is already over the bounded range.
  const Extremum bounded = siso ? siso->minimum(range.lo_rad_s, range.hi_rad_s) : lowest;
  r.bounded_lo_rad_s = range.lo_rad_s, r.bounded_hi_rad_s = range.hi_rad_s;
  r.bounded_min_eig = bounded.value;
  r.bounded_min_eig_w_rad_s = bounded.w_rad_s;
  r.infimum_at_infinity = std::isinf(w_env) && (std::isinf(r.min_eig_w_rad_s) || bounded.w_rad_s >= r.bounded_hi_rad_s * (1 - 1e-9));
  return r;
}

PassivityResult passivityTest(const LinearVmcProblem& p, double w_env) { return passivityTest(PreparedProblem(p), w_env); }

}  // namespace vmc
