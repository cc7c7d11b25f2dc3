#pragma once
// `vmc sim --model robot.xml --controller controller.toml`: a user's robot under a described
// controller, as a Scenario, so that it runs, is judged and is written exactly as the built-in
// scenarios are (scenario_runner.hpp, the CLI's report and --out folder).
//
// The plant loads the MJCF once; the controller loads its own copy (its own MuJoCo model and
// data), which only the sensors feed (described_controller.hpp). Criteria are thresholds on trace
// statistics over a time window; every criterion's value is also reported as a metric.

#include <string>

#include "simulation/controllers/controller_description.hpp"
#include "simulation/scenarios/scenario.hpp"

namespace vmc {

class DescribedScenario : public Scenario {
 public:
  /// model_path: the MJCF file; name: how the run is named (the controller file's stem).
  DescribedScenario(std::string model_path, SimulationDescription description, std::string name);
  std::string name() const override { return name_; }
  std::string summary() const override { return "a described controller on " + model_path_; }
  ScenarioParameters parameters() const override { return {}; }
  /// Throws ParameterError naming the controller file's key for names the model does not have,
  /// initial states of the wrong size, criteria on columns the trace will not have.
  ScenarioSetup build(const ScenarioParameters& params) const override;
  const SimulationDescription& description() const { return d_; }

 private:
  std::string model_path_, name_;
  SimulationDescription d_;
};

/// The value of one criterion's statistic over its window of the trace (NaN: no row in the window).
double traceStatistic(const TraceTable& trace, const CriterionDescription& c);

}  // namespace vmc
