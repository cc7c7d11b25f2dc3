#pragma once
// `vmc locus`: the poles of CL' as one scalar parameter moves (thesis Figure 8-4, generalised).

#include <string>

#include "cli/command.hpp"
#include "cli/problem_flags.hpp"

namespace vmc::cli {

class LocusCommand : public Command {
 public:
  /// name "locus", or "rlocus": the same command under the name MATLAB and python-control users know.
  explicit LocusCommand(CLI::App& parent, const std::string& name = "locus");
  int run() override;

 private:
  std::string name_;
  std::unique_ptr<ProblemFlags> flags_;
  std::string param_ = "wv";
  std::string from_text_ = "1", to_text_ = "60";  ///< parsed in run(): errors name --from / --to
  double max_move_ = 0.02;
  bool json_ = false;
  std::string out_dir_, report_;
};

}  // namespace vmc::cli
