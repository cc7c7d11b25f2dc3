#include "cli/analyze_command.hpp"

#include <iostream>
#include <sstream>

#include "analysis/realisability/realisability_report.hpp"
#include "cli/report_command.hpp"
#include "plots/analysis_plots.hpp"
#include "reports/analysis_report.hpp"
#include "io/checked_write.hpp"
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
  if (app_->count("--report")) checkReportTarget("--report", report_);
  const ProblemConfig config = flags_->resolve();
  const LinearVmcProblem problem = config.build();
  std::optional<OutputDirectory> out = openOutput(out_dir_);
  std::optional<OutputDirectory> scratch = openReportScratch(report_, out.has_value(), "analyze");
  const RealisabilityReport report = analyzeRealisability(problem, config["wb"], config["wenv"]);
  const nlohmann::json json = analysisJson(report, config.relevantValues(), config.actuator);
  std::ostringstream text;
  if (json_) text << json.dump(2) << "\n";
  else printAnalysisTable(text, report, config.relevantValues(), config.actuator);
  writeStdout(text.str());
  if (OutputDirectory* folder = out ? &*out : scratch ? &*scratch : nullptr) {
    nlohmann::json recorded = json;
    recorded["run"] = runJson(command_line_);
    folder->writeFile("analysis.json", recorded.dump(2) + "\n");
    writeAnalysisPlots(*folder, problem, report, config.relevantValues());
    folder->commit();
    if (out) std::cerr << "vmc analyze: wrote results and plots to " << out->target().string() << "\n";
    if (!report_.empty()) finishReport("analyze", *folder, report_, scratch.has_value());
  }
  return 0;
}

}  // namespace vmc::cli
