#include "cli/analyze_command.hpp"

#include <fstream>
#include <iostream>

#include "analysis/realisability/realisability_report.hpp"
#include "cli/report_command.hpp"
#include "plots/analysis_plots.hpp"
#include "reports/analysis_report.hpp"
#include "reports/output_directory.hpp"
#include "reports/run_metadata.hpp"

namespace vmc::cli {

AnalyzeCommand::AnalyzeCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "analyze",
      "Can this virtual model be realised with these actuators? Small-gain stability (7.3), passivity "
      "(7.7/7.9), spreads of VM' and CL' below w_b (7.2), poles of CL and CL'. Default: thesis chapter 8 "
      "(point mass M_r under a virtual spring-damper, SEA actuator). Frequencies in rad/s, SI units.");
  flags_ = std::make_unique<ProblemFlags>(*app_);
  app_->add_flag("--json", json_, "print one JSON object instead of the table");
  app_->add_option("--out", out_dir_, "write CSV data, PNG and SVG plots (and their gnuplot scripts) to this folder");
  app_->add_option("--report", report_, "write one self-contained HTML page of this run (see vmc report)");
}

int AnalyzeCommand::run() {
  if (!report_.empty()) checkReportTarget("--report", report_);
  const ProblemConfig config = flags_->resolve();
  const LinearVmcProblem problem = config.build();
  const RealisabilityReport report = analyzeRealisability(problem, config["wb"], config["wenv"]);
  const nlohmann::json json = analysisJson(report, config.relevantValues(), config.actuator);
  if (json_) std::cout << json.dump(2) << "\n";
  else printAnalysisTable(std::cout, report, config.relevantValues(), config.actuator);
  const std::filesystem::path folder = out_dir_.empty() && !report_.empty() ? scratchOutputFolder("analyze") : std::filesystem::path(out_dir_);
  if (!folder.empty()) {
    OutputDirectory out(folder);
    nlohmann::json recorded = json;
    recorded["run"] = runJson(command_line_);
    std::ofstream(out.file("analysis.json")) << recorded.dump(2) << "\n";
    writeAnalysisPlots(out, problem, report, config.relevantValues());
    out.commit();
    if (!out_dir_.empty()) std::cerr << "vmc analyze: wrote results and plots to " << out.target().string() << "\n";
  }
  if (!report_.empty()) {
    writeReport("analyze", {folder}, report_);
    if (out_dir_.empty()) std::filesystem::remove_all(folder);
  }
  return 0;
}

}  // namespace vmc::cli
