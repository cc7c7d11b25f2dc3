#include "cli/analyze_command.hpp"

#include <iostream>
#include <sstream>

#include "analysis/realisability/realisability_report.hpp"
#include "plots/analysis_plots.hpp"
#include "reports/analysis_report.hpp"
#include "io/checked_write.hpp"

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
}

int AnalyzeCommand::run() {
  const ProblemConfig config = flags_->resolve();
  const LinearVmcProblem problem = config.build();
  std::optional<OutputDirectory> out = openOutput(out_dir_);
  const RealisabilityReport report = analyzeRealisability(problem, config["wb"], config["wenv"]);
  const nlohmann::json json = analysisJson(report, config.relevantValues(), config.actuator);
  std::ostringstream text;
  if (json_) text << json.dump(2) << "\n";
  else printAnalysisTable(text, report, config.relevantValues(), config.actuator);
  writeStdout(text.str());
  if (out) {
    out->writeFile("analysis.json", json.dump(2) + "\n");
    writeAnalysisPlots(*out, problem, report);
    out->commit();
    std::cerr << "vmc analyze: wrote results and plots to " << out->target().string() << "\n";
  }
  return 0;
}

}  // namespace vmc::cli
