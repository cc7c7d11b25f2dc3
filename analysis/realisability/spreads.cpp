#include "analysis/realisability/spreads.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lti/frequency_response.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "analysis/realisability/prepared_problem.hpp"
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

SpreadResult performanceSpreads(const PreparedProblem& pp, double wb) {
  requirePositive("wb", wb, "break frequency, rad/s");
  const FrequencyRange full = pp.searchRange();
  const FrequencyRange band{std::min(full.lo_rad_s, wb * 1e-3), wb};
  const std::vector<double> grid = searchGrid(band, pp.characteristicRoots());
  const LinearVmcProblem& p = pp.problem();
  Extremum vm{}, cl{};
  if (pp.isSiso()) {  // sigma_max = sigma_min = |.|: scalar arithmetic
    const SisoPolynomials& poly = pp.siso();
    const auto vm_spread = [&poly](double w) {
      const SisoMagnitudes m = sisoMagnitudes(poly, w);
      return std::abs(m.vm - m.vm_actual);
    };
    const auto cl_spread = [&poly](double w) {
      const SisoMagnitudes m = sisoMagnitudes(poly, w);
      return std::abs(m.cl - m.cl_actual);
    };
    std::vector<double> vm_values(grid.size()), cl_values(grid.size());  // one pass feeds both searches
    for (size_t i = 0; i < grid.size(); ++i) {
      const SisoMagnitudes m = sisoMagnitudes(poly, grid[i]);
      vm_values[i] = std::abs(m.vm - m.vm_actual);
      cl_values[i] = std::abs(m.cl - m.cl_actual);
    }
    vm = maximizeSampled(vm_spread, grid, std::move(vm_values));
    cl = maximizeSampled(cl_spread, grid, std::move(cl_values));
  } else {
    // A pole of CL on the axis (zeta_v = 0) makes the spread infinite there, not an error.
    const auto guarded = [](double (*f)(const LinearVmcProblem&, double), const LinearVmcProblem& q, double w) {
      try {
        return f(q, w);
      } catch (const std::domain_error&) {
        return HUGE_VAL;
      }
    };
    vm = maximize([&](double w) { return guarded(virtualModelSpread, p, w); }, grid);
    cl = maximize([&](double w) { return guarded(closedLoopSpread, p, w); }, grid);
  }
  // A pole of CL on the axis below w_b (zeta_v = 0): |CL| is infinite there, and so is the spread
  // (the grid never lands on it exactly and would report a large finite number instead).
  for (const Complex& pole : pp.desiredPoles())
    if (std::abs(pole.real()) <= 1e-12 * std::abs(pole) && std::abs(pole.imag()) <= wb) cl = {std::abs(pole.imag()), HUGE_VAL};
  return {wb, vm.value, vm.w_rad_s, cl.value, cl.w_rad_s};
}

SpreadResult performanceSpreads(const LinearVmcProblem& p, double wb) { return performanceSpreads(PreparedProblem(p), wb); }

}  // namespace vmc
