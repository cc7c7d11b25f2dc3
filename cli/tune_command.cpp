#include "cli/tune_command.hpp"

#include <fstream>
#include <iomanip>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/report_command.hpp"
#include "plots/plot_writer.hpp"
#include "plots/quantity_labels.hpp"
#include "reports/json_numbers.hpp"
#include "reports/run_metadata.hpp"
#include "sweeps/tuning.hpp"

namespace vmc::cli {

TuneCommand::TuneCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "tune",
      "Tune virtual gains with NLopt (cobyla, isres, auglag): maximise a parameter or minimise an output of "
      "vmc analyze subject to requirements such as small_gain_margin >= 1 or passivity_margin >= 0 (a TOML spec, "
      "see configs/tune-*.toml). Multi-start on worker threads, fixed seeds.");
  app_->add_option("spec", spec_path_, "tune spec (TOML)")->required()->check(CLI::ExistingFile);
  app_->add_flag("--json", json_, "print one JSON object");
  app_->add_option("-j,--jobs", threads_, "threads for the starts (default: all cores)");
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
  if (!report_.empty()) checkReportTarget("--report", report_);
  const TuneSpec spec = TuneSpec::load(spec_path_);
  const int threads = threads_ > 0 ? threads_ : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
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
  if (json_) std::cout << j.dump() << "\n";
  else {
    std::cout << std::setprecision(10) << "vmc tune (" << spec.algorithm << ", " << spec.starts << " start(s), "
              << r.evaluations << " evaluations): " << j["objective"].get<std::string>() << "\n";
    for (size_t i = 0; i < spec.variables.size(); ++i)
      std::cout << "  " << spec.variables[i].name << ": start " << r.start.params[i] << " -> best " << r.best.params[i] << "\n";
    for (size_t i = 0; i < spec.constraints.size(); ++i)
      std::cout << "  " << spec.constraints[i].output << (spec.constraints[i].is_minimum ? " >= " : " <= ")
                << spec.constraints[i].bound << ": start " << r.start.constraint_values[i] << ", best "
                << r.best.constraint_values[i] << "\n";
  }
  const std::filesystem::path folder = out_dir_.empty() && !report_.empty() ? scratchOutputFolder("tune") : std::filesystem::path(out_dir_);
  if (!folder.empty()) {
    OutputDirectory out(folder);
    nlohmann::json recorded = j, bounds = nlohmann::json::object();
    for (const TuneConstraint& c : spec.constraints) bounds[c.output] = {{"sense", c.is_minimum ? ">=" : "<="}, {"bound", c.bound}};
    recorded["constraint_bounds"] = bounds;
    recorded["run"] = runJson(command_line_);
    std::ofstream(out.file("tune.json")) << recorded.dump(2) << "\n";
    std::vector<Row> rows;
    for (const auto& [k, f] : r.history) rows.push_back({static_cast<double>(k), f});
    writeCsv(out, "history.csv", {"evaluation", "best_feasible_objective"}, rows);
    const std::string objective_label =
        axisLabel(spec.maximize_variable.empty() ? spec.minimize_output : spec.maximize_variable);
    renderFigures(out, {{"convergence",
                         {{"Convergence: best feasible objective (" + j["objective"].get<std::string>() + ")", "evaluation",
                           objective_label, false, false, {{"history.csv", 1, 2, "best so far", "lines lw 2 lc rgb '#0060ad'", "", 0}}, ""}}}});
    out.commit();
    if (!out_dir_.empty()) std::cerr << "vmc tune: wrote " << out.target().string() << "\n";
  }
  if (!report_.empty()) {
    writeReport("tune", {folder}, report_);
    if (out_dir_.empty()) std::filesystem::remove_all(folder);
  }
  return 0;
}

}  // namespace vmc::cli
