#pragma once
// A subcommand of `vmc`: registers its options on construction, runs when selected.

#include <string>

#include <CLI/CLI.hpp>

namespace vmc::cli {

class Command {
 public:
  virtual ~Command() = default;
  CLI::App* app() const { return app_; }
  bool selected() const { return app_->parsed(); }
  /// Returns the process exit code; throws ParameterError for bad input.
  virtual int run() = 0;
  /// The command line as typed, recorded in output folders and reports (reports/run_metadata.hpp).
  void setCommandLine(std::string line) { command_line_ = std::move(line); }

 protected:
  CLI::App* app_ = nullptr;
  std::string command_line_ = "vmc";
};

}  // namespace vmc::cli
