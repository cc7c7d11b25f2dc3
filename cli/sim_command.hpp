#pragma once
// `vmc sim SCENARIO`: a full nonlinear simulation of a named experiment, judged by its criteria.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "simulation/scenarios/scenario.hpp"

namespace vmc::cli {

class SimCommand : public Command {
 public:
  explicit SimCommand(CLI::App& parent);
  int run() override;

 private:
  /// --model and --controller as a scenario, checked (exit 2 for a bad file) before any work.
  std::unique_ptr<Scenario> describedScenario() const;
  std::string scenario_, model_, controller_file_, out_dir_, report_, actuator_, engine_ = "cvode", control_, integrator_;
  std::vector<std::string> sets_, ground_steps_;
  double ground_slope_ = 0.0;
  double t_end_ = 0.0;
  std::optional<double> rtol_, atol_, timestep_, max_wall_;
  std::optional<long> max_steps_, max_total_steps_;
  bool json_ = false, list_ = false, search_ = false;
};

}  // namespace vmc::cli
