#include "analysis/realisability/realisability_report.hpp"

#include <cmath>
#include <stdexcept>

#include "analysis/realisability/prepared_problem.hpp"

namespace vmc {

Verdict verdictOf(const RealisabilityReport& r) {
  if (!r.passivity.stable) return Verdict::unstable;
  if (!r.passivity.pass) return Verdict::not_passive;
  if (!r.small_gain.pass) return Verdict::stable_not_certified;
  return Verdict::realisable;
}

std::string verdictName(Verdict v) {
  switch (v) {
    case Verdict::unstable: return "unstable";
    case Verdict::not_passive: return "not passive";
    case Verdict::stable_not_certified: return "stable but not certified";
    case Verdict::realisable: return "realisable";
  }
  return "";
}

const std::vector<std::string>& requirementNames() {
  static const std::vector<std::string> names = {"stable", "small-gain", "passivity"};
  return names;
}

bool requirementHolds(const RealisabilityReport& r, const std::string& name) {
  if (name == "stable") return r.passivity.stable;
  if (name == "small-gain") return r.small_gain.pass;
  if (name == "passivity") return r.passivity.pass;
  throw std::invalid_argument("unknown requirement " + name);
}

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
