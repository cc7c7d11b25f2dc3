#include "sweeps/evaluation_job.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "config/problem_config.hpp"
#include "config/toml_reader.hpp"
#include "models/parameter_error.hpp"
#include "simulation/scenarios/scenario_runner.hpp"
#include "sweeps/analyze_job.hpp"

namespace vmc {

bool EvaluationJob::hasOutput(const std::string& name) const {
  const std::vector<std::string> names = outputNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool isEvaluationJobKey(const std::string& key) {
  return key == "job" || key == "sim" || key == "base" || key == "reference" || key == "large_force";
}

namespace {

std::string exact(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string exact(const Eigen::MatrixXd& m) {
  std::string s = "[";
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    s += r ? "; " : "";
    for (Eigen::Index c = 0; c < m.cols(); ++c) s += (c ? " " : "") + exact(m(r, c));
  }
  return s + "]";
}

class AnalyzeJob : public EvaluationJob {
 public:
  AnalyzeJob(ProblemConfig base, AnalyzeOutputSettings settings) : base_(std::move(base)), settings_(std::move(settings)) {}
  std::string description() const override { return "vmc analyze"; }
  std::vector<std::pair<std::string, std::string>> record() const override {
    std::vector<std::pair<std::string, std::string>> r = {{"job", description()}, {"base.actuator", base_.actuator}};
    for (const auto& [key, value] : base_.values) r.emplace_back("base." + key, exact(value));
    if (base_.mimo) {
      const MimoMatrices& m = *base_.mimo;
      r.insert(r.end(), {{"base.mimo.robot_mass", exact(m.robot_mass)}, {"base.mimo.robot_damping", exact(m.robot_damping)},
                         {"base.mimo.robot_stiffness", exact(m.robot_stiffness)}, {"base.mimo.vm_stiffness", exact(m.vm_stiffness)},
                         {"base.mimo.vm_damping", exact(m.vm_damping)}});
    }
    if (const auto& ref = settings_.reference)
      r.insert(r.end(), {{"reference.signal", ref->signal == SetPointReference::Signal::kSine ? "sine" : "step"},
                         {"reference.amplitude", exact(ref->amplitude)},
                         {"reference.frequency", exact(ref->frequency_rad_s)}});
    if (const auto& lf = settings_.large_force)
      r.insert(r.end(), {{"large_force.force_amplitude", exact(lf->force_amplitude)},
                         {"large_force.motor_force_limit", exact(lf->motor_force_limit)}});
    return r;
  }
  bool hasParameter(const std::string& name) const override {
    return base_.values.count(name) > 0 || isImplementationParameter(name);
  }
  bool hasOutput(const std::string& name) const override {
    const std::vector<std::string>& extra = implementationOutputNames();
    return EvaluationJob::hasOutput(name) || std::find(extra.begin(), extra.end(), name) != extra.end();
  }
  std::string parameterUnit(const std::string& name) const override {
    // The unit is the last parenthesised group of the flag's description, e.g. "(rad/s)".
    for (const ScalarParameter& p : scalarParameters())
      if (p.key == name) {
        const auto open = p.description.rfind('('), close = p.description.rfind(')');
        if (open != std::string::npos && close > open && p.description.find(' ', open) > close)
          return p.description.substr(open + 1, close - open - 1);
      }
    return "";
  }
  std::vector<std::string> outputNames() const override { return analyzeOutputNames(settings_); }
  std::vector<double> evaluate(const std::vector<std::string>& names, const std::vector<double>& values,
                               const std::vector<std::string>& outputs) const override {
    ProblemConfig c = base_;
    AnalyzeOutputSettings settings = settings_;
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "vm_k_scale") settings.vm_k_scale = values[i];
      else if (names[i] == "vm_b_scale") settings.vm_b_scale = values[i];
      else c.values[names[i]] = values[i];
    }
    return evaluateAnalyzeOutputs(c, outputs, settings);
  }

 private:
  static bool isImplementationParameter(const std::string& name) {
    const std::vector<std::string>& names = implementationParameterNames();
    return std::find(names.begin(), names.end(), name) != names.end();
  }

  ProblemConfig base_;
  AnalyzeOutputSettings settings_;
};

/// Scenario parameter overrides, one set per perturbed run ([[sim.perturbation]]).
using Perturbations = std::vector<std::map<std::string, double>>;

class SimulationJob : public EvaluationJob {
 public:
  SimulationJob(const Scenario& scenario, ScenarioRunOptions options, Perturbations perturbations)
      : scenario_(scenario), options_(std::move(options)), perturbations_(std::move(perturbations)) {
    withOverrides(scenario_.parameters(), options_.overrides);  // names and values checked now
    for (const auto& perturbation : perturbations_) withOverrides(scenario_.parameters(), perturbation);
    // The metric names come from the scenario itself: a very short run reports them.
    ScenarioRunOptions probe = options_;
    probe.t_end_s = 0.01;
    for (const auto& [name, _] : runScenario(scenario_, probe).evaluation.metrics) metrics_.push_back(name);
  }
  std::string description() const override { return "vmc sim " + scenario_.name(); }
  std::vector<std::pair<std::string, std::string>> record() const override {
    const auto control = options_.control ? (*options_.control == ControlMode::kContinuous ? "continuous" : "sampled") : "";
    std::vector<std::pair<std::string, std::string>> r = {
        {"job", description()},
        {"sim.engine", options_.engine == SimulationEngine::kMujoco ? "mujoco" : "cvode"},
        {"sim.actuator", options_.actuator},
        {"sim.control", control},
        {"sim.t_end", exact(options_.t_end_s)},
        {"sim.rtol", exact(options_.relative_tolerance)},
        {"sim.max_steps", std::to_string(options_.max_steps)}};
    for (const auto& [key, value] : options_.overrides) r.emplace_back("base." + key, exact(value));
    for (size_t i = 0; i < perturbations_.size(); ++i)
      for (const auto& [key, value] : perturbations_[i])
        r.emplace_back("sim.perturbation." + std::to_string(i + 1) + "." + key, exact(value));
    return r;
  }
  bool hasParameter(const std::string& name) const override { return scenario_.parameters().count(name) > 0; }
  std::string parameterUnit(const std::string& name) const override {
    const ScenarioParameters p = scenario_.parameters();
    const auto it = p.find(name);
    return it == p.end() || it->second.unit == "-" ? "" : it->second.unit;
  }
  /// The run's own outputs, and with perturbations min_NAME and max_NAME of each over the nominal
  /// run and every perturbed one: a worst case is min_steps, max_height_dev_max, max_fell.
  std::vector<std::string> outputNames() const override {
    std::vector<std::string> names = metrics_;
    for (const char* extra : {"pass", "fell", "complete", "sim_s", "wall_s"}) names.push_back(extra);
    if (perturbations_.empty()) return names;
    const size_t own = names.size();
    for (const char* bound : {"min_", "max_"})
      for (size_t i = 0; i < own; ++i) names.push_back(bound + names[i]);
    return names;
  }
  std::vector<double> evaluate(const std::vector<std::string>& names, const std::vector<double>& values,
                               const std::vector<std::string>& outputs) const override {
    std::map<std::string, double> point;
    for (size_t i = 0; i < names.size(); ++i) point[names[i]] = values[i];
    std::map<std::string, double> v = runOutputs(point, {});
    for (const auto& [name, value] : std::map<std::string, double>(v)) v["min_" + name] = v["max_" + name] = value;
    for (const auto& perturbation : perturbations_)
      for (const auto& [name, value] : runOutputs(point, perturbation)) {
        v["min_" + name] = std::min(v["min_" + name], value);
        v["max_" + name] = std::max(v["max_" + name], value);
      }
    std::vector<double> out;
    for (const auto& name : outputs) out.push_back(v.count(name) ? v.at(name) : std::nan(""));
    return out;
  }

 private:
  /// One run at the point with a perturbation's parameters on top (they win over the point's).
  std::map<std::string, double> runOutputs(const std::map<std::string, double>& point,
                                           const std::map<std::string, double>& perturbation) const {
    ScenarioRunOptions o = options_;
    for (const auto& [name, value] : point) o.overrides[name] = value;
    for (const auto& [name, value] : perturbation) o.overrides[name] = value;
    const ScenarioRun run = runScenario(scenario_, o);
    if (!run.sim.complete) throw std::runtime_error(run.sim.failure);
    std::map<std::string, double> v(run.evaluation.metrics.begin(), run.evaluation.metrics.end());
    v["pass"] = run.pass;
    v["fell"] = !run.sim.stop_reason.empty();
    v["complete"] = run.sim.complete;
    v["sim_s"] = run.sim.t_reached_s;
    v["wall_s"] = run.sim.wall_s;
    return v;
  }

  const Scenario& scenario_;
  ScenarioRunOptions options_;
  Perturbations perturbations_;
  std::vector<std::string> metrics_;
};

/// [[sim.perturbation]] tables: each a set of scenario parameters (numbers) for one more run.
Perturbations simPerturbations(const toml::table& sim) {
  Perturbations out;
  const TomlTableReader t(sim, "[sim] ");
  const std::vector<const toml::table*> tables = t.tableArray("perturbation");
  for (size_t i = 0; i < tables.size(); ++i) {
    const std::string prefix = "[[sim.perturbation]] " + std::to_string(i + 1);
    if (tables[i]->empty()) throw ParameterError(prefix, "needs at least one scenario parameter");
    std::map<std::string, double> p;
    for (const auto& [raw, node] : *tables[i])
      p[std::string(raw.str())] = tomlNodeNumber(node, prefix + " " + std::string(raw.str()), {-1e300, 1e300, false, false, false, ""});
    out.push_back(p);
  }
  return out;
}

ScenarioRunOptions simOptions(const toml::table& sim) {
  const TomlTableReader t(sim, "[sim] ");
  t.allowOnly({"scenario", "engine", "actuator", "control", "t_end", "perturbation"});
  ScenarioRunOptions o;
  o.engine = t.optionalString("engine", {"cvode", "mujoco"}).value_or("cvode") == "mujoco" ? SimulationEngine::kMujoco
                                                                                          : SimulationEngine::kCvode;
  o.actuator = t.optionalString("actuator", {"", "ideal", "sea", "bandlimited"}).value_or("");
  if (!o.actuator.empty()) parseActuatorKind(t.field("actuator"), o.actuator);
  o.control = t.optionalString("control", {"sampled", "continuous"}).value_or("sampled") == "continuous"
                  ? ControlMode::kContinuous
                  : ControlMode::kSampled;
  // 0: the scenario's own duration; a day of simulated time is far beyond any shipped scenario.
  o.t_end_s = t.optionalNumber("t_end", {0.0, 86400.0, false, false, false, "s (0: the scenario's)"}).value_or(0.0);
  return o;
}


/// [reference]: signal = "step" | "sine", amplitude (m or rad), frequency (rad/s, sine only).
SetPointReference readReference(const toml::table& table) {
  const TomlTableReader t(table, "[reference] ");
  t.allowOnly({"signal", "amplitude", "frequency"});
  SetPointReference r;
  const std::string signal = t.optionalString("signal", {"step", "sine"}).value_or("step");
  r.signal = signal == "sine" ? SetPointReference::Signal::kSine : SetPointReference::Signal::kStep;
  r.amplitude = t.number("amplitude", {0.0, 1e12, true, false, false, "m or rad"});
  if (r.signal == SetPointReference::Signal::kSine) r.frequency_rad_s = t.number("frequency", {0.0, 1e12, true, false, false, "rad/s"});
  else if (t.has("frequency")) throw ParameterError(t.field("frequency"), "only a signal = \"sine\" reference has a frequency");
  return r;
}

/// [large_force]: force_amplitude and motor_force_limit (N, or N m).
LargeForceSettings readLargeForce(const toml::table& table) {
  const TomlTableReader t(table, "[large_force] ");
  t.allowOnly({"force_amplitude", "motor_force_limit"});
  return {t.number("force_amplitude", {0.0, 1e12, true, false, false, "N or N m"}),
          t.number("motor_force_limit", {0.0, 1e12, true, false, false, "N or N m"})};
}

}  // namespace

std::shared_ptr<const EvaluationJob> loadEvaluationJob(const toml::table& root, const std::string& path) {
  const TomlTableReader t(root, "");
  const std::string job = t.optionalString("job", {"analyze", "sim"}).value_or("analyze");
  const toml::table* base = t.optionalTable("base");
  if (job == "analyze") {
    if (t.has("sim")) throw ParameterError("sim", "a [sim] table needs job = \"sim\"");
    ProblemConfig config = ProblemConfig::defaults();
    if (base) config.mergeTable(*base, "[base] ");
    AnalyzeOutputSettings settings;
    if (const toml::table* ref = t.optionalTable("reference")) settings.reference = readReference(*ref);
    if (const toml::table* lf = t.optionalTable("large_force")) settings.large_force = readLargeForce(*lf);
    return std::make_shared<AnalyzeJob>(config, settings);
  }
  for (const char* key : {"reference", "large_force"})
    if (t.has(key)) throw ParameterError(key, std::string("a [") + key + "] table is for job = \"analyze\"");
  const toml::table* sim = t.optionalTable("sim");
  if (!sim) throw ParameterError("sim", "job = \"sim\" needs a [sim] table with the scenario (in " + path + ")");
  const Scenario& scenario = findScenario(TomlTableReader(*sim, "[sim] ").string("scenario"));
  ScenarioRunOptions options = simOptions(*sim);
  if (base)
    for (const auto& [raw, node] : *base) {
      const std::string name(raw.str());
      options.overrides[name] = tomlNodeNumber(node, "[base] " + name, {-1e300, 1e300, false, false, false, ""});
    }
  return std::make_shared<SimulationJob>(scenario, options, simPerturbations(*sim));
}

}  // namespace vmc
