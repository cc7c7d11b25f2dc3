#pragma once
// A spec file written for one test, in gtest's temporary folder.

#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace vmc {

inline std::string writeSpec(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace vmc
