// The SEA-equivalent quantities: -3 dB bandwidth against closed forms and the defining equation,
// w_n and zeta_n recovered from a physical SEA built from them.

#include <cmath>

#include <gtest/gtest.h>

#include "lti/state_space_to_tf.hpp"
#include "models/actuators/actuator_bandwidth.hpp"

namespace vmc {
namespace {

TEST(ForceBandwidth, FirstOrderSourceIsItsCorner) {
  EXPECT_NEAR(forceBandwidthRadS(bandlimitedTorqueSource(37.0).G), 37.0, 1e-9);
}

TEST(ForceBandwidth, IdealSourceNeverRollsOff) { EXPECT_TRUE(std::isinf(forceBandwidthRadS(idealTorqueSource().G))); }

TEST(ForceBandwidth, SeaMagnitudeIsMinus3dBThereAndBelowBeyond) {
  for (double zn : {0.3, 0.7071, 2.0}) {
    const ActuatorModel sea = seaNormalized(10.0, 30.0, zn);
    const double wb = forceBandwidthRadS(sea.G);
    EXPECT_NEAR(std::abs(sea.G.atFrequency(wb)), std::sqrt(0.5), 1e-9) << zn;
    for (double f : {1.01, 2.0, 10.0}) EXPECT_LT(std::abs(sea.G.atFrequency(f * wb)), std::sqrt(0.5)) << zn;
    // the closed form of |G|^2 = 1/2 for eq 6.2: x = w^2 solves x^2 - 2 w_n^2 (1 + 2 zeta^2) x - w_n^4 = 0
    const double a = 30.0 * 30.0 * (1.0 + 2.0 * zn * zn);
    EXPECT_NEAR(wb, std::sqrt(a + std::sqrt(a * a + std::pow(30.0, 4))), 1e-9 * wb) << zn;
  }
}

TEST(SeaEquivalent, PhysicalSeaGivesBackItsNormalizedParameters) {
  const SeaPhysicalParameters p = seaPhysicalFromNormalized(250.0, 80.0, 0.4, 0.3);
  const SeaEquivalent e = seaEquivalent(seaPhysical(p));
  ASSERT_TRUE(e.second_order);
  EXPECT_NEAR(e.wn_rad_s, 80.0, 1e-9);
  EXPECT_NEAR(e.zn, 0.4, 1e-12);
  EXPECT_NEAR(e.ks_n_per_m, 250.0, 1e-9);
  EXPECT_NEAR(e.force_bandwidth_hz * 2.0 * M_PI, e.force_bandwidth_rad_s, 1e-12);
}

TEST(StateSpaceToTf, RecoversTheRealisedTransferFunction) {
  const TransferFunction tf({3.0, -1.0, 2.0, 0.5}, {6.0, 11.0, 6.0, 1.0});  // (0.5 s^3 + 2 s^2 - s + 3) / ((s+1)(s+2)(s+3))
  const TransferFunction back = transferFunctionOf(StateSpace::fromTransferFunction(tf));
  for (int k = 0; k <= 3; ++k) {
    EXPECT_NEAR(back.num()[k], tf.num()[k], 1e-12) << k;
    EXPECT_NEAR(back.den()[k], tf.den()[k], 1e-12) << k;
  }
}

TEST(StateSpaceToTf, MatchesTheStateSpaceAtEveryPoint) {
  StateSpace s{Eigen::MatrixXd(3, 3), Eigen::MatrixXd(3, 1), Eigen::MatrixXd(1, 3), Eigen::MatrixXd(1, 1)};
  s.A << -1.0, 2.0, 0.5, -3.0, -0.2, 1.0, 0.3, 0.0, -4.0;
  s.B << 1.0, -2.0, 0.5;
  s.C << 0.7, 0.1, -1.3;
  s.D << 0.25;
  const TransferFunction tf = transferFunctionOf(s);
  for (const Complex z : {Complex(0.0, 1.0), Complex(-0.5, 3.0), Complex(2.0, -7.0)})
    EXPECT_NEAR(std::abs(tf(z) - s.evaluate(z)(0, 0)), 0.0, 1e-12);
}

}  // namespace
}  // namespace vmc
