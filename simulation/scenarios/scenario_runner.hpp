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
  double absolute_tolerance = 0.0;  ///< 0: the scenario's
  std::string integrator;           ///< "" : the default for the control mode (defaultIntegrator)
  long max_steps = 0;               ///< integrator steps allowed per control tick (0: the default)
  long max_total_steps = 0;         ///< whole-run step budget (0: defaultStepBudget(t_end))
  double max_wall_s = 0.0;          ///< whole-run wall-clock budget, s (0: none)
  double mujoco_timestep_s = 0.0;   ///< MuJoCo engine's timestep (0: the control period)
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

/// Throws ParameterError naming `--ground-step` for a step that rises or falls more than the
/// robot stands tall at qpos0 (its highest point above its lowest contact point): no foot can
/// meet such a ground; the contact spring would be compressed by metres at the first touch.
void requireGroundWithinReach(const GroundProfile& ground, const RobotSetup& robot, const Eigen::VectorXd& qpos0);

}  // namespace vmc
