#include "analysis/realisability/realisability_report.hpp"

#include <cmath>

#include "analysis/realisability/prepared_problem.hpp"

namespace vmc {

RealisabilityReport analyzeRealisability(const LinearVmcProblem& p, double wb, double w_env) {
  const PreparedProblem prepared(p);  // roots, realisations and grid once, shared by every test
  RealisabilityReport r;
  r.small_gain = smallGainTest(prepared);
  r.passivity = passivityTest(prepared, w_env);
  // The index needs the bands over all frequencies: the test's own when it checked all of them.
  r.passivity_index = std::isinf(w_env) ? passivityIndex(prepared, r.passivity.fail_bands) : passivityIndex(prepared);
  r.passivity_margin = passivityMargin(prepared);
  r.spreads = performanceSpreads(prepared, wb);
  r.cl_poles = prepared.desiredPoles();
  r.cl_actual_poles = prepared.actualPoles();
  r.cl_zeros = prepared.desiredZeros();
  r.cl_actual_zeros = prepared.actualZeros();
  return r;
}

}  // namespace vmc
