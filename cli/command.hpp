#pragma once
// A subcommand of `vmc`: registers its options on construction, runs when selected.

#include <CLI/CLI.hpp>

namespace vmc::cli {

class Command {
 public:
  virtual ~Command() = default;
  CLI::App* app() const { return app_; }
  bool selected() const { return app_->parsed(); }
  /// Returns the process exit code; throws ParameterError for bad input.
  virtual int run() = 0;

 protected:
  CLI::App* app_ = nullptr;
};

}  // namespace vmc::cli
