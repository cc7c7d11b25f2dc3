#pragma once
// `vmc analyze`: small-gain, passivity, spreads and poles of one linear problem (thesis ch. 6-8),
// with a top-line verdict and --require for scripts. `vmc bode` and `vmc sigma` are the same
// command under the names MATLAB and python-control users know: the same options, and the
// frequency table of `analyze --out` (frequency.csv) on stdout, Bode columns or singular values.

#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/mjcf_pose_flags.hpp"
#include "cli/problem_flags.hpp"
#include "plots/analysis_plots.hpp"

namespace vmc::cli {

class AnalyzeCommand : public Command {
 public:
  enum class Mode { analyze, bode, sigma };
  explicit AnalyzeCommand(CLI::App& parent, Mode mode = Mode::analyze);
  int run() override;

 private:
  FrequencyGridOptions gridOptions() const;
  std::vector<std::string> requirements() const;
  std::string name() const;
  /// --model: the robot part of the problem linearised from the MJCF (vmc linearize in one step).
  void applyModel(ProblemConfig& config) const;

  Mode mode_;
  std::unique_ptr<ProblemFlags> flags_;
  bool json_ = false;
  std::string out_dir_, report_, require_, w_min_, w_max_, points_, model_;
  MjcfPoseFlags pose_flags_;
};

}  // namespace vmc::cli
