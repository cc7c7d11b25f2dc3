// Torques, admissibility and conditioning of section 2.4, and the components of 2.5 / chapter 5.

#include <gtest/gtest.h>

#include "virtual_models/components.hpp"
#include "virtual_models/saturation.hpp"
#include "virtual_models/serial_chain.hpp"

namespace vmc {
namespace {

TEST(SerialChain, TorquesAreTheEnergyBalanceOfVirtualWork) {
  // tau^T dTheta = F^T dX (the derivation of 2.5): check with a random J, rotation and force.
  SerialChain c;
  c.J = Eigen::MatrixXd::Random(3, 4);
  const double a = 0.7;
  c.R_OA = Eigen::Matrix3d::Identity();
  c.R_OA.topLeftCorner(2, 2) << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  const Eigen::Vector3d f_o(1.0, -2.0, 0.5);
  const Eigen::Vector4d dtheta(0.1, -0.3, 0.2, 0.05);
  const Eigen::Vector3d dx_o = c.jacobianInO() * dtheta;
  EXPECT_NEAR(jointTorques(c, f_o).dot(dtheta), f_o.dot(dx_o), 1e-12);
}

TEST(SerialChain, InadmissibleForceReportsTheLostPart) {
  Eigen::MatrixXd j(3, 2);  // two joints: only the x-z plane of forces with theta fixed... rank 2 in R^3
  j << 1.0, 0.0, 0.0, 1.0, 0.0, 0.0;
  const Admissibility ok = admissibility(j, Eigen::Vector3d(2.0, -1.0, 0.0));
  EXPECT_TRUE(ok.admissible);
  const Admissibility bad = admissibility(j, Eigen::Vector3d(0.0, 3.0, 4.0));
  EXPECT_FALSE(bad.admissible);
  EXPECT_NEAR(bad.lost_fraction, 0.8, 1e-12);
  EXPECT_LT((bad.lost - Eigen::Vector3d(0, 0, 4)).norm(), 1e-12);
}

TEST(SerialChain, ConditioningFlagsRankLoss) {
  Eigen::Matrix2d regular, singular;
  regular << 2.0, 0.0, 0.0, 0.5;
  singular << 1.0, 2.0, 2.0, 4.0;
  EXPECT_FALSE(conditioning(regular).singular);
  EXPECT_NEAR(conditioning(regular).sigma_min, 0.5, 1e-14);
  EXPECT_TRUE(conditioning(singular).singular);
  EXPECT_EQ(conditioning(singular).rank, 1);
}

TEST(Components, SpringDamperForceEnergyAndDissipation) {
  const Eigen::Matrix2d k = Eigen::Vector2d(100.0, 40.0).asDiagonal(), b = Eigen::Vector2d(5.0, 2.0).asDiagonal();
  const SpringDamper sd(k, b, SetPoint::constant(Eigen::Vector2d(0.5, 0.0)));
  const Eigen::Vector2d x(0.4, 0.1), v(1.0, -2.0);
  EXPECT_LT((sd.force(x, v, 0.0) - Eigen::Vector2d(100 * 0.1 - 5 * 1.0, -40 * 0.1 + 2 * 2.0)).norm(), 1e-12);
  EXPECT_NEAR(sd.storedEnergy(x, 0.0), 0.5 * (100 * 0.01 + 40 * 0.01), 1e-12);
  EXPECT_NEAR(sd.dissipatedPower(x, v, 0.0), 5 * 1.0 + 2 * 4.0, 1e-12);
}

TEST(Components, SpringForceIsMinusTheGradientOfItsEnergy) {
  const PolynomialSpringDamper hard(1, {200.0, 0.0, 5000.0}, {3.0}, Eigen::VectorXd::Constant(1, 0.1));
  const Eigen::VectorXd zero_v = Eigen::VectorXd::Zero(1);
  for (double x : {-0.2, 0.05, 0.3}) {
    const double h = 1e-6;
    const double dv = (hard.storedEnergy(Eigen::VectorXd::Constant(1, x + h), 0) -
                       hard.storedEnergy(Eigen::VectorXd::Constant(1, x - h), 0)) / (2 * h);
    EXPECT_NEAR(hard.force(Eigen::VectorXd::Constant(1, x), zero_v, 0)(0), -dv, 1e-6);
  }
  EXPECT_NEAR(hard.dissipatedPower(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 2.0), 0), 3.0 * 4.0, 1e-12);
  EXPECT_THROW(PolynomialSpringDamper(1, {1.0, 2.0}, {}, Eigen::VectorXd::Zero(1)), std::invalid_argument);
}

TEST(Components, VirtualMassExchangesMomentumAndComponentsSuperpose) {
  auto mass = std::make_shared<VirtualMass>(2.0, 50.0, 0.0, Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Zero(1));
  auto push = std::make_shared<ConstantForce>(Eigen::VectorXd::Constant(1, 3.0));
  ComponentSum sum({mass, push});
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(1), v = Eigen::VectorXd::Zero(1);
  EXPECT_NEAR(sum.force(x, v, 0)(0), 50.0 * 0.1 + 3.0, 1e-12);
  // A held robot (X fixed): the undamped mass oscillates, its energy is conserved to O(dt).
  const double e0 = mass->storedEnergy(x, 0);
  for (int k = 0; k < 20000; ++k) sum.advance(x, v, 1e-5);
  EXPECT_NEAR(mass->storedEnergy(x, 0), e0, 1e-3 * e0);
  EXPECT_GT(std::abs(mass->velocity()(0)), 0.0);
}

TEST(Saturation, LargestForceAlongADirectionAndVertices) {
  Eigen::Matrix2d t;
  t << 2.0, 0.0, 1.0, 1.0;
  const Eigen::Vector2d limits(12.0, 18.0);
  // u = (1, 0): loads are (2, 1): alpha = min(12/2, 18/1) = 6.
  EXPECT_NEAR(largestForceAlong(t, limits, Eigen::Vector2d(1, 0)), 6.0, 1e-12);
  // u = (0, 1): loads (0, 1): only the second joint limits: 18.
  EXPECT_NEAR(largestForceAlong(t, limits, Eigen::Vector2d(0, 1)), 18.0, 1e-12);
  for (const Eigen::VectorXd& v : forcePolytopeVertices(t, limits)) {
    const Eigen::Vector2d tau = t * v;
    EXPECT_NEAR(std::abs(tau(0)), 12.0, 1e-12);
    EXPECT_NEAR(std::abs(tau(1)), 18.0, 1e-12);
  }
  EXPECT_TRUE(std::isinf(largestForceAlong(Eigen::Matrix2d::Zero(), limits, Eigen::Vector2d(1, 0))));
}

}  // namespace
}  // namespace vmc

#include "models/mechanisms/planar_legs.hpp"
#include "virtual_models/component_torques.hpp"

namespace vmc {
namespace {

TEST(ComponentTorques, SpringDamperOnTheSingleLegDoesTheWorkItsEnergyLoses) {
  // Power balance of chapter 5 with ideal actuators: the joint power tau^T Theta_dot delivered to
  // the robot equals -(dV/dt of the spring) - (damper dissipation), the spring's V measured along
  // the motion by finite differences.
  const PlanarLegGeometry g{0.3, 0.3};
  const Eigen::Matrix3d k = Eigen::Vector3d(800.0, 1200.0, 40.0).asDiagonal();
  const Eigen::Matrix3d b = Eigen::Vector3d(20.0, 30.0, 1.0).asDiagonal();
  const SpringDamper sd(k, b, SetPoint::constant(Eigen::Vector3d(0.02, 0.5, 0.1)));
  const Eigen::Vector3d q(-0.3, 0.8, 0.1), qd(0.4, -1.1, 0.6);
  const ComponentEvaluation e = evaluateComponent(singleLegChain(g, q), sd, qd, 0.0);
  const double h = 1e-6;
  const auto energy_at = [&](double s) {
    const SerialChain c = singleLegChain(g, q + s * qd);
    return sd.storedEnergy(c.R_OA * c.X, 0.0);
  };
  const double dv_dt = (energy_at(h) - energy_at(-h)) / (2 * h);
  EXPECT_NEAR(e.torques.dot(qd), -dv_dt - e.dissipated_power_W, 1e-6 * (std::abs(dv_dt) + e.dissipated_power_W));
  EXPECT_THROW(evaluateComponent(singleLegChain(g, q), ConstantForce(Eigen::Vector2d(1, 0)), qd, 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace vmc
