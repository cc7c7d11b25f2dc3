#pragma once
// Shared by the simulation tests: a controller that drives nothing, and readable access to a
// scenario run's metrics and criteria.

#include <stdexcept>
#include <string>
#include <vector>

#include "simulation/controllers/controller.hpp"
#include "simulation/scenarios/scenario_runner.hpp"

namespace vmc::test {

/// No actuated joints: the plant alone.
class NoController : public Controller {
 public:
  std::vector<std::string> actuatedJoints() const override { return {}; }
  Command evaluate(const Sensors&) const override { return {}; }
};

inline double metric(const ScenarioRun& run, const std::string& name) {
  for (const auto& [n, v] : run.evaluation.metrics)
    if (n == name) return v;
  throw std::out_of_range("no metric " + name);
}

/// The failure, the stop reason and every criterion, for an assertion's message.
inline std::string describe(const ScenarioRun& run) {
  std::string s = run.sim.failure + run.sim.stop_reason;
  for (const auto& c : run.evaluation.criteria)
    s += "\n  " + c.name + " = " + std::to_string(c.value) + " (" + c.limit + ")" + (c.pass ? "" : "  FAILED");
  return s;
}

}  // namespace vmc::test
