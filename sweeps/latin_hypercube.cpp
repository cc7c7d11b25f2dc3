#include "sweeps/latin_hypercube.hpp"

#include <algorithm>
#include <numeric>
#include <random>

namespace vmc {

std::vector<std::vector<double>> latinHypercube(int count, const std::vector<double>& lo, const std::vector<double>& hi,
                                                unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> pts(count, std::vector<double>(lo.size()));
  for (size_t d = 0; d < lo.size(); ++d) {
    std::vector<int> strata(count);
    std::iota(strata.begin(), strata.end(), 0);
    std::shuffle(strata.begin(), strata.end(), rng);
    for (int k = 0; k < count; ++k) {
      const double fraction = (strata[k] + u(rng)) / count;
      pts[k][d] = lo[d] + fraction * (hi[d] - lo[d]);
    }
  }
  return pts;
}

}  // namespace vmc
