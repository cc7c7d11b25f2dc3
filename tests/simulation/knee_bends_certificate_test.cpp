// The linear certificate against the nonlinear robot (issue 12 part 3): the limit finder against a
// Routh-Hurwitz closed form, the growth-rate fit on known signals, and short nonlinear runs either
// side of the predicted crossing.

#include <cmath>

#include <gtest/gtest.h>

#include "analysis/realisability/parameter_limits.hpp"
#include "simulation/validation/knee_bends_certificate.hpp"

namespace vmc {
namespace {

/// A mass M on a normalized SEA (k_s, w_n, zeta_n) under VM = k + b s.
LinearVmcProblem seaMass(double m, double ks, double wn, double zn, double k, double b) {
  LinearVmcProblem p;
  p.robot = {Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  p.virtual_model = {Eigen::MatrixXd::Constant(1, 1, k), Eigen::MatrixXd::Constant(1, 1, b)};
  p.actuators = {seaNormalized(ks, wn, zn)};
  return p;
}

TEST(ParameterLimits, RhpCrossingMatchesRouthHurwitz) {
  // CL' characteristic polynomial: M s^2 den + (2 zn wn s + wn^2)(k + b s) + ks s^2, i.e.
  // a4 = M, a3 = 2 zn wn M, a2 = M wn^2 + 2 zn wn b + ks, a1 = 2 zn wn k + wn^2 b, a0 = wn^2 k.
  // Quartic Routh-Hurwitz: stable iff a3 a2 a1 > a4 a1^2 + a3^2 a0, a quadratic in k at equality.
  const double m = 9.0, ks = 10000.0, wn = 125.0, zn = 0.7, b = 150.0;
  const double a4 = m, a3 = 2 * zn * wn * m, a2 = m * wn * wn + 2 * zn * wn * b + ks;
  const double c1 = 2 * zn * wn, c0 = wn * wn * b;  // a1 = c1 k + c0
  // a3 a2 (c1 k + c0) - a4 (c1 k + c0)^2 - a3^2 wn^2 k = 0  ->  A k^2 + B k + C = 0
  const double A = -a4 * c1 * c1, B = a3 * a2 * c1 - 2 * a4 * c1 * c0 - a3 * a3 * wn * wn, C = a3 * a2 * c0 - a4 * c0 * c0;
  const double k_cross = (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
  ASSERT_GT(k_cross, 0.0);
  const ParameterLimits limits =
      parameterLimits([&](double k) { return seaMass(m, ks, wn, zn, k, b); }, 100.0, 1e6);
  EXPECT_NEAR(limits.rhp_crossing / k_cross, 1.0, 1e-9);
  // At the crossing s = j w with w^2 = a1 / a3.
  EXPECT_NEAR(limits.crossing_w_rad_s, std::sqrt((c1 * k_cross + c0) / a3), 1e-4 * limits.crossing_w_rad_s);
  // Both certificates are sufficient conditions for stability: they give up first.
  EXPECT_LE(limits.small_gain_limit, limits.rhp_crossing);
  EXPECT_LE(limits.passivity_limit, limits.rhp_crossing);
  EXPECT_LT(largestPoleRealPart(seaMass(m, ks, wn, zn, 0.99 * k_cross, b)), 0.0);
  EXPECT_GT(largestPoleRealPart(seaMass(m, ks, wn, zn, 1.01 * k_cross, b)), 0.0);
}

TEST(ParameterLimits, LowerLimitOfTheDampingIsWhereStabilityBegins) {
  // Stiff enough that too little damping destabilises CL': the limit is scanned down from `to`.
  const auto family = [](double b) { return seaMass(9.0, 10000.0, 125.0, 0.7, 45000.0, b); };
  ASSERT_GT(largestPoleRealPart(family(0.1)), 0.0);
  const ParameterLimits limits = parameterLimits(family, 0.1, 1e5, 120, LimitSense::kLower);
  ASSERT_TRUE(std::isfinite(limits.rhp_crossing));
  EXPECT_GT(largestPoleRealPart(family(0.999 * limits.rhp_crossing)), 0.0);
  EXPECT_LT(largestPoleRealPart(family(1.001 * limits.rhp_crossing)), 0.0);
  // The certificates need more damping than stability does.
  EXPECT_GE(limits.small_gain_limit, limits.rhp_crossing);
  EXPECT_GE(limits.passivity_limit, limits.rhp_crossing);
}

TEST(ParameterLimits, NoCrossingIsNaN) {
  // An ideal actuator: CL' = CL is stable for every positive stiffness.
  const ParameterLimits limits = parameterLimits(
      [](double k) {
        LinearVmcProblem p = seaMass(1.0, 1.0, 1.0, 1.0, k, 1.0);
        p.actuators = {idealTorqueSource()};
        return p;
      },
      1.0, 1e4, 20);
  EXPECT_TRUE(std::isnan(limits.rhp_crossing));
  EXPECT_TRUE(std::isnan(limits.passivity_limit));
}

TEST(GrowthFit, RecoversTheExponentOfAnOscillation) {
  for (double sigma : {-6.0, -0.5, 0.0, 0.7, 4.0}) {
    std::vector<double> t, y;
    for (int i = 0; i <= 2000; ++i) {
      t.push_back(i * 1e-3);
      y.push_back(0.45 + 1e-4 * std::exp(sigma * t.back()) * std::sin(90.0 * t.back() + 0.3));
    }
    int used = 0;
    const double fitted = fitGrowthRate(t, y, 0.1, 0.14, 1e-12, 1.0, &used);
    EXPECT_NEAR(fitted, sigma, 0.15) << sigma;
    EXPECT_GE(used, 10);
  }
  // Windows beyond the cap are left out: the fit sees only the growth before it.
  std::vector<double> t, y;
  for (int i = 0; i <= 2000; ++i) t.push_back(i * 1e-3), y.push_back(1e-4 * std::exp(3.0 * t.back()) * std::sin(90.0 * t.back()));
  int used = 0;
  EXPECT_NEAR(fitGrowthRate(t, y, 0.0, 0.14, 1e-12, 1e-3, &used), 3.0, 0.15);
  EXPECT_LT(used, 14);
}

TEST(KneeBendsCertificate, LinearModelAndShortRunsEitherSideOfTheCrossing) {
  const std::map<std::string, double> rigid = {{"ground_stiffness", 2.0e6}};
  const KneeBendsLinearModel linear = kneeBendsLinearModel(rigid);
  // The body over both legs: most of the 10 kg robot moves with the hip.
  EXPECT_GT(linear.linearization.mass(0, 0), 8.0);
  EXPECT_LT(linear.linearization.mass(0, 0), 10.0);
  EXPECT_GT(linear.reflection_rad2_per_m2, 10.0);
  const ParameterLimits limits =
      parameterLimits([&](double k) { return linear.problem(k, linear.b_z_n_s_per_m); }, 10.0, 1e6, 60);
  ASSERT_TRUE(std::isfinite(limits.rhp_crossing));
  EXPECT_GT(limits.rhp_crossing, linear.k_z_n_per_m);  // the scenario's own gains are stable

  GrowthOptions o;
  o.t_end_s = 0.8;
  o.window_s = 2.0 * 2.0 * M_PI / limits.crossing_w_rad_s;
  const GrowthMeasurement below = measureGrowth(rigid, "k_z", 0.6 * limits.rhp_crossing, o);
  const GrowthMeasurement above = measureGrowth(rigid, "k_z", 1.5 * limits.rhp_crossing, o);
  EXPECT_TRUE(below.complete) << below.failure;
  EXPECT_FALSE(below.unstable()) << below.growth_rate_1_s;
  EXPECT_TRUE(above.unstable()) << above.growth_rate_1_s;

  // The whole simulation model linearised about the settled state agrees on the side of the crossing.
  const SettledState settled = settledState(rigid, "k_z", 0.6 * limits.rhp_crossing, 1.0);
  EXPECT_LT(fullModelGrowthRate(rigid, "k_z", 0.6 * limits.rhp_crossing, settled), 0.0);
  EXPECT_GT(fullModelGrowthRate(rigid, "k_z", 1.5 * limits.rhp_crossing, settled), 0.0);
}

}  // namespace
}  // namespace vmc
