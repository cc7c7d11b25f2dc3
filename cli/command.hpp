#pragma once
// A subcommand of `vmc`: registers its options on construction, runs when selected.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "io/output_directory.hpp"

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
  /// The output folder of `option` (when given: an empty value is given, and refused), checked
  /// and locked now, so call it before any long work (io/output_directory.hpp says what it checks).
  std::optional<OutputDirectory> openOutput(const std::string& typed, const std::string& option = "--out") const {
    if (app_->count(option) == 0) return std::nullopt;
    return std::optional<OutputDirectory>(std::in_place, typed, option);
  }

  CLI::App* app_ = nullptr;
  std::string command_line_ = "vmc";
};

}  // namespace vmc::cli
