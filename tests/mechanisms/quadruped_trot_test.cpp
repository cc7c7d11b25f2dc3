// Zhang et al. 2016 trot support model: kinematics (1), Jacobian (4) against finite differences,
// det Q identity, Q^-1 against the appendix closed form, static equilibrium (6)-(11) with gravity
// computed independently from a rotation, hand-solved symmetric stances, torques against
// vmc::jointTorques and virtual work, singular configurations, and the `forces trot-support` CLI.

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/forces_trot_support_command.hpp"
#include "models/mechanisms/quadruped_trot.hpp"
#include "models/parameter_error.hpp"
#include "virtual_models/serial_chain.hpp"

namespace {

using vmc::Leg;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

const Leg kAllLegs[] = {Leg::FL, Leg::FR, Leg::HL, Leg::HR};

Eigen::Vector3d randomJoints(std::mt19937& rng) {
  std::uniform_real_distribution<double> roll(-0.4, 0.4), hip(-1.0, 0.6), knee(0.3, 1.8);
  return {roll(rng), hip(rng), knee(rng)};
}

Eigen::Matrix3d finiteDifferenceJacobian(const vmc::QuadrupedGeometry& g, Leg leg, const Eigen::Vector3d& q) {
  const double eps = 1e-6;
  Eigen::Matrix3d J;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d qp = q, qm = q;
    qp(j) += eps;
    qm(j) -= eps;
    J.col(j) = (vmc::footPosition(g, leg, qp) - vmc::footPosition(g, leg, qm)) / (2 * eps);
  }
  return J;
}

// Gravity in the body frame from the frame definitions, independent of eqs (12)-(14): the body is
// pitched by phi_y about its y axis, R_WB = R_y(phi_y), world gravity (0, 0, -M g).
Eigen::Vector3d gravityInBody(double pitch, double mass, double g) {
  const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return R_WB.transpose() * Eigen::Vector3d(0, 0, -mass * g);
}

TEST(QuadrupedTrot, DefaultGeometryIsTable1) {
  const vmc::QuadrupedGeometry g;
  EXPECT_DOUBLE_EQ(g.l, 0.45);
  EXPECT_DOUBLE_EQ(g.w, 0.175);
  EXPECT_DOUBLE_EQ(g.h, 0.1);
  EXPECT_DOUBLE_EQ(g.a0, 0.05);
  EXPECT_DOUBLE_EQ(g.a1, 0.3);
  EXPECT_DOUBLE_EQ(g.a2, 0.3);
  EXPECT_DOUBLE_EQ(vmc::kZhangTorsoMassKg, 100.0);
}

TEST(QuadrupedTrot, SignParametersOfEqs2And3) {
  EXPECT_EQ(vmc::legDelta(Leg::FL), 1);
  EXPECT_EQ(vmc::legDelta(Leg::FR), 1);
  EXPECT_EQ(vmc::legDelta(Leg::HL), -1);
  EXPECT_EQ(vmc::legDelta(Leg::HR), -1);
  EXPECT_EQ(vmc::legLambda(Leg::FL), 1);
  EXPECT_EQ(vmc::legLambda(Leg::HL), 1);
  EXPECT_EQ(vmc::legLambda(Leg::FR), -1);
  EXPECT_EQ(vmc::legLambda(Leg::HR), -1);
  EXPECT_EQ(vmc::parseLeg("hr"), Leg::HR);
  EXPECT_THROW(vmc::parseLeg("XL"), vmc::ParameterError);
}

TEST(QuadrupedTrot, FootPositionAtHandCheckedPoses) {
  vmc::QuadrupedGeometry g;
  g.l = 0.4;
  g.w = 0.2;
  g.h = 0.12;
  g.a0 = 0.06;
  g.a1 = 0.31;
  g.a2 = 0.29;
  // Straight leg hanging down: foot below the roll joint at depth a0 + a1 + a2.
  const Eigen::Vector3d fl = vmc::footPosition(g, Leg::FL, Eigen::Vector3d::Zero());
  EXPECT_NEAR(fl(0), 0.4, 1e-15);
  EXPECT_NEAR(fl(1), 0.2, 1e-15);
  EXPECT_NEAR(fl(2), -0.12 - 0.66, 1e-15);
  const Eigen::Vector3d hr = vmc::footPosition(g, Leg::HR, Eigen::Vector3d::Zero());
  EXPECT_NEAR(hr(0), -0.4, 1e-15);
  EXPECT_NEAR(hr(1), -0.2, 1e-15);
  // Roll by +90 deg: the whole leg points along +y at the roll joint's height.
  const Eigen::Vector3d rolled = vmc::footPosition(g, Leg::FR, Eigen::Vector3d(M_PI / 2, 0, 0));
  EXPECT_NEAR(rolled(0), 0.4, 1e-15);
  EXPECT_NEAR(rolled(1), -0.2 + 0.66, 1e-15);
  EXPECT_NEAR(rolled(2), -0.12, 1e-15);
  // Thigh horizontal backwards (theta1 = +90 deg), shank folded down (theta2 = -90 deg).
  const Eigen::Vector3d folded = vmc::footPosition(g, Leg::HL, Eigen::Vector3d(0, M_PI / 2, -M_PI / 2));
  EXPECT_NEAR(folded(0), -0.4 - 0.31, 1e-15);
  EXPECT_NEAR(folded(1), 0.2, 1e-15);
  EXPECT_NEAR(folded(2), -0.12 - 0.06 - 0.29, 1e-15);
  // The link lengths are preserved: the foot lies a1 + a2 from the pitch hip for theta2 = 0.
  const Eigen::Vector3d q(0.3, -0.7, 0.0);
  const Eigen::Vector3d p = vmc::footPosition(g, Leg::FL, q);
  const Eigen::Vector3d pitch_hip(0.4, 0.2 + 0.06 * std::sin(0.3), -0.12 - 0.06 * std::cos(0.3));
  EXPECT_NEAR((p - pitch_hip).norm(), 0.6, 1e-14);
}

TEST(QuadrupedTrot, JacobianMatchesCentralFiniteDifferencesForAllLegs) {
  std::mt19937 rng(20160101);
  vmc::QuadrupedGeometry g;
  g.a0 = 0.07;  // make a0 and a1 distinct from each other and from a2
  g.a1 = 0.33;
  g.a2 = 0.27;
  for (Leg leg : kAllLegs) {
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Vector3d q = randomJoints(rng);
      const Eigen::Matrix3d J = vmc::legJacobian(g, leg, q);
      const Eigen::Matrix3d Jfd = finiteDifferenceJacobian(g, leg, q);
      EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-8) << vmc::legName(leg) << " q = " << q.transpose();
      EXPECT_EQ(vmc::legChain(g, leg, q).J, J);
      EXPECT_EQ(vmc::legChain(g, leg, q).X, vmc::footPosition(g, leg, q));
    }
  }
}

TEST(QuadrupedTrot, PrintedJacobianEntryOneTwoIsATypo) {
  // Eq (4) prints dx/dtheta1 = -a0 c1 - a2 c12; the finite difference says -a1 c1 - a2 c12.
  vmc::QuadrupedGeometry g;
  g.a0 = 0.05;
  g.a1 = 0.3;
  const Eigen::Vector3d q(0.1, -0.4, 0.9);
  const double printed = -g.a0 * std::cos(q(1)) - g.a2 * std::cos(q(1) + q(2));
  const double fd = finiteDifferenceJacobian(g, Leg::FL, q)(0, 1);
  EXPECT_GT(std::abs(printed - fd), 0.1);
  EXPECT_NEAR(vmc::legJacobian(g, Leg::FL, q)(0, 1), fd, 1e-8);
}

TEST(QuadrupedTrot, DeterminantIdentityAtRandomConfigurations) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d pf(u(rng), u(rng), u(rng)), ph(u(rng), u(rng), u(rng));
    const double det = vmc::supportMatrix(pf, ph).determinant();
    const double expected = 2 * (pf(1) - ph(1)) * (ph(0) * pf(2) - pf(0) * ph(2));
    EXPECT_NEAR(det, expected, 1e-12);
    EXPECT_NEAR(vmc::supportDeterminant(pf, ph), expected, 1e-15);
  }
  const vmc::QuadrupedGeometry g;
  for (int trial = 0; trial < 50; ++trial) {
    const vmc::TrotSupportResult r = vmc::trotSupport(g, Leg::FR, Leg::HL, randomJoints(rng), randomJoints(rng),
                                                      Vec5::Zero(), 0.0, 100.0);
    EXPECT_NEAR(r.q.determinant(), r.det_q, 1e-12);
  }
}

// The appendix, eqs (39)-(68), typed from the paper: Q^-1 without its last column.
Eigen::Matrix<double, 6, 5> appendixInverse(const Eigen::Vector3d& pf, const Eigen::Vector3d& ph) {
  const double xF = pf(0), yF = pf(1), zF = pf(2), xH = ph(0), yH = ph(1), zH = ph(2);
  const double D = 2 * (yF - yH) * (xH * zF - xF * zH);
  const double E = 2 * xH * zF - 2 * xF * zH;
  Eigen::Matrix<double, 6, 5> q;
  q(0, 0) = ((xF - xH) * yH * zF - ((xF + xH) * yF - 2 * xF * yH) * zH) / D;
  q(0, 1) = (xF + xH) * (xF * yH - xH * yF) / (2 * (yF - yH) * (xF * zH - xH * zF));
  q(0, 2) = (xF - xH) * (xF + xH) / D;
  q(0, 3) = (xF + xH) / E;
  q(0, 4) = (xF - xH) * (zF + zH) / D;
  q(1, 0) = (yH * zF - yF * zH) / E;
  q(1, 1) = (xH * yF - xF * yH) / E;
  q(1, 2) = (xF - xH) / E;
  q(1, 3) = (yF - yH) / E;
  q(1, 4) = (zF - zH) / E;
  q(2, 0) = (zF + zH) * (yH * zF - yF * zH) / D;
  q(2, 1) = (xF * yH * (zH - zF) + xH * (yF * (zF + zH) - 2 * yH * zF)) / D;
  q(2, 2) = (xF + xH) * (zF - zH) / D;
  q(2, 3) = (zF + zH) / E;
  q(2, 4) = (zF - zH) * (zF + zH) / D;
  q(3, 0) = ((2 * xH * yF - (xF + xH) * yH) * zF + (xH - xF) * yF * zH) / D;
  q(3, 1) = (xF + xH) * (xF * yH - xH * yF) / D;
  q(3, 2) = (xF - xH) * (xF + xH) / (2 * (yF - yH) * (xF * zH - xH * zF));
  q(3, 3) = (xF + xH) / (2 * xF * zH - 2 * xH * zF);
  q(3, 4) = -(xF - xH) * (zF + zH) / D;
  q.row(4) = q.row(1);  // (59)-(63) repeat (44)-(48): f_H,y = f_F,y
  q(5, 0) = (zF + zH) * (yF * zH - yH * zF) / D;
  q(5, 1) = (xH * yF * (zF - zH) + xF * (yH * (zF + zH) - 2 * yF * zH)) / D;
  q(5, 2) = -(xF + xH) * (zF - zH) / D;
  q(5, 3) = (zF + zH) / (2 * xF * zH - 2 * xH * zF);
  q(5, 4) = (zH * zH - zF * zF) / D;
  return q;
}

TEST(QuadrupedTrot, InverseAgreesWithTheAppendix) {
  std::mt19937 rng(38);
  const vmc::QuadrupedGeometry g;
  std::uniform_real_distribution<double> u(-300.0, 300.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d qf = randomJoints(rng), qh = randomJoints(rng);
    const Vec5 wrench(u(rng), u(rng), u(rng), u(rng), u(rng));
    const vmc::TrotSupportResult r = vmc::trotSupport(g, Leg::FL, Leg::HR, qf, qh, wrench, 0.2, 80.0);
    const Eigen::Matrix<double, 6, 5> inv = appendixInverse(r.foot_front, r.foot_hind);
    EXPECT_LT((r.q.inverse().leftCols<5>() - inv).cwiseAbs().maxCoeff(), 1e-9);
    const Vec6 expected = inv * r.rhs.head<5>();
    EXPECT_LT((r.ground_forces - expected).cwiseAbs().maxCoeff(), 1e-8 * (1 + expected.norm()));
  }
}

TEST(QuadrupedTrot, GroundForcesSatisfyStaticEquilibrium) {
  // Eqs (6)-(11): F = f_F + f_H + G (x and z), T = r_F x f_F + r_H x f_H, plus (16).
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-200.0, 200.0), pitch(-0.5, 0.5);
  vmc::QuadrupedGeometry g;
  g.l = 0.5;
  g.w = 0.15;
  g.h = 0.08;
  for (auto pair : {std::make_pair(Leg::FL, Leg::HR), std::make_pair(Leg::FR, Leg::HL)}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Vec5 wrench(u(rng), u(rng), u(rng), u(rng), u(rng));
      const double phi = pitch(rng), mass = 60.0 + trial;
      const vmc::TrotSupportResult r =
          vmc::trotSupport(g, pair.first, pair.second, randomJoints(rng), randomJoints(rng), wrench, phi, mass, 9.81);
      const Eigen::Vector3d fF = r.ground_forces.head<3>(), fH = r.ground_forces.tail<3>();
      const Eigen::Vector3d net = fF + fH + gravityInBody(phi, mass, 9.81);
      const Eigen::Vector3d moment = r.foot_front.cross(fF) + r.foot_hind.cross(fH);
      const double tol = 1e-9 * (1 + wrench.norm() + mass * 9.81);
      EXPECT_NEAR(net(0), wrench(0), tol);
      EXPECT_NEAR(net(2), wrench(1), tol);
      EXPECT_NEAR(moment(0), wrench(2), tol);
      EXPECT_NEAR(moment(1), wrench(3), tol);
      EXPECT_NEAR(moment(2), wrench(4), tol);
      EXPECT_NEAR(fF(1), fH(1), tol);
      EXPECT_TRUE(r.ground_forces.allFinite());
    }
  }
}

TEST(QuadrupedTrot, SymmetricStanceCarriesHalfTheWeightOnEachFoot) {
  const vmc::QuadrupedGeometry g;
  const Eigen::Vector3d q(0.0, -0.5, 1.0);  // a1 = a2: the foot is straight below the pitch hip
  const double M = 100.0, grav = 9.81;
  const vmc::TrotSupportResult r = vmc::trotSupport(g, Leg::FL, Leg::HR, q, q, Vec5::Zero(), 0.0, M, grav);
  const double depth = 0.1 + 0.05 + 0.6 * std::cos(0.5);
  EXPECT_NEAR(r.foot_front(0), 0.45, 1e-14);
  EXPECT_NEAR(r.foot_front(1), 0.175, 1e-14);
  EXPECT_NEAR(r.foot_front(2), -depth, 1e-14);
  EXPECT_NEAR(r.foot_hind(0), -0.45, 1e-14);
  EXPECT_NEAR(r.foot_hind(1), -0.175, 1e-14);
  EXPECT_NEAR(r.det_q, 2 * 0.35 * (2 * 0.45 * depth), 1e-12);
  Vec6 expected;
  expected << 0, 0, M * grav / 2, 0, 0, M * grav / 2;
  EXPECT_LT((r.ground_forces - expected).cwiseAbs().maxCoeff(), 1e-9);
  // Only the knee works: tau = -J^T f with J row z = (0, a1 s1 + a2 s12 = 0, a2 s12).
  const double knee = -0.3 * std::sin(0.5) * M * grav / 2;  // ~ -70.5 N m: resists the knee folding
  Vec6 tau;
  tau << 0, 0, knee, 0, 0, knee;
  EXPECT_LT((r.torques - tau).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(r.pseudo_pitch, 0.0, 1e-15);
  EXPECT_NEAR(r.height, depth, 1e-14);
}

TEST(QuadrupedTrot, PitchedSymmetricStanceSolvedByHand) {
  // Feet (l, w, -H) and (-l, -w, -H), zero wrench, pitch phi. By hand from (6)-(11), (16):
  // f_Fx = f_Hx = -M g s / 2, f_Fz - f_Hz = H M g s / l, f_Fz + f_Hz = M g c, f_y = -w M g s / (2 l).
  vmc::QuadrupedGeometry g;
  g.l = 0.4;
  g.w = 0.2;
  const Eigen::Vector3d q(0.0, -0.5, 1.0);
  const double M = 90.0, grav = 9.8, phi = 0.2, s = std::sin(phi), c = std::cos(phi);
  const double H = g.h + g.a0 + 0.6 * std::cos(0.5);
  const vmc::TrotSupportResult r = vmc::trotSupport(g, Leg::FR, Leg::HL, q, q, Vec5::Zero(), phi, M, grav);
  EXPECT_NEAR(r.foot_front(1), -0.2, 1e-14);  // FR is on the right
  EXPECT_NEAR(r.foot_hind(1), 0.2, 1e-14);
  const double dz = H * M * grav * s / g.l;
  // For FR+HL the front foot is at y = -w: f_y = +w M g s / (2 l).
  Vec6 expected;
  expected << -M * grav * s / 2, g.w * M * grav * s / (2 * g.l), (M * grav * c + dz) / 2,  //
      -M * grav * s / 2, g.w * M * grav * s / (2 * g.l), (M * grav * c - dz) / 2;
  EXPECT_LT((r.ground_forces - expected).cwiseAbs().maxCoeff(), 1e-9);
  // Nose down (phi > 0): gravity pulls forward, the ground pushes back and the front foot carries more.
  EXPECT_LT(r.ground_forces(0), 0.0);
  EXPECT_GT(r.ground_forces(2), r.ground_forces(5));
}

TEST(QuadrupedTrot, TorquesEqualMinusJacobianTransposeForcePerLeg) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  const vmc::QuadrupedGeometry g;
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Vector3d qf = randomJoints(rng), qh = randomJoints(rng);
    const Vec5 wrench(u(rng), u(rng), u(rng), u(rng), u(rng));
    const vmc::TrotSupportResult r = vmc::trotSupport(g, Leg::FL, Leg::HR, qf, qh, wrench, -0.1, 100.0);
    const Eigen::Vector3d fF = r.ground_forces.head<3>(), fH = r.ground_forces.tail<3>();
    const Eigen::VectorXd tF = vmc::jointTorques(vmc::legChain(g, Leg::FL, qf), -fF);
    const Eigen::VectorXd tH = vmc::jointTorques(vmc::legChain(g, Leg::HR, qh), -fH);
    EXPECT_LT((r.torques.head<3>() - tF).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((r.torques.tail<3>() - tH).cwiseAbs().maxCoeff(), 1e-9);
    // Virtual work, independent of the Jacobian code: tau . dq = (-f) . dp for a small joint motion.
    for (int j = 0; j < 3; ++j) {
      const double eps = 1e-6;
      Eigen::Vector3d qp = qf, qm = qf;
      qp(j) += eps;
      qm(j) -= eps;
      const Eigen::Vector3d dp = (vmc::footPosition(g, Leg::FL, qp) - vmc::footPosition(g, Leg::FL, qm)) / (2 * eps);
      EXPECT_NEAR(r.torques(j), -fF.dot(dp), 1e-6 * (1 + fF.norm()));
    }
  }
}

TEST(QuadrupedTrot, EqualLateralFootPositionIsSingular) {
  vmc::QuadrupedGeometry g;
  g.w = 0.0;
  const Eigen::Vector3d q(0.0, -0.5, 1.0);
  try {
    vmc::trotSupport(g, Leg::FL, Leg::HR, q, q, Vec5::Zero(), 0.0, 100.0);
    FAIL() << "expected SingularConfiguration";
  } catch (const vmc::SingularConfiguration& e) {
    EXPECT_NE(std::string(e.what()).find("y_F = y_H"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("nan"), std::string::npos) << e.what();
  }
  // Same with the default w: roll both legs so that the feet meet at y = 0.
  const vmc::QuadrupedGeometry d;
  const double r = d.a0 + 0.6 * std::cos(0.5);
  const double roll = std::asin(d.w / r);
  EXPECT_THROW(vmc::trotSupport(d, Leg::FL, Leg::HR, Eigen::Vector3d(-roll, -0.5, 1.0),
                                Eigen::Vector3d(roll, -0.5, 1.0), Vec5::Zero(), 0.0, 100.0),
               vmc::SingularConfiguration);
}

TEST(QuadrupedTrot, FeetCollinearWithTheBodyOriginAreSingular) {
  const vmc::QuadrupedGeometry g;
  // a1 s1 + a2 s12 = +-l puts each foot straight below the body origin (x_F = x_H = 0).
  const double t = std::asin(g.l / (g.a1 + g.a2));
  try {
    vmc::trotSupport(g, Leg::FR, Leg::HL, Eigen::Vector3d(0, t, 0), Eigen::Vector3d(0, -t, 0), Vec5::Zero(), 0, 100);
    FAIL() << "expected SingularConfiguration";
  } catch (const vmc::SingularConfiguration& e) {
    EXPECT_NE(std::string(e.what()).find("x_H z_F = x_F z_H"), std::string::npos) << e.what();
  }
  // Slightly off the singular line the result is finite (and large).
  const vmc::TrotSupportResult r = vmc::trotSupport(g, Leg::FR, Leg::HL, Eigen::Vector3d(0, t + 1e-3, 0),
                                                    Eigen::Vector3d(0, -t, 0), Vec5::Zero(), 0, 100);
  EXPECT_TRUE(r.ground_forces.allFinite());
  EXPECT_TRUE(r.torques.allFinite());
}

TEST(QuadrupedTrot, RejectsNonDiagonalPairsAndBadNumbers) {
  const vmc::QuadrupedGeometry g;
  const Eigen::Vector3d q(0.0, -0.5, 1.0);
  const auto field = [&](Leg f, Leg h, double mass) {
    try {
      vmc::trotSupport(g, f, h, q, q, Vec5::Zero(), 0.0, mass);
    } catch (const vmc::ParameterError& e) {
      return e.field();
    }
    return std::string("none");
  };
  EXPECT_EQ(field(Leg::FL, Leg::HL, 100), "legs");
  EXPECT_EQ(field(Leg::FR, Leg::HR, 100), "legs");
  EXPECT_EQ(field(Leg::FL, Leg::FR, 100), "legs");
  EXPECT_EQ(field(Leg::HR, Leg::FL, 100), "legs");  // order is front, hind
  EXPECT_EQ(field(Leg::FL, Leg::HR, -1), "mass");
  EXPECT_EQ(field(Leg::FR, Leg::HL, 100), "none");
  vmc::QuadrupedGeometry bad;
  bad.a1 = 0.0;
  EXPECT_THROW(vmc::trotSupport(bad, Leg::FL, Leg::HR, q, q, Vec5::Zero(), 0, 100), vmc::ParameterError);
  EXPECT_THROW(vmc::trotSupport(g, Leg::FL, Leg::HR, Eigen::Vector3d(NAN, 0, 0), q, Vec5::Zero(), 0, 100),
               vmc::ParameterError);
}

TEST(QuadrupedTrot, PseudoPitchAndHeight) {
  const Eigen::Vector3d pf(0.5, 0.1, -0.6), ph(-0.4, -0.1, -0.7);
  EXPECT_NEAR(vmc::pseudoPitch(pf, ph), std::atan(0.1 / 0.9), 1e-15);
  EXPECT_NEAR(vmc::pseudoPitch(ph, pf), std::atan(0.1 / 0.9), 1e-15);  // printed atan, not atan2
  EXPECT_NEAR(vmc::pseudoPitch(Eigen::Vector3d(0, 0, -0.5), Eigen::Vector3d(0, 0, -0.6)), M_PI / 2, 1e-15);
  const vmc::QuadrupedGeometry g;
  const vmc::TrotSupportResult r = vmc::trotSupport(g, Leg::FL, Leg::HR, Eigen::Vector3d(0, -0.5, 1.2),
                                                    Eigen::Vector3d(0, -0.5, 1.0), Vec5::Zero(), 0, 100);
  EXPECT_NEAR(r.height, -(r.foot_front(2) + r.foot_hind(2)) / 2, 1e-15);
  EXPECT_GT(r.pseudo_pitch, 0.0);  // front foot higher (more knee flexion) than the hind foot
}

// ---------------------------------------------------------------- CLI: vmc forces trot-support

struct CliRun {
  std::string out;
  int code = -1;
};

CliRun runCli(const std::vector<std::string>& args) {
  CLI::App app{"vmc"};
  CLI::App* forces = app.add_subcommand("forces", "forces");
  vmc::cli::TrotSupportCommand command(*forces);
  std::vector<std::string> argv = {"forces", "trot-support"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<std::string> reversed(argv.rbegin(), argv.rend());
  app.parse(reversed);
  EXPECT_TRUE(command.selected());
  std::ostringstream captured;
  std::streambuf* old = std::cout.rdbuf(captured.rdbuf());
  CliRun run;
  try {
    run.code = command.run();
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  run.out = captured.str();
  return run;
}

std::string cliErrorField(const std::vector<std::string>& args) {
  try {
    runCli(args);
  } catch (const vmc::ParameterError& e) {
    return e.field();
  }
  return "none";
}

TEST(TrotSupportCli, JsonContractWithNegativeValues) {
  const CliRun run = runCli({"--legs", "FL,HR", "--joints=0.1,-0.5,1.0,0,-0.5,1.0", "--wrench=10,-20,3,-4,5",
                             "--pitch=-0.1", "--mass", "100", "--json"});
  ASSERT_EQ(run.code, 0);
  const nlohmann::json j = nlohmann::json::parse(run.out);
  const vmc::TrotSupportResult r =
      vmc::trotSupport(vmc::QuadrupedGeometry{}, Leg::FL, Leg::HR, Eigen::Vector3d(0.1, -0.5, 1.0),
                       Eigen::Vector3d(0, -0.5, 1.0), (Vec5() << 10, -20, 3, -4, 5).finished(), -0.1, 100.0);
  ASSERT_EQ(j["feet"].size(), 6u);
  ASSERT_EQ(j["ground_forces"].size(), 6u);
  ASSERT_EQ(j["torques"].size(), 6u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(j["feet"][i].get<double>(), r.foot_front(i));
    EXPECT_DOUBLE_EQ(j["feet"][i + 3].get<double>(), r.foot_hind(i));
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(j["ground_forces"][i].get<double>(), r.ground_forces(i));
    EXPECT_DOUBLE_EQ(j["torques"][i].get<double>(), r.torques(i));
  }
  EXPECT_DOUBLE_EQ(j["det_Q"].get<double>(), r.det_q);
  EXPECT_DOUBLE_EQ(j["height"].get<double>(), r.height);
  EXPECT_DOUBLE_EQ(j["pseudo_pitch"].get<double>(), r.pseudo_pitch);
  // The negative theta1 really arrived: with theta0 = 0.1 the front foot is displaced to +y.
  EXPECT_GT(j["feet"][1].get<double>(), 0.175);
}

TEST(TrotSupportCli, GeometryFlagsOverrideTable1) {
  const CliRun run = runCli({"--legs=FR,HL", "--joints=0,-0.5,1,0,-0.5,1", "--l", "0.5", "--w", "0.2", "--h", "0.2",
                             "--a0", "0.1", "--a1", "0.4", "--a2", "0.4", "--json"});
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_NEAR(j["feet"][0].get<double>(), 0.5 + 0.4 * std::sin(0.5) - 0.4 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(j["feet"][1].get<double>(), -0.2, 1e-12);
  EXPECT_NEAR(j["feet"][2].get<double>(), -0.2 - 0.1 - 0.8 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(j["feet"][3].get<double>(), -0.5, 1e-12);
  EXPECT_NEAR(j["ground_forces"][2].get<double>(), 100 * 9.81 / 2, 1e-9);
}

TEST(TrotSupportCli, TableHasUnits) {
  const CliRun run = runCli({});
  EXPECT_EQ(run.code, 0);
  EXPECT_NE(run.out.find("N m"), std::string::npos);
  EXPECT_NE(run.out.find("(m)"), std::string::npos);
  EXPECT_NE(run.out.find("FL"), std::string::npos);
}

TEST(TrotSupportCli, BadInputNamesTheField) {
  EXPECT_EQ(cliErrorField({"--joints=0.1,-0.5,1.0,0,-0.5"}), "joints");
  EXPECT_EQ(cliErrorField({"--wrench=1,2,3"}), "wrench");
  EXPECT_EQ(cliErrorField({"--legs=FL,HL"}), "legs");
  EXPECT_EQ(cliErrorField({"--legs=FL"}), "legs");
  EXPECT_EQ(cliErrorField({"--legs=FL,XX"}), "legs");
  EXPECT_EQ(cliErrorField({"--mass=-1"}), "mass");
  EXPECT_EQ(cliErrorField({"--a1=-0.3"}), "a1");
  EXPECT_EQ(cliErrorField({}), "none");
}

TEST(TrotSupportCli, DegenerateGeometryIsRejectedByItsName) {
  // w = 0 puts every hip on the centre line, singular (y_F = y_H) in every pose: the geometry is
  // at fault, not the joints (issue 9: --w=1e-308 blamed joints).
  try {
    runCli({"--w", "0", "--joints=0,-0.5,1,0,-0.5,1"});
    FAIL() << "expected ParameterError";
  } catch (const vmc::ParameterError& e) {
    EXPECT_EQ(e.field(), "w");
    EXPECT_NE(std::string(e.what()).find("[0.001, 100] m"), std::string::npos) << e.what();
  }
}

}  // namespace
