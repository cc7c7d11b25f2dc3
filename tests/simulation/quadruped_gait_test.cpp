// The trot state machine of Zhang et al. 2016 Figure 6 on scripted foot-switch sequences: the stand,
// touchdowns ignored before 3/4 T_f, the brief three-leg support, the pair switch with the swing
// clock reset, both feet at once, a late touchdown that waits.
#include <gtest/gtest.h>

#include "simulation/controllers/quadruped_gait.hpp"

namespace vmc {
namespace {

// Switch order FL, FR, HL, HR.
constexpr std::array<bool, 4> kAllDown{true, true, true, true};
constexpr std::array<bool, 4> kBDown{false, true, true, false};  // FR, HL: pair B on the ground, A in the air
constexpr std::array<bool, 4> kBAndFL{true, true, true, false};
constexpr std::array<bool, 4> kADown{true, false, false, true};

TEST(TrotGait, StandsThenLiftsPairAFirst) {
  TrotGait gait(0.5, 0.3);
  EXPECT_FALSE(gait.update(0.0, kAllDown));
  EXPECT_EQ(gait.phase(), TrotPhase::kStand);
  for (Leg l : {Leg::FL, Leg::FR, Leg::HL, Leg::HR}) EXPECT_EQ(gait.role(l), LegRole::kSupport);
  EXPECT_FALSE(gait.update(0.2, kAllDown));
  EXPECT_TRUE(gait.update(0.3, kAllDown));
  EXPECT_EQ(gait.phase(), TrotPhase::kSwingA);
  EXPECT_TRUE(gait.switchedAt(0.3));
  EXPECT_DOUBLE_EQ(gait.swingTime(0.3), 0.0);
  EXPECT_EQ(gait.role(Leg::FL), LegRole::kSwing);
  EXPECT_EQ(gait.role(Leg::HR), LegRole::kSwing);
  EXPECT_EQ(gait.role(Leg::FR), LegRole::kSupport);
  EXPECT_EQ(gait.role(Leg::HL), LegRole::kSupport);
}

TEST(TrotGait, TouchdownsBeforeThreeQuartersOfTheSwingAreIgnored) {
  TrotGait gait(0.5, 0.0);
  gait.update(0.0, kAllDown);  // the swing begins: the feet are still on the ground at lift-off
  for (double t = 0.001; t < 0.3745; t += 0.001) {
    EXPECT_FALSE(gait.update(t, kAllDown)) << "t = " << t;
    EXPECT_EQ(gait.phase(), TrotPhase::kSwingA);
  }
}

TEST(TrotGait, OneFootDownIsTheBriefThreeLegSupportAndBothSwitchThePairs) {
  TrotGait gait(0.5, 0.0);
  gait.update(0.0, kAllDown);
  EXPECT_FALSE(gait.update(0.2, kBDown));
  EXPECT_TRUE(gait.update(0.40, kBAndFL));  // FL lands after 3/4 T_f = 0.375 s
  EXPECT_EQ(gait.phase(), TrotPhase::kTouchdownA);
  EXPECT_EQ(gait.role(Leg::FL), LegRole::kLanded);
  EXPECT_EQ(gait.role(Leg::HR), LegRole::kSwing);
  // FL's switch bouncing open again does not un-land it.
  EXPECT_FALSE(gait.update(0.41, kBDown));
  EXPECT_EQ(gait.role(Leg::FL), LegRole::kLanded);
  EXPECT_TRUE(gait.update(0.45, kAllDown));  // HR lands: the pairs exchange roles, t restarts
  EXPECT_EQ(gait.phase(), TrotPhase::kSwingB);
  EXPECT_EQ(gait.steps(), 1);
  EXPECT_DOUBLE_EQ(gait.swingTime(0.45), 0.0);
  EXPECT_EQ(gait.role(Leg::FR), LegRole::kSwing);
  EXPECT_EQ(gait.role(Leg::HL), LegRole::kSwing);
  EXPECT_EQ(gait.role(Leg::FL), LegRole::kSupport);
  EXPECT_EQ(gait.role(Leg::HR), LegRole::kSupport);
  // The next swing is again deaf until its own 3/4 T_f.
  EXPECT_FALSE(gait.update(0.45 + 0.3, kAllDown));
  EXPECT_TRUE(gait.update(0.45 + 0.38, kAllDown));
  EXPECT_EQ(gait.phase(), TrotPhase::kSwingA);
  EXPECT_EQ(gait.steps(), 2);
}

TEST(TrotGait, BothFeetDownInOneSampleGoStraightToTheNextSwing) {
  TrotGait gait(0.25, 0.0);
  gait.update(0.0, kAllDown);
  EXPECT_TRUE(gait.update(0.2, kAllDown));  // > 3/4 * 0.25
  EXPECT_EQ(gait.phase(), TrotPhase::kSwingB);
  EXPECT_EQ(gait.steps(), 1);
}

TEST(TrotGait, ALateTouchdownWaits) {
  TrotGait gait(0.5, 0.0);
  gait.update(0.0, kAllDown);
  for (double t = 0.4; t < 1.5; t += 0.01) EXPECT_FALSE(gait.update(t, kBDown));  // Figure 4's D3: no time-out
  EXPECT_EQ(gait.phase(), TrotPhase::kSwingA);
  EXPECT_TRUE(gait.update(1.5, kADown));  // pair A down (B in the air: say, pushed off)
  EXPECT_EQ(gait.phase(), TrotPhase::kSwingB);
  EXPECT_NEAR(gait.swingTime(1.6), 0.1, 1e-12);
}

TEST(TrotGait, RejectsANonPositiveSwingTime) { EXPECT_THROW(TrotGait(0.0, 0.1), std::invalid_argument); }

}  // namespace
}  // namespace vmc
