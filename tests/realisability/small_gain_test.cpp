// Small-gain certificate (7.3) on systems whose answer is known.

#include <gtest/gtest.h>

#include "lti/frequency_response.hpp"
#include "analysis/realisability/small_gain.hpp"
#include "models/linear/chapter8.hpp"

namespace vmc {
namespace {

LinearVmcProblem withActuator(const Chapter8Parameters& c, const ActuatorModel& a) {
  LinearVmcProblem p = chapter8Problem(c);
  p.actuators = {a};
  return p;
}

/// max over w of |T(jw)| |E(jw)| by brute force on a very fine grid: an independent reference.
double bruteForcePeak(const LinearVmcProblem& p, double w_lo, double w_hi, int n) {
  double peak = 0.0;
  for (double w : logspace(w_lo, w_hi, n)) peak = std::max(peak, loopGain(p, w) / inverseErrorGain(p, w));
  return peak;
}

TEST(SmallGain, IdealActuatorHasNoErrorAndAnInfiniteMargin) {
  const SmallGainResult r = smallGainTest(withActuator({}, idealTorqueSource()));
  EXPECT_TRUE(r.pass);
  EXPECT_TRUE(std::isinf(r.margin));
}

TEST(SmallGain, BandlimitedSourceMatchesClosedForm) {
  // G = b/(s+b), Z = 0  =>  E = s/(s+b);  T = (2 zv wv s + wv^2)/(s^2 + 2 zv wv s + wv^2).
  // With zv = 1/sqrt(2) |T| |E| is smooth; check the margin against a 2e5-point brute force.
  Chapter8Parameters c;
  c.wv = 20.0;
  const LinearVmcProblem p = withActuator(c, bandlimitedTorqueSource(15.0));
  const SmallGainResult r = smallGainTest(p);
  const double reference = 1.0 / bruteForcePeak(p, 1e-2, 1e4, 200000);
  EXPECT_NEAR(r.margin, reference, 1e-6 * reference);
  EXPECT_EQ(r.pass, reference > 1.0);
  // |E(j w_v)| -> 1 as the bandwidth drops, while |T(j w_v)| > 1: a 5 rad/s source cannot certify
  // a 20 rad/s virtual model; a 400 rad/s one can (|E| <= w/400 where |T| is large).
  EXPECT_FALSE(smallGainTest(withActuator(c, bandlimitedTorqueSource(5.0))).pass);
  EXPECT_TRUE(smallGainTest(withActuator(c, bandlimitedTorqueSource(400.0))).pass);
}

TEST(SmallGain, NarrowResonanceIsNotMissed) {
  // zeta_v = 1e-4 puts a peak of |T| ~ 1/(2 zeta_v) = 5000 in a band ~5e-4 rad/s wide at w_v.
  Chapter8Parameters c;
  c.zv = 1e-4;
  const LinearVmcProblem p = chapter8Problem(c);
  const SmallGainResult r = smallGainTest(p);
  const double at_peak = 1.0 / (loopGain(p, c.wv) / inverseErrorGain(p, c.wv));
  EXPECT_LE(r.margin, at_peak * (1.0 + 1e-9));
  EXPECT_NEAR(r.worst_w_rad_s, c.wv, 1e-3 * c.wv);
  // A plain 400-point log grid over the same range misses the peak by orders of magnitude.
  const double coarse = 1.0 / bruteForcePeak(p, 1e-2, 1e4, 400);
  EXPECT_GT(coarse, 10.0 * r.margin);
  EXPECT_FALSE(r.pass);
}

TEST(SmallGain, ChapterEightMarginShrinksWithVirtualBandwidth) {
  double previous = HUGE_VAL;
  for (double wv : {5.0, 10.0, 25.0}) {
    Chapter8Parameters c;
    c.wv = wv;
    const SmallGainResult r = smallGainTest(chapter8Problem(c));
    EXPECT_TRUE(r.pass) << "wv=" << wv;  // the thesis: stability guaranteed at wv = wn/6 (Figure 8-1)
    EXPECT_LT(r.margin, previous);
    previous = r.margin;
  }
  Chapter8Parameters unstable;
  unstable.wv = 45.0;
  EXPECT_FALSE(smallGainTest(chapter8Problem(unstable)).pass);
}

}  // namespace
}  // namespace vmc
