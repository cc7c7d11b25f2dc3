#pragma once
// Performance spreads of section 7.2: how far the realised virtual model VM' and closed loop CL'
// stray from VM and CL below the break frequency w_b, in maximum and minimum singular values:
//   d_vm = max_{w <= w_b} max( |smax VM - smax VM'|, |smin VM - smin VM'| ), likewise d_cl.

#include "analysis/realisability/frequency_search.hpp"

namespace vmc {

class PreparedProblem;

struct SpreadResult {
  double wb_rad_s = 0.0;
  double d_vm = 0.0;          ///< in the units of VM (N/m)
  double d_vm_w_rad_s = 0.0;  ///< where d_vm is attained
  double d_cl = 0.0;          ///< in the units of CL (m/N); +inf when CL has a pole on the axis below w_b
  double d_cl_w_rad_s = 0.0;
};

/// Searched on the pole-seeded grid below w_b with golden-section polishing (frequency_search.hpp).
SpreadResult performanceSpreads(const PreparedProblem& p, double wb_rad_s);
SpreadResult performanceSpreads(const LinearVmcProblem& p, double wb_rad_s);

/// The pointwise spreads at one frequency.
double virtualModelSpread(const LinearVmcProblem& p, double w_rad_s);
double closedLoopSpread(const LinearVmcProblem& p, double w_rad_s);

}  // namespace vmc
