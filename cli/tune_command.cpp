#include "cli/tune_command.hpp"

#include <algorithm>
#include <cmath>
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
      "see configs/tune-*.toml). 8 starts by default (the given start + a seeded Latin hypercube) on worker "
      "threads; then the best point is verified and polished (moved along the objective until a constraint or bound "
      "is active, and probed for feasible improving directions; polish = false skips it). Prints each start's stop "
      "reason, the spread of local optima, what is active and what was verified; --out adds history.csv (every "
      "evaluation) and the convergence of each start. Limits: starts in [1, ") +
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

namespace {

nlohmann::json startsJson(const TuneSpec& spec, const TuneResult& r) {
  nlohmann::json starts = nlohmann::json::array();
  for (size_t k = 0; k < r.starts.size(); ++k) {
    const TuneStart& s = r.starts[k];
    nlohmann::json x0 = nlohmann::json::object();
    for (size_t i = 0; i < spec.variables.size(); ++i) x0[spec.variables[i].name] = s.x0[i];
    starts.push_back({{"index", k + 1},
                      {"x0", x0},
                      {"stop_reason", s.stop_reason},
                      {"evaluations", s.evaluations},
                      {"found_feasible", s.found},
                      {"best", s.found ? pointJson(spec, s.best) : nlohmann::json(nullptr)}});
  }
  return starts;
}

std::string numberText(double x) {
  std::ostringstream s;
  s << std::setprecision(10) << x;
  return s.str();
}

std::string objectiveName(const TuneSpec& spec) {
  return spec.maximize_variable.empty() ? "minimize " + spec.minimize_output : "maximize " + spec.maximize_variable;
}

/// history.csv: every evaluation (start 0 is the polish).
void writeHistory(OutputDirectory& folder, const TuneSpec& spec, const TuneResult& r) {
  std::vector<std::string> header = {"evaluation", "start"};
  for (const TuneVariable& v : spec.variables) header.push_back(v.name);
  header.push_back("objective");
  for (const TuneConstraint& c : spec.constraints) header.push_back(c.output);
  header.push_back("feasible");
  header.push_back("best_feasible_objective");
  std::vector<Row> rows;
  for (size_t k = 0; k < r.evaluations_log.size(); ++k) {
    const TuneEvaluation& e = r.evaluations_log[k];
    Row row = {static_cast<double>(k + 1), static_cast<double>(e.start)};
    row.insert(row.end(), e.point.params.begin(), e.point.params.end());
    row.push_back(e.point.objective);
    row.insert(row.end(), e.point.constraint_values.begin(), e.point.constraint_values.end());
    row.push_back(e.point.feasible ? 1.0 : 0.0);
    row.push_back(r.history[k].second);
    rows.push_back(row);
  }
  writeCsv(folder, "history.csv", header, rows);
}

/// convergence.csv: the best feasible objective of each start after each of its evaluations.
Figure convergenceFigure(OutputDirectory& folder, const TuneSpec& spec, const TuneResult& r) {
  std::vector<std::string> header = {"evaluation_in_start"};
  size_t longest = 0;
  for (size_t k = 0; k < r.starts.size(); ++k)
    header.push_back("start_" + std::to_string(k + 1)), longest = std::max(longest, r.starts[k].best_so_far.size());
  std::vector<Row> rows;
  for (size_t e = 0; e < longest; ++e) {
    Row row = {static_cast<double>(e + 1)};
    for (const TuneStart& s : r.starts) row.push_back(e < s.best_so_far.size() ? s.best_so_far[e] : NAN);
    rows.push_back(row);
  }
  writeCsv(folder, "convergence.csv", header, rows);
  std::vector<Series> series;
  for (size_t k = 0; k < r.starts.size(); ++k)
    series.push_back({"convergence.csv", 1, static_cast<int>(k) + 2, "start " + std::to_string(k + 1), "lines lw 2", "", 0});
  const std::string objective_label = axisLabel(spec.maximize_variable.empty() ? spec.minimize_output : spec.maximize_variable);
  return {"convergence",
          {{"Convergence: best feasible objective per start (" + objectiveName(spec) + ")", "evaluation of the start",
            objective_label, false, false, series, ""}}};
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
  nlohmann::json active = nlohmann::json::array();
  for (const TuneActive& a : r.active) active.push_back({{"name", a.name}, {"kind", a.kind}});
  const TuneVerification& v = r.verification;
  const nlohmann::json j = {{"algorithm", spec.algorithm},
                            {"objective", objectiveName(spec)},
                            {"evaluations", r.evaluations},
                            {"starts", spec.starts},
                            {"seed", spec.seed},
                            {"best", pointJson(spec, r.best)},
                            {"best_start", r.best_start},
                            {"start", pointJson(spec, r.start)},
                            {"stop_reason", r.stop_reason},
                            {"stop_reasons", r.stop_reasons},
                            {"active", active},
                            {"spread", {{"min", jsonNumber(r.spread_min)}, {"max", jsonNumber(r.spread_max)},
                                        {"starts_at_best", r.starts_at_best}}},
                            {"verification", {{"performed", v.performed}, {"verified", v.verified},
                                              {"budget_exhausted", v.budget_exhausted}, {"evaluations", v.evaluations},
                                              {"objective_before", jsonNumber(v.objective_before)}, {"summary", v.summary}}},
                            {"per_start", startsJson(spec, r)},
                            {"history", history}};
  std::ostringstream text;
  if (json_) text << j.dump() << "\n";
  else {
    text << std::setprecision(10) << "vmc tune (" << spec.algorithm << ", " << spec.starts << " start(s), "
         << r.evaluations << " evaluations + " << v.evaluations << " to polish): " << objectiveName(spec) << "\n";
    for (size_t i = 0; i < spec.variables.size(); ++i)
      text << "  " << spec.variables[i].name << ": start " << r.start.params[i] << " -> best " << r.best.params[i] << "\n";
    if (!spec.minimize_output.empty())
      text << "  " << spec.minimize_output << ": start " << r.start.objective << " -> best " << r.best.objective << "\n";
    for (size_t i = 0; i < spec.constraints.size(); ++i)
      text << "  " << spec.constraints[i].output << (spec.constraints[i].is_minimum ? " >= " : " <= ")
           << spec.constraints[i].bound << ": start " << r.start.constraint_values[i] << ", best "
           << r.best.constraint_values[i] << "\n";
    text << "  stop reason: " << r.stop_reason << "\n";
    for (size_t k = 0; k < r.starts.size(); ++k)
      text << "    start " << k + 1 << ": " << r.starts[k].stop_reason << ", "
           << (r.starts[k].found ? "local optimum " + numberText(r.starts[k].best.objective) : std::string("no feasible point"))
           << " (" << r.starts[k].evaluations << " evaluations)\n";
    text << "  spread of the local optima: " << r.spread_min << " to " << r.spread_max << " (" << r.starts_at_best << " of "
         << r.starts.size() << " starts within 1e-6 of the best)\n";
    text << "  active: ";
    for (size_t k = 0; k < r.active.size(); ++k) text << (k ? ", " : "") << r.active[k].name;
    text << (r.active.empty() ? "nothing binds\n" : "\n");
    text << "  verified: " << v.summary << "\n";
  }
  writeStdout(text.str());
  if (OutputDirectory* folder = out ? &*out : scratch ? &*scratch : nullptr) {
    nlohmann::json recorded = j, bounds = nlohmann::json::object();
    for (const TuneConstraint& c : spec.constraints) bounds[c.output] = {{"sense", c.is_minimum ? ">=" : "<="}, {"bound", c.bound}};
    recorded["constraint_bounds"] = bounds;
    recorded["run"] = runJson(command_line_);
    folder->writeFile("tune.json", recorded.dump(2) + "\n");
    writeHistory(*folder, spec, r);
    renderFigures(*folder, {convergenceFigure(*folder, spec, r)});
    folder->commit();
    if (out) std::cerr << "vmc tune: wrote " << out->target().string() << "\n";
    if (!report_.empty()) finishReport("tune", *folder, report_, scratch.has_value());
  }
  return 0;
}

}  // namespace vmc::cli
