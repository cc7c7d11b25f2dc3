#pragma once
// Latin-hypercube samples: one point in each of `count` equal strata per dimension, the strata
// permuted independently per dimension (McKay, Beckman and Conover 1979), from one seeded generator.

#include <vector>

namespace vmc {

/// count points of lo.size() dimensions in the box [lo, hi]; the same seed gives the same points.
std::vector<std::vector<double>> latinHypercube(int count, const std::vector<double>& lo, const std::vector<double>& hi,
                                                unsigned seed);

}  // namespace vmc
