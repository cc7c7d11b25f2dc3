#include "sweeps/tune_polish.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace vmc {

namespace {

constexpr double kBisectionTolerance = 1e-9;  ///< relative, of the objective variable
constexpr double kImprovement = 1e-8;         ///< relative: ten bisection tolerances
constexpr double kFirstStep = 1e-2, kLastStep = 1e-6;  ///< compass steps, fractions of the range
constexpr int kClimbProbes = 16;

class Polisher {
 public:
  explicit Polisher(const PolishProblem& p) : p_(p) {}

  bool exhausted() const { return evaluations_ >= p_.max_evaluations; }
  int evaluations() const { return evaluations_; }

  TunePoint evaluate(const std::vector<double>& x) {
    ++evaluations_;
    return p_.evaluate(x);
  }

  struct Climb {
    TunePoint point;
    std::vector<int> blocking;
  };

  /// The highest feasible x_o at or above x's, the other variables fixed; nullopt if no probe is feasible.
  std::optional<Climb> climb(std::vector<double> x) {
    const int o = p_.objective_variable;
    const double from = x[o], to = p_.hi[o];
    if (from >= to) {
      TunePoint q = evaluate(x);
      return q.feasible ? std::optional<Climb>(Climb{q, {-1}}) : std::nullopt;
    }
    std::vector<double> t;
    for (int i = 0; i <= kClimbProbes; ++i) t.push_back(i == kClimbProbes ? to : from + (to - from) * std::ldexp(1.0, i - kClimbProbes));
    std::optional<TunePoint> feasible;
    size_t above = 0;
    for (size_t i = 0; i < t.size() && !exhausted(); ++i) {
      x[o] = t[i];
      TunePoint q = evaluate(x);
      if (q.feasible) feasible = q, above = i + 1;
    }
    if (!feasible) return std::nullopt;
    if (above == t.size()) return Climb{*feasible, {-1}};
    double lo = (*feasible).params[o], hi = t[above];
    TunePoint lo_point = *feasible, hi_point;
    x[o] = hi;
    hi_point = evaluate(x);
    while (hi - lo > kBisectionTolerance * std::max(std::abs(hi), 1e-300) && !exhausted()) {
      x[o] = 0.5 * (lo + hi);
      TunePoint q = evaluate(x);
      if (q.feasible) lo = x[o], lo_point = q;
      else hi = x[o], hi_point = q;
    }
    return Climb{lo_point, violated(hi_point)};
  }

  bool improves(const TunePoint& q, const TunePoint& best) const {
    if (!q.feasible) return false;
    const double margin = kImprovement * std::max(std::abs(best.objective), 1e-300);
    return p_.objective_variable >= 0 ? q.objective > best.objective + margin : q.objective < best.objective - margin;
  }

 private:
  /// Which constraints fail at an infeasible point (all of them for an invalid point).
  static std::vector<int> violated(const TunePoint& q) {
    std::vector<int> v;
    for (size_t i = 0; i < q.constraint_violations.size(); ++i)
      if (!(q.constraint_violations[i] <= 0.0)) v.push_back(static_cast<int>(i));
    return v;
  }

  const PolishProblem& p_;
  int evaluations_ = 0;
};

std::string positionOf(double x, double lo, double hi) {
  if (x <= lo) return "lower bound";
  if (x >= hi) return "upper bound";
  return "interior";
}

}  // namespace

PolishResult polish(const PolishProblem& problem, const TunePoint& start) {
  Polisher polisher(problem);
  PolishResult r;
  r.best = start;
  r.objective_before = start.objective;
  const int o = problem.objective_variable;
  const int n = static_cast<int>(problem.lo.size());
  if (o >= 0) {
    if (std::optional<Polisher::Climb> c = polisher.climb(start.params)) {
      if (c->point.objective >= r.best.objective) r.best = c->point;
      r.blocking = c->blocking;
    }
  }
  std::vector<double> step(n);
  for (int j = 0; j < n; ++j) step[j] = kFirstStep * (problem.hi[j] - problem.lo[j]);
  const auto converged = [&] {
    for (int j = 0; j < n; ++j)
      if (j != o && step[j] >= kLastStep * (problem.hi[j] - problem.lo[j])) return false;
    return true;
  };
  while (!converged() && !polisher.exhausted()) {
    for (int j = 0; j < n && !polisher.exhausted(); ++j) {
      if (j == o || step[j] < kLastStep * (problem.hi[j] - problem.lo[j])) continue;
      bool improved = false;
      for (double direction : {+1.0, -1.0}) {
        std::vector<double> x = r.best.params;
        x[j] = std::clamp(x[j] + direction * step[j], problem.lo[j], problem.hi[j]);
        if (x[j] == r.best.params[j]) continue;  // at that bound: only inwards
        if (o >= 0) {
          std::optional<Polisher::Climb> c = polisher.climb(x);
          if (c && polisher.improves(c->point, r.best)) r.best = c->point, r.blocking = c->blocking, improved = true;
        } else {
          TunePoint q = polisher.evaluate(x);
          if (polisher.improves(q, r.best)) r.best = q, improved = true;
        }
        if (improved) break;
      }
      step[j] *= improved ? 2.0 : 0.25;
    }
  }
  r.evaluations = polisher.evaluations();
  r.budget_exhausted = polisher.exhausted();
  r.verified = converged() && !r.budget_exhausted;
  for (int j = 0; j < n; ++j)
    if (j != o) r.probes.push_back({j, positionOf(r.best.params[j], problem.lo[j], problem.hi[j]), step[j]});
  return r;
}

}  // namespace vmc
