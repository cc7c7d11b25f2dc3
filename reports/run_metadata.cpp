#include "reports/run_metadata.hpp"

#include "vmc_version.hpp"

namespace vmc {

std::string vmcVersion() { return kVersion; }

namespace {
std::string shellQuoted(const std::string& arg) {
  if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,+@%") ==
                          std::string::npos)
    return arg;
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string shellCommandLine(int argc, const char* const* argv) {
  std::string line = "vmc";
  for (int i = 1; i < argc; ++i) line += " " + shellQuoted(argv[i]);
  return line;
}

nlohmann::json runJson(const std::string& command_line) {
  return {{"command", command_line}, {"vmc_version", vmcVersion()}};
}

}  // namespace vmc
