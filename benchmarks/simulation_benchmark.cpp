// Work-precision of the simulation engines, measured the same way for every engine and integrator
// (issue 10 part 1), in one run:
//
//   error_m       largest difference in the root (base) position over the first 1 s against a
//                 reference run of the same engine: CVODE BDF at rtol = atol = 1e-10 for the
//                 cvode engine's integrators, MuJoCo at a 1/32 ms timestep for MuJoCo's stepping
//   error_vs_cvode_ref_m   the same against the CVODE reference (across engines: MuJoCo's own
//                 soft contacts are a different model, so this is not MuJoCo's integration error)
//   cpu_per_sim_s          CPU seconds per simulated second of the simulating thread (least of
//                 kRepeats runs; on a shared machine CPU time is what load disturbs least),
//                 wall_per_sim_s beside it; faster_than_real_time = 1 / cpu_per_sim_s
//   ratio_vs_mujoco        cpu_per_sim_s / that of MuJoCo's native stepping (mj_step1 / mj_step2)
//                 at 1 ms on the same MJCF with the same controller and trace, measured in this run
//   ratio_vs_bare_mj_step  the same against a bare mj_step loop on the MJCF (no controller, no
//                 trace): the floor under any MuJoCo-driven simulation of the robot
//   target        5: issue 10's target for stupid-walking at error <= 1e-4 m
//   meets_target  1 when error_m <= 1e-4 m and ratio_vs_mujoco <= 5
// Every run has the same trace settings (a row per 5 ms, no energy audit), so the engines do the
// same bookkeeping around their integration.
//
// Run: build/benchmarks/vmc_benchmarks --benchmark_filter=WorkPrecision
// Adding a scenario (e.g. the quadruped trot) is one line: its name in kScenarios below.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "simulation/engine/mujoco_stepper.hpp"
#include "simulation/scenarios/scenario_runner.hpp"

namespace {

const std::vector<std::string> kScenarios = {"knee-bends", "stupid-walking", "trot-omni"};
constexpr double kSimulated_s = 1.0;
constexpr int kRepeats = 2;
constexpr double kTargetError_m = 1e-4, kTargetRatio = 5.0;

/// One engine configuration: the cvode engine with an integrator and tolerances, or MuJoCo's
/// stepping at a timestep.
struct Config {
  bool mujoco = false;
  std::string integrator;
  double rtol = 1e-6, atol = 1e-8;
  double timestep_s = 0.0;  ///< MuJoCo's (the cvode engine ignores it)
  bool keep_newton_matrix = true;  ///< IntegratorOptions::keep_newton_matrix (false: the rows named newton=fresh)
};
Config mujocoAt(double timestep_s) { return {true, "", 1e-6, 1e-8, timestep_s}; }
Config cvodeEngine(const std::string& integrator, double rtol, double atol) { return {false, integrator, rtol, atol, 0.0}; }

struct Run {
  vmc::SimulationResult sim;
  std::vector<int> root_columns;  ///< trace columns of the root's position
  double cpu_s = 0.0;             ///< this thread's CPU time for the run (load on the machine barely moves it)
};

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Trace columns of the root body's translational coordinates: a free joint's first three qpos,
/// or the slide joints of the first body below the world (a planar robot's root_x, root_z).
std::vector<int> rootColumns(const vmc::RobotModel& model, const vmc::TraceTable& trace) {
  const mjModel* m = model.mj();
  std::vector<int> out;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_bodyid[j] != 1) continue;
    const std::string name = mj_id2name(m, mjOBJ_JOINT, j) ? mj_id2name(m, mjOBJ_JOINT, j) : "joint" + std::to_string(j);
    if (m->jnt_type[j] == mjJNT_FREE)
      for (int k = 0; k < 3; ++k) out.push_back(trace.column("q_" + name + "_" + std::to_string(k)));
    if (m->jnt_type[j] == mjJNT_SLIDE) out.push_back(trace.column("q_" + name));
  }
  if (out.empty()) throw std::runtime_error("the model's root body has no free or slide joint to measure");
  return out;
}

/// The README's "Stupid Walking (ideal actuators)" table: the walk on ideal torque sources with the
/// parameters tuned for them (the scenario's defaults before it moved to the 20 Hz SEAs, issue 12),
/// so the table's figures stay comparable with the runs measured before.
struct Measured {
  std::string actuator;  ///< "": the scenario's default
  std::map<std::string, double> overrides;
};
Measured measuredAs(const std::string& scenario) {
  if (scenario != "stupid-walking") return {};
  return {"ideal", {{"stride", 0.36}, {"single_support_fraction", 0.5}, {"over_foot", 0.12}, {"limp_delay", 0.04},
                    {"push", 5.0}, {"swing_kp", 40.0}, {"swing_kd", 1.2}, {"swing_press", 0.0}}};
}

Run simulateOnce(const std::string& scenario_name, const Config& c) {
  const vmc::Scenario& scenario = vmc::findScenario(scenario_name);
  const Measured measured = measuredAs(scenario_name);
  vmc::ScenarioSetup setup = scenario.build(vmc::withOverrides(scenario.parameters(), measured.overrides));
  const vmc::ActuatorKind kind =
      vmc::parseActuatorKind("actuator", measured.actuator.empty() ? setup.default_actuator : measured.actuator);
  for (auto& a : setup.robot.actuators) a.kind = kind;
  vmc::SimulationOptions& o = setup.options;
  o.t_end_s = kSimulated_s;
  o.trace_period_s = 0.005;
  o.energy_audit = false;
  o.stop_condition = nullptr;  // a reference and a loose run must cover the same second
  o.integrator.method = c.integrator;
  o.integrator.relative_tolerance = c.rtol;
  o.integrator.absolute_tolerance = c.atol;
  o.integrator.keep_newton_matrix = c.keep_newton_matrix;
  o.integrator.max_total_steps = 100000000;
  o.mujoco_timestep_s = c.timestep_s;
  Run run;
  const double cpu_start = threadCpuSeconds();
  if (c.mujoco) {
    run.sim = vmc::simulateMujoco(setup.robot, *setup.controller, setup.qpos0, setup.qvel0, o);
  } else {
    vmc::RobotSystem system(setup.robot, *setup.controller);
    run.sim = vmc::simulate(system, setup.qpos0, setup.qvel0, o);
  }
  run.cpu_s = threadCpuSeconds() - cpu_start;
  run.root_columns = rootColumns(*setup.robot.model, run.sim.trace);
  return run;
}

/// Least CPU time of kRepeats runs (the machine is shared: the minimum is the least disturbed).
Run simulateBest(const std::string& scenario, const Config& c) {
  Run best = simulateOnce(scenario, c);
  for (int i = 1; i < kRepeats; ++i) {
    Run r = simulateOnce(scenario, c);
    if (r.cpu_s < best.cpu_s) best = std::move(r);
  }
  return best;
}

/// MuJoCo's bare mj_step on the scenario's MJCF with its own contacts, no controller, no trace: the
/// floor under any MuJoCo-driven simulation of that robot (CPU s per simulated s, best of kRepeats).
double bareMjStepCpu(const std::string& scenario_name, double timestep_s) {
  const vmc::Scenario& scenario = vmc::findScenario(scenario_name);
  const vmc::ScenarioSetup setup = scenario.build(scenario.parameters());
  const auto model = vmc::RobotModel::shared(setup.robot.model->path(), true)->withNativeStepping(timestep_s);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kRepeats; ++i) {
    vmc::RobotData data(model);
    mjData* d = data.mj();
    Eigen::Map<Eigen::VectorXd>(d->qpos, model->nq()) = setup.qpos0;
    Eigen::Map<Eigen::VectorXd>(d->qvel, model->nv()) = setup.qvel0;
    const long steps = std::lround(kSimulated_s / timestep_s);
    const double start = threadCpuSeconds();
    for (long k = 0; k < steps; ++k) mj_step(model->mj(), d);
    best = std::min(best, threadCpuSeconds() - start);
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  return best / kSimulated_s;
}

double rootError(const Run& a, const Run& b) {
  const auto& ra = a.sim.trace.rows;
  const auto& rb = b.sim.trace.rows;
  if (ra.size() != rb.size()) return std::nan("");
  double worst = 0.0;
  for (size_t i = 0; i < ra.size(); ++i)
    for (size_t k = 0; k < a.root_columns.size(); ++k)
      worst = std::max(worst, std::abs(ra[i][a.root_columns[k]] - rb[i][b.root_columns[k]]));
  return worst;
}

/// References and MuJoCo's 1 ms baseline, computed once per scenario and shared by every row.
struct Baseline {
  Run cvode_reference, mujoco_reference, mujoco_1ms;
  double bare_mj_step_cpu_per_sim_s = 0.0;
};
Baseline& baseline(const std::string& scenario) {
  static std::map<std::string, std::unique_ptr<Baseline>> cache;
  auto& b = cache[scenario];
  if (!b) {
    b = std::make_unique<Baseline>();
    b->cvode_reference = simulateOnce(scenario, cvodeEngine("cvode-bdf", 1e-10, 1e-10));
    b->mujoco_reference = simulateOnce(scenario, mujocoAt(0.001 / 32));
    b->mujoco_1ms = simulateBest(scenario, mujocoAt(0.001));
    b->bare_mj_step_cpu_per_sim_s = bareMjStepCpu(scenario, 0.001);
  }
  return *b;
}

void workPrecision(benchmark::State& state, const std::string& scenario, const Config& c) {
  Baseline& base = baseline(scenario);
  Run run;
  for (auto _ : state) run = simulateBest(scenario, c);
  if (!run.sim.complete) {
    state.SkipWithError(run.sim.failure.c_str());
    return;
  }
  // MuJoCo's own 1 ms row (each scenario's first) runs the divisor's configuration again: the
  // divisor is the least of all four runs, so that one disturbed baseline run (21.7 against
  // 14.1 ms once, on Stupid Walking) cannot flatter every ratio after it.
  if (c.mujoco && c.timestep_s == 0.001 && run.cpu_s < base.mujoco_1ms.cpu_s) base.mujoco_1ms = run;
  const double wall = run.sim.wall_s / kSimulated_s, cpu = run.cpu_s / kSimulated_s;
  const double ratio = cpu / (base.mujoco_1ms.cpu_s / kSimulated_s);
  const double error = rootError(run, c.mujoco ? base.mujoco_reference : base.cvode_reference);
  state.counters["error_m"] = error;
  state.counters["error_vs_cvode_ref_m"] = rootError(run, base.cvode_reference);
  state.counters["wall_per_sim_s"] = wall;
  state.counters["cpu_per_sim_s"] = cpu;
  state.counters["ratio_vs_mujoco"] = ratio;
  state.counters["ratio_vs_bare_mj_step"] = cpu / base.bare_mj_step_cpu_per_sim_s;
  state.counters["faster_than_real_time"] = 1.0 / cpu;
  state.counters["target"] = kTargetRatio;
  state.counters["meets_target"] = error <= kTargetError_m && ratio <= kTargetRatio ? 1.0 : 0.0;
  state.counters["steps_per_sim_s"] = static_cast<double>(run.sim.stats.steps) / kSimulated_s;
  state.counters["rhs_per_sim_s"] = static_cast<double>(run.sim.stats.rhs_evals) / kSimulated_s;
}

std::string tolText(double v) {
  char s[16];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

/// Every row of the table: MuJoCo at 1, 0.5, 0.25 ms, then each integrator over tolerances.
const bool kRegistered = [] {
  std::vector<Config> configs = {mujocoAt(0.001), mujocoAt(0.0005), mujocoAt(0.00025)};
  const std::vector<std::pair<double, double>> tolerances = {{1e-6, 1e-8}, {3e-5, 3e-7}, {1e-4, 1e-6}, {1e-3, 1e-5}};
  for (const char* integrator : {"cvode-bdf", "dirk-ark32", "dirk-esdirk43", "dirk-sdirk21", "rosw-ros34pw2"})
    for (const auto& [rtol, atol] : tolerances) configs.push_back(cvodeEngine(integrator, rtol, atol));
  // The explicit pairs are stability-limited by the friction's stiffness: one tolerance suffices.
  for (const char* integrator : {"erk-bs32", "erk-dp54"}) configs.push_back(cvodeEngine(integrator, 1e-4, 1e-6));
  // The default method with ARKODE's own restart (Newton matrix and rate estimate forgotten at
  // every control tick), against which keeping them is measured in the same run.
  for (const auto& [rtol, atol] : tolerances) {
    Config fresh = cvodeEngine("dirk-esdirk43", rtol, atol);
    fresh.keep_newton_matrix = false;
    configs.push_back(fresh);
  }
  for (const std::string& scenario : kScenarios)
    for (const Config& c : configs) {
      const std::string name = "WorkPrecision/" + scenario + "/" +
                               (c.mujoco ? "mujoco-euler/dt=" + tolText(c.timestep_s)
                                         : c.integrator + "/rtol=" + tolText(c.rtol) + ",atol=" + tolText(c.atol) +
                                               (c.keep_newton_matrix ? "" : ",newton=fresh"));
      benchmark::RegisterBenchmark(name.c_str(), [scenario, c](benchmark::State& s) { workPrecision(s, scenario, c); })
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
  return true;
}();

}  // namespace

namespace {

// Issue 10 part 3: sweeps and tuning build a scenario per point. Loading the MJCF from XML each
// time against sharing the one immutable model (RobotModel::shared) and making a fresh mjData.
void BM_ModelLoadFromXml(benchmark::State& state, const char* model) {
  for (auto _ : state) benchmark::DoNotOptimize(vmc::RobotModel::load(model));
}
void BM_ModelSharedWithFreshData(benchmark::State& state, const char* model) {
  for (auto _ : state) {
    vmc::RobotData data(vmc::RobotModel::shared(model));
    benchmark::DoNotOptimize(data.mj());
  }
}
void BM_ScenarioBuildPerSweepPoint(benchmark::State& state, const char* scenario_name) {
  const vmc::Scenario& scenario = vmc::findScenario(scenario_name);
  for (auto _ : state) benchmark::DoNotOptimize(scenario.build(scenario.parameters()).controller.get());
}
BENCHMARK_CAPTURE(BM_ModelLoadFromXml, spring_turkey, "spring_turkey")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ModelLoadFromXml, zhang_quadruped, "zhang_quadruped")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ModelSharedWithFreshData, spring_turkey, "spring_turkey")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ModelSharedWithFreshData, zhang_quadruped, "zhang_quadruped")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ScenarioBuildPerSweepPoint, stupid_walking, "stupid-walking")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ScenarioBuildPerSweepPoint, trot_omni, "trot-omni")->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// trot-omni (Zhang 2016 section 6.1) on both engines in one run, so that the ratio is measured on
// one machine state: the default engine (CVODE, our contact, 1 kHz sampled controller) and MuJoCo's
// own Euler stepping at 1 ms with its contacts, the same MJCF model and the same controller. The
// first 10 s with 2.5 s segments: in place, forward, left, yaw.
// Counters: wall time per simulated second of each engine, their ratio, and real-time factors, by
// wall time and by this thread's CPU time (`*_cpu_*`).
// Run: build/benchmarks/vmc_benchmarks --benchmark_filter=TrotOmni
/// integrator, rtol, atol: the cvode engine's configuration ("", 0, 0: the scenario's default).
void BM_TrotOmniCvodeAgainstMujoco(benchmark::State& state, const char* integrator, double rtol, double atol) {
  const double t_end_s = 10.0;
  double wall[2] = {0.0, 0.0}, cpu[2] = {0.0, 0.0}, steps[2] = {0.0, 0.0};
  const vmc::SimulationEngine engines[2] = {vmc::SimulationEngine::kCvode, vmc::SimulationEngine::kMujoco};
  for (auto _ : state) {
    for (int e = 0; e < 2; ++e) {
      vmc::ScenarioRunOptions o;
      o.t_end_s = t_end_s;
      o.engine = engines[e];
      o.overrides = {{"segment_duration", 2.5}, {"settle", 1.0}};
      if (e == 0) {
        o.integrator = integrator;
        o.relative_tolerance = rtol;
        o.absolute_tolerance = atol;
      }
      const double cpu_start = threadCpuSeconds();
      const vmc::ScenarioRun run = vmc::runScenario(vmc::findScenario("trot-omni"), o);
      cpu[e] += threadCpuSeconds() - cpu_start;
      if (!run.sim.complete || !run.sim.stop_reason.empty())
        state.SkipWithError((run.sim.failure + run.sim.stop_reason).c_str());
      wall[e] += run.sim.wall_s;
      steps[e] += run.sim.stats.steps;
    }
  }
  const double sim = static_cast<double>(state.iterations()) * t_end_s;
  state.counters["cvode_wall_per_sim_s"] = wall[0] / sim;
  state.counters["mujoco_wall_per_sim_s"] = wall[1] / sim;
  state.counters["cvode_over_mujoco"] = wall[0] / wall[1];
  state.counters["cvode_real_time_factor"] = sim / wall[0];
  state.counters["mujoco_real_time_factor"] = sim / wall[1];
  state.counters["cvode_steps_per_sim_s"] = steps[0] / sim;
  // The same from this thread's CPU time, which the machine's other load barely moves.
  state.counters["cvode_cpu_real_time_factor"] = sim / cpu[0];
  state.counters["mujoco_cpu_real_time_factor"] = sim / cpu[1];
  state.counters["cvode_over_mujoco_cpu"] = cpu[0] / cpu[1];
}

BENCHMARK_CAPTURE(BM_TrotOmniCvodeAgainstMujoco, default, "", 0.0, 0.0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TrotOmniCvodeAgainstMujoco, rosw_rtol_1e_4, "rosw-ros34pw2", 1e-4, 1e-6)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
