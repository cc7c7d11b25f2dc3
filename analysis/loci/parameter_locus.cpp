#include "analysis/loci/parameter_locus.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "lti/eigenvalues.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace {

double cost(const std::vector<Complex>& a, const std::vector<Complex>& b, const std::vector<int>& perm) {
  double c = 0.0;
  for (size_t i = 0; i < a.size(); ++i) c += std::norm(a[i] - b[perm[i]]);
  return c;
}

double maxRealPart(const std::vector<Complex>& poles) {
  double m = -HUGE_VAL;
  for (const Complex& p : poles) m = std::max(m, p.real());
  return m;
}

int countReal(const std::vector<Complex>& poles) {
  int n = 0;
  for (const Complex& p : poles)
    if (p.imag() == 0.0 || std::abs(p.imag()) <= 1e-9 * std::max(1.0, std::abs(p))) ++n;
  return n;
}

struct Stepper {
  bool logarithmic;
  double toParameter(double u) const { return logarithmic ? std::exp(u) : u; }
  double toCoordinate(double p) const { return logarithmic ? std::log(p) : p; }
};

}  // namespace

std::vector<Complex> matchPoles(const std::vector<Complex>& current, std::vector<Complex> next) {
  const size_t n = current.size();
  if (next.size() != n) throw std::runtime_error("locus: the number of poles changed along the parameter range");
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  if (n <= 9) {  // exhaustive optimal assignment: 9! = 362880 permutations at most
    std::vector<int> best = perm;
    double best_cost = cost(current, next, perm);
    while (std::next_permutation(perm.begin(), perm.end())) {
      const double c = cost(current, next, perm);
      if (c < best_cost) best_cost = c, best = perm;
    }
    perm = best;
  } else {  // greedy: repeatedly take the globally closest unmatched pair
    std::vector<bool> used_a(n, false), used_b(n, false);
    for (size_t k = 0; k < n; ++k) {
      double best = HUGE_VAL;
      size_t bi = 0, bj = 0;
      for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j)
          if (!used_a[i] && !used_b[j] && std::norm(current[i] - next[j]) < best)
            best = std::norm(current[i] - next[j]), bi = i, bj = j;
      used_a[bi] = used_b[bj] = true;
      perm[bi] = static_cast<int>(bj);
    }
  }
  std::vector<Complex> ordered(n);
  for (size_t i = 0; i < n; ++i) ordered[i] = next[perm[i]];
  return ordered;
}

double bisectSignChange(const std::function<double(double)>& g, double a, double b) {
  double ga = g(a);
  for (int it = 0; it < 200 && std::abs(b - a) > 1e-12 * std::max(std::abs(a), std::abs(b)); ++it) {
    const double mid = 0.5 * (a + b);
    const double gm = g(mid);
    if ((gm > 0.0) == (ga > 0.0)) a = mid, ga = gm;
    else b = mid;
  }
  return 0.5 * (a + b);
}

namespace {
using LongComplex = std::complex<long double>;
using LongComplexMatrix = Eigen::Matrix<LongComplex, Eigen::Dynamic, Eigen::Dynamic>;

/// tr((sI - A)^-1) and tr((sI - A)^-1 dA) in long double.
std::pair<LongComplex, LongComplex> resolventTraces(const Eigen::MatrixXd& a, const Eigen::MatrixXd& da, LongComplex s) {
  const int n = static_cast<int>(a.rows());
  LongComplexMatrix shifted = -a.cast<long double>().cast<LongComplex>();
  shifted.diagonal().array() += s;
  const LongComplexMatrix inverse = Eigen::PartialPivLU<LongComplexMatrix>(shifted).inverse();
  LongComplex t_s = inverse.trace(), t_p = 0.0L;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) t_p += inverse(i, j) * static_cast<long double>(da(j, i));
  return {t_s, t_p};
}
}  // namespace

double solveCrossing(const SystemMatrixFunction& a_of, double p0, double w0, double p_lo, double p_hi) {
  // Balance once (a diagonal similarity by powers of 2 leaves det(sI - A) unchanged).
  const Eigen::VectorXd d = balancingScales(a_of(p0));
  const auto balanced = [&](double p) { return Eigen::MatrixXd(d.cwiseInverse().asDiagonal() * a_of(p) * d.asDiagonal()); };
  const bool real_crossing = std::abs(w0) <= 1e-9 * std::max(1.0, std::abs(p0));
  long double p = p0, w = real_crossing ? 0.0L : std::abs(w0);
  const double width = p_hi - p_lo;
  for (int it = 0; it < 30; ++it) {
    const double h = 1e-5 * std::max(std::abs(static_cast<double>(p)), 1e-3 * width);
    const Eigen::MatrixXd a = balanced(static_cast<double>(p));
    const Eigen::MatrixXd da = (balanced(static_cast<double>(p) + h) - balanced(static_cast<double>(p) - h)) / (2.0 * h);
    const auto [t_s, t_p_raw] = resolventTraces(a, da, LongComplex(0.0L, w));
    const LongComplex t_p = -t_p_raw;  // d log det / dp
    if (!std::isfinite(std::abs(t_s)) || !std::isfinite(std::abs(t_p))) break;
    // t_p dp + j t_s dw = -1 (Newton on log det = 0 - log det at the root, i.e. det -> 0).
    long double dp, dw = 0.0L;
    if (real_crossing) {
      if (t_p.real() == 0.0L) break;
      dp = -1.0L / t_p.real();
    } else {
      const long double a11 = t_p.real(), a12 = -t_s.imag(), a21 = t_p.imag(), a22 = t_s.real();
      const long double det = a11 * a22 - a12 * a21;
      if (det == 0.0L) break;
      dp = (-1.0L * a22) / det;
      dw = (a21 * 1.0L) / det;
    }
    p += dp;
    w += dw;
    if (!(p > p_lo - width && p < p_hi + width)) return p0;
    if (std::abs(dp) <= 2e-16L * std::abs(p) && std::abs(dw) <= 2e-16L * std::max(std::abs(w), 1.0L)) break;
  }
  return (p >= p_lo - 1e-9 * width && p <= p_hi + 1e-9 * width) ? static_cast<double>(p) : p0;
}

Locus computeLocus(const PoleFunction& poles_at, const LocusOptions& o) {
  if (!std::isfinite(o.from) || !std::isfinite(o.to) || !(o.to > o.from))
    throw ParameterError("to", o.to, "the locus range needs from < to (from = " + std::to_string(o.from) + ")");
  const Stepper stepper{o.from > 0.0 && o.to / o.from > 10.0};
  const double u_end = stepper.toCoordinate(o.to);
  double u = stepper.toCoordinate(o.from);
  const double span = u_end - u;
  double h = span / 200.0;
  const double h_min = span * o.min_step_fraction;

  Locus locus;
  std::vector<Complex> current = poles_at(o.from);
  locus.branches.resize(current.size());
  const auto record = [&locus](double p, const std::vector<Complex>& poles) {
    locus.parameters.push_back(p);
    for (size_t i = 0; i < poles.size(); ++i) locus.branches[i].push_back({p, poles[i]});
  };
  record(o.from, current);
  const auto max_re = [&poles_at](double p) { return maxRealPart(poles_at(p)); };

  while (u < u_end && static_cast<int>(locus.parameters.size()) < o.max_points) {
    const double u_next = std::min(u + h, u_end);
    std::vector<Complex> next = matchPoles(current, poles_at(stepper.toParameter(u_next)));
    double move = 0.0;
    for (size_t i = 0; i < next.size(); ++i)
      move = std::max(move, std::abs(next[i] - current[i]) / std::max({std::abs(current[i]), std::abs(next[i]), o.pole_scale}));
    if (move > o.max_move_fraction && h > h_min) {
      h = std::max(h / 2.0, h_min);
      continue;
    }
    const double p = stepper.toParameter(u), p_next = stepper.toParameter(u_next);
    if (countReal(current) != countReal(next)) {
      const int real_before = countReal(current);
      double a = p, b = p_next;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (a + b);
        (countReal(poles_at(mid)) == real_before ? a : b) = mid;
      }
      locus.break_points.push_back(0.5 * (a + b));
      record(0.5 * (a + b), matchPoles(current, poles_at(0.5 * (a + b))));
    }
    if ((maxRealPart(current) < 0.0) != (maxRealPart(next) < 0.0)) {
      double crossing = bisectSignChange(max_re, p, p_next);
      if (o.system_matrix) {
        const std::vector<Complex> at = poles_at(crossing);
        const Complex lead = *std::max_element(at.begin(), at.end(), [](Complex a, Complex b) { return a.real() < b.real(); });
        crossing = solveCrossing(o.system_matrix, crossing, lead.imag(), std::min(p, p_next), std::max(p, p_next));
      }
      locus.rhp_crossings.push_back(crossing);
    }
    record(p_next, next);
    current = std::move(next);
    u = u_next;
    if (move < o.max_move_fraction / 4.0) h *= 1.5;
  }
  return locus;
}

}  // namespace vmc
