#include "reports/progress_bar.hpp"

#include <algorithm>

#include <gtest/gtest.h>

namespace vmc {
namespace {

TEST(ProgressBar, NoEtaBeforeAnyProgressAndOneFinalLine) {
  ::testing::internal::CaptureStderr();
  const ProgressBar bar(true, "work");
  bar.update(0.0);
  bar.update(0.5);
  bar.update(1.0);
  bar.update(1.0);  // the simulator reports its end twice
  const std::string text = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  const std::string at_zero = text.substr(0, text.find('\r', 1));
  EXPECT_EQ(at_zero.find("ETA 0 s"), std::string::npos) << at_zero;
  EXPECT_NE(at_zero.find("0%, ETA --"), std::string::npos) << at_zero;
  EXPECT_NE(text.find("100%, done in"), std::string::npos) << text;
}

TEST(ProgressBar, DisabledPrintsNothing) {
  ::testing::internal::CaptureStderr();
  ProgressBar(false, "quiet").update(0.5);
  EXPECT_TRUE(::testing::internal::GetCapturedStderr().empty());
}

}  // namespace
}  // namespace vmc
