#include "cli/analyze_command.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "analysis/realisability/realisability_report.hpp"
#include "cli/report_command.hpp"
#include "io/checked_write.hpp"
#include "io/csv.hpp"
#include "models/parameter_error.hpp"
#include "reports/analysis_report.hpp"
#include "reports/run_metadata.hpp"

namespace vmc::cli {

namespace {

const char* kAnalyzeHelp =
    "Can this virtual model be realised with these actuators? A verdict (realisable, stable but not certified, "
    "not passive, unstable), small-gain stability (7.3, sufficient only), passivity (7.7/7.9), spreads of VM' and "
    "CL' below w_b (7.2), poles of CL and CL'. Default: thesis chapter 8 (point mass M_r under a virtual "
    "spring-damper, SEA actuator). Frequencies in rad/s, SI units.";
const char* kBodeHelp =
    "Bode diagrams of G, Z, VM, VM', CL and CL' (MATLAB and python-control: bode): magnitude (dB; the largest "
    "singular value for several joints) and phase (deg; entry 1,1) as CSV on stdout, the columns of analyze --out's "
    "frequency.csv; --out writes the same folder as analyze --out. Same problem options as vmc analyze.";
const char* kSigmaHelp =
    "Singular values of VM, VM', CL and CL' and the small-gain curves over frequency (MATLAB and python-control: "
    "sigma) as CSV on stdout, the columns of analyze --out's frequency.csv; --out writes the same folder as analyze "
    "--out. Same problem options as vmc analyze.";

const std::vector<std::string> kBodeColumns = {"w_rad_s",    "G_db",     "G_deg",       "Z_db",      "Z_deg",
                                               "VM_smax_db", "VM11_deg", "VMa_smax_db", "VMa11_deg", "CL_smax_db",
                                               "CL11_deg",   "CLa_smax_db", "CLa11_deg"};
const std::vector<std::string> kSigmaColumns = {"w_rad_s",     "VM_smax_db",  "VM_smin_db",  "VMa_smax_db",
                                                "VMa_smin_db", "CL_smax_db",  "CL_smin_db",  "CLa_smax_db",
                                                "CLa_smin_db", "T_smax_db",   "inv_E_smax_db"};

/// The named columns of a table, in that order.
std::string selectedColumns(const FrequencyTable& t, const std::vector<std::string>& names) {
  std::vector<size_t> index;
  for (const std::string& n : names)
    index.push_back(std::find(t.header.begin(), t.header.end(), n) - t.header.begin());
  std::vector<Row> rows;
  for (const Row& row : t.rows) {
    Row r;
    for (size_t i : index) r.push_back(row[i]);
    rows.push_back(r);
  }
  return csvText(names, rows);
}

/// "sea" when every joint has the same type, else "per joint: sea, tf, ...".
std::string actuatorLabel(const LinearVmcProblem& p) {
  std::string list;
  bool same = true;
  for (const ActuatorModel& a : p.actuators) {
    list += (list.empty() ? "" : ", ") + a.name;
    same = same && a.name == p.actuators.front().name;
  }
  return same ? p.actuators.front().name : "per joint: " + list;
}

}  // namespace

AnalyzeCommand::AnalyzeCommand(CLI::App& parent, Mode mode) : mode_(mode) {
  app_ = parent.add_subcommand(name(), mode == Mode::analyze ? kAnalyzeHelp : mode == Mode::bode ? kBodeHelp : kSigmaHelp);
  flags_ = std::make_unique<ProblemFlags>(*app_);
  if (mode == Mode::analyze) {
    app_->add_flag("--json", json_, "print one JSON object instead of the table");
    app_->add_option("--require", require_,
                     "comma-separated checks that must hold, else exit status 1: stable (every pole of CL' in Re < 0), "
                     "small-gain (7.3 certified), passivity (7.7/7.9), e.g. --require stable,passivity");
  }
  app_->add_option("--w-min", w_min_, "lowest frequency of the plots and frequency.csv (rad/s, > 0; default: a decade "
                                      "below the dynamics, at most 0.1)");
  app_->add_option("--w-max", w_max_, "highest frequency of the plots and frequency.csv (rad/s, > --w-min; default: a "
                                      "decade above the dynamics, at least 1000)");
  app_->add_option("--points", points_, "exactly this many log-spaced frequencies (2 to 100000) instead of the default "
                                        "grid (600 log-spaced points plus points around every resonance)");
  app_->add_option("--model", model_, "linearise this MJCF robot (file, or the stem of one in models/robots) at --pose or "
                                      "--keyframe and analyse it: vmc linearize and analyze --config in one step; the "
                                      "virtual model is --kv and --bv on every coordinate");
  pose_flags_.add(*app_);
  app_->add_option("--out", out_dir_, "write CSV data, PNG and SVG plots (and their gnuplot scripts) to this folder");
  app_->add_option("--report", report_, "write one self-contained HTML page of this run (see vmc report)");
}

std::string AnalyzeCommand::name() const {
  return mode_ == Mode::analyze ? "analyze" : mode_ == Mode::bode ? "bode" : "sigma";
}

FrequencyGridOptions AnalyzeCommand::gridOptions() const {
  FrequencyGridOptions g;
  const NumberRange w_range{0.0, 1e12, true, false, false, "rad/s"};
  if (app_->count("--w-min")) {
    g.w_min_rad_s = parseNumber("--w-min", w_min_);
    if (!w_range.contains(g.w_min_rad_s)) throw ParameterError("--w-min", w_min_, "must be a number " + w_range.describe());
  }
  if (app_->count("--w-max")) {
    g.w_max_rad_s = parseNumber("--w-max", w_max_);
    if (!w_range.contains(g.w_max_rad_s)) throw ParameterError("--w-max", w_max_, "must be a number " + w_range.describe());
  }
  if (app_->count("--points")) {
    const double n = parseNumber("--points", points_);
    if (!(n >= 2 && n <= 100000 && n == static_cast<int>(n)))
      throw ParameterError("--points", points_, "must be an integer in [2, 100000]");
    g.points = static_cast<int>(n);
  }
  return g;
}

std::vector<std::string> AnalyzeCommand::requirements() const {
  std::vector<std::string> names;
  if (mode_ != Mode::analyze || !app_->count("--require")) return names;
  std::stringstream list(require_);
  std::string name;
  while (std::getline(list, name, ',')) {
    const std::vector<std::string>& known = requirementNames();
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw ParameterError("--require", "unknown check '" + name + "' (expected a comma-separated list of stable, "
                                        "small-gain, passivity)");
    names.push_back(name);
  }
  if (names.empty() || require_.back() == ',')
    throw ParameterError("--require", "'" + require_ + "' names no check (expected e.g. stable,small-gain,passivity)");
  return names;
}

void AnalyzeCommand::applyModel(ProblemConfig& config) const {
  if (model_.empty()) {
    if (pose_flags_.anyGiven(*app_)) throw ParameterError("--pose/--keyframe/--joints/--frame", "need --model ROBOT.xml");
    return;
  }
  if (config.mimo || config.robot)
    throw ParameterError("--model", "and the config's [mimo] or [robot] table both give the robot: give one");
  if (!config.virtualModelByGains())
    throw ParameterError("--model", "needs the virtual model as --kv and --bv (stiffness and damping on every "
                                    "coordinate, N/m and N s/m or N m/rad and N m s/rad)");
  const std::shared_ptr<const RobotModel> model = loadMjcfModel("--model", model_);
  const MjcfLinearization lin = linearizeMjcf(model, pose_flags_.request(model->mj()));
  const int n = static_cast<int>(lin.coordinates.size());
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const auto gain = [&](const char* key) { return std::isnan(config[key]) ? 0.0 : config[key]; };  // one alone: the other 0
  config.mimo = MimoMatrices{lin.mass, lin.damping, lin.stiffness, gain("kv") * identity, gain("bv") * identity};
  config.joint_kinds.clear();
  for (bool rotary : lin.rotary) config.joint_kinds.push_back(rotary ? JointKind::rotary : JointKind::linear);
}

int AnalyzeCommand::run() {
  if (app_->count("--report")) checkReportTarget("--report", report_);
  const std::vector<std::string> required = requirements();
  FrequencyGridOptions grid = gridOptions();
  ProblemConfig config = flags_->resolve();
  applyModel(config);
  const LinearVmcProblem problem = config.build();
  // Both ends resolved (defaults included) before the order is checked, so --w-max alone below the
  // default lower end is refused too.
  const std::vector<double> w = plotGrid(problem, grid);
  if (!(w.back() > w.front()))
    throw ParameterError(app_->count("--w-max") ? "--w-max" : "--w-min",
                         app_->count("--w-max") ? w_max_ : w_min_,
                         "the range must have --w-min < --w-max (got " + formatNumber(w.front()) + " to " + formatNumber(w.back()) + " rad/s)");
  std::optional<OutputDirectory> out = openOutput(out_dir_);
  std::optional<OutputDirectory> scratch = openReportScratch(report_, out.has_value(), name());
  const RealisabilityReport report = analyzeRealisability(problem, config["wb"], config["wenv"]);
  const AnalysisContext context{config.relevantValues(), actuatorLabel(problem), &problem, required,
                                config.jointActuatorValues(problem.joints())};
  const nlohmann::json json = analysisJson(report, context);
  std::ostringstream text;
  if (mode_ == Mode::bode) text << selectedColumns(analysisFrequencyTable(problem, grid), kBodeColumns);
  else if (mode_ == Mode::sigma) text << selectedColumns(analysisFrequencyTable(problem, grid), kSigmaColumns);
  else if (json_) text << json.dump(2) << "\n";
  else printAnalysisTable(text, report, context);
  writeStdout(text.str());
  if (OutputDirectory* folder = out ? &*out : scratch ? &*scratch : nullptr) {
    nlohmann::json recorded = json;
    recorded["run"] = runJson(command_line_);
    folder->writeFile("analysis.json", recorded.dump(2) + "\n");
    writeAnalysisPlots(*folder, problem, report, config.relevantValues(), grid);
    folder->commit();
    if (out) std::cerr << "vmc " << name() << ": wrote results and plots to " << out->target().string() << "\n";
    if (!report_.empty()) finishReport(name(), *folder, report_, scratch.has_value());
  }
  if (!requirementsMet(report, context)) {
    for (const std::string& r : required)
      if (!requirementHolds(report, r)) std::cerr << "vmc analyze: required check failed: " << r << "\n";
    return 1;
  }
  return 0;
}

}  // namespace vmc::cli
