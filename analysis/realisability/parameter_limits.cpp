#include "analysis/realisability/parameter_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/passivity.hpp"
#include "analysis/realisability/small_gain.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The first scan point where holds() turns false, refined by bisection to rel 1e-10.
double firstFailure(const std::function<bool(double)>& holds, const std::vector<double>& scan) {
  if (!holds(scan.front())) return scan.front();
  for (size_t i = 1; i < scan.size(); ++i) {
    if (holds(scan[i])) continue;
    double a = scan[i - 1], b = scan[i];
    while (std::abs(b - a) > 1e-10 * std::max(std::abs(a), std::abs(b))) {
      const double mid = 0.5 * (a + b);
      (holds(mid) ? a : b) = mid;
    }
    return 0.5 * (a + b);
  }
  return kNaN;
}

}  // namespace

double largestPoleRealPart(const LinearVmcProblem& p) {
  double m = -std::numeric_limits<double>::infinity();
  for (const Complex& pole : actualClosedLoopSystem(p).poles()) m = std::max(m, pole.real());
  return m;
}

ParameterLimits parameterLimits(const ProblemFamily& problem_at, double from, double to, int scan_points, LimitSense sense) {
  if (!(from > 0.0 && to > from && std::isfinite(to)))
    throw ParameterError("from", from, "must satisfy 0 < from < to = " + std::to_string(to));
  std::vector<double> scan(std::max(scan_points, 2));
  for (size_t i = 0; i < scan.size(); ++i) scan[i] = from * std::pow(to / from, static_cast<double>(i) / (scan.size() - 1));
  if (sense == LimitSense::kLower) std::reverse(scan.begin(), scan.end());  // towards the failure
  ParameterLimits limits;
  const auto growth = [&](double p) { return largestPoleRealPart(problem_at(p)); };
  limits.rhp_crossing = kNaN;
  limits.crossing_w_rad_s = kNaN;
  if (growth(scan.front()) >= 0.0) {
    limits.rhp_crossing = scan.front();
  } else {
    for (size_t i = 1; i < scan.size(); ++i)
      if (growth(scan[i]) >= 0.0) {
        limits.rhp_crossing = bisectSignChange(growth, scan[i - 1], scan[i]);
        break;
      }
  }
  if (std::isfinite(limits.rhp_crossing)) {
    double w = 0.0, re = -std::numeric_limits<double>::infinity();
    for (const Complex& pole : actualClosedLoopSystem(problem_at(limits.rhp_crossing)).poles())
      if (pole.real() > re) re = pole.real(), w = std::abs(pole.imag());
    limits.crossing_w_rad_s = w;
  }
  limits.small_gain_limit = firstFailure([&](double p) { return smallGainTest(problem_at(p)).pass; }, scan);
  limits.passivity_limit = firstFailure([&](double p) { return passivityTest(problem_at(p), INFINITY).pass; }, scan);
  return limits;
}

}  // namespace vmc
