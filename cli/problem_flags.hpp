#pragma once
// The problem parameters as command-line flags: one flag per scalar, --actuator and --config.

#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "models/linear/problem_config.hpp"

namespace vmc::cli {

/// Flags for every scalar, --actuator and --config, attached to a subcommand. After parsing,
/// call resolve() to get defaults < file < flags.
class ProblemFlags {
 public:
  explicit ProblemFlags(CLI::App& app);
  ProblemConfig resolve() const;

 private:
  std::map<std::string, double> flag_values_;
  std::map<std::string, CLI::Option*> flag_options_;
  std::string actuator_;
  CLI::Option* actuator_option_ = nullptr;
  std::string config_path_;
};

}  // namespace vmc::cli
