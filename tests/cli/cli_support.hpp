#pragma once
// Runs the vmc binary as a user would and captures its exit code, stdout and stderr.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace cli_test {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code;
  std::string out, err;
};

/// The whole file (binary: bytes as written).
inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs `vmc ARGS` through the shell (so ARGS may redirect stdout), in folder `dir` when given.
inline CommandResult vmc(const std::string& args, const fs::path& dir = {}) {
  const fs::path err_file = fs::temp_directory_path() / ("vmc_cli_err_" + std::to_string(::getpid()));
  const std::string cd = dir.empty() ? std::string() : "cd '" + dir.string() + "' && ";
  const std::string cmd = cd + std::string(VMC_BINARY) + " " + args + " 2>" + err_file.string();
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = pclose(pipe);
  std::string err = slurp(err_file);
  fs::remove(err_file);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, err};
}

/// configs/sweep-ks-wv.toml at 150 x 150 points, for tests that kill a sweep or hold its lock
/// part-way: the shipped 40 x 40 map takes about 30 ms since an analysis point costs 18 us, which a
/// kill after 50 rows (polled every 5 ms), or a second run starting while the first one works, can miss.
inline std::string slowSweepSpec() {
  std::string text = slurp(std::string(VMC_SOURCE_DIR) + "/configs/sweep-ks-wv.toml");
  for (size_t at; (at = text.find("count = 40")) != std::string::npos;) text.replace(at, 10, "count = 150");
  return text;
}

inline fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("vmc_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

}  // namespace cli_test
