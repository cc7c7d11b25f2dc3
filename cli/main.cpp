// vmc: virtual model control analysis under real actuator limits.

#include <iostream>
#include <memory>
#include <vector>

#include "cli/analyze_command.hpp"
#include "cli/linearize_command.hpp"
#include "cli/forces_dual_leg_command.hpp"
#include "cli/forces_trot_support_command.hpp"
#include "cli/locus_command.hpp"
#include "cli/report_command.hpp"
#include "cli/saturation_command.hpp"
#include "cli/sim_command.hpp"
#include "cli/sweep_command.hpp"
#include "cli/tune_command.hpp"
#include "cli/validate_command.hpp"
#include "io/checked_write.hpp"
#include "io/io_error.hpp"
#include "models/parameter_error.hpp"
#include "reports/run_metadata.hpp"
#include "vmc_version.hpp"

namespace {

/// Everything on stdout must have reached it: a full disk or /dev/full fails at the last flush.
/// (A command that failed has said why already, a failed write to stdout included.)
int checkedExit(int code) {
  const std::string failure = vmc::stdoutFailure();
  if (failure.empty() || code != 0) return code;
  std::cerr << "vmc: error: " << failure << "\n";
  return 1;
}

int run(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
  vmc::installCheckedStdout();
  return checkedExit(run(argc, argv));
}

namespace {

int run(int argc, char** argv) {
  CLI::App app{"vmc: design and analyse virtual model control of legged robots under real actuator limits "
               "(Pratt 1995). Run `vmc COMMAND --help` for each command's options."};
  app.set_version_flag("--version", std::string("vmc ") + vmc::kVersion, "print the version of vmc and exit");
  app.require_subcommand(1);
  std::vector<std::unique_ptr<vmc::cli::Command>> commands;
  commands.push_back(std::make_unique<vmc::cli::AnalyzeCommand>(app));
  commands.push_back(std::make_unique<vmc::cli::LocusCommand>(app));
  commands.push_back(std::make_unique<vmc::cli::LinearizeCommand>(app));
  // The names MATLAB and python-control users know (README: "MATLAB names").
  commands.push_back(std::make_unique<vmc::cli::AnalyzeCommand>(app, vmc::cli::AnalyzeCommand::Mode::bode));
  commands.push_back(std::make_unique<vmc::cli::AnalyzeCommand>(app, vmc::cli::AnalyzeCommand::Mode::sigma));
  commands.push_back(std::make_unique<vmc::cli::LocusCommand>(app, "rlocus"));
  CLI::App* forces = app.add_subcommand(
      "forces", "Virtual forces to joint torques for the worked mechanisms (thesis ch. 2-3, Zhang 2016)");
  forces->require_subcommand(1);
  commands.push_back(std::make_unique<vmc::cli::DualLegCommand>(*forces));
  commands.push_back(std::make_unique<vmc::cli::TrotSupportCommand>(*forces));
  CLI::App* saturation = app.add_subcommand("saturation", "Static virtual actuator saturation (thesis 6.1)");
  saturation->require_subcommand(1);
  commands.push_back(std::make_unique<vmc::cli::SaturationSingleLegCommand>(*saturation));
  commands.push_back(std::make_unique<vmc::cli::SimCommand>(app));
  commands.push_back(std::make_unique<vmc::cli::SweepCommand>(app));
  commands.push_back(std::make_unique<vmc::cli::TuneCommand>(app));
  commands.push_back(std::make_unique<vmc::cli::ValidateCommand>(app));
  commands.push_back(std::make_unique<vmc::cli::ReportCommand>(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "vmc: error: " << e.what() << " (see vmc --help)\n";
    return 2;
  }
  for (const auto& command : commands) {
    if (!command->selected()) continue;
    std::string name = command->app()->get_name();  // "forces dual-leg" for nested commands
    for (const CLI::App* a = command->app()->get_parent(); a && a->get_parent(); a = a->get_parent())
      name = a->get_name() + " " + name;
    try {
      command->setCommandLine(vmc::shellCommandLine(argc, argv));
      return command->run();
    } catch (const vmc::ParameterError& e) {
      std::cerr << "vmc " << name << ": error: " << e.what() << "\n";
      return 2;
    } catch (const vmc::IoError& e) {  // a failed write: the path (or stdout) and the cause
      std::cerr << "vmc " << name << ": error: " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "vmc " << name << ": failed: " << e.what() << "\n";
      return 1;
    }
  }
  return 2;
}

}  // namespace
