#include "simulation/scenarios/scenario_runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "models/parameter_error.hpp"
#include "simulation/engine/mujoco_stepper.hpp"

namespace vmc {

namespace {

/// The robot's height at its initial configuration: the highest body origin, site or body centre
/// of mass above the lowest contact point (m).
double standingHeight(const RobotSetup& robot, const Eigen::VectorXd& qpos0) {
  RobotData data(robot.model);
  data.setState(qpos0, Eigen::VectorXd::Zero(robot.model->nv()));
  const mjModel* m = robot.model->mj();
  const mjData* d = data.mj();
  double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
  for (int b = 1; b < m->nbody; ++b) top = std::max({top, d->xpos[3 * b + 2], d->xipos[3 * b + 2]});
  for (int s = 0; s < m->nsite; ++s) top = std::max(top, d->site_xpos[3 * s + 2]);
  for (const auto& c : robot.model->contactPoints(robot.contact_sites)) bottom = std::min(bottom, d->site_xpos[3 * c.site_id + 2] - c.radius_m);
  return std::isfinite(top) && std::isfinite(bottom) ? top - bottom : 0.0;
}

}  // namespace

void requireGroundWithinReach(const GroundProfile& ground, const RobotSetup& robot, const Eigen::VectorXd& qpos0) {
  const double height_m = standingHeight(robot, qpos0);
  for (const GroundStep& step : ground.steps) {
    if (std::abs(step.rise_m) <= height_m) continue;
    std::ostringstream value;
    value << step.x_m << ":" << step.rise_m;
    throw ParameterError("--ground-step '" + value.str() + "'", "rises " + std::to_string(step.rise_m) +
                         " m: a step taller than the robot (" + std::to_string(height_m) + " m standing) is not a ground a foot can meet");
  }
}

ScenarioRun runScenario(const Scenario& scenario, const ScenarioRunOptions& o) {
  ScenarioSetup setup = scenario.build(withOverrides(scenario.parameters(), o.overrides));
  // An empty default keeps each joint's own actuator type (a described controller's [[actuator]]).
  const std::string actuator = o.actuator.empty() ? setup.default_actuator : o.actuator;
  if (!actuator.empty()) {
    const ActuatorKind kind = parseActuatorKind("--actuator", actuator);
    for (auto& a : setup.robot.actuators) a.kind = kind;
  }
  if (o.t_end_s > 0.0) setup.options.t_end_s = o.t_end_s;
  if (o.control) setup.options.control = *o.control;
  if (o.relative_tolerance > 0.0) setup.options.integrator.relative_tolerance = o.relative_tolerance;
  if (o.absolute_tolerance > 0.0) setup.options.integrator.absolute_tolerance = o.absolute_tolerance;
  if (!o.integrator.empty()) setup.options.integrator.method = o.integrator;
  if (o.ground) {
    if (o.engine == SimulationEngine::kMujoco)
      throw ParameterError("ground", "MuJoCo's own stepping uses the model's flat floor; slopes and steps need the cvode engine");
    requireGroundWithinReach(*o.ground, setup.robot, setup.qpos0);
    setup.robot.ground = *o.ground;
  }
  if (o.engine == SimulationEngine::kMujoco && !setup.robot.ground.flat())
    throw ParameterError("engine", "MuJoCo's own stepping has only the model's flat floor; " + scenario.name() +
                                       "'s terrain (slopes, steps, ramps) needs the cvode engine");
  if (o.max_steps > 0) setup.options.integrator.max_steps_per_call = o.max_steps;
  if (o.max_total_steps > 0) setup.options.integrator.max_total_steps = o.max_total_steps;
  if (o.max_wall_s > 0.0) setup.options.max_wall_s = o.max_wall_s;
  if (o.mujoco_timestep_s > 0.0) setup.options.mujoco_timestep_s = o.mujoco_timestep_s;
  setup.options.progress = o.progress;

  ScenarioRun run;
  run.scenario = scenario.name();
  run.actuator = actuator.empty() ? "per joint" : actuator;
  run.control = setup.options.control == ControlMode::kContinuous ? "continuous" : "sampled";
  if (o.engine == SimulationEngine::kMujoco) {
    run.sim = simulateMujoco(setup.robot, *setup.controller, setup.qpos0, setup.qvel0, setup.options);
  } else {
    RobotSystem system(setup.robot, *setup.controller);
    try {
      run.sim = simulate(system, setup.qpos0, setup.qvel0, setup.options);
    } catch (const ParameterError& e) {
      // A bound the engine checks (requireRepresentableSampledLoop) fails for what the user set:
      // name those parameters first, as typed.
      if (o.overrides.empty()) throw;
      std::string names;
      for (const auto& [name, value] : o.overrides) names += (names.empty() ? "" : ", ") + name;
      throw ParameterError(names, e.what());
    }
  }
  run.evaluation = setup.evaluate(run.sim);
  run.pass = run.sim.complete;
  for (const auto& c : run.evaluation.criteria) run.pass = run.pass && c.pass;
  run.figures = setup.figures;
  run.sticks = setup.sticks;
  return run;
}

}  // namespace vmc
