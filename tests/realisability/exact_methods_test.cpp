// The exact (grid-free) small-gain and passivity methods against closed forms and against the
// grid method on random problems, including narrow resonances and several joints.

#include <random>

#include <gtest/gtest.h>

#include "lti/frequency_response.hpp"
#include "analysis/realisability/frequency_search.hpp"
#include "analysis/realisability/passivity.hpp"
#include "analysis/realisability/prepared_problem.hpp"
#include "analysis/realisability/realisability_report.hpp"
#include "analysis/realisability/small_gain.hpp"
#include "models/linear/chapter8.hpp"
#include "tests/realisability/test_problems.hpp"

namespace vmc {
namespace {

/// The grid method: max of sigma_max(T) sigma_max(E) through the matrix route on a dense log grid
/// plus the pole-seeded points, every local maximum polished (frequency_search.hpp).
Extremum gridPeak(const LinearVmcProblem& p, int points) {
  const PreparedProblem pp(p);
  std::vector<double> grid = logspace(pp.searchRange().lo_rad_s, pp.searchRange().hi_rad_s, points);
  const std::vector<double> seeded = pp.searchGrid();
  grid.insert(grid.end(), seeded.begin(), seeded.end());
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  return maximize([&p](double w) { return loopGain(p, w) / inverseErrorGain(p, w); }, grid);
}

Chapter8Parameters randomChapterEight(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Chapter8Parameters c;
  c.ks = 10.0 * std::pow(10.0, u(rng)), c.wn = 30.0 * std::pow(10.0, 0.5 * u(rng));
  c.zn = 0.2 + 0.3 * (u(rng) + 1.0), c.mr = 10.0 * std::pow(10.0, u(rng));
  c.zv = std::pow(10.0, -3.0 + 1.5 * (u(rng) + 1.0)), c.wv = 15.0 * std::pow(10.0, 0.5 * u(rng));  // zv from 1e-3
  return c;
}

TEST(ExactSmallGain, OneJointMatchesTheGridMethodOnRandomProblems) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const Chapter8Parameters c = randomChapterEight(rng);
    LinearVmcProblem p = chapter8Problem(c);
    if (trial % 3 == 1) p.actuators = {bandlimitedTorqueSource(c.wn)};
    if (trial % 3 == 2) p.actuators = {seaPhysical({0.5, c.ks, 0.05 * c.ks, 3.0, 0.02})};
    const SmallGainResult exact = smallGainTest(p);
    ASSERT_EQ(exact.method, "rational");
    const Extremum grid = gridPeak(p, 20000);
    // The exact supremum is never below what any grid sees, and a fine polished grid finds it.
    EXPECT_GE(1.0 / exact.margin, grid.value * (1.0 - 1e-12)) << "trial " << trial;
    EXPECT_NEAR(1.0 / exact.margin, grid.value, 1e-8 * grid.value) << "trial " << trial;
    EXPECT_NEAR(exact.worst_w_rad_s, grid.w_rad_s, 1e-4 * grid.w_rad_s) << "trial " << trial;
  }
}

TEST(ExactSmallGain, NarrowResonancePeakIsExactWithoutAGrid) {
  // zeta_v = 1e-6: |T| peaks at ~1/(2 zeta_v) within 1e-5 rad/s of w_v. The stationary point of
  // |T E|^2 is a root of one polynomial; its value is the pointwise maximum there.
  Chapter8Parameters c;
  c.zv = 1e-6;
  const LinearVmcProblem p = chapter8Problem(c);
  const SmallGainResult r = smallGainTest(p);
  const double w = r.worst_w_rad_s;
  const double at = loopGain(p, w) / inverseErrorGain(p, w);
  EXPECT_NEAR(1.0 / r.margin, at, 1e-9 * at);
  for (double dw : {-1e-9, 1e-9, -1e-7, 1e-7})  // a maximum: its neighbours are lower
    EXPECT_LE(loopGain(p, w * (1 + dw)) / inverseErrorGain(p, w * (1 + dw)), at * (1 + 1e-12));
  EXPECT_NEAR(w, c.wv, 1e-4 * c.wv);
}

TEST(ExactSmallGain, UndampedDesiredLoopIsMarginalAndTheCertificateDoesNotApply) {
  // zeta_v = 0 (issue 9 case 14): T has poles at +-j w_v; the product is infinite there.
  Chapter8Parameters c;
  c.zv = 0.0;
  const LinearVmcProblem p = chapter8Problem(c);
  const SmallGainResult r = smallGainTest(p);
  EXPECT_FALSE(r.t_stable);
  EXPECT_FALSE(r.applicable);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.margin, 0.0);
  EXPECT_NEAR(r.worst_w_rad_s, c.wv, 1e-12 * c.wv);
  // Everything else is still reported: passivity, spreads and poles.
  const RealisabilityReport report = analyzeRealisability(p, 10.0, HUGE_VAL);
  EXPECT_FALSE(report.small_gain.applicable);
  EXPECT_EQ(report.passivity.fail_bands.empty(), report.passivity_index >= 0.0);
  EXPECT_EQ(report.cl_poles.size(), 2u);
  // Continuity: the margin tends to 0 as zeta_v does.
  c.zv = 1e-6;
  EXPECT_LT(smallGainTest(chapter8Problem(c)).margin, 1e-4);
}

TEST(ExactSmallGain, MimoDecoupledAxesEqualTheWorstAxis) {
  // Two decoupled chapter-8 axes: sigma_max(T) sigma_max(E) at each w is max_i |T_i| * max_i |E_i|,
  // never below the worst single axis and never above the product of the two axes' norms.
  Chapter8Parameters slow, fast;
  fast.wv = 20.0;
  const LinearVmcProblem p = testing::decoupledChapterEightAxes(slow, fast), b = chapter8Problem(fast);
  const SmallGainResult r = smallGainTest(p);
  const Extremum grid = gridPeak(p, 20000);
  EXPECT_NEAR(1.0 / r.margin, grid.value, 1e-7 * grid.value);
  EXPECT_LE(r.margin, smallGainTest(b).margin * (1 + 1e-9));
}

TEST(ExactSmallGain, MimoMatchesTheGridMethodOnRandomProblems) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    const LinearVmcProblem p = testing::randomMimoProblem(seed % 2 == 0 ? 2 : 3, seed);
    const SmallGainResult exact = smallGainTest(p);
    const Extremum grid = gridPeak(p, 20000);
    EXPECT_GE(1.0 / exact.margin, grid.value * (1.0 - 1e-9)) << "seed " << seed << " method " << exact.method;
    EXPECT_NEAR(1.0 / exact.margin, grid.value, 1e-6 * grid.value) << "seed " << seed << " method " << exact.method;
  }
}

/// A point mass under a virtual spring with negative damping b_v < 0 on an ideal actuator:
/// Re Y(jw) = b_v w^2 / |k_v - m w^2 + j b_v w|^2 < 0 at every w > 0: active from w -> 0 to infinity.
LinearVmcProblem negativeDamping(int joints) {
  LinearVmcProblem p;
  p.robot = {2.0 * Eigen::MatrixXd::Identity(joints, joints), Eigen::MatrixXd::Zero(joints, joints),
             Eigen::MatrixXd::Zero(joints, joints)};
  p.virtual_model = {100.0 * Eigen::MatrixXd::Identity(joints, joints), Eigen::MatrixXd::Identity(joints, joints)};
  p.virtual_model.damping(0, 0) = -1.0;
  for (int i = 0; i < joints; ++i) p.actuators.push_back(idealTorqueSource());
  return p;
}

TEST(ExactPassivity, ABandReachingZeroIsReportedFromZero) {
  for (int joints : {1, 2}) {
    const PassivityResult r = passivityTest(negativeDamping(joints), HUGE_VAL);
    ASSERT_EQ(r.fail_bands.size(), 1u) << joints << " joints";
    EXPECT_EQ(r.fail_bands[0].first, 0.0) << joints << " joints";
    EXPECT_TRUE(std::isinf(r.fail_bands[0].second)) << joints << " joints";
    EXPECT_FALSE(r.pass);
    EXPECT_LT(passivityIndex(PreparedProblem(negativeDamping(joints))), 0.0);
  }
}

TEST(ExactPassivity, MimoHamiltonianEdgesMatchTheGridMethod) {
  // Random 2- and 3-joint problems, with the virtual stiffness raised until some are active:
  // every band edge of the Hamiltonian test against a bisected dense-grid sign change.
  int with_bands = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    LinearVmcProblem p = testing::randomMimoProblem(seed % 2 == 0 ? 2 : 3, seed);
    p.virtual_model.stiffness *= 1.0 + 0.5 * (seed % 4);
    const PassivityResult exact = passivityTest(p, HUGE_VAL);
    const PreparedProblem pp(p);
    std::vector<double> grid = logspace(pp.searchRange().lo_rad_s, pp.searchRange().hi_rad_s, 20000);
    const auto f = [&p](double w) { return normalizedHermitianMinEigenvalue(p, w); };
    // The edges are where lambda_min crosses 0 (a threshold of -tolerance would move an edge where
    // lambda_min rolls off slowly).
    std::vector<std::pair<double, double>> reference = bandsBelow(f, grid, 0.0);
    ASSERT_EQ(exact.fail_bands.size(), reference.size()) << "seed " << seed;
    for (size_t i = 0; i < reference.size(); ++i) {
      if (reference[i].first > grid.front()) {
        EXPECT_NEAR(exact.fail_bands[i].first, reference[i].first, 1e-9 * reference[i].first);
      }
      if (reference[i].second < grid.back()) {
        EXPECT_NEAR(exact.fail_bands[i].second, reference[i].second, 1e-9 * reference[i].second);
      } else {
        EXPECT_TRUE(std::isinf(exact.fail_bands[i].second));
      }
    }
    with_bands += !reference.empty();
    EXPECT_EQ(passivityIndex(pp) >= 0.0, exact.fail_bands.empty()) << "seed " << seed;
  }
  EXPECT_GT(with_bands, 2);  // the comparison saw active bands, not only passive problems
}

TEST(ExactPassivity, OneJointMinimumEigenvalueIsTheTrueMinimum) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    Chapter8Parameters c = randomChapterEight(rng);
    c.wv *= 2.0;  // some active
    const LinearVmcProblem p = chapter8Problem(c);
    const PassivityResult r = passivityTest(p, HUGE_VAL);
    const PreparedProblem pp(p);
    const Extremum grid = minimize([&p](double w) { return hermitianPartMinEigenvalue(p, w); },
                                   logspace(pp.searchRange().lo_rad_s, pp.searchRange().hi_rad_s, 20000));
    EXPECT_LE(r.min_eig, grid.value + 1e-12 * std::abs(grid.value)) << "trial " << trial;
    if (grid.value < 0.0) {
      EXPECT_NEAR(r.min_eig, grid.value, 1e-8 * std::abs(grid.value)) << "trial " << trial;
    }
  }
}

TEST(PassivityMarginThroughInstability, StaysContinuousWhenARealPoleCrosses) {
  // A destabilising robot spring k = -50 N/m under a virtual spring k_v: CL' = 1/(m s^2 + b_v s + k + k_v)
  // is frequency-passive for every k_v (Re Y = b_v w^2/|.|^2 >= 0) and loses stability at k_v = 50,
  // where a real pole crosses s = 0. The margin must cross 0 there, continuously.
  const auto margin = [](double kv) {
    LinearVmcProblem p;
    p.robot = {Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Constant(1, 1, -50.0)};
    p.virtual_model = {Eigen::MatrixXd::Constant(1, 1, kv), Eigen::MatrixXd::Constant(1, 1, 4.0)};
    p.actuators = {idealTorqueSource()};
    return passivityMargin(p);
  };
  EXPECT_GT(margin(60.0), 0.0);
  EXPECT_LT(margin(40.0), 0.0);
  EXPECT_LT(std::abs(margin(50.0 * (1 + 1e-7))), 1e-6);
  EXPECT_LT(std::abs(margin(50.0 * (1 - 1e-7))), 1e-6);
}

TEST(PassivityMarginThroughInstability, ChapterEightIsContinuousAcrossTheStabilityLimit) {
  // Above w_v ~ 39.7589 a complex pair of CL' crosses the axis; the margin has no jump there.
  const auto margin = [](double wv) {
    Chapter8Parameters c;
    c.wv = wv;
    return passivityMargin(chapter8Problem(c));
  };
  for (double wv : {39.0, 39.75, 39.77, 41.0}) EXPECT_LT(margin(wv), 0.0);  // not passive above 30.03
  EXPECT_NEAR(margin(39.7589 * (1 + 1e-6)), margin(39.7589 * (1 - 1e-6)), 1e-4);
}

TEST(PassivityIndex, ContinuousAndOfTheTestsSignForSeveralJoints) {
  // Steps of 1 % in the virtual stiffness through the loss of passivity: the index changes sign
  // with the exact test, and no step jumps (each change within 10x the median change).
  const LinearVmcProblem base = testing::randomMimoProblem(2, 21);
  std::vector<double> values;
  bool passive_seen = false, active_seen = false;
  for (double scale = 0.5; scale <= 3.0; scale *= 1.01) {
    LinearVmcProblem p = base;
    p.virtual_model.stiffness *= scale;
    const PreparedProblem pp(p);
    const double index = passivityIndex(pp);
    const bool passive = passivityTest(pp, HUGE_VAL).fail_bands.empty();
    EXPECT_EQ(index >= 0.0, passive) << "scale " << scale;
    (passive ? passive_seen : active_seen) = true;
    values.push_back(index);
  }
  EXPECT_TRUE(passive_seen && active_seen);
  std::vector<double> steps;
  for (size_t i = 1; i < values.size(); ++i) steps.push_back(std::abs(values[i] - values[i - 1]));
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (size_t i = 0; i < steps.size(); ++i) EXPECT_LE(steps[i], 10.0 * median + 1e-12) << "step " << i;
}

}  // namespace
}  // namespace vmc
