#include "cli/sim_command.hpp"

#include <cmath>
#include <iostream>
#include <optional>

#include <unistd.h>

#include "config/toml_reader.hpp"
#include "models/parameter_error.hpp"
#include "reports/progress_bar.hpp"
#include "reports/simulation_report.hpp"

namespace vmc::cli {

namespace {
std::string scenarioList() {
  std::string s = "scenarios:";
  for (const auto& sc : scenarioRegistry()) s += "\n  " + sc->name() + ": " + sc->summary();
  return s;
}

/// "name=value" -> (name, value), the value a finite number.
std::pair<std::string, double> parseSet(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw ParameterError("--set '" + text + "'", "must be NAME=VALUE");
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  try {
    size_t used = 0;
    const double v = std::stod(value, &used);
    if (used != value.size()) throw std::invalid_argument(value);
    return {name, v};
  } catch (const std::exception&) {
    throw ParameterError("--set " + name, "value '" + value + "' is not a number");
  }
}

/// "X:H" -> a step at x = X m rising H m.
GroundStep parseGroundStep(const std::string& text) {
  const auto colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument(text);
    size_t a = 0, b = 0;
    const double x = std::stod(text.substr(0, colon), &a), h = std::stod(text.substr(colon + 1), &b);
    if (a != colon || b != text.size() - colon - 1 || !std::isfinite(x) || !std::isfinite(h)) throw std::invalid_argument(text);
    return {x, h};
  } catch (const std::exception&) {
    throw ParameterError("--ground-step '" + text + "'", "must be X:H in metres, e.g. 1.5:0.02");
  }
}

}  // namespace

SimCommand::SimCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "sim",
      "Run a scenario through the full nonlinear dynamics (MuJoCo model, SUNDIALS CVODE, compliant ground contact, "
      "actuator states, 1 kHz sampled controller) and judge it by its criteria. Exit status: 0 every criterion "
      "passed, 1 a criterion failed, 3 the integrator failed (the trace so far is kept, marked INCOMPLETE), "
      "2 bad input.\n" + scenarioList());
  app_->add_option("scenario", scenario_, "scenario name (see --list)");
  app_->add_flag("--list", list_, "list the scenarios and their parameters (with units and defaults)");
  app_->add_option("--out", out_dir_, "write trace.csv, the figures (PNG, SVG, .gp), summary.json to this folder");
  app_->add_flag("--json", json_, "print one JSON object");
  app_->add_option("--t-end", t_end_, "simulated time, s (default: the scenario's)")->check(CLI::PositiveNumber);
  app_->add_option("--actuator", actuator_, "every joint's actuator: ideal | sea | bandlimited (default: the scenario's)")
      ->check(CLI::IsMember({"ideal", "sea", "bandlimited"}));
  app_->add_option("--engine", engine_, "cvode (our contact, CVODE BDF) | mujoco (MuJoCo's stepping and contacts, 1 ms) | "
                                        "both (run both, metrics side by side)")
      ->check(CLI::IsMember({"cvode", "mujoco", "both"}));
  app_->add_option("--control", control_, "sampled (1 kHz zero-order hold, default) | continuous (inside the ODE)")
      ->check(CLI::IsMember({"sampled", "continuous"}));
  app_->add_option("--rtol", rtol_, "CVODE relative tolerance (default: the scenario's, 1e-6)")->check(CLI::PositiveNumber);
  app_->add_option("--max-steps", max_steps_, "CVODE steps allowed per control tick before the run fails with 'too much work' "
                                             "(default 100000)")->check(CLI::PositiveNumber);
  app_->add_option("--ground-slope", ground_slope_, "ground slope along +x, rad (uphill > 0; cvode engine)");
  app_->add_option("--ground-step", ground_steps_, "a step in the ground at X m rising H m, as X:H (repeatable; H < 0 steps down)");
  app_->add_option("--set", sets_, "scenario parameter NAME=VALUE (repeatable; see --list)");
}

int SimCommand::run() {
  if (list_) {
    for (const auto& sc : scenarioRegistry()) {
      std::cout << sc->name() << ": " << sc->summary() << "\n";
      for (const auto& [name, p] : sc->parameters())
        std::cout << "    " << name << " = " << p.value << " " << p.unit << "  (" << p.doc << ")\n";
    }
    return 0;
  }
  if (scenario_.empty()) throw ParameterError("scenario", "is required (one of the names in vmc sim --list)");
  const Scenario& scenario = findScenario(scenario_);
  // CLI11's PositiveNumber lets nan and inf through (0 means "not given": the scenario's own).
  if (t_end_ != 0.0) requireInRange("--t-end", t_end_, {0.0, 86400.0, true, false, false, "s"});
  if (rtol_ != 0.0) requireInRange("--rtol", rtol_, {1e-14, 0.1, false, false, false, ""});
  ScenarioRunOptions options;
  options.t_end_s = t_end_;
  options.actuator = actuator_;
  options.relative_tolerance = rtol_;
  options.max_steps = max_steps_;
  if (control_ == "continuous") options.control = ControlMode::kContinuous;
  if (control_ == "sampled") options.control = ControlMode::kSampled;
  for (const auto& s : sets_) options.overrides.insert(parseSet(s));
  if (ground_slope_ != 0.0 || !ground_steps_.empty()) {
    GroundProfile ground;
    if (!(std::abs(ground_slope_) < 0.5)) throw ParameterError("--ground-slope", ground_slope_, "must be within +-0.5 rad");
    ground.slope_rad = ground_slope_;
    for (const auto& text : ground_steps_) ground.steps.push_back(parseGroundStep(text));
    options.ground = ground;
  }
  withOverrides(scenario.parameters(), options.overrides);  // validate names before any work
  const bool terminal = isatty(STDERR_FILENO) && !json_;

  auto runOn = [&](SimulationEngine engine, const std::string& label) {
    ScenarioRunOptions o = options;
    o.engine = engine;
    const ProgressBar bar(terminal, "vmc sim " + scenario_ + " (" + label + ")");
    o.progress = [bar](double done) { bar.update(done); };
    return runScenario(scenario, o);
  };
  const bool both = engine_ == "both";
  ScenarioRun run = runOn(engine_ == "mujoco" ? SimulationEngine::kMujoco : SimulationEngine::kCvode, both ? "cvode" : engine_);
  const SimulationReportContext context{both ? "cvode" : engine_, run.actuator, run.control};
  nlohmann::json j = simulationJson(run, context);
  std::optional<ScenarioRun> second;
  if (both) {
    second = runOn(SimulationEngine::kMujoco, "mujoco");
    j["comparison"] = engineComparisonJson(run, *second);
  }
  if (json_) std::cout << j.dump() << "\n";
  else {
    printSimulationSummary(std::cout, run, context);
    if (second) printEngineComparison(std::cout, run, *second);
  }
  if (!run.sim.complete) std::cerr << "vmc sim: " << run.sim.failure << "\n";
  if (!out_dir_.empty()) {
    OutputDirectory out(out_dir_);
    writeSimulationOutput(out, run, j);
    out.commit();
    std::cerr << "vmc sim: wrote " << out.target().string() << (run.sim.complete ? "" : " (INCOMPLETE)") << "\n";
  }
  if (!run.sim.complete) return 3;
  return run.pass && (!second || second->sim.complete) ? 0 : 1;
}

}  // namespace vmc::cli
