#pragma once
// `vmc validate knee-bends`: the linear certificate's stability limits (chapters 7-8) against where
// the nonlinear Spring Turkey actually goes unstable (simulation/validation/knee_bends_certificate.hpp).

#include <string>
#include <vector>

#include "cli/command.hpp"

namespace vmc::cli {

class ValidateCommand : public Command {
 public:
  explicit ValidateCommand(CLI::App& parent);
  int run() override;

 private:
  std::string case_, param_ = "k_z", out_dir_, control_ = "sampled";
  std::vector<std::string> sets_;
  double t_end_ = 2.0, pinned_stiffness_ = 2.0e6, kick_ = 0.005, span_ = 0.5;
  int points_ = 9, bisections_ = 6;
  bool json_ = false, skip_compliant_ = false;
};

}  // namespace vmc::cli
