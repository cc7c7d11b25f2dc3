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
  bool resume_ = false;
};

}  // namespace vmc::cli
