#pragma once
// Everything chapter 7 asks of one linear problem, in one call.

#include <vector>

#include "analysis/realisability/passivity.hpp"
#include "analysis/realisability/small_gain.hpp"
#include "analysis/realisability/spreads.hpp"

namespace vmc {

struct RealisabilityReport {
  SmallGainResult small_gain;
  PassivityResult passivity;
  double passivity_index = 0.0;   ///< passivityIndex: continuous, >= 0 iff H(w) >= 0 at every w
  double passivity_margin = 0.0;  ///< passivityMargin: min(frequency margin, stability margin of CL')
  SpreadResult spreads;
  std::vector<Complex> cl_poles, cl_actual_poles;  ///< poles of CL (7.5) and CL' (7.6)
  std::vector<Complex> cl_zeros, cl_actual_zeros;  ///< their invariant zeros
};

RealisabilityReport analyzeRealisability(const LinearVmcProblem& p, double wb_rad_s, double w_env_rad_s);

}  // namespace vmc
