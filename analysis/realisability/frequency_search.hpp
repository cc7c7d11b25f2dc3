#pragma once
// Searching scalar functions of frequency without missing narrow resonances.
//
// Method (documented in README "Frequency search"): a log grid over the band of interest, plus
// points clustered around the natural frequency w0 = |p| of every characteristic root p of the
// problem, at w0 (1 + k zeta) for k = -8..8 where zeta = -Re(p)/|p| (floored at 1e-9): a resonance
// of damping zeta has a peak of relative width ~zeta around w0, so it is always sampled on its
// peak. Every interior grid extremum is then polished by golden-section search in log(w) between
// its neighbours, and every sign change is bracketed and bisected to a relative width of 1e-12.

#include <functional>
#include <utility>
#include <vector>

#include "lti/polynomial.hpp"
#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

using FrequencyFunction = std::function<double(double w_rad_s)>;

struct FrequencyRange {
  double lo_rad_s, hi_rad_s;
};

/// All the roots whose natural frequencies shape the chapter-7 responses of a problem: closed-loop
/// poles of CL and CL', actuator poles and zeros, robot poles, and the zeros of VM.
std::vector<Complex> characteristicRoots(const LinearVmcProblem& p);

/// Two decades below the slowest and three above the fastest nonzero root ([1e-2, 1e3] if none).
FrequencyRange defaultSearchRange(const std::vector<Complex>& roots);

/// The grid described above, restricted to the range, sorted and without duplicates.
std::vector<double> searchGrid(const FrequencyRange& range, const std::vector<Complex>& roots, int base_points = 400);

struct Extremum {
  double w_rad_s;
  double value;
};
/// The global minimum of f over the grid's span, polished around every local grid minimum.
Extremum minimize(const FrequencyFunction& f, const std::vector<double>& grid);
/// The global maximum, likewise.
Extremum maximize(const FrequencyFunction& f, const std::vector<double>& grid);
/// The same from values already sampled on the grid (values[i] = f(grid[i])), e.g. when one pass
/// over the grid feeds several searches.
Extremum maximizeSampled(const FrequencyFunction& f, const std::vector<double>& grid, std::vector<double> values);

/// The frequency intervals inside the grid's span where f < threshold, edges bisected.
std::vector<std::pair<double, double>> bandsBelow(const FrequencyFunction& f, const std::vector<double>& grid,
                                                  double threshold);

}  // namespace vmc
