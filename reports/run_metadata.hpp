#pragma once
// What every output folder records about the run that wrote it, so a report (or a colleague) can
// reproduce it: the command line, shell-quoted as typed, and the vmc version.

#include <string>

#include <nlohmann/json.hpp>

namespace vmc {

/// The CMake project version vmc was built as (vmc_version.hpp, generated), e.g. "0.1.0".
std::string vmcVersion();

/// argv joined with spaces, each argument quoted for a POSIX shell when it needs it; argv[0] is
/// written as "vmc".
std::string shellCommandLine(int argc, const char* const* argv);

/// {"command": ..., "vmc_version": ...}, stored as "run" in analysis.json, locus.json,
/// summary.json, tune.json and sweep.json.
nlohmann::json runJson(const std::string& command_line);

}  // namespace vmc
