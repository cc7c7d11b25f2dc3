// Passivity of the port admittance Y = s CL' (corrected 7.7 / 7.9) on systems with known answers.

#include <gtest/gtest.h>

#include "lti/frequency_response.hpp"
#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/passivity.hpp"
#include "models/linear/chapter8.hpp"
#include "tests/realisability/test_problems.hpp"

namespace vmc {
namespace {

/// For the chapter-8 point mass, Re Y(jw) has the sign of Im VM'(jw) =
///   w [ w_n^4 b_v + w^2 (w_n^2 b_v (4 zeta_n^2 - 1) + 2 zeta_n w_n (k_s - k_v)) ] / |den|^2,
/// so passivity is lost above w* = sqrt(w_n^4 b_v / -c2) exactly when c2 < 0.
double passivityEdge(const Chapter8Parameters& c) {
  const double bv = 2.0 * c.zv * c.wv * c.mr, kv = c.mr * c.wv * c.wv;
  const double c2 = c.wn * c.wn * bv * (4.0 * c.zn * c.zn - 1.0) + 2.0 * c.zn * c.wn * (c.ks - kv);
  return c2 < 0.0 ? std::sqrt(std::pow(c.wn, 4) * bv / -c2) : HUGE_VAL;
}

TEST(Passivity, MassSpringDamperWithIdealActuatorIsPassive) {
  LinearVmcProblem p = chapter8Problem({});
  p.actuators = {idealTorqueSource()};
  const PassivityResult r = passivityTest(p, HUGE_VAL);
  EXPECT_TRUE(r.pass);
  EXPECT_TRUE(r.fail_bands.empty());
  EXPECT_GE(r.min_eig, -1e-12);
}

TEST(Passivity, ChapterEightLosesPassivityAboveTheClosedFormEdge) {
  Chapter8Parameters c;
  c.wv = 31.0;
  const double edge = passivityEdge(c);
  ASSERT_TRUE(std::isfinite(edge));
  const PassivityResult r = passivityTest(chapter8Problem(c), HUGE_VAL);
  EXPECT_FALSE(r.pass);
  ASSERT_EQ(r.fail_bands.size(), 1u);
  EXPECT_NEAR(r.fail_bands[0].first, edge, 1e-8 * edge);
  EXPECT_TRUE(std::isinf(r.fail_bands[0].second));  // open-ended: active up to w -> infinity
  EXPECT_LT(r.min_eig, 0.0);
  // Below the edge the environment's roll-off makes it passive again (7.9).
  EXPECT_TRUE(passivityTest(chapter8Problem(c), 0.9 * edge).pass);
  EXPECT_FALSE(passivityTest(chapter8Problem(c), 1.1 * edge).pass);
}

TEST(Passivity, ChapterEightBoundaryInVirtualBandwidth) {
  // c2 = 0 is a quadratic in w_v; with the defaults its positive root is w_v* ~ 30.03 rad/s.
  const Chapter8Parameters c;
  const double a = -2.0 * c.zn * c.wn * c.mr;  // coefficient of w_v^2 (after dividing by w_n)
  const double b = c.wn * c.wn * 2.0 * c.zv * c.mr * (4.0 * c.zn * c.zn - 1.0);
  const double k = 2.0 * c.zn * c.wn * c.ks;
  const double boundary = (-b - std::sqrt(b * b - 4.0 * a * k)) / (2.0 * a);
  EXPECT_NEAR(boundary, 30.03, 0.01);
  Chapter8Parameters below = c, above = c;
  below.wv = boundary * (1.0 - 1e-4);
  above.wv = boundary * (1.0 + 1e-4);
  EXPECT_TRUE(passivityTest(chapter8Problem(below), HUGE_VAL).pass);
  EXPECT_FALSE(passivityTest(chapter8Problem(above), HUGE_VAL).pass);
}

/// Robot: unit mass. VM = 1 + s. Actuator: G = 1 and an output impedance with a sharp resonance,
/// Z = a s H(s), H = 2 zeta w0 s / (s^2 + 2 zeta w0 s + w0^2), so that Re[VM'/(jw)] = 1 - a Re H(jw)
/// is negative only where Re H > 1/a: for a = 2 the band w0 (sqrt(1 + zeta^2) -+ zeta).
LinearVmcProblem narrowActiveBand(double zeta, double w0) {
  LinearVmcProblem p;
  p.robot = {Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  p.virtual_model = {Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1)};
  const Polynomial den{w0 * w0, 2.0 * zeta * w0, 1.0};
  p.actuators = {{"resonant", TransferFunction(Polynomial{1.0}, Polynomial{1.0}),
                  TransferFunction(Polynomial{0.0, 0.0, 2.0 * 2.0 * zeta * w0}, den)}};
  return p;
}

TEST(Passivity, NarrowResonanceACoarseGridWouldMiss) {
  const double zeta = 1e-4, w0 = 10.0;
  const LinearVmcProblem p = narrowActiveBand(zeta, w0);
  const PassivityResult r = passivityTest(p, HUGE_VAL);
  ASSERT_EQ(r.fail_bands.size(), 1u);
  const double lo = w0 * (std::sqrt(1.0 + zeta * zeta) - zeta), hi = w0 * (std::sqrt(1.0 + zeta * zeta) + zeta);
  EXPECT_NEAR(r.fail_bands[0].first, lo, 1e-9 * w0);
  EXPECT_NEAR(r.fail_bands[0].second, hi, 1e-9 * w0);
  EXPECT_FALSE(r.pass);
  // The same test on a 1000-point log grid from 1e-2 to 1e4 rad/s sees nothing wrong.
  double coarse_min = HUGE_VAL;
  for (double w : logspace(1e-2, 1e4, 1000)) coarse_min = std::min(coarse_min, hermitianPartMinEigenvalue(p, w));
  EXPECT_GT(coarse_min, 0.0);
}

TEST(Passivity, MimoPassiveAndNonPassive) {
  // Two decoupled chapter-8 axes: one at w_v = 5 (passive), one at w_v = 31 (not): the MIMO
  // port fails exactly where the second axis does.
  Chapter8Parameters slow, fast;
  fast.wv = 31.0;
  const LinearVmcProblem a = chapter8Problem(slow);
  LinearVmcProblem p = testing::decoupledChapterEightAxes(slow, fast);
  const PassivityResult r = passivityTest(p, HUGE_VAL);
  ASSERT_EQ(r.fail_bands.size(), 1u);
  EXPECT_NEAR(r.fail_bands[0].first, passivityEdge(fast), 1e-8 * passivityEdge(fast));
  EXPECT_TRUE(std::isinf(r.fail_bands[0].second));
  p.virtual_model = {a.virtual_model.stiffness(0, 0) * Eigen::MatrixXd::Identity(2, 2),
                     a.virtual_model.damping(0, 0) * Eigen::MatrixXd::Identity(2, 2)};
  p.actuators = {a.actuators[0], a.actuators[0]};
  EXPECT_TRUE(passivityTest(p, HUGE_VAL).pass);
}

TEST(Passivity, VirtualSpringStifferThanThePhysicalSpringIsNotPassive) {
  // Vallery et al.: with cascaded SEA force control and no damping, a virtual stiffness above k_s
  // cannot be rendered passively; at or below k_s it can (c2 = 2 zeta_n w_n (k_s - k_v) here).
  Chapter8Parameters c;
  c.zv = 0.0;
  c.wv = std::sqrt(1.2 * c.ks / c.mr);  // k_v = 1.2 k_s
  EXPECT_FALSE(passivityTest(chapter8Problem(c), HUGE_VAL).pass);
  c.wv = std::sqrt(0.8 * c.ks / c.mr);
  const PassivityResult soft = passivityTest(chapter8Problem(c), HUGE_VAL);
  EXPECT_TRUE(soft.fail_bands.empty());
}

}  // namespace
}  // namespace vmc

namespace vmc {
namespace {

double marginAt(double wv) {
  Chapter8Parameters c;
  c.wv = wv;
  return passivityMargin(chapter8Problem(c));
}

TEST(PassivityMargin, SignAgreesWithTheTestAndItCrossesZeroAtTheBoundary) {
  for (double wv : {2.0, 5.0, 10.0, 25.0, 29.0, 31.0, 35.0}) {
    Chapter8Parameters c;
    c.wv = wv;
    const PassivityResult r = passivityTest(chapter8Problem(c), HUGE_VAL);
    EXPECT_EQ(marginAt(wv) >= 0.0, r.fail_bands.empty()) << "wv = " << wv << " margin " << marginAt(wv);
  }
  // The boundary of the closed form (positive root of w_v^2 - 30 w_v - 1 = 0 with the defaults,
  // exactly: c2 = 0) is where the margin crosses zero, continuously.
  const Chapter8Parameters c;
  const double a = -2.0 * c.zn * c.wn * c.mr, b = c.wn * c.wn * 2.0 * c.zv * c.mr * (4.0 * c.zn * c.zn - 1.0);
  const double k = 2.0 * c.zn * c.wn * c.ks;
  const double boundary = (-b - std::sqrt(b * b - 4.0 * a * k)) / (2.0 * a);
  EXPECT_NEAR(bisectSignChange(marginAt, 20.0, 40.0), boundary, 1e-9 * boundary);
  EXPECT_LT(std::abs(marginAt(boundary * (1 + 1e-6))), 1e-4);
  EXPECT_LT(std::abs(marginAt(boundary * (1 - 1e-6))), 1e-4);
}

TEST(PassivityMargin, DetectsTheNarrowMidFrequencyBand) {
  EXPECT_LT(passivityMargin(narrowActiveBand(1e-4, 10.0)), 0.0);
  LinearVmcProblem ideal = chapter8Problem({});
  ideal.actuators = {idealTorqueSource()};
  EXPECT_GT(passivityMargin(ideal), 0.0);
}

}  // namespace
}  // namespace vmc
