#pragma once
// Everything chapter 7 asks of one linear problem, in one call.

#include <string>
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

/// The top line of an analysis, worst first: CL' not (asymptotically) stable; stable but the port
/// not passive; stable and passive but the small-gain certificate (7.3, sufficient only) fails, which
/// says nothing against stability; and realisable: stable, small-gain certified and passive.
enum class Verdict { unstable, not_passive, stable_not_certified, realisable };
Verdict verdictOf(const RealisabilityReport& r);
/// "unstable", "not passive", "stable but not certified", "realisable".
std::string verdictName(Verdict v);

/// The checks `--require` can name, and whether each holds.
const std::vector<std::string>& requirementNames();  ///< stable, small-gain, passivity
bool requirementHolds(const RealisabilityReport& r, const std::string& name);

RealisabilityReport analyzeRealisability(const LinearVmcProblem& p, double wb_rad_s, double w_env_rad_s);

}  // namespace vmc
