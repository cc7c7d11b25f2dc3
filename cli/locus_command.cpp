#include "cli/locus_command.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "models/parameter_error.hpp"
#include "cli/report_command.hpp"
#include "plots/analysis_plots.hpp"
#include "reports/analysis_report.hpp"
#include "io/checked_write.hpp"
#include "reports/run_metadata.hpp"

namespace vmc::cli {

LocusCommand::LocusCommand(CLI::App& parent, const std::string& name) : name_(name) {
  app_ = parent.add_subcommand(
      name,
      std::string(name == "rlocus" ? "The same as vmc locus (MATLAB and python-control: rlocus, but over any parameter, not "
                                     "only a loop gain). "
                                   : "") +
          "Locus of all closed-loop poles of CL' while one parameter moves, with adaptive steps, break points "
          "and the parameter values where a pole crosses into the right half plane. Default: w_v from 1 to 60 "
          "rad/s on the thesis chapter 8 example (Figure 8-4).");
  flags_ = std::make_unique<ProblemFlags>(*app_);
  app_->add_option("--param", param_, "the parameter that moves: any of the scalar flags, e.g. wv, ks, wn, zn, mr")
      ->capture_default_str();
  app_->add_option("--from", from_text_, "start of the range (the parameter's unit, within its range: see vmc analyze --help)")
      ->capture_default_str();
  app_->add_option("--to", to_text_, "end of the range (> --from, within the parameter's range)")->capture_default_str();
  app_->add_option("--max-move", max_move_, "largest relative pole movement per step (adaptive stepping)")
      ->capture_default_str();
  app_->add_flag("--json", json_, "print one JSON object instead of the table");
  app_->add_option("--out", out_dir_, "write locus.csv and the root-locus plot (PNG, SVG) to this folder");
  app_->add_option("--report", report_, "write one self-contained HTML page of this run (see vmc report)");
}

int LocusCommand::run() {
  if (app_->count("--report")) checkReportTarget("--report", report_);
  const ProblemConfig base = flags_->resolve();
  const ScalarParameter& moving = scalarParameter(param_, "--param");
  ProblemConfig probe = base;  // kv or bv moving puts the virtual model in gains form
  probe.values[param_] = moving.default_value;
  if (std::isnan(probe.values[param_])) probe.values[param_] = 1.0;
  const bool gains_against_shape = (param_ == "kv" || param_ == "bv") && (base.given.count("wv") || base.given.count("zv"));
  if (!probe.affectsProblem(param_) || gains_against_shape)
    throw ParameterError("--param", "'" + param_ + "' does not change the poles of this problem (actuator " +
                                        base.actuator + (base.mimo ? ", MIMO matrices" : "") + ")");
  const double from = parseNumber("--from", from_text_), to = parseNumber("--to", to_text_);
  requireInRange("--from", from, moving.range);
  requireInRange("--to", to, moving.range);
  if (!(to > from)) throw ParameterError("--from", formatNumber(from), "must be < --to = " + formatNumber(to));
  if (!(max_move_ > 0.0 && max_move_ < 1.0)) throw ParameterError("--max-move", max_move_, "must be in (0, 1)");
  const auto poles_at = [&base, this](double value) {
    ProblemConfig c = base;
    c.values[param_] = value;
    return actualClosedLoopSystem(c.build()).poles();
  };
  poles_at(from);  // both ends must be valid parameter values: fail before any work
  poles_at(to);
  std::optional<OutputDirectory> out = openOutput(out_dir_);
  std::optional<OutputDirectory> scratch = openReportScratch(report_, out.has_value(), name_);
  LocusOptions options;
  options.from = from;
  options.to = to;
  options.max_move_fraction = max_move_;
  options.system_matrix = [&base, this](double value) {  // crossings solved for (p, w) directly
    ProblemConfig c = base;
    c.values[param_] = value;
    return actualClosedLoopSystem(c.build()).A;
  };
  const Locus locus = computeLocus(poles_at, options);
  const nlohmann::json json = locusJson(locus, param_, from, to);
  std::ostringstream text;
  if (json_) text << json.dump() << "\n";
  else printLocusTable(text, locus, param_, from, to);
  writeStdout(text.str());
  if (OutputDirectory* folder = out ? &*out : scratch ? &*scratch : nullptr) {
    nlohmann::json recorded = json;
    recorded["run"] = runJson(command_line_);
    folder->writeFile("locus.json", recorded.dump() + "\n");
    writeLocusPlots(*folder, locus, param_);
    folder->commit();
    if (out) std::cerr << "vmc " << name_ << ": wrote results and plots to " << out->target().string() << "\n";
    if (!report_.empty()) finishReport(name_, *folder, report_, scratch.has_value());
  }
  return 0;
}

}  // namespace vmc::cli
