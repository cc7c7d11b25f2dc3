#pragma once
// `vmc sim SCENARIO --search`: bisection of one scenario parameter for the boundary between the
// values where the scenario passes its criteria and where it fails (the largest impulse survived,
// the top speed, the smallest actuator bandwidth). It assumes one boundary in the bracket (pass on
// one side, fail on the other); both ends are run first, and a bracket that does not bracket is
// reported as such, never as a boundary.

#include <functional>
#include <string>
#include <vector>

#include "simulation/scenarios/scenario_runner.hpp"

namespace vmc {

struct SearchEvaluation {
  double value = 0.0;
  bool pass = false;
  std::string why;  ///< the failed criteria, the stop reason or the integrator's failure ("" when it passed)
};

struct SearchResult {
  ScenarioSearch search;
  std::vector<SearchEvaluation> evaluations;  ///< in the order run
  bool bracketed = false;  ///< passed at search.passing and failed at search.failing
  double boundary = 0.0;   ///< the passing end of the final bracket; not bracketed: the failing end if it passed
                           ///< (a bound: the boundary lies beyond), NaN if the passing end failed
  double failing = 0.0;    ///< the failing end of the final bracket (NaN when nothing failed)
  std::string note;        ///< why there is no boundary, when not bracketed
};

/// Runs the bisection with `base` options (its overrides are kept; the searched parameter is set per
/// run, and search.actuator, when given, replaces the actuator). `progress` hears of each evaluation.
/// Throws ParameterError when the parameter is not one of the scenario's.
SearchResult runSearch(const Scenario& scenario, const ScenarioRunOptions& base, const ScenarioSearch& search,
                       const std::function<void(const SearchEvaluation&)>& progress = {});

}  // namespace vmc
