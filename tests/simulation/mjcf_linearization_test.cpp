// simulation/linearization: M, D, K of MJCF robots at a pose against closed forms (a pendulum
// with MJCF damping and spring, the double pendulum, its tip in task space) and Spring Turkey's
// leg with the foot pinned against the kinematics of thesis eqs 3.1-3.2.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "models/mechanisms/spring_turkey.hpp"
#include "models/parameter_error.hpp"
#include "simulation/linearization/mjcf_linearization.hpp"

namespace vmc {
namespace {

constexpr double kG = 9.81;

/// A 2 kg point-like bob on a 0.7 m massless rod (inertia 0.01 about its centre), hinge damping
/// 0.3 N m s/rad and stiffness 4 N m/rad, armature 0.05 kg m^2.
std::shared_ptr<const RobotModel> pendulum() {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "vmc_linearization_pendulum.xml";
  std::ofstream(path) << R"(<mujoco><compiler angle="radian"/><option gravity="0 0 -9.81"/>
  <worldbody><body name="arm"><joint name="swing" type="hinge" axis="0 1 0" damping="0.3" stiffness="4" armature="0.05"/>
  <inertial pos="0 0 -0.7" mass="2" diaginertia="0.01 0.01 0.01"/><site name="bob" pos="0 0 -0.7"/></body></worldbody></mujoco>)";
  return RobotModel::load(path.string());
}

TEST(MjcfLinearization, PendulumMatchesClosedFormWithMjcfDampingAndSpring) {
  for (double theta0 : {0.0, 0.6, 2.5}) {
    MjcfLinearizationRequest r;
    r.qpos = Eigen::VectorXd::Constant(1, theta0);
    const MjcfLinearization lin = linearizeMjcf(pendulum(), r);
    ASSERT_EQ(lin.coordinates, std::vector<std::string>{"swing"});
    EXPECT_TRUE(lin.rotary[0]);
    EXPECT_NEAR(lin.mass(0, 0), 0.01 + 2.0 * 0.49 + 0.05, 1e-12);
    EXPECT_NEAR(lin.damping(0, 0), 0.3, 1e-15);
    // Hanging down at 0: K = m g l cos(theta0) + k_joint (inverted beyond pi/2: K_g < 0).
    EXPECT_NEAR(lin.stiffness(0, 0), 2.0 * kG * 0.7 * std::cos(theta0) + 4.0, 1e-6);
  }
}

TEST(MjcfLinearization, PendulumBobAlongXIsTheMassOverCos) {
  // A hinge about +y turns -z toward -x: x = -l sin(theta), J = -l cos(theta), Lambda = H / J^2, K_x = K / J^2.
  const double theta0 = 0.4, l = 0.7;
  MjcfLinearizationRequest r;
  r.qpos = Eigen::VectorXd::Constant(1, theta0);
  r.frame = "bob";
  r.directions = {Eigen::Vector3d::UnitX()};
  const MjcfLinearization lin = linearizeMjcf(pendulum(), r);
  const double j = -l * std::cos(theta0), h = 0.01 + 2.0 * l * l + 0.05;
  EXPECT_EQ(lin.coordinates, std::vector<std::string>{"bob.x"});
  EXPECT_FALSE(lin.rotary[0]);
  EXPECT_NEAR(lin.mass(0, 0), h / (j * j), 1e-10);
  EXPECT_NEAR(lin.damping(0, 0), 0.3 / (j * j), 1e-10);
  EXPECT_NEAR(lin.stiffness(0, 0), (2.0 * kG * l * std::cos(theta0) + 4.0) / (j * j), 1e-6);
  EXPECT_NEAR(lin.task_to_joint(0, 0), 1.0 / j, 1e-12);
}

/// Two 1 m, 1 kg uniform rods (double_pendulum.xml), angles q1, q2 from hanging down.
Eigen::Matrix2d doublePendulumMass(double q2) {
  const double i = 1.0 / 12.0, c = std::cos(q2);
  Eigen::Matrix2d m;
  m << 2 * i + 0.25 + 1.0 + 0.25 + c, i + 0.25 + 0.5 * c, i + 0.25 + 0.5 * c, i + 0.25;
  return m;
}
Eigen::Matrix2d doublePendulumGravityStiffness(double q1, double q2) {
  // V = -g (1.5 cos q1 + 0.5 cos(q1 + q2)): K = Hessian of V.
  Eigen::Matrix2d k;
  const double c12 = 0.5 * kG * std::cos(q1 + q2);
  k << 1.5 * kG * std::cos(q1) + c12, c12, c12, c12;
  return k;
}

TEST(MjcfLinearization, DoublePendulumJointAndTaskSpaceMatchClosedForms) {
  const double q1 = 0.3, q2 = 0.9;
  MjcfLinearizationRequest r;
  r.qpos = Eigen::Vector2d(q1, q2);
  const auto model = RobotModel::load("double_pendulum");
  const MjcfLinearization joint = linearizeMjcf(model, r);
  EXPECT_LT((joint.mass - doublePendulumMass(q2)).norm(), 1e-12);
  EXPECT_LT((joint.stiffness - doublePendulumGravityStiffness(q1, q2)).norm(), 1e-6);
  EXPECT_LT(joint.stiffness_asymmetry, 1e-6);
  EXPECT_EQ(joint.damping.norm(), 0.0);

  // Tip at (-sin q1 - sin(q1 + q2), -cos q1 - cos(q1 + q2)) in (x, z); square J: Lambda = J^-T H J^-1.
  r.frame = "tip";
  r.directions = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
  const MjcfLinearization task = linearizeMjcf(model, r);
  Eigen::Matrix2d j;
  j << -std::cos(q1) - std::cos(q1 + q2), -std::cos(q1 + q2), std::sin(q1) + std::sin(q1 + q2), std::sin(q1 + q2);
  const Eigen::Matrix2d ji = j.inverse();
  EXPECT_LT((task.mass - ji.transpose() * doublePendulumMass(q2) * ji).norm(), 1e-9);
  EXPECT_LT((task.stiffness - ji.transpose() * doublePendulumGravityStiffness(q1, q2) * ji).norm(), 1e-5);
  EXPECT_LT((task.task_to_joint - ji).norm(), 1e-10);
  EXPECT_EQ(task.coordinates, (std::vector<std::string>{"tip.x", "tip.z"}));

  // One direction of two joints: Lambda = 1 / (j H^-1 j^T), the elbow free.
  r.directions = {Eigen::Vector3d::UnitX()};
  const MjcfLinearization along_x = linearizeMjcf(model, r);
  const Eigen::RowVector2d jx = j.row(0);
  EXPECT_NEAR(along_x.mass(0, 0), 1.0 / (jx * doublePendulumMass(q2).inverse() * jx.transpose())(0, 0), 1e-10);
}

TEST(MjcfLinearization, SpringTurkeyLegWithItsFootPinnedFollowsEquations31To32) {
  // Single support on the left foot, pitch locked: the hip point (x, z) moves the hip and knee
  // as the closed-form leg (eq 3.2, springTurkeyFootJacobian) says, dq = -J_leg^-1 dX, whatever
  // the inertia; and Lambda is T^T H T over (root_x, root_z, hip, knee), T = [I; -J_leg^-1].
  const auto model = RobotModel::load("spring_turkey");
  const SpringTurkeyGeometry g;
  const SpringTurkeyLegJoints leg{0.0, -0.5, 1.1};
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q << 0.0, 0.5, 0.0, leg.hip_rad, leg.knee_rad, 0.2, 0.4;
  MjcfLinearizationRequest r;
  r.qpos = q;
  r.joints = {"root_x", "root_z", "left_hip", "left_knee"};
  r.pinned_sites = {"left_foot"};
  r.frame = "torso";
  r.directions = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
  const MjcfLinearization lin = linearizeMjcf(model, r);
  const Eigen::Matrix2d j_leg = springTurkeyFootJacobian(g, leg).rightCols<2>();  // d(foot - hip)/d(hip, knee)
  const Eigen::Matrix2d dq_dx = -j_leg.inverse();  // foot still: d(hip) = -d(foot - hip)
  EXPECT_LT((lin.task_to_joint.bottomRows<2>() - dq_dx).norm(), 1e-9) << lin.task_to_joint;
  EXPECT_LT((lin.task_to_joint.topRows<2>() - Eigen::Matrix2d::Identity()).norm(), 1e-9);

  RobotData data(model);
  data.setState(q, Eigen::VectorXd::Zero(7));
  const Eigen::MatrixXd h = data.massMatrix();
  const std::vector<int> dofs = {0, 1, 3, 4};
  Eigen::Matrix4d hs;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) hs(a, b) = h(dofs[a], dofs[b]);
  Eigen::Matrix<double, 4, 2> t;
  t << Eigen::Matrix2d::Identity(), dq_dx;
  EXPECT_LT((lin.mass - t.transpose() * hs * t).norm(), 1e-9 * lin.mass.norm());
}

TEST(MjcfLinearization, BadRequestsNameTheField) {
  const auto model = RobotModel::load("double_pendulum");
  MjcfLinearizationRequest r;
  r.qpos = Eigen::Vector2d(0.1, 0.2);
  const auto field = [&](MjcfLinearizationRequest bad) {
    try {
      linearizeMjcf(model, bad);
    } catch (const ParameterError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  MjcfLinearizationRequest b = r;
  b.qpos = Eigen::Vector3d::Zero();
  EXPECT_EQ(field(b), "--pose");
  b = r, b.joints = {"knee"};
  EXPECT_EQ(field(b), "--joints");
  b = r, b.frame = "nowhere", b.directions = {Eigen::Vector3d::UnitX()};
  EXPECT_EQ(field(b), "--frame");
  b = r, b.frame = "tip";
  EXPECT_EQ(field(b), "--direction");
  // The tip cannot move along y (hinges about y): Lambda would be singular.
  b = r, b.frame = "tip", b.directions = {Eigen::Vector3d::UnitY()};
  EXPECT_EQ(field(b), "--direction");
  b = r, b.pinned_sites = {"tip"};
  EXPECT_EQ(field(b), "--pin");
}

}  // namespace
}  // namespace vmc
