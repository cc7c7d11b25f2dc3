#include "analysis/realisability/realisability_report.hpp"

#include "analysis/realisability/closed_loop.hpp"

namespace vmc {

RealisabilityReport analyzeRealisability(const LinearVmcProblem& p, double wb, double w_env) {
  RealisabilityReport r;
  r.small_gain = smallGainTest(p);
  r.passivity = passivityTest(p, w_env);
  r.spreads = performanceSpreads(p, wb);
  const StateSpace cl = desiredClosedLoopSystem(p), cl_actual = actualClosedLoopSystem(p);
  r.cl_poles = cl.poles();
  r.cl_actual_poles = cl_actual.poles();
  r.cl_zeros = cl.zeros();
  r.cl_actual_zeros = cl_actual.zeros();
  return r;
}

}  // namespace vmc
