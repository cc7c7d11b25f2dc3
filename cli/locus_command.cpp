#include "cli/locus_command.hpp"

#include <fstream>
#include <iostream>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "models/parameter_error.hpp"
#include "plots/analysis_plots.hpp"
#include "reports/analysis_report.hpp"
#include "reports/output_directory.hpp"

namespace vmc::cli {

LocusCommand::LocusCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "locus",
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
}

int LocusCommand::run() {
  const ProblemConfig base = flags_->resolve();
  const ScalarParameter& moving = scalarParameter(param_, "--param");
  if (!base.affectsProblem(param_))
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
  LocusOptions options;
  options.from = from;
  options.to = to;
  options.max_move_fraction = max_move_;
  const Locus locus = computeLocus(poles_at, options);
  const nlohmann::json json = locusJson(locus, param_, from, to);
  if (json_) std::cout << json.dump() << "\n";
  else printLocusTable(std::cout, locus, param_, from, to);
  if (!out_dir_.empty()) {
    OutputDirectory out(out_dir_);
    std::ofstream(out.file("locus.json")) << json.dump() << "\n";
    writeLocusPlots(out, locus, param_);
    out.commit();
    std::cerr << "vmc locus: wrote results and plots to " << out.target().string() << "\n";
  }
  return 0;
}

}  // namespace vmc::cli
