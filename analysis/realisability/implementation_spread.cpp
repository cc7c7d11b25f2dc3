#include "analysis/realisability/implementation_spread.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lti/frequency_response.hpp"
#include "analysis/realisability/frequency_search.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

LinearVirtualModel scaledVirtualModel(const LinearVirtualModel& desired, double k_scale, double b_scale) {
  requirePositive("vm_k_scale", k_scale, "scale of the implemented virtual stiffness");
  if (!(b_scale >= 0.0 && std::isfinite(b_scale)))
    throw ParameterError("vm_b_scale", b_scale, "must be >= 0 (scale of the implemented virtual damping)");
  return {k_scale * desired.stiffness, b_scale * desired.damping};
}

double desiredClosedLoopSpread(const LinearVmcProblem& desired, const LinearVirtualModel& implemented, double wb) {
  requirePositive("wb", wb, "break frequency, rad/s");
  LinearVmcProblem realised = desired;
  realised.virtual_model = implemented;
  realised.validate();
  std::vector<Complex> roots = characteristicRoots(desired), more = characteristicRoots(realised);
  roots.insert(roots.end(), more.begin(), more.end());
  const FrequencyRange full = defaultSearchRange(roots);
  const std::vector<double> grid = searchGrid({std::min(full.lo_rad_s, wb * 1e-3), wb}, roots);
  const auto spread = [&](double w) {
    const Complex s(0.0, w);
    try {
      const Eigen::VectorXd a = singularValues(desiredClosedLoop(desired, s)), b = singularValues(actualClosedLoop(realised, s));
      return std::max(std::abs(a(0) - b(0)), std::abs(a(a.size() - 1) - b(b.size() - 1)));
    } catch (const std::domain_error&) {  // a pole on the axis
      return HUGE_VAL;
    }
  };
  return maximize(spread, grid).value;
}

}  // namespace vmc
