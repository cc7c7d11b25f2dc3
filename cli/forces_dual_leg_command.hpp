#pragma once
// `vmc forces dual-leg`: the thesis's dual-leg split (eqs 3.8-3.17) of one body wrench between two legs.

#include <vector>

#include "cli/command.hpp"

namespace vmc::cli {

class DualLegCommand : public Command {
 public:
  explicit DualLegCommand(CLI::App& forces);
  int run() override;

 private:
  double tibia_ = 0.3, femur_ = 0.3;
  std::vector<double> joints_, wrench_;
  bool json_ = false;
};

}  // namespace vmc::cli
