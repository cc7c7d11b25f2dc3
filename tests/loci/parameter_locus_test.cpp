// Parameter loci: crossings known in closed form (Routh-Hurwitz), break points, continuity.

#include <gtest/gtest.h>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "models/linear/chapter8.hpp"

namespace vmc {
namespace {

TEST(ParameterLocus, CubicCrossesAtTheRouthHurwitzGain) {
  // s^3 + 2 s^2 + s + K: Routh-Hurwitz stable iff 2 * 1 > K, so the crossing is at K = 2 exactly.
  const PoleFunction poles = [](double k) { return Polynomial{k, 1.0, 2.0, 1.0}.roots(); };
  LocusOptions o;
  o.from = 0.1;
  o.to = 10.0;
  const Locus locus = computeLocus(poles, o);
  ASSERT_EQ(locus.rhp_crossings.size(), 1u);
  EXPECT_NEAR(locus.rhp_crossings[0], 2.0, 1e-6 * 2.0);
  EXPECT_EQ(locus.branches.size(), 3u);
}

TEST(ParameterLocus, BreakPointOfTheSecondOrderLocusIsIncluded) {
  // s^2 + 2 s + K: two real roots for K < 1, a complex pair for K > 1: break-away at K = 1, s = -1.
  const PoleFunction poles = [](double k) { return Polynomial{k, 2.0, 1.0}.roots(); };
  LocusOptions o;
  o.from = 0.2;
  o.to = 3.0;
  const Locus locus = computeLocus(poles, o);
  ASSERT_EQ(locus.break_points.size(), 1u);
  EXPECT_NEAR(locus.break_points[0], 1.0, 1e-9);
  EXPECT_TRUE(locus.rhp_crossings.empty());
}

TEST(ParameterLocus, BranchesAreContinuous) {
  const PoleFunction poles = [](double k) { return Polynomial{k, 1.0, 2.0, 1.0}.roots(); };
  LocusOptions o;
  o.from = 0.1;
  o.to = 10.0;
  const Locus locus = computeLocus(poles, o);
  for (const auto& branch : locus.branches)
    for (size_t i = 1; i < branch.size(); ++i) {
      const double scale = std::max({std::abs(branch[i].pole), std::abs(branch[i - 1].pole), o.pole_scale});
      // A step may exceed the limit only at the forced minimum step near a break point.
      EXPECT_LE(std::abs(branch[i].pole - branch[i - 1].pole) / scale, 4.0 * o.max_move_fraction);
    }
}

/// Routh-Hurwitz for the corrected chapter-8 quartic a4 s^4 + ... + a0: stable iff all a_i > 0 and
/// a3 a2 a1 - a1^2 a4 - a3^2 a0 > 0. Returns that Hurwitz determinant as a function of w_v.
double hurwitzDeterminant(double wv) {
  const Chapter8Parameters c;
  const double m = c.mr, zn = c.zn, wn = c.wn, zv = c.zv;
  const double a4 = m, a3 = 2 * zn * wn * m, a2 = c.ks + m * ((2 * zn * wn) * (2 * zv * wv) + wn * wn);
  const double a1 = m * (2 * zv * wv * wn * wn + 2 * zn * wn * wv * wv), a0 = m * wv * wv * wn * wn;
  return a3 * a2 * a1 - a1 * a1 * a4 - a3 * a3 * a0;
}

TEST(ParameterLocus, ChapterEightCrossingMatchesRouthHurwitz) {
  const double reference = bisectSignChange(hurwitzDeterminant, 30.0, 50.0);
  ASSERT_GT(hurwitzDeterminant(30.0), 0.0);
  ASSERT_LT(hurwitzDeterminant(50.0), 0.0);
  LocusOptions o;  // the thesis's Figure 8-4: w_v from 1 to 60
  const Locus locus = computeLocus(
      [](double wv) {
        Chapter8Parameters c;
        c.wv = wv;
        return actualClosedLoopSystem(chapter8Problem(c)).poles();
      },
      o);
  ASSERT_EQ(locus.rhp_crossings.size(), 1u);
  EXPECT_NEAR(locus.rhp_crossings[0], reference, 1e-6 * reference);
}

TEST(ParameterLocus, RejectsAnEmptyRange) {
  LocusOptions o;
  o.from = 5.0;
  o.to = 5.0;
  EXPECT_THROW(computeLocus([](double) { return std::vector<Complex>{}; }, o), std::invalid_argument);
}

}  // namespace
}  // namespace vmc
