#include "cli/tune_command.hpp"

#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/jobs_option.hpp"
#include "cli/report_command.hpp"
#include "io/checked_write.hpp"
#include "plots/plot_writer.hpp"
#include "plots/quantity_labels.hpp"
#include "reports/json_numbers.hpp"
#include "reports/run_metadata.hpp"
#include "sweeps/tuning.hpp"

namespace vmc::cli {

TuneCommand::TuneCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "tune",
      std::string("Tune virtual gains with NLopt (cobyla, isres, auglag): maximise a parameter or minimise an output of "
      "vmc analyze subject to requirements such as small_gain_margin >= 1 or passivity_margin >= 0 (a TOML spec, "
      "see configs/tune-*.toml). Multi-start on worker threads, fixed seeds. Limits: starts in [1, ") +
      std::to_string(kMaxTuneStarts) + "], max_evaluations >= 1 with starts x max_evaluations <= " +
      std::to_string(kMaxTuneEvaluations) + ", seed in [0, 4294967295], xtol_rel in (0, 1].");
  app_->add_option("spec", spec_path_, "tune spec (TOML)")->required()->check(CLI::ExistingFile);
  app_->add_flag("--json", json_, "print one JSON object");
  jobs_option_ = app_->add_option("-j,--jobs", threads_, "threads for the starts, 1 to " + std::to_string(kMaxThreads) + " (default: all cores)");
  app_->add_option("--out", out_dir_, "write the result, the convergence history (CSV) and its plot to this folder");
  app_->add_option("--report", report_, "write one self-contained HTML page of this run (see vmc report)");
}

namespace {
nlohmann::json pointJson(const TuneSpec& spec, const TunePoint& p) {
  nlohmann::json params = nlohmann::json::object(), constraints = nlohmann::json::object();
  for (size_t i = 0; i < spec.variables.size(); ++i) params[spec.variables[i].name] = p.params[i];
  for (size_t i = 0; i < spec.constraints.size(); ++i) constraints[spec.constraints[i].output] = jsonNumber(p.constraint_values[i]);
  return {{"params", params}, {"objective", jsonNumber(p.objective)}, {"constraints", constraints}, {"feasible", p.feasible}};
}
}  // namespace

int TuneCommand::run() {
  if (app_->count("--report")) checkReportTarget("--report", report_);
  const int threads = threadCount(jobs_option_, threads_);
  const TuneSpec spec = TuneSpec::load(spec_path_);
  std::optional<OutputDirectory> out = openOutput(out_dir_);
  std::optional<OutputDirectory> scratch = openReportScratch(report_, out.has_value(), "tune");
  const TuneResult r = tune(spec, threads);
  nlohmann::json history = nlohmann::json::array();
  for (const auto& [k, f] : r.history) history.push_back({k, jsonNumber(f)});
  const nlohmann::json j = {{"algorithm", spec.algorithm},
                            {"objective", spec.maximize_variable.empty() ? "minimize " + spec.minimize_output
                                                                         : "maximize " + spec.maximize_variable},
                            {"evaluations", r.evaluations},
                            {"starts", spec.starts},
                            {"seed", spec.seed},
                            {"best", pointJson(spec, r.best)},
                            {"start", pointJson(spec, r.start)},
                            {"history", history},
                            {"stop_reasons", r.stop_reasons}};
  std::ostringstream text;
  if (json_) text << j.dump() << "\n";
  else {
    text << std::setprecision(10) << "vmc tune (" << spec.algorithm << ", " << spec.starts << " start(s), "
              << r.evaluations << " evaluations): " << j["objective"].get<std::string>() << "\n";
    for (size_t i = 0; i < spec.variables.size(); ++i)
      text << "  " << spec.variables[i].name << ": start " << r.start.params[i] << " -> best " << r.best.params[i] << "\n";
    for (size_t i = 0; i < spec.constraints.size(); ++i)
      text << "  " << spec.constraints[i].output << (spec.constraints[i].is_minimum ? " >= " : " <= ")
                << spec.constraints[i].bound << ": start " << r.start.constraint_values[i] << ", best "
                << r.best.constraint_values[i] << "\n";
  }
  writeStdout(text.str());
  if (OutputDirectory* folder = out ? &*out : scratch ? &*scratch : nullptr) {
    nlohmann::json recorded = j, bounds = nlohmann::json::object();
    for (const TuneConstraint& c : spec.constraints) bounds[c.output] = {{"sense", c.is_minimum ? ">=" : "<="}, {"bound", c.bound}};
    recorded["constraint_bounds"] = bounds;
    recorded["run"] = runJson(command_line_);
    folder->writeFile("tune.json", recorded.dump(2) + "\n");
    std::vector<Row> rows;
    for (const auto& [k, f] : r.history) rows.push_back({static_cast<double>(k), f});
    writeCsv(*folder, "history.csv", {"evaluation", "best_feasible_objective"}, rows);
    const std::string objective_label =
        axisLabel(spec.maximize_variable.empty() ? spec.minimize_output : spec.maximize_variable);
    renderFigures(*folder, {{"convergence",
                             {{"Convergence: best feasible objective (" + j["objective"].get<std::string>() + ")", "evaluation",
                               objective_label, false, false, {{"history.csv", 1, 2, "best so far", "lines lw 2 lc rgb '#0060ad'", "", 0}}, ""}}}});
    folder->commit();
    if (out) std::cerr << "vmc tune: wrote " << out->target().string() << "\n";
    if (!report_.empty()) finishReport("tune", *folder, report_, scratch.has_value());
  }
  return 0;
}

}  // namespace vmc::cli
