#pragma once
// Small-gain stability certificate of eq 7.3: the loop of Figure 7-1 b) is stable if T is stable and
//   sigma_max[T(jw)] sigma_max[E(jw)] < 1  for all w.
// Sufficient, not necessary.

#include "analysis/realisability/frequency_search.hpp"

namespace vmc {

struct SmallGainResult {
  bool pass = false;
  bool t_stable = false;      ///< T (equivalently CL) has all poles in the open left half plane
  double margin = 0.0;        ///< min over w of 1 / (sigma_max[T] sigma_max[E]); +inf when E = 0
  double worst_w_rad_s = 0.0; ///< where that minimum is attained
};

SmallGainResult smallGainTest(const LinearVmcProblem& p);

/// sigma_max[T(jw)] and 1 / sigma_max[E(jw)], the two curves of the small-gain plot.
double loopGain(const LinearVmcProblem& p, double w_rad_s);
double inverseErrorGain(const LinearVmcProblem& p, double w_rad_s);

}  // namespace vmc
