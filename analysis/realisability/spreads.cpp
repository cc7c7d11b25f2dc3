#include "analysis/realisability/spreads.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/lti/frequency_response.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace {
double spread(const Eigen::MatrixXcd& desired, const Eigen::MatrixXcd& actual) {
  const Eigen::VectorXd a = singularValues(desired), b = singularValues(actual);
  return std::max(std::abs(a(0) - b(0)), std::abs(a(a.size() - 1) - b(b.size() - 1)));
}
}  // namespace

double virtualModelSpread(const LinearVmcProblem& p, double w) {
  const Complex s(0.0, w);
  return spread(virtualModel(p, s), actualVirtualModel(p, s));
}

double closedLoopSpread(const LinearVmcProblem& p, double w) {
  const Complex s(0.0, w);
  return spread(desiredClosedLoop(p, s), actualClosedLoop(p, s));
}

SpreadResult performanceSpreads(const LinearVmcProblem& p, double wb) {
  requirePositive("wb", wb, "break frequency, rad/s");
  const std::vector<Complex> roots = characteristicRoots(p);
  const FrequencyRange full = defaultSearchRange(roots);
  const FrequencyRange band{std::min(full.lo_rad_s, wb * 1e-3), wb};
  const std::vector<double> grid = searchGrid(band, roots);
  const Extremum vm = maximize([&p](double w) { return virtualModelSpread(p, w); }, grid);
  const Extremum cl = maximize([&p](double w) { return closedLoopSpread(p, w); }, grid);
  return {wb, vm.value, vm.w_rad_s, cl.value, cl.w_rad_s};
}

}  // namespace vmc
