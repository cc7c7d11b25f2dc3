// The planar examples of thesis chapter 3 against finite differences and re-derived closed forms.

#include <random>

#include <gtest/gtest.h>

#include "models/mechanisms/planar_legs.hpp"
#include "tests/mechanisms/printed_dual_leg.hpp"

namespace vmc {
namespace {

template <typename Kinematics>
Eigen::MatrixXd finiteDifferenceJacobian(const Kinematics& x_of_q, Eigen::VectorXd q) {
  const double h = 1e-6;
  const Eigen::VectorXd x0 = x_of_q(q);
  Eigen::MatrixXd j(x0.size(), q.size());
  for (int k = 0; k < q.size(); ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp(k) += h;
    qm(k) -= h;
    j.col(k) = (x_of_q(qp) - x_of_q(qm)) / (2.0 * h);
  }
  return j;
}

std::mt19937 rng(42);
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

TEST(SingleLeg, JacobianMatchesFiniteDifferencesOfEq31) {
  const PlanarLegGeometry g{0.31, 0.27};
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d q(uniform(-1, 1), uniform(-2, 2), uniform(-1, 1));
    const auto x = [&g](const Eigen::VectorXd& qq) { return Eigen::VectorXd(singleLegChain(g, qq).X); };
    EXPECT_LT((singleLegChain(g, q).J - finiteDifferenceJacobian(x, q)).norm(), 1e-8);
  }
}

TEST(SingleLeg, LimpAnkleMapMatchesEq37AndZeroesTheAnkleTorque) {
  const PlanarLegGeometry g{0.31, 0.27};
  const double l1 = g.tibia_m, l2 = g.femur_m;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d q(uniform(-0.6, 0.6), uniform(0.2, 2.0), uniform(-1, 1));
    const LimpAnkleMap m = limpAnkleMap(g, q);
    const double z = l1 * std::cos(q(0)) + l2 * std::cos(q(0) + q(1));
    Eigen::Matrix2d printed;  // eq 3.7, re-derived by hand: it is correct as printed
    printed << -l1 * l2 * std::sin(q(1)) / z, -l1 * std::cos(q(0)) / z, 0.0, -1.0;
    EXPECT_LT((m.torque_map - printed).norm(), 1e-12);
    // The full torque vector for the resolved force has tau_a = 0.
    const Eigen::Vector2d fz_ft(uniform(-50, 50), uniform(-5, 5));
    const Eigen::Vector3d f(m.fx_from_fz_ftheta * fz_ft, fz_ft(0), fz_ft(1));
    const Eigen::Vector3d tau = jointTorques(singleLegChain(g, q), f);
    EXPECT_NEAR(tau(0), 0.0, 1e-10);
    EXPECT_LT((tau.tail<2>() - m.torque_map * fz_ft).norm(), 1e-10);
  }
}

TEST(SingleLeg, StraightKneeIsNamedAndHipAtFootLevelThrows) {
  const PlanarLegGeometry g;
  const LimpAnkleMap straight = limpAnkleMap(g, Eigen::Vector3d(0.1, 0.0, 0.2));
  EXPECT_TRUE(straight.conditioning.singular);
  EXPECT_NE(straight.singularity.find("knee fully extended"), std::string::npos);
  EXPECT_TRUE(limpAnkleMap(g, Eigen::Vector3d(0.1, 0.8, 0.2)).singularity.empty());
  EXPECT_THROW(limpAnkleMap(g, Eigen::Vector3d(M_PI / 2, 0.0, 0.0)), SingularConfiguration);
}

/// Eq 3.15 as printed, at a configuration.
Eigen::Matrix<double, 6, 3> printedEq315(const PlanarLegGeometry& g, const Eigen::Matrix<double, 6, 1>& q) {
  const double l1 = g.tibia_m, l2 = g.femur_m;
  return testing::printedEq315(-l1 * std::cos(q(0)) - l2 * std::cos(q(0) + q(1)), -l1 * std::sin(q(0)) - l2 * std::sin(q(0) + q(1)),
                               -l1 * std::cos(q(3)) - l2 * std::cos(q(3) + q(4)), -l1 * std::sin(q(3)) - l2 * std::sin(q(3) + q(4)));
}

TEST(DualLeg, SplitSatisfiesEveryConstraintAndMatchesEq315) {
  const PlanarLegGeometry g{0.3, 0.3};
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::Matrix<double, 6, 1> q;
    q << uniform(-0.5, 0.0), uniform(0.3, 1.5), uniform(-1, 1), uniform(0.0, 0.5), uniform(0.3, 1.5), uniform(-1, 1);
    const Eigen::Vector3d wrench(uniform(-20, 20), uniform(50, 150), uniform(-5, 5));
    const DualLegResult r = dualLegForces(g, q, wrench);
    const Eigen::Vector3d fl = r.leg_forces.head<3>(), fr = r.leg_forces.tail<3>();
    EXPECT_LT((fl + fr - wrench).norm(), 1e-10);                          // 3.10
    const Eigen::Vector3d tl = jointTorques(singleLegChain(g, q.head<3>()), fl);
    const Eigen::Vector3d tr = jointTorques(singleLegChain(g, q.tail<3>()), fr);
    EXPECT_NEAR(tl(0), 0.0, 1e-10);                                        // 3.11
    EXPECT_NEAR(tr(0), 0.0, 1e-10);                                        // 3.12
    EXPECT_NEAR(tl(2), tr(2), 1e-10);                                      // 3.13
    EXPECT_LT((r.torques - Eigen::Vector4d(tl(1), tl(2), tr(1), tr(2))).norm(), 1e-10);
    // The printed 3.15 agrees with the constraints (checked by hand: it is correct as printed).
    EXPECT_LT((r.leg_forces - printedEq315(g, q) * wrench).norm(), 1e-9 * r.leg_forces.norm());
  }
}

TEST(DualLeg, PartitionedAndSquareSolversAgree) {
  const PlanarLegGeometry g;
  Eigen::Matrix<double, 6, 1> q;
  q << -0.3, 0.9, 0.2, 0.25, 0.7, -0.4;
  const ParallelProblem p = dualLegProblem(g, q);
  const Eigen::Vector3d wrench(3.0, 98.1, -1.5);
  const Eigen::VectorXd a = distributeSquare(p, wrench), b = distributePartitioned(p, wrench);
  const Eigen::VectorXd c = distributePseudoInverse(p, wrench);
  EXPECT_LT((a - b).norm(), 1e-10 * a.norm());
  EXPECT_LT((a - c).norm(), 1e-10 * a.norm());
}

TEST(DualLeg, SingularitiesAreNamedNeverNaN) {
  const PlanarLegGeometry g;
  Eigen::Matrix<double, 6, 1> q;
  q << -0.3, 0.0, 0.3, 0.25, 0.7, -0.4;  // left knee straight
  const DualLegResult straight = dualLegForces(g, q, Eigen::Vector3d(0, 100, 0));
  EXPECT_EQ(straight.singularity, "left knee fully extended (theta_lk = 0)");
  EXPECT_TRUE(straight.torques.allFinite());
  q << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;  // both legs straight up from the same point: collinear
  EXPECT_THROW(dualLegForces(g, q, Eigen::Vector3d(0, 100, 0)), SingularConfiguration);
}

TEST(Foot, JacobianRotationAndDeterminantOfEq324) {
  const FootGeometry g{0.12, 0.35};
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2d q(uniform(-1, 1), uniform(0.2, 2.5));
    const double tf = uniform(-0.5, 0.5);
    const SerialChain c = footChain(g, q, tf);
    const auto x = [&](const Eigen::VectorXd& qq) { return Eigen::VectorXd(footChain(g, qq, tf).X); };
    EXPECT_LT((c.J - finiteDifferenceJacobian(x, q)).norm(), 1e-8);
    // 3.21: the displacement in {O}, as printed (re-derived: correct).
    const double l1 = g.toe_to_ankle_m, l2 = g.ankle_to_body_m;
    const Eigen::Vector2d printed(-l2 * std::cos(tf - q(1) - q(0)) - l1 * std::cos(tf - q(0)),
                                  l2 * std::sin(tf - q(1) - q(0)) + l1 * std::sin(tf - q(0)));
    EXPECT_LT((c.R_OA * c.X - printed).norm(), 1e-12);
    // The force-to-torque map of 3.24 has determinant L1 L2 sin(theta_a) up to sign.
    const Eigen::Matrix2d map = c.J.transpose() * c.R_OA.transpose();
    EXPECT_NEAR(std::abs(map.determinant()), std::abs(l1 * l2 * std::sin(q(1))), 1e-12);
  }
}

}  // namespace
}  // namespace vmc
