// Wall time per simulated second of `stupid-walking` (the same model and controller) on
//  - CVODE with the 1 kHz sampled controller (restart per tick, Jacobian reuse): the default,
//  - CVODE with the same sampling done naively (no restarts: the held torque jumps inside the
//    integrator's history),
//  - CVODE with the controller evaluated continuously inside the right-hand side,
//  - MuJoCo's own Euler stepping at 1 ms with its own contacts.
// Counters: sim_s_per_wall_s (real-time factor), wall_per_sim_s, integrator steps per simulated s.
// Run: build/benchmarks/vmc_benchmarks --benchmark_filter=StupidWalking
#include <benchmark/benchmark.h>

#include "simulation/scenarios/scenario_runner.hpp"

namespace {

void runWalk(benchmark::State& state, vmc::SimulationEngine engine, vmc::ControlMode mode, bool naive) {
  const double t_end_s = 4.0;
  double wall = 0.0, steps = 0.0, rhs = 0.0, fails = 0.0;
  for (auto _ : state) {
    vmc::SimulationResult sim;
    const vmc::Scenario& scenario = vmc::findScenario("stupid-walking");
    if (naive) {
      // Naive sampling is an engine option, not a scenario option: build and run by hand.
      vmc::ScenarioSetup setup = scenario.build(scenario.parameters());
      setup.options.t_end_s = t_end_s;
      setup.options.naive_sampling = true;
      vmc::RobotSystem sys(setup.robot, *setup.controller);
      sim = vmc::simulate(sys, setup.qpos0, setup.qvel0, setup.options);
    } else {
      vmc::ScenarioRunOptions o;
      o.t_end_s = t_end_s;
      o.engine = engine;
      o.control = mode;
      sim = vmc::runScenario(scenario, o).sim;
    }
    const vmc::SimulationResult& rr = sim;
    if (!rr.complete) state.SkipWithError(rr.failure.c_str());
    wall += rr.wall_s;
    steps += rr.stats.steps;
    rhs += rr.stats.rhs_evals;
    fails += rr.stats.error_test_failures;
  }
  const double runs = static_cast<double>(state.iterations()), sim = runs * t_end_s;
  state.counters["wall_per_sim_s"] = wall / sim;
  state.counters["sim_s_per_wall_s"] = sim / wall;
  state.counters["steps_per_sim_s"] = steps / sim;
  state.counters["rhs_per_sim_s"] = rhs / sim;
  state.counters["err_test_fails_per_sim_s"] = fails / sim;
}

void BM_StupidWalkingCvodeSampled(benchmark::State& s) { runWalk(s, vmc::SimulationEngine::kCvode, vmc::ControlMode::kSampled, false); }
void BM_StupidWalkingCvodeNaiveSampled(benchmark::State& s) { runWalk(s, vmc::SimulationEngine::kCvode, vmc::ControlMode::kSampled, true); }
void BM_StupidWalkingCvodeContinuous(benchmark::State& s) { runWalk(s, vmc::SimulationEngine::kCvode, vmc::ControlMode::kContinuous, false); }
void BM_StupidWalkingMujoco(benchmark::State& s) { runWalk(s, vmc::SimulationEngine::kMujoco, vmc::ControlMode::kSampled, false); }

BENCHMARK(BM_StupidWalkingCvodeSampled)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_StupidWalkingCvodeNaiveSampled)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_StupidWalkingCvodeContinuous)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_StupidWalkingMujoco)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
