#pragma once
// What the plot tests share: reading back the scripts and data files a figure wrote.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vmc::testing {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace vmc::testing
