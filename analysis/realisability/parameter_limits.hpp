#pragma once
// Where a one-parameter family of chapter-7 problems stops being realisable: the three
// predictions of thesis chapters 7-8 that `vmc validate` checks against the nonlinear robot.
//
//   rhp_crossing      the smallest p where CL' (7.6) gets a pole with Re >= 0: the exact stability
//                     limit of the linear model (necessary and sufficient), bisected on
//                     max Re(eig A(p)) of actualClosedLoopSystem (closed_loop.hpp) to rel 1e-12
//   small_gain_limit  the smallest p where the certificate of eq 7.3 stops holding: sufficient
//                     only, so it lies at or below rhp_crossing
//   passivity_limit   the smallest p where the port of section 7.3 stops being passive (corrected
//                     7.7 over all w; passivity.hpp), which also needs CL' stable, so it lies at or
//                     below rhp_crossing too
// Each is bracketed on a logarithmic scan of [from, to] (from > 0) and then bisected: the limit is
// the first change from "holds" to "fails" on the scan, NaN when the property holds everywhere on
// it, `from` when it fails already there. An upper limit scans upwards from `from`; a lower limit
// (a least damping, say) scans downwards from `to`, and "below" then reads "above": the limits are
// the largest values where the property fails, `to` when it fails already there.

#include <functional>

#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

struct ParameterLimits {
  double rhp_crossing = 0.0;      ///< parameter's unit; NaN: CL' stable over the whole range
  double crossing_w_rad_s = 0.0;  ///< |Im| of the pole that crosses (0: a real pole), rad/s
  double small_gain_limit = 0.0;  ///< NaN: certified over the whole range
  double passivity_limit = 0.0;   ///< NaN: passive over the whole range
};

using ProblemFamily = std::function<LinearVmcProblem(double parameter)>;

enum class LimitSense { kUpper, kLower };

/// Throws ParameterError("from") unless 0 < from < to.
ParameterLimits parameterLimits(const ProblemFamily& problem_at, double from, double to, int scan_points = 120,
                                LimitSense sense = LimitSense::kUpper);

/// max Re of the poles of CL' (1/s): < 0 stable.
double largestPoleRealPart(const LinearVmcProblem& p);

}  // namespace vmc
