#pragma once
// `vmc tune CONFIG`: offline gain tuning with NLopt against small-gain, passivity and spread requirements.

#include <string>

#include "cli/command.hpp"

namespace vmc::cli {

class TuneCommand : public Command {
 public:
  explicit TuneCommand(CLI::App& parent);
  int run() override;

 private:
  std::string spec_path_, out_dir_, report_;
  int threads_ = 0;
  CLI::Option* jobs_option_ = nullptr;
  bool json_ = false;
};

}  // namespace vmc::cli
