#pragma once
// `vmc analyze`: small-gain, passivity, spreads and poles of one linear problem (thesis ch. 6-8).

#include <string>

#include "cli/command.hpp"
#include "cli/problem_flags.hpp"

namespace vmc::cli {

class AnalyzeCommand : public Command {
 public:
  explicit AnalyzeCommand(CLI::App& parent);
  int run() override;

 private:
  std::unique_ptr<ProblemFlags> flags_;
  bool json_ = false;
  std::string out_dir_, report_;
};

}  // namespace vmc::cli
