#include "simulation/scenarios/scenario_runner.hpp"

#include "models/parameter_error.hpp"
#include "simulation/engine/mujoco_stepper.hpp"

namespace vmc {

ScenarioRun runScenario(const Scenario& scenario, const ScenarioRunOptions& o) {
  ScenarioSetup setup = scenario.build(withOverrides(scenario.parameters(), o.overrides));
  const std::string actuator = o.actuator.empty() ? setup.default_actuator : o.actuator;
  const ActuatorKind kind = parseActuatorKind("--actuator", actuator);
  for (auto& a : setup.robot.actuators) a.kind = kind;
  if (o.t_end_s > 0.0) setup.options.t_end_s = o.t_end_s;
  if (o.control) setup.options.control = *o.control;
  if (o.relative_tolerance > 0.0) setup.options.integrator.relative_tolerance = o.relative_tolerance;
  if (o.ground) {
    if (o.engine == SimulationEngine::kMujoco)
      throw ParameterError("ground", "MuJoCo's own stepping uses the model's flat floor; slopes and steps need the cvode engine");
    setup.robot.ground = *o.ground;
  }
  if (o.max_steps > 0) setup.options.integrator.max_steps_per_call = o.max_steps;
  setup.options.progress = o.progress;

  ScenarioRun run;
  run.scenario = scenario.name();
  run.actuator = actuator;
  run.control = setup.options.control == ControlMode::kContinuous ? "continuous" : "sampled";
  if (o.engine == SimulationEngine::kMujoco) {
    run.sim = simulateMujoco(setup.robot, *setup.controller, setup.qpos0, setup.qvel0, setup.options);
  } else {
    RobotSystem system(setup.robot, *setup.controller);
    run.sim = simulate(system, setup.qpos0, setup.qvel0, setup.options);
  }
  run.evaluation = setup.evaluate(run.sim);
  run.pass = run.sim.complete;
  for (const auto& c : run.evaluation.criteria) run.pass = run.pass && c.pass;
  run.figures = setup.figures;
  run.sticks = setup.sticks;
  return run;
}

}  // namespace vmc
