#include "analysis/realisability/small_gain.hpp"

#include <cmath>
#include <limits>

#include "analysis/lti/frequency_response.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"

namespace vmc {

double loopGain(const LinearVmcProblem& p, double w) { return maxSingularValue(loopTransfer(p, Complex(0.0, w))); }

double inverseErrorGain(const LinearVmcProblem& p, double w) {
  return 1.0 / maxSingularValue(multiplicativeError(p, Complex(0.0, w)));
}

SmallGainResult smallGainTest(const LinearVmcProblem& p) {
  const std::vector<Complex> roots = characteristicRoots(p);
  const std::vector<double> grid = searchGrid(defaultSearchRange(roots), roots);
  const auto product = [&p](double w) {
    const Complex s(0.0, w);
    return maxSingularValue(loopTransfer(p, s)) * maxSingularValue(multiplicativeError(p, s));
  };
  const Extremum worst = maximize(product, grid);
  SmallGainResult r;
  r.t_stable = isStable(desiredClosedLoopSystem(p).poles());
  r.margin = worst.value > 0.0 ? 1.0 / worst.value : std::numeric_limits<double>::infinity();
  r.worst_w_rad_s = worst.w_rad_s;
  r.pass = r.t_stable && r.margin > 1.0;
  return r;
}

}  // namespace vmc
