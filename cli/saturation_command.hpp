#pragma once
// `vmc saturation single-leg`: static virtual actuator saturation (thesis section 6.1).

#include <string>
#include <vector>

#include "cli/command.hpp"

namespace vmc::cli {

class SaturationSingleLegCommand : public Command {
 public:
  explicit SaturationSingleLegCommand(CLI::App& saturation);
  int run() override;

 private:
  double tibia_ = 0.3, femur_ = 0.3;
  std::vector<double> joints_, tau_max_{18.0, 12.0}, direction_{1.0, 0.0};
  bool json_ = false;
  std::string out_dir_;
};

}  // namespace vmc::cli
