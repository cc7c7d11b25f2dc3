#pragma once
// The problem parameters as command-line flags: one flag per scalar, --actuator and --config.

#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "config/problem_config.hpp"

namespace vmc::cli {

/// Flags for every scalar, --actuator and --config, attached to a subcommand. After parsing,
/// call resolve() to get defaults < file < flags. A flag's value is read as text and parsed here,
/// so that `--wv ''` or `--wv 5x` is an error naming --wv (CLI11 would read '' as 0), and a value
/// out of the parameter's range names the flag and the range.
class ProblemFlags {
 public:
  explicit ProblemFlags(CLI::App& app);
  ProblemConfig resolve() const;

 private:
  std::map<std::string, std::string> flag_text_;
  std::map<std::string, CLI::Option*> flag_options_;
  std::string actuator_;
  CLI::Option* actuator_option_ = nullptr;
  std::string config_path_;
};

/// "--KEY VALUE (UNIT)": the range of a parameter as --help shows it.
std::string rangeHelp(const ScalarParameter& parameter);

}  // namespace vmc::cli
