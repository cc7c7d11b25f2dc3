#include "analysis/realisability/frequency_search.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "lti/frequency_response.hpp"
#include "analysis/realisability/prepared_problem.hpp"

namespace vmc {

namespace {
double goldenSection(const FrequencyFunction& f, double w_lo, double w_hi, double sign) {
  // Minimises sign * f over [w_lo, w_hi] in log(w).
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = std::log(w_lo), b = std::log(w_hi);
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = sign * f(std::exp(c)), fd = sign * f(std::exp(d));
  for (int it = 0; it < 80 && (b - a) > 1e-13 * std::max(1.0, std::abs(a)); ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - ratio * (b - a);
      fc = sign * f(std::exp(c));
    } else {
      a = c, c = d, fc = fd;
      d = a + ratio * (b - a);
      fd = sign * f(std::exp(d));
    }
  }
  return std::exp(fc < fd ? c : d);
}

Extremum extremumOfSamples(const FrequencyFunction& f, const std::vector<double>& grid, std::vector<double> values,
                           double sign) {
  for (double& v : values) v *= sign;
  size_t best = 0;
  for (size_t i = 1; i < grid.size(); ++i)
    if (values[i] < values[best]) best = i;
  Extremum result{grid[best], values[best]};
  for (size_t i = 1; i + 1 < grid.size(); ++i) {
    if (!(values[i] <= values[i - 1] && values[i] <= values[i + 1])) continue;
    const double w = goldenSection(f, grid[i - 1], grid[i + 1], sign);
    const double v = sign * f(w);
    if (v < result.value) result = {w, v};
  }
  result.value *= sign;
  return result;
}

Extremum extremum(const FrequencyFunction& f, const std::vector<double>& grid, double sign) {
  std::vector<double> values(grid.size());
  for (size_t i = 0; i < grid.size(); ++i) values[i] = f(grid[i]);
  return extremumOfSamples(f, grid, std::move(values), sign);
}

double bisectEdge(const FrequencyFunction& f, double inside, double outside, double threshold) {
  // f(inside) < threshold <= f(outside); shrink in log(w) to 1e-12 relative.
  for (int it = 0; it < 200 && std::abs(outside - inside) > 1e-12 * std::abs(inside); ++it) {
    const double mid = std::sqrt(inside * outside);
    (f(mid) < threshold ? inside : outside) = mid;
  }
  return 0.5 * (inside + outside);
}
}  // namespace

std::vector<Complex> characteristicRoots(const LinearVmcProblem& p) { return PreparedProblem(p).characteristicRoots(); }

FrequencyRange defaultSearchRange(const std::vector<Complex>& roots) {
  double lo = HUGE_VAL, hi = 0.0;
  for (const Complex& r : roots) {
    const double w = std::abs(r);
    if (w > 1e-12) lo = std::min(lo, w), hi = std::max(hi, w);
  }
  if (hi == 0.0) return {1e-2, 1e3};
  return {lo * 1e-2, hi * 1e3};
}

std::vector<double> searchGrid(const FrequencyRange& range, const std::vector<Complex>& roots, int base_points) {
  std::vector<double> grid = logspace(range.lo_rad_s, range.hi_rad_s, base_points);
  // A root's 17 points depend on |r| and Re r only: a conjugate pair, or a root that several of the
  // problem's polynomials share, gives the same points, so each (|r|, Re r) is seeded once.
  std::vector<std::pair<double, double>> seeds;  // (w0, Re r)
  seeds.reserve(roots.size());
  for (const Complex& r : roots)
    if (std::abs(r) >= 1e-12) seeds.emplace_back(std::abs(r), r.real());
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  grid.reserve(grid.size() + 17 * seeds.size());
  for (const auto& [w0, re] : seeds) {
    const double zeta = std::max(-re / w0, 1e-9);
    const double width = std::min(std::abs(zeta), 0.5);
    // A root on the imaginary axis (a marginally stable loop, zeta_v = 0) is a frequency where the
    // response is infinite: bracket it, never evaluate on it.
    const bool on_axis = std::abs(re) <= 1e-12 * w0;
    for (int k = -8; k <= 8; ++k) {
      if (k == 0 && on_axis) continue;
      const double w = w0 * (1.0 + k * width / 4.0);
      if (w >= range.lo_rad_s && w <= range.hi_rad_s) grid.push_back(w);
    }
  }
  // The log grid is sorted already: sort the root-seeded tail and merge.
  std::sort(grid.begin() + base_points, grid.end());
  std::inplace_merge(grid.begin(), grid.begin() + base_points, grid.end());
  grid.erase(std::unique(grid.begin(), grid.end(), [](double a, double b) { return std::abs(a - b) <= 1e-15 * b; }),
             grid.end());
  return grid;
}

Extremum minimize(const FrequencyFunction& f, const std::vector<double>& grid) { return extremum(f, grid, 1.0); }
Extremum maximize(const FrequencyFunction& f, const std::vector<double>& grid) { return extremum(f, grid, -1.0); }

Extremum maximizeSampled(const FrequencyFunction& f, const std::vector<double>& grid, std::vector<double> values) {
  return extremumOfSamples(f, grid, std::move(values), -1.0);
}

std::vector<std::pair<double, double>> bandsBelow(const FrequencyFunction& f, const std::vector<double>& grid,
                                                  double threshold) {
  std::vector<std::pair<double, double>> bands;
  std::vector<bool> below(grid.size());
  for (size_t i = 0; i < grid.size(); ++i) below[i] = f(grid[i]) < threshold;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (!below[i]) continue;
    const double lo = (i == 0) ? grid[0] : bisectEdge(f, grid[i], grid[i - 1], threshold);
    size_t j = i;
    while (j + 1 < grid.size() && below[j + 1]) ++j;
    const double hi = (j + 1 == grid.size()) ? grid[j] : bisectEdge(f, grid[j], grid[j + 1], threshold);
    bands.emplace_back(lo, hi);
    i = j;
  }
  // A dip narrower than the grid spacing shows as a local grid minimum above the threshold:
  // polish it, and bracket a band around it when the polished value is below.
  for (size_t i = 1; i + 1 < grid.size(); ++i) {
    if (below[i] || below[i - 1] || below[i + 1]) continue;
    const double vi = f(grid[i]);
    if (!(vi <= f(grid[i - 1]) && vi <= f(grid[i + 1]))) continue;
    const double w = goldenSection(f, grid[i - 1], grid[i + 1], 1.0);
    if (f(w) < threshold)
      bands.emplace_back(bisectEdge(f, w, grid[i - 1], threshold), bisectEdge(f, w, grid[i + 1], threshold));
  }
  std::sort(bands.begin(), bands.end());
  return bands;
}

}  // namespace vmc
