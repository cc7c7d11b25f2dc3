#pragma once
// -j / --jobs for the commands that run work on threads (sweep, tune).

#include <algorithm>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "models/parameter_error.hpp"

namespace vmc::cli {

/// More threads than this is a typo, not a machine.
constexpr int kMaxThreads = 1024;

/// The threads to use: -j N with N in [1, kMaxThreads] (0 and negative counts are errors, not
/// "all cores"); every core when -j is not given.
inline int threadCount(const CLI::Option* jobs_option, int requested) {
  if (jobs_option->count() == 0) return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (requested < 1 || requested > kMaxThreads)
    throw ParameterError("-j", std::to_string(requested), "must be an integer in [1, " + std::to_string(kMaxThreads) + "]");
  return requested;
}

}  // namespace vmc::cli
