#pragma once
// The flags that choose where and how an MJCF robot is linearised (--pose or --keyframe, --joints,
// --frame with --direction and --pin, --step), shared by `vmc linearize` and `vmc analyze --model`
// so that both read them the same way and name them the same in errors.

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "simulation/linearization/mjcf_linearization.hpp"

namespace vmc::cli {

struct MjcfPoseFlags {
  std::string keyframe, frame;
  std::vector<double> pose;
  std::vector<std::string> joints, directions, pins;
  double step = 1e-6;

  void add(CLI::App& app);
  /// True when any of the flags was given (analyze refuses them without --model).
  bool anyGiven(const CLI::App& app) const;
  /// The request for this model; throws ParameterError naming the flag.
  MjcfLinearizationRequest request(const mjModel* m) const;
};

/// Loads an MJCF file (or the stem of one in models/robots); a failure names `field` and the path.
std::shared_ptr<const RobotModel> loadMjcfModel(const std::string& field, const std::string& path);

}  // namespace vmc::cli
