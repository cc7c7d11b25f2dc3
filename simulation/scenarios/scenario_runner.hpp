#pragma once
// Runs one scenario on the chosen engine with the chosen actuators and judges it.

#include <map>
#include <optional>
#include <string>

#include "simulation/scenarios/scenario.hpp"

namespace vmc {

enum class SimulationEngine { kCvode, kMujoco };

struct ScenarioRunOptions {
  double t_end_s = 0.0;             ///< 0: the scenario's own duration
  std::string actuator;             ///< "" (scenario default), ideal, sea, bandlimited: every joint
  SimulationEngine engine = SimulationEngine::kCvode;
  std::optional<ControlMode> control;     ///< default: the scenario's (sampled at 1 kHz)
  double relative_tolerance = 0.0;  ///< 0: the scenario's
  long max_steps = 0;               ///< CVODE steps allowed per control tick (0: the default)
  std::optional<GroundProfile> ground;  ///< replaces the scenario's flat ground (CVODE engine only)
  std::map<std::string, double> overrides;  ///< scenario parameters
  std::function<void(double)> progress;
};

struct ScenarioRun {
  std::string scenario;
  std::string actuator;  ///< the actuator every joint had (the option, or the scenario's default)
  std::string control;   ///< "sampled" or "continuous", as run
  SimulationResult sim;
  ScenarioEvaluation evaluation;
  bool pass = false;  ///< the run completed and every criterion passed
  std::vector<TraceFigureSpec> figures;
  std::vector<StickFigureSpec> sticks;
};

ScenarioRun runScenario(const Scenario& scenario, const ScenarioRunOptions& options);

}  // namespace vmc
