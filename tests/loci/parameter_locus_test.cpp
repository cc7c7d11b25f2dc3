// Parameter loci: crossings known in closed form (Routh-Hurwitz), break points, continuity.

#include <tuple>

#include <gtest/gtest.h>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "models/linear/chapter8.hpp"
#include "tests/lti/multiprecision.hpp"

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

/// The companion matrix of s^3 + 2 s^2 + s + K.
Eigen::MatrixXd cubicCompanion(double k) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, 3);
  a(1, 0) = a(2, 1) = 1.0;
  a(0, 2) = -k, a(1, 2) = -1.0, a(2, 2) = -2.0;
  return a;
}

TEST(ParameterLocus, CrossingSolvedDirectlyToTwelveDigits) {
  // Newton on (K, w) with det(jw I - A(K)) = 0: K = 2, w = 1 exactly.
  LocusOptions o;
  o.from = 0.1;
  o.to = 10.0;
  o.system_matrix = cubicCompanion;
  const Locus locus = computeLocus([](double k) { return Polynomial{k, 1.0, 2.0, 1.0}.roots(); }, o);
  ASSERT_EQ(locus.rhp_crossings.size(), 1u);
  EXPECT_NEAR(locus.rhp_crossings[0], 2.0, 2e-12 * 2.0);
}

/// The chapter-8 problem with one parameter set, as the CLI's locus builds it.
Eigen::MatrixXd chapterEightMatrix(Chapter8Parameters c, double Chapter8Parameters::*field, double value) {
  c.*field = value;
  return actualClosedLoopSystem(chapter8Problem(c)).A;
}

/// 50-digit Routh-Hurwitz reference for the crossing in one parameter.
double exactCrossing(Chapter8Parameters c, double Chapter8Parameters::*field, double lo, double hi) {
  using testing::Mp;
  const auto h = [&c, field](const Mp& v) {
    // The quartic with the multiprecision value of the moving parameter (zv or wv).
    const Mp m(c.mr), zn(c.zn), wn(c.wn), ks(c.ks);
    Mp zv(c.zv), wv(c.wv);
    (field == &Chapter8Parameters::zv ? zv : wv) = v;
    const Mp kv = m * wv * wv, bv = 2 * zv * wv * m, a = 2 * zn * wn, w2 = wn * wn;
    return testing::hurwitzDeterminant({w2 * kv, a * kv + w2 * bv, m * w2 + a * bv + ks, a * m, m});
  };
  return static_cast<double>(testing::bisect(h, Mp(lo), Mp(hi)));
}

Locus chapterEightLocus(const Chapter8Parameters& c, double Chapter8Parameters::*field, double from, double to) {
  LocusOptions o;
  o.from = from;
  o.to = to;
  o.system_matrix = [c, field](double v) { return chapterEightMatrix(c, field, v); };
  return computeLocus(
      [c, field](double v) {
        Chapter8Parameters d = c;
        d.*field = v;
        return actualClosedLoopSystem(chapter8Problem(d)).poles();
      },
      o);
}

TEST(ParameterLocus, ChapterEightCrossingToTwelveDigitsAgainstMultiprecisionRouthHurwitz) {
  const double reference = exactCrossing({}, &Chapter8Parameters::wv, 30.0, 50.0);
  EXPECT_NEAR(reference, 39.7589, 1e-4);  // the README's figure
  const Locus locus = chapterEightLocus({}, &Chapter8Parameters::wv, 1.0, 60.0);
  ASSERT_EQ(locus.rhp_crossings.size(), 1u);
  EXPECT_NEAR(locus.rhp_crossings[0], reference, 1e-12 * reference);
}

TEST(ParameterLocus, IssueExampleCrossingIsTheSameWhateverTheRange) {
  // vmc locus --param zv --ks 150 --wn 80 --zn 0.3 --mr 12 --wv 35: exact 0.0381096815..., where a
  // bisection on the unpolished poles gave 0.0381096867 and a different value for another range.
  Chapter8Parameters c;
  c.ks = 150, c.wn = 80, c.zn = 0.3, c.mr = 12, c.wv = 35;
  const double first = exactCrossing(c, &Chapter8Parameters::zv, 0.01, 0.1);
  const double second = exactCrossing(c, &Chapter8Parameters::zv, 0.5, 1.0);  // the other crossing, near 0.699
  EXPECT_NEAR(first, 0.0381096815, 1e-10);
  for (const auto& [from, to, count] : {std::tuple{0.01, 1.5, 2u}, std::tuple{0.001, 3.0, 2u}, std::tuple{0.02, 0.05, 1u}}) {
    const Locus locus = chapterEightLocus(c, &Chapter8Parameters::zv, from, to);
    ASSERT_EQ(locus.rhp_crossings.size(), count) << from << ".." << to;
    EXPECT_NEAR(locus.rhp_crossings[0], first, 1e-12 * first) << from << ".." << to;
    if (count == 2) {
      EXPECT_NEAR(locus.rhp_crossings[1], second, 1e-12 * second) << from << ".." << to;
    }
  }
}

TEST(ParameterLocus, RejectsAnEmptyRange) {
  LocusOptions o;
  o.from = 5.0;
  o.to = 5.0;
  EXPECT_THROW(computeLocus([](double) { return std::vector<Complex>{}; }, o), std::invalid_argument);
}

}  // namespace
}  // namespace vmc
