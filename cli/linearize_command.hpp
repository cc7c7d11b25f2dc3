#pragma once
// `vmc linearize ROBOT.xml`: the chapter-7 robot (M, D, K) of an MJCF model at a pose, in joint
// coordinates or along a frame's directions, written as a problem `vmc analyze --config` reads
// (simulation/linearization/mjcf_linearization.hpp does the numerics).

#include <string>
#include <vector>

#include "cli/command.hpp"

namespace vmc::cli {

class LinearizeCommand : public Command {
 public:
  explicit LinearizeCommand(CLI::App& parent);
  int run() override;

 private:
  std::string model_, keyframe_, frame_, out_;
  std::vector<double> pose_, kv_, bv_;
  std::vector<std::string> joints_, directions_, pins_;
  double step_ = 1e-6;
  bool json_ = false;
};

}  // namespace vmc::cli
