#include "simulation/scenarios/scenario_search.hpp"

#include <cmath>

#include "models/parameter_error.hpp"

namespace vmc {

namespace {

std::string whyFailed(const ScenarioRun& run) {
  if (!run.sim.complete) return "incomplete: " + run.sim.failure;
  std::string why = run.sim.stop_reason;
  for (const Criterion& c : run.evaluation.criteria)
    if (!c.pass) why += (why.empty() ? "" : "; ") + c.name + " = " + std::to_string(c.value) + " (" + c.limit + ")";
  return why;
}

}  // namespace

SearchResult runSearch(const Scenario& scenario, const ScenarioRunOptions& base, const ScenarioSearch& search,
                       const std::function<void(const SearchEvaluation&)>& progress) {
  if (!scenario.parameters().count(search.parameter))
    throw ParameterError("--search", "scenario " + scenario.name() + " has no parameter '" + search.parameter + "'");
  requirePositive("search.tolerance", search.tolerance, "the parameter's unit");
  SearchResult result;
  result.search = search;
  auto evaluate = [&](double value) {
    ScenarioRunOptions o = base;
    o.overrides[search.parameter] = value;
    if (!search.actuator.empty()) o.actuator = search.actuator;
    const ScenarioRun run = runScenario(scenario, o);
    const SearchEvaluation e{value, run.pass, run.pass ? "" : whyFailed(run)};
    result.evaluations.push_back(e);
    if (progress) progress(e);
    return e.pass;
  };
  double pass = search.passing, fail = search.failing;
  if (!evaluate(pass)) {
    result.boundary = std::nan("");
    result.failing = pass;
    result.note = "fails already at the passing end " + std::to_string(pass) + ": the boundary lies beyond it";
    return result;
  }
  if (evaluate(fail)) {
    result.boundary = fail;
    result.failing = std::nan("");
    result.note = "passes even at the failing end " + std::to_string(fail) + ": the boundary lies beyond it";
    return result;
  }
  // Invariant: `pass` passed, `fail` failed.
  while (std::abs(fail - pass) > search.tolerance) {
    const double mid = 0.5 * (pass + fail);
    (evaluate(mid) ? pass : fail) = mid;
  }
  result.bracketed = true;
  result.boundary = pass;
  result.failing = fail;
  return result;
}

}  // namespace vmc
