#include "cli/sim_command.hpp"
#include "cli/set_option.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include <unistd.h>

#include "cli/report_command.hpp"
#include "io/checked_write.hpp"
#include "config/controller_config.hpp"
#include "config/toml_reader.hpp"
#include "models/parameter_error.hpp"
#include "reports/json_numbers.hpp"
#include "reports/progress_bar.hpp"
#include "reports/run_metadata.hpp"
#include "reports/simulation_report.hpp"
#include "simulation/scenarios/described_scenario.hpp"

namespace vmc::cli {

namespace {
std::string scenarioList() {
  std::string s = "scenarios:";
  for (const auto& sc : scenarioRegistry()) s += "\n  " + sc->name() + ": " + sc->summary();
  return s;
}


/// An optional positive number within [lo, hi]; 0 (not given) stays 0.
/// An optional number in its range (config/toml_reader's check and message); not given: 0, the
/// scenario's or engine's own default.
double optionInRange(const std::string& flag, const std::optional<double>& value, const NumberRange& range) {
  if (!value) return 0.0;
  requireInRange(flag, *value, range);
  return *value;
}

/// An optional count >= 1; not given: 0 (the default).
long countOption(const std::string& flag, const std::optional<long>& value) {
  if (!value) return 0;
  if (*value < 1) throw ParameterError(flag, static_cast<double>(*value), "must be a whole number >= 1");
  return *value;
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
      "Run a scenario through the full nonlinear dynamics (MuJoCo model, SUNDIALS ARKODE or CVODE, compliant ground "
      "contact, actuator states, 1 kHz sampled controller) and judge it by its criteria. Exit status: 0 every criterion "
      "passed, 1 a criterion failed, 3 the integrator failed (the trace so far is kept, marked INCOMPLETE), "
      "2 bad input.\n" + scenarioList());
  app_->add_option("scenario", scenario_, "scenario name (see --list); or your own robot with --model and --controller");
  app_->add_option("--model", model_, "your robot: an MJCF file (with --controller; README \"Your own robot in simulation\")");
  app_->add_option("--controller", controller_file_, "your virtual model controller: a TOML file of components, actuators, sensors, "
                                                     "states and criteria (with --model; see examples/)");
  app_->add_flag("--list", list_, "list the scenarios and their parameters (with units and defaults)");
  app_->add_option("--out", out_dir_, "write trace.csv, the figures (PNG, SVG, .gp), summary.json to this folder");
  app_->add_flag("--json", json_, "print one JSON object");
  app_->add_option("--t-end", t_end_, "simulated time, s (default: the scenario's)")->check(CLI::PositiveNumber);
  app_->add_option("--actuator", actuator_, "every joint's actuator: ideal | sea | bandlimited (default: the scenario's)")
      ->check(CLI::IsMember({"ideal", "sea", "bandlimited"}));
  app_->add_option("--engine", engine_, "cvode (our contact, SUNDIALS: see --integrator) | mujoco (MuJoCo's stepping and contacts, --timestep) | "
                                        "both (run both, metrics side by side)")
      ->check(CLI::IsMember({"cvode", "mujoco", "both"}));
  app_->add_option("--control", control_, "sampled (1 kHz zero-order hold, default) | continuous (inside the ODE)")
      ->check(CLI::IsMember({"sampled", "continuous"}));
  std::string methods;
  for (const auto& m : integratorNames()) methods += "\n    " + m.name + ": " + m.description;
  app_->add_option("--integrator", integrator_,
                   "cvode engine's integrator (default: " + defaultIntegrator(ControlMode::kSampled) + " for sampled control, " +
                       defaultIntegrator(ControlMode::kContinuous) + " for continuous):" + methods);
  app_->add_option("--rtol", rtol_, "integrator relative tolerance (default: the scenario's, 1e-6)");
  app_->add_option("--atol", atol_, "integrator absolute tolerance, in the state's units (m, rad, m/s, N m ...; default: "
                                    "the scenario's, 1e-8 or 1e-6)");
  app_->add_option("--timestep", timestep_, "mujoco engine's timestep, s; must divide the 1 ms control period "
                                            "(default 0.001; e.g. 0.0005, 0.00025)");
  app_->add_option("--max-steps", max_steps_, "integrator steps allowed per control tick before the run fails with 'too much work' "
                                             "(default 100000)");
  app_->add_option("--max-total-steps", max_total_steps_,
                   "integrator steps allowed over the whole run before it fails with 'too much work' (default " +
                       std::to_string(defaultStepBudget(1.0)) + " per simulated second, at least " +
                       std::to_string(defaultStepBudget(0.0)) + ")");
  app_->add_option("--max-wall", max_wall_, "end the run as an integrator failure after this many seconds of wall-clock time "
                                           "(default: no limit)");
  app_->add_option("--ground-slope", ground_slope_, "ground slope along +x, rad (uphill > 0; cvode engine)");
  app_->add_option("--ground-step", ground_steps_, "a step in the ground at X m rising H m, as X:H (repeatable; H < 0 steps down)");
  app_->add_option("--set", sets_, "scenario parameter NAME=VALUE (repeatable; see --list)");
  app_->add_option("--report", report_, "write one self-contained HTML page of this run (see vmc report)");
  app_->add_flag("--search", search_, "after the run, bisect the scenario's search parameter for the boundary between "
                                      "passing and failing (see --list: trot-impact's impulse, trot-speed's speed, "
                                      "trot-omni's actuator bandwidth); sequential runs, each with a progress line");
}

std::unique_ptr<Scenario> SimCommand::describedScenario() const {
  if (model_.empty()) throw ParameterError("--model", "is required with --controller (the robot's MJCF file)");
  if (controller_file_.empty()) throw ParameterError("--controller", "is required with --model (the controller's TOML file)");
  if (!scenario_.empty())
    throw ParameterError("scenario '" + scenario_ + "'", "is given with --model and --controller: run a named scenario or your own robot, not both");
  for (const auto& [flag, path] : {std::pair<std::string, std::string>{"--model", model_}, {"--controller", controller_file_}})
    if (!std::filesystem::is_regular_file(path)) throw ParameterError(flag + " " + path, "no such file");
  auto scenario = std::make_unique<DescribedScenario>(model_, readControllerFile(controller_file_), controller_file_);
  try {
    scenario->build({});  // every name and size checked now, before a folder is opened or a second simulated
  } catch (const ParameterError& e) {
    throw ParameterError(controller_file_, e.what());
  } catch (const std::runtime_error& e) {  // MuJoCo's message for an MJCF that does not load, on one line
    std::string message = e.what();
    std::replace(message.begin(), message.end(), '\n', ' ');
    while (!message.empty() && message.back() == ' ') message.pop_back();
    throw ParameterError("--model " + model_, message);
  }
  return scenario;
}

int SimCommand::run() {
  if (list_) {
    std::ostringstream text;
    for (const auto& sc : scenarioRegistry()) {
      text << sc->name() << ": " << sc->summary() << "\n";
      for (const auto& [name, p] : sc->parameters())
        text << "    " << name << " = " << p.value << " " << p.unit << "  (" << p.doc << ")\n";
      if (const auto s = sc->search())
        text << "    --search: " << s->result << " = the boundary of " << s->parameter << " between " << s->passing
             << " (passes) and " << s->failing << " (fails), to " << s->tolerance
             << (s->actuator.empty() ? "" : ", " + s->actuator + " actuators") << ": " << s->doc << "\n";
    }
    writeStdout(text.str());
    return 0;
  }
  std::unique_ptr<Scenario> described;
  if (!model_.empty() || !controller_file_.empty()) described = describedScenario();
  if (described && !actuator_.empty() && !static_cast<const DescribedScenario&>(*described).description().controller.encoders.empty())
    throw ParameterError("--actuator", "would drive the encoder-only joints of [sensors] encoders too: give each [[actuator]] its type in the file");
  if (described && !sets_.empty())
    throw ParameterError("--set", "applies to named scenarios; a controller file's numbers are its own keys (edit the file)");
  if (scenario_.empty() && !described) throw ParameterError("scenario", "is required (one of the names in vmc sim --list)");
  const Scenario& scenario = described ? *described : findScenario(scenario_);
  const std::string title = described ? scenario.name() : scenario_;
  // CLI11's PositiveNumber lets nan and inf through (0 means "not given": the scenario's own).
  if (t_end_ != 0.0) requireInRange("--t-end", t_end_, {0.0, 86400.0, true, false, false, "s"});
  ScenarioRunOptions options;
  options.t_end_s = t_end_;
  options.actuator = actuator_;
  options.relative_tolerance = optionInRange("--rtol", rtol_, {1e-14, 0.1, false, false, false, ""});
  options.absolute_tolerance = optionInRange("--atol", atol_, {1e-300, 1.0, false, false, false, ""});
  options.mujoco_timestep_s = optionInRange("--timestep", timestep_, {1e-7, 0.001, false, false, false, "s"});
  options.max_wall_s = optionInRange("--max-wall", max_wall_, {0.0, 1e9, true, false, false, "s"});
  options.max_steps = countOption("--max-steps", max_steps_);
  options.max_total_steps = countOption("--max-total-steps", max_total_steps_);
  options.integrator = integrator_;
  if (!integrator_.empty()) {
    IntegratorOptions probe;
    probe.method = integrator_;
    try {
      validate(probe);
    } catch (const ParameterError&) {
      throw ParameterError("--integrator '" + integrator_ + "'", "is not known (known: " + integratorNameList() + ")");
    }
    if (engine_ == "mujoco")
      throw ParameterError("--integrator", "chooses the cvode engine's integrator; --engine mujoco steps with MuJoCo's Euler (see --timestep)");
  }
  if (timestep_ && engine_ == "cvode")
    throw ParameterError("--timestep", "is MuJoCo's timestep (--engine mujoco or both); the cvode engine's steps follow --rtol and --atol");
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
  const ScenarioParameters parameters = withOverrides(scenario.parameters(), options.overrides);  // validated before any work
  const std::optional<ScenarioSearch> search = search_ ? scenario.search() : std::nullopt;
  if (search_ && !search) throw ParameterError("--search", "scenario " + title + " has no search (see vmc sim --list)");
  if (search_ && engine_ == "both") throw ParameterError("--search", "runs on one engine: give --engine cvode or mujoco");
  if (app_->count("--report")) checkReportTarget("--report", report_);
  std::optional<OutputDirectory> out = openOutput(out_dir_);  // refuse a bad --out before simulating
  std::optional<OutputDirectory> scratch = openReportScratch(report_, out.has_value(), "sim");
  const bool terminal = isatty(STDERR_FILENO) && !json_;

  auto runOn = [&](SimulationEngine engine, const std::string& label) {
    ScenarioRunOptions o = options;
    o.engine = engine;
    if (engine == SimulationEngine::kMujoco) o.integrator.clear();  // each engine takes its own options (--engine both)
    else o.mujoco_timestep_s = 0.0;
    const ProgressBar bar(terminal, "vmc sim " + title + " (" + label + ")");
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
  if (search) {
    ScenarioRunOptions o = options;
    o.engine = engine_ == "mujoco" ? SimulationEngine::kMujoco : SimulationEngine::kCvode;
    std::cerr << "vmc sim " << title << " --search: " << search->parameter << " from " << search->passing << " (passes) toward "
              << search->failing << " (fails), to " << search->tolerance << "\n";
    const SearchResult found = runSearch(scenario, o, *search, [&](const SearchEvaluation& e) {
      std::cerr << "  " << search->parameter << " = " << e.value << ": " << (e.pass ? "PASS" : "FAIL  " + e.why) << "\n";
    });
    j["search"] = searchJson(found);
    j["metrics"][search->result] = jsonNumber(found.boundary);
  }
  std::ostringstream text;
  if (json_) text << j.dump() << "\n";
  else {
    printSimulationSummary(text, run, context);
    if (second) printEngineComparison(text, run, *second);
    if (j.contains("search")) printSearch(text, j["search"]);
  }
  writeStdout(text.str());
  if (!run.sim.complete) std::cerr << "vmc sim: " << run.sim.failure << "\n";
  if (OutputDirectory* folder = out ? &*out : scratch ? &*scratch : nullptr) {
    nlohmann::json recorded = j, params = nlohmann::json::object();
    for (const auto& [name, p] : parameters) params[name] = {{"value", p.value}, {"unit", p.unit}, {"doc", p.doc}};
    recorded["parameters"] = params;
    recorded["run"] = runJson(command_line_);
    writeSimulationOutput(*folder, run, recorded, second ? &*second : nullptr);
    folder->commit();
    if (out) std::cerr << "vmc sim: wrote " << out->target().string() << (run.sim.complete ? "" : " (INCOMPLETE)") << "\n";
    if (!report_.empty()) finishReport("sim", *folder, report_, scratch.has_value());
  }
  if (!run.sim.complete) return 3;
  return run.pass && (!second || second->sim.complete) ? 0 : 1;
}

}  // namespace vmc::cli
