// The 3D hexapod tripod of thesis section 3.4: leg kinematics and Jacobian (checked against
// finite differences and against the printed eq 3.25), the natural constraints of point feet,
// the design constraints 3.31-3.33 and the three distribution methods of section 2.6.
//
// Findings about the print (see also models/mechanisms/hexapod.hpp for the frame conventions):
//  * eq 3.25 agrees exactly with J^T derived here (test PrintedEq325MatchesDerivedJacobianTranspose)
//    once the conventions are fixed: hip yaw h2 about z_B first, then roll h1 about R_z(h2) x_B, knee
//    parallel to h1, z up, joint torque = J^T F with J the body's velocity relative to the foot.
//  * eq 3.39 / 3.43 agree with -(N^b)^-1 N^a = [r_foot]_x of the derived constraint n = r x f.
//  * eq 3.38, last row, prints [0 0 1 0 0 -2 0 0 0], i.e. f_z1 = 2 f_z2; eq 3.33 (and 3.40, 3.42)
//    say f_y1 = 2 f_y2, i.e. the row should be [0 1 0 0 -2 0 0 0 0].
//  * the text before 3.31 says leg 1's lateral force matches "the sum of the vertical forces of
//    legs 2 and 3"; eq 3.33 matches the sum of their lateral forces (f_y2 + f_y3 = 2 f_y2).
//  * eq 3.42 prints f^r = M f^m, so its matrix M is -B in the sign convention f^r = c - B f^m of
//    eq 2.17 (3.40's lower-left block is B); not an error, but easy to misread.
//  * eq 3.41 (A^m - A^r B) agrees term by term with the derivation (test PrintedEq341...).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "models/mechanisms/hexapod.hpp"

namespace vmc {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

HexapodLegAngles randomLeg(std::mt19937& rng) {
  // Knee well bent (away from the straight-knee singularity), hip angles moderate.
  std::uniform_real_distribution<double> knee(0.4, 1.8), h1(-0.7, 0.7), h2(-0.6, 0.6), sign(-1.0, 1.0);
  HexapodLegAngles q;
  q.knee = (sign(rng) < 0.0 ? -1.0 : 1.0) * knee(rng);
  q.hip1 = h1(rng);
  q.hip2 = h2(rng);
  return q;
}

/// A random tripod stance whose three foot-force-to-torque maps are well conditioned.
TripodAngles randomStance(std::mt19937& rng, const HexapodGeometry& g) {
  TripodAngles a;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    a = {randomLeg(rng), randomLeg(rng), randomLeg(rng)};
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      const Conditioning c = conditioning(hexapodFootForceToTorque(g.L, g.hip[i], a[i]));
      ok = ok && c.sigma_min > 0.05 * c.sigma_max;
    }
    if (ok) return a;
  }
  ADD_FAILURE() << "no well-conditioned stance found in 1000 draws";
  return a;
}

/// The matrix of eq 3.25 exactly as printed (3 x 6, rows k, h1, h2).
Eigen::Matrix<double, 3, 6> printedEq325(double L, const Eigen::Vector2d& P, const HexapodLegAngles& q) {
  const double s1 = std::sin(q.hip1), c1 = std::cos(q.hip1), s2 = std::sin(q.hip2), c2 = std::cos(q.hip2);
  const double px = P.x(), py = P.y();
  Eigen::Matrix<double, 3, 6> m;
  m << -L * s2 * c1, L * c2 * c1, L * s1 - px * s2 + py * c2, -c2, -s2, 0.0,  //
      0.0, 0.0, -px * s2 + py * c2, -c2, -s2, 0.0,                             //
      -py, px, 0.0, 0.0, 0.0, -1.0;
  return m;
}

/// -(J^{ib})^-1 J^{ia} exactly as printed in eq 3.39 (maps (f_x, f_y, f_z) to (n_x, n_y, n_z)).
Matrix3d printedEq339(double L, const Eigen::Vector2d& P, const HexapodLegAngles& q) {
  const double S = std::sin(q.knee + q.hip1) + std::sin(q.hip1);
  const double C = std::cos(q.knee + q.hip1) + std::cos(q.hip1);
  const double s2 = std::sin(q.hip2), c2 = std::cos(q.hip2);
  Matrix3d m;
  m << 0.0, L * C, P.y() + L * c2 * S,  //
      -L * C, 0.0, L * s2 * S - P.x(),  //
      -L * c2 * S - P.y(), -L * s2 * S + P.x(), 0.0;
  return m;
}

Vector6d randomWrench(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6d F;
  F << 20.0 * u(rng), 20.0 * u(rng), 100.0 + 20.0 * u(rng), 5.0 * u(rng), 5.0 * u(rng), 5.0 * u(rng);
  return F;
}

// ---------------------------------------------------------------- leg kinematics -------------

TEST(HexapodLeg, ZeroAnglesPointStraightDown) {
  const double L = 0.15;
  const Eigen::Vector2d P(0.2, 0.12);
  const HexapodLegKinematics k = hexapodLegKinematics(L, P, {});
  EXPECT_NEAR((k.knee - Vector3d(0.2, 0.12, -0.15)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((k.foot - Vector3d(0.2, 0.12, -0.30)).norm(), 0.0, 1e-15);
}

TEST(HexapodLeg, HandComputedPoses) {
  const double L = 0.15;
  const Eigen::Vector2d P(0.2, 0.12);
  const double h = M_PI / 2;
  // Knee at +90 deg about x: the shank swings from -z to +y.
  HexapodLegKinematics k = hexapodLegKinematics(L, P, {h, 0.0, 0.0});
  EXPECT_NEAR((k.foot - Vector3d(0.2, 0.27, -0.15)).norm(), 0.0, 1e-15);
  // Roll +90 deg (leg straight along +y), then yaw +90 deg (+y becomes -x).
  k = hexapodLegKinematics(L, P, {0.0, h, h});
  EXPECT_NEAR((k.knee - Vector3d(0.05, 0.12, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((k.foot - Vector3d(-0.1, 0.12, 0.0)).norm(), 0.0, 1e-15);
}

TEST(HexapodLeg, FootMatchesClosedFormAndLinkLengths) {
  std::mt19937 rng(11);
  const double L = 0.17;
  const Eigen::Vector2d P(-0.1, 0.3);
  for (int t = 0; t < 20; ++t) {
    const HexapodLegAngles q = randomLeg(rng);
    const HexapodLegKinematics k = hexapodLegKinematics(L, P, q);
    const double S = std::sin(q.hip1) + std::sin(q.hip1 + q.knee);
    const Vector3d foot(P.x() - L * std::sin(q.hip2) * S, P.y() + L * std::cos(q.hip2) * S,
                        -L * (std::cos(q.hip1) + std::cos(q.hip1 + q.knee)));
    EXPECT_NEAR((k.foot - foot).norm(), 0.0, 1e-14);
    EXPECT_NEAR((k.knee - k.hip).norm(), L, 1e-14);
    EXPECT_NEAR((k.foot - k.knee).norm(), L, 1e-14);
    // The knee angle is the angle between the two links.
    EXPECT_NEAR(std::acos((k.knee - k.hip).normalized().dot((k.foot - k.knee).normalized())), std::abs(q.knee), 1e-9);
  }
}

/// Central difference of the pose of {B} relative to {A} = the body twist [v; w] in {B}.
Matrix63d finiteDifferenceJacobian(double L, const Eigen::Vector2d& P, const HexapodLegAngles& q, double h) {
  Matrix63d j;
  const HexapodLegKinematics k0 = hexapodLegKinematics(L, P, q);
  const Matrix3d R_AB = k0.R_BA.transpose();
  for (int c = 0; c < 3; ++c) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(c) = h;
    const Vector3d qv = q.asVector();
    const HexapodLegKinematics kp = hexapodLegKinematics(L, P, {qv(0) + d(0), qv(1) + d(1), qv(2) + d(2)});
    const HexapodLegKinematics km = hexapodLegKinematics(L, P, {qv(0) - d(0), qv(1) - d(1), qv(2) - d(2)});
    const Vector3d p_dot = (kp.X_position - km.X_position) / (2 * h);
    const Matrix3d R_dot = (kp.R_BA.transpose() - km.R_BA.transpose()) / (2 * h);
    const Matrix3d w_hat = R_AB.transpose() * R_dot;  // body angular velocity, skew form
    j.block<3, 1>(0, c) = R_AB.transpose() * p_dot;
    j.block<3, 1>(3, c) = Vector3d(w_hat(2, 1) - w_hat(1, 2), w_hat(0, 2) - w_hat(2, 0), w_hat(1, 0) - w_hat(0, 1)) / 2;
  }
  return j;
}

TEST(HexapodLeg, JacobianMatchesCentralFiniteDifferences) {
  std::mt19937 rng(5);
  const double L = 0.15;
  const std::array<Eigen::Vector2d, 3> hips = {Eigen::Vector2d(0.0, -0.12), Eigen::Vector2d(0.2, 0.12),
                                               Eigen::Vector2d(-0.3, 0.05)};
  for (int t = 0; t < 30; ++t) {
    const HexapodLegAngles q = randomLeg(rng);
    const Eigen::Vector2d& P = hips[t % 3];
    const Matrix63d j = hexapodLegJacobian(L, P, q);
    const Matrix63d fd = finiteDifferenceJacobian(L, P, q, 1e-5);
    EXPECT_LT((j - fd).norm(), 1e-8 * (1.0 + j.norm())) << "t = " << t << "\nJ =\n" << j << "\nFD =\n" << fd;
  }
}

TEST(HexapodLeg, SerialChainIsTheSameJacobianSeenFromTheFoot) {
  std::mt19937 rng(8);
  const double L = 0.15, h = 1e-5;
  const Eigen::Vector2d P(0.2, 0.12);
  for (int t = 0; t < 10; ++t) {
    const HexapodLegAngles q = randomLeg(rng);
    const SerialChain chain = hexapodLegChain(L, P, q);
    EXPECT_LT((chain.jacobianInO() - MatrixXd(hexapodLegJacobian(L, P, q))).norm(), 1e-12);
    // Position rows of chain.J are d X_position / d Theta in {A}.
    for (int c = 0; c < 3; ++c) {
      Vector3d d = Vector3d::Zero();
      d(c) = h;
      const Vector3d qv = q.asVector();
      const SerialChain cp = hexapodLegChain(L, P, {qv(0) + d(0), qv(1) + d(1), qv(2) + d(2)});
      const SerialChain cm = hexapodLegChain(L, P, {qv(0) - d(0), qv(1) - d(1), qv(2) - d(2)});
      EXPECT_LT((chain.J.block(0, c, 3, 1) - (cp.X.head(3) - cm.X.head(3)) / (2 * h)).norm(), 1e-9);
    }
    // X's rotation part is ^A_B R = R_BA^T.
    const Eigen::AngleAxisd rot(chain.X.tail(3).norm(), chain.X.tail(3).normalized());
    EXPECT_LT((rot.toRotationMatrix() - hexapodLegKinematics(L, P, q).R_BA.transpose()).norm(), 1e-12);
  }
}

TEST(HexapodLeg, PrintedEq325MatchesDerivedJacobianTranspose) {
  // The print agrees with J^T under the conventions of hexapod.hpp (no typo found in 3.25).
  std::mt19937 rng(3);
  const HexapodGeometry g;
  for (int t = 0; t < 30; ++t) {
    const HexapodLegAngles q = randomLeg(rng);
    const Eigen::Vector2d& P = g.hip[t % 3];
    const Eigen::Matrix<double, 3, 6> jt = hexapodLegJacobian(g.L, P, q).transpose();
    EXPECT_LT((jt - printedEq325(g.L, P, q)).norm(), 1e-13) << "derived J^T\n" << jt << "\nprinted\n" << printedEq325(g.L, P, q);
  }
}

TEST(HexapodLeg, TorquesOfAFootForceAreMinusFootJacobianTransposeTimesForce) {
  // Independent route: a leg pushing the body with force f through its foot needs
  // tau = -(d r_foot / d Theta)^T f (virtual work with the body held, foot moving), with the foot
  // Jacobian taken by finite differences of the forward kinematics.
  std::mt19937 rng(21);
  const double L = 0.15, h = 1e-6;
  const Eigen::Vector2d P(0.0, -0.12);
  for (int t = 0; t < 20; ++t) {
    const HexapodLegAngles q = randomLeg(rng);
    Matrix3d foot_jac;
    for (int c = 0; c < 3; ++c) {
      Vector3d qp = q.asVector(), qm = q.asVector();
      qp(c) += h;
      qm(c) -= h;
      foot_jac.col(c) = (hexapodLegKinematics(L, P, {qp(0), qp(1), qp(2)}).foot -
                         hexapodLegKinematics(L, P, {qm(0), qm(1), qm(2)}).foot) / (2 * h);
    }
    const Vector3d f(3.0, -7.0, 40.0);
    const Vector3d r = hexapodLegKinematics(L, P, q).foot;
    Vector6d F;
    F << f, r.cross(f);
    const Vector3d tau = jointTorques(hexapodLegChain(L, P, q), F);
    EXPECT_LT((tau + foot_jac.transpose() * f).norm(), 1e-7 * (1.0 + tau.norm()));
    EXPECT_LT((hexapodFootForceToTorque(L, P, q) * f - tau).norm(), 1e-12 * (1.0 + tau.norm()));
  }
}

TEST(HexapodLeg, NaturalConstraintsMatchPrintedEq339AndTheFootBallJoint) {
  std::mt19937 rng(4);
  const HexapodGeometry g;
  for (int t = 0; t < 20; ++t) {
    const HexapodLegAngles q = randomLeg(rng);
    const Eigen::Vector2d& P = g.hip[t % 3];
    const Vector3d r = hexapodLegKinematics(g.L, P, q).foot;
    const Eigen::Matrix<double, 3, 6> N = pointFootConstraints(r);
    // CFS = moments: -(N^b)^-1 N^a.
    const Matrix3d nb = N.rightCols(3), na = N.leftCols(3);
    const Matrix3d m = -nb.inverse() * na;
    EXPECT_LT((m - printedEq339(g.L, P, q)).norm(), 1e-13);
    // A passive ball joint at the foot has axes e_k through r; their torques [e_k x r; -e_k]^T F
    // vanish exactly on N F = 0: the two row spaces coincide.
    Eigen::Matrix<double, 3, 6> foot_torque;
    for (int k = 0; k < 3; ++k) foot_torque.row(k) << Vector3d::Unit(k).cross(r).transpose(), -Vector3d::Unit(k).transpose();
    Eigen::Matrix<double, 6, 6> stacked;
    stacked << N, foot_torque;
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(stacked);
    EXPECT_EQ(lu.rank(), 3);
  }
}

TEST(HexapodLeg, StraightKneeIsReportedAsSingular) {
  HexapodGeometry g;
  TripodAngles a = {HexapodLegAngles{0.9, -0.4, 0.1}, HexapodLegAngles{-0.8, 0.6, 0.0}, HexapodLegAngles{0.0, 0.3, 0.2}};
  try {
    hexapodTripodProblem(g, a);
    FAIL() << "expected SingularConfiguration";
  } catch (const SingularConfiguration& e) {
    EXPECT_NE(e.name().find("leg 3 knee fully extended"), std::string::npos) << e.what();
  }
  // Foot straight under the hip (h1 = -k/2): the yaw joint cannot resist any foot force.
  a[2] = HexapodLegAngles{0.8, -0.4, 0.3};
  EXPECT_THROW(hexapodTripodProblem(g, a), SingularConfiguration);
}

// ---------------------------------------------------------------- tripod distribution --------

void expectConstraints(const ParallelProblem& problem, const VectorXd& f, const Vector6d& F, bool eq_3_33,
                       double tol) {
  Vector6d sum = Vector6d::Zero();
  for (int i = 0; i < 3; ++i) sum += f.segment<6>(6 * i);
  EXPECT_LT((sum - F).norm(), tol * F.norm()) << "sum f_i = F (2.11)";
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT((problem.paths[i].natural * f.segment<6>(6 * i)).norm(), tol * F.norm()) << "natural, leg " << i + 1;
  }
  const auto fx = [&](int leg) { return f(6 * (leg - 1) + 0); };
  const auto fy = [&](int leg) { return f(6 * (leg - 1) + 1); };
  EXPECT_NEAR(fx(3), fx(2), tol * F.norm()) << "3.31";
  EXPECT_NEAR(fy(3), fy(2), tol * F.norm()) << "3.32";
  if (eq_3_33) {
    EXPECT_NEAR(fy(1), 2.0 * fy(2), tol * F.norm()) << "3.33";
  }
}

TEST(HexapodTripod, ProblemHasThesisDimensions) {
  std::mt19937 rng(1);
  const HexapodGeometry g;
  const ParallelProblem pr = hexapodTripodProblem(g, randomStance(rng, g));
  EXPECT_EQ(pr.n, 6);
  EXPECT_EQ(pr.p(), 3);
  EXPECT_EQ(pr.unconstrainedCount(), 9);
  EXPECT_EQ(pr.redundancy(), 3);  // r = p d - n = 3 (3.30)
  EXPECT_EQ(pr.design.dependent.size(), 3u);
  EXPECT_NO_THROW(pr.validate());
  EXPECT_EQ(hexapodTripodProblem(g, randomStance(rng, g), false).design.dependent.size(), 2u);
}

TEST(HexapodTripod, ThreeMethodsAgreeAndSatisfyAllConstraints) {
  std::mt19937 rng(2026);
  HexapodGeometry g;
  for (int t = 0; t < 25; ++t) {
    const TripodAngles a = randomStance(rng, g);
    const Vector6d F = randomWrench(rng);
    const ParallelProblem pr = hexapodTripodProblem(g, a);
    const VectorXd sq = distributeSquare(pr, F);
    const VectorXd pa = distributePartitioned(pr, F);
    const VectorXd pi = distributePseudoInverse(pr, F);
    EXPECT_LT((sq - pa).norm(), 1e-9 * sq.norm()) << "t = " << t;
    EXPECT_LT((sq - pi).norm(), 1e-9 * sq.norm()) << "t = " << t;
    expectConstraints(pr, sq, F, true, 1e-10);
    expectConstraints(pr, pa, F, true, 1e-10);
    // Moments at each foot, stated directly from the kinematics: n_i = r_i x f_i.
    for (int i = 0; i < 3; ++i) {
      const Vector3d r = hexapodLegKinematics(g.L, g.hip[i], a[i]).foot;
      const Vector6d fi = pa.segment<6>(6 * i);
      EXPECT_LT((fi.tail<3>() - r.cross(fi.head<3>())).norm(), 1e-10 * F.norm());
    }
  }
}

TEST(HexapodTripod, PartitionedAgreesWithPrintedEq341To343) {
  // Reference solution built from the printed reduced system 3.41 (A^m - A^r B, entries s_ij),
  // then 3.42 (RFS from MFS) and 3.43 (moments): an independent route to the leg forces.
  std::mt19937 rng(77);
  HexapodGeometry g;
  for (int t = 0; t < 10; ++t) {
    const TripodAngles a = randomStance(rng, g);
    const Vector6d F = randomWrench(rng);
    const double L = g.L;
    std::array<double, 3> Px, Py, c21, s21, C, S;  // C = c_{h1+k} + c_h1, S = s_{h1+k} + s_h1
    for (int i = 0; i < 3; ++i) {
      Px[i] = g.hip[i].x();
      Py[i] = g.hip[i].y();
      c21[i] = std::cos(a[i].hip2);
      s21[i] = std::sin(a[i].hip2);
      C[i] = std::cos(a[i].hip1 + a[i].knee) + std::cos(a[i].hip1);
      S[i] = std::sin(a[i].hip1 + a[i].knee) + std::sin(a[i].hip1);
    }
    const double s42 = Py[0] + L * c21[0] * S[0];
    // s44 as printed: -2L s_h11 s_k1 - ... + 2L c_h11 (c_k1 + 1) = 2 L C_1 + L C_2 + L C_3
    double s44 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double w = i == 0 ? 2.0 : 1.0;
      s44 += w * (-L * std::sin(a[i].hip1) * std::sin(a[i].knee) + L * std::cos(a[i].hip1) * (std::cos(a[i].knee) + 1));
    }
    const double s45 = Py[1] + L * c21[1] * S[1], s46 = Py[2] + L * c21[2] * S[2];
    const double s51 = -L * std::cos(a[0].hip1 + a[0].knee) - L * std::cos(a[0].hip1);
    const double s52 = -Px[0] + L * s21[0] * S[0];
    double s53 = 0.0;
    for (int i = 1; i < 3; ++i)
      s53 += L * std::cos(a[i].hip1) * (-std::cos(a[i].knee) - 1) + L * std::sin(a[i].hip1) * std::sin(a[i].knee);
    const double s55 = -Px[1] + L * s21[1] * (std::sin(a[1].hip1) * (std::cos(a[1].knee) + 1) + std::cos(a[1].hip1) * std::sin(a[1].knee));
    const double s56 = -Px[2] + L * s21[2] * S[2];
    const double s61 = -Py[0] - L * c21[0] * S[0];
    const double s63 = -Py[1] - Py[2] - L * c21[1] * S[1] - L * c21[2] * S[2];
    const double s64 = 2 * Px[0] + Px[1] + Px[2] - 2 * L * s21[0] * S[0] - L * s21[1] * S[1] - L * s21[2] * S[2];
    Eigen::Matrix<double, 6, 6> m;
    m << 1, 0, 2, 0, 0, 0,  //
        0, 0, 0, 4, 0, 0,   //
        0, 1, 0, 0, 1, 1,   //
        0, s42, 0, s44, s45, s46,  //
        s51, s52, s53, 0, s55, s56,  //
        s61, 0, s63, s64, 0, 0;
    const Vector6d mfs = m.fullPivLu().solve(F);  // f_x1 f_z1 f_x2 f_y2 f_z2 f_z3
    // 3.42: f_x3 = f_x2, f_y3 = f_y2, f_y1 = 2 f_y2.
    const std::array<Vector3d, 3> force = {Vector3d(mfs(0), 2 * mfs(3), mfs(1)), Vector3d(mfs(2), mfs(3), mfs(4)),
                                           Vector3d(mfs(2), mfs(3), mfs(5))};
    const VectorXd pa = distributePartitioned(hexapodTripodProblem(g, a), F);
    for (int i = 0; i < 3; ++i) {
      Vector6d expected;
      expected << force[i], printedEq339(L, g.hip[i], a[i]) * force[i];  // 3.43
      EXPECT_LT((pa.segment<6>(6 * i) - expected).norm(), 1e-9 * pa.norm()) << "t = " << t << ", leg " << i + 1;
    }
  }
}

TEST(HexapodTripod, SymmetricStanceUnderPureWeightSharesByHand) {
  // Legs 2 and 3 mirror each other about the y-z plane (hips at x = +-0.2, same angles, yaw 0), and
  // leg 1's foot mirrors theirs about the x-z plane.  A pure vertical force W through {B}'s origin is
  // then carried by vertical foot forces alone (they satisfy 3.31-3.33 trivially), with moment balance
  // about x and y giving f_z1 = W / 2, f_z2 = f_z3 = W / 4, and the yaw torques are zero.
  HexapodGeometry g;
  g.L = 0.15;
  g.hip = {Eigen::Vector2d(0.0, -0.12), Eigen::Vector2d(0.2, 0.12), Eigen::Vector2d(-0.2, 0.12)};
  const TripodAngles a = {HexapodLegAngles{0.9, -0.6, 0.0}, HexapodLegAngles{-0.9, 0.6, 0.0},
                          HexapodLegAngles{-0.9, 0.6, 0.0}};
  const double W = 90.0;
  Vector6d F;
  F << 0, 0, W, 0, 0, 0;
  for (DistributionMethod m : {DistributionMethod::Square, DistributionMethod::Partitioned, DistributionMethod::PseudoInverse}) {
    const TripodForces out = hexapodTripodForces(g, a, F, m);
    const std::array<double, 3> share = {W / 2, W / 4, W / 4};
    for (int i = 0; i < 3; ++i) {
      const Vector3d r = hexapodLegKinematics(g.L, g.hip[i], a[i]).foot;
      Vector6d expected;
      expected << 0, 0, share[i], r.y() * share[i], -r.x() * share[i], 0;
      EXPECT_LT((out.force[i] - expected).norm(), 1e-10 * W) << "leg " << i + 1 << ": " << out.force[i].transpose();
      // Hand torques for f = (0, 0, z) through the foot: tau = -(d r_z / d Theta) z with
      // r_z = -L (c_h1 + c_h1k):  tau_k = -z L s_h1k,  tau_h1 = -z L (s_h1 + s_h1k),  tau_h2 = 0.
      const double s1 = std::sin(a[i].hip1), s1k = std::sin(a[i].hip1 + a[i].knee);
      EXPECT_NEAR(out.torque[i](0), -share[i] * g.L * s1k, 1e-10 * W);
      EXPECT_NEAR(out.torque[i](1), -share[i] * g.L * (s1 + s1k), 1e-10 * W);
      EXPECT_NEAR(out.torque[i](2), 0.0, 1e-10 * W);
    }
  }
}

TEST(HexapodTripod, JointTorquesAreJacobianTransposeOfEachLegsForce) {
  std::mt19937 rng(9);
  HexapodGeometry g;
  for (int t = 0; t < 10; ++t) {
    const TripodAngles a = randomStance(rng, g);
    const Vector6d F = randomWrench(rng);
    const TripodForces out = hexapodTripodForces(g, a, F);
    for (int i = 0; i < 3; ++i) {
      // via the printed 3.25 and via the foot force (tau = -(dr/dTheta)^T f, using the closed-form
      // derivative of the foot position).
      EXPECT_LT((out.torque[i] - printedEq325(g.L, g.hip[i], a[i]) * out.force[i]).norm(), 1e-10 * F.norm());
      const HexapodLegAngles& q = a[i];
      const double s1 = std::sin(q.hip1), c1 = std::cos(q.hip1), s1k = std::sin(q.hip1 + q.knee),
                   c1k = std::cos(q.hip1 + q.knee), s2 = std::sin(q.hip2), c2 = std::cos(q.hip2), L = g.L;
      Matrix3d dr;  // columns d/dk, d/dh1, d/dh2 of (P_x - L s2 S, P_y + L c2 S, -L (c1 + c1k))
      dr << -L * s2 * c1k, -L * s2 * (c1 + c1k), -L * c2 * (s1 + s1k),  //
          L * c2 * c1k, L * c2 * (c1 + c1k), -L * s2 * (s1 + s1k),      //
          L * s1k, L * (s1 + s1k), 0.0;
      EXPECT_LT((out.torque[i] + dr.transpose() * out.force[i].head<3>()).norm(), 1e-10 * F.norm());
    }
  }
}

TEST(HexapodTripod, PseudoInverseWithoutEq333KeepsTheRemainingConstraints) {
  std::mt19937 rng(31);
  HexapodGeometry g;
  int differs = 0;
  for (int t = 0; t < 20; ++t) {
    const TripodAngles a = randomStance(rng, g);
    const Vector6d F = randomWrench(rng);
    const ParallelProblem pr = hexapodTripodProblem(g, a, false);
    EXPECT_THROW(distributeSquare(pr, F), std::invalid_argument);
    EXPECT_THROW(distributePartitioned(pr, F), std::invalid_argument);
    const VectorXd f = distributePseudoInverse(pr, F);
    expectConstraints(pr, f, F, false, 1e-10);
    if (std::abs(f(1) - 2.0 * f(7)) > 1e-6 * F.norm()) ++differs;
    // Minimum norm over the 7 free components (f_x1 f_y1 f_z1 f_x2 f_y2 f_z2 f_z3): they must lie
    // in the row space of the map A from them to the total wrench (built here from n = r x f).
    std::array<Vector3d, 3> r;
    for (int i = 0; i < 3; ++i) r[i] = hexapodLegKinematics(g.L, g.hip[i], a[i]).foot;
    Eigen::Matrix<double, 6, 7> A;
    for (int j = 0; j < 7; ++j) {
      Eigen::Matrix<double, 7, 1> e = Eigen::Matrix<double, 7, 1>::Unit(j);
      std::array<Vector3d, 3> fl = {Vector3d(e(0), e(1), e(2)), Vector3d(e(3), e(4), e(5)), Vector3d(e(3), e(4), e(6))};
      Vector6d w = Vector6d::Zero();
      for (int i = 0; i < 3; ++i) w += (Vector6d() << fl[i], r[i].cross(fl[i])).finished();
      A.col(j) = w;
    }
    Eigen::Matrix<double, 7, 1> free;
    free << f(0), f(1), f(2), f(6), f(7), f(8), f(14);
    EXPECT_LT((A * free - F).norm(), 1e-10 * F.norm());
    const Eigen::Matrix<double, 7, 7> null_proj =
        Eigen::Matrix<double, 7, 7>::Identity() - A.transpose() * (A * A.transpose()).inverse() * A;
    EXPECT_LT((null_proj * free).norm(), 1e-9 * free.norm()) << "not the minimum-norm solution";
  }
  EXPECT_GT(differs, 15);  // 3.33 really was dropped
}

}  // namespace
}  // namespace vmc
