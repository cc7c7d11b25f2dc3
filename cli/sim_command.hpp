#pragma once
// `vmc sim SCENARIO`: a full nonlinear simulation of a named experiment, judged by its criteria.

#include <string>
#include <vector>

#include "cli/command.hpp"

namespace vmc::cli {

class SimCommand : public Command {
 public:
  explicit SimCommand(CLI::App& parent);
  int run() override;

 private:
  std::string scenario_, out_dir_, report_, actuator_, engine_ = "cvode", control_;
  std::vector<std::string> sets_, ground_steps_;
  double ground_slope_ = 0.0;
  double t_end_ = 0.0, rtol_ = 0.0;
  long max_steps_ = 0;
  bool json_ = false, list_ = false;
};

}  // namespace vmc::cli
