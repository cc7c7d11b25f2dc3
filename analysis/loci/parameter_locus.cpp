#include "analysis/loci/parameter_locus.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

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
    if ((maxRealPart(current) < 0.0) != (maxRealPart(next) < 0.0))
      locus.rhp_crossings.push_back(bisectSignChange(max_re, p, p_next));
    record(p_next, next);
    current = std::move(next);
    u = u_next;
    if (move < o.max_move_fraction / 4.0) h *= 1.5;
  }
  return locus;
}

}  // namespace vmc
