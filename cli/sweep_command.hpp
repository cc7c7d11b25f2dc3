#pragma once
// `vmc sweep SPEC`: a parameter sweep of `vmc analyze` quantities on threads and MPI ranks.

#include <string>

#include "cli/command.hpp"

namespace vmc::cli {

class SweepCommand : public Command {
 public:
  explicit SweepCommand(CLI::App& parent);
  int run() override;

 private:
  std::string spec_path_, out_csv_, plots_dir_, report_;
  int threads_ = 0;
  CLI::Option* jobs_option_ = nullptr;
  bool resume_ = false;
  bool allow_large_ = false;
};

}  // namespace vmc::cli
