#pragma once
// `vmc linearize ROBOT.xml`: the chapter-7 robot (M, D, K) of an MJCF model at a pose, in joint
// coordinates or along a frame's directions, written as a problem `vmc analyze --config` reads
// (simulation/linearization/mjcf_linearization.hpp does the numerics).

#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/mjcf_pose_flags.hpp"

namespace vmc::cli {

class LinearizeCommand : public Command {
 public:
  explicit LinearizeCommand(CLI::App& parent);
  int run() override;

 private:
  std::string model_, out_;
  std::vector<double> kv_, bv_;
  MjcfPoseFlags pose_flags_;
  bool json_ = false;
};

}  // namespace vmc::cli
