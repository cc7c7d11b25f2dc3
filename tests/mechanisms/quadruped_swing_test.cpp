// Zhang et al. 2016 swing phase (section 4.1): the foot path of eqs 29-30 is continuous in position
// and velocity at every phase boundary, its velocity is the derivative of its position, it starts,
// peaks and lands where the paper says; the landing point of eqs 27-28.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "models/mechanisms/quadruped_swing.hpp"

namespace vmc {
namespace {

struct Case {
  double x0, xd0, x_T, z0, z_h, T;
};

std::vector<Case> randomCases() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-0.3, 0.3), v(-1.5, 1.5), z0(-0.65, -0.55), lift(0.05, 0.2), T(0.2, 0.8);
  std::vector<Case> cases = {{0.2, -0.5, 0.575, -0.6, -0.5, 0.5}};  // a front foot at 0.5 m/s, Table 2's T_f and z_h
  for (int i = 0; i < 20; ++i) {
    const double z = z0(rng);
    cases.push_back({x(rng), v(rng), x(rng), z, z + lift(rng), T(rng)});
  }
  return cases;
}

// Limits from either side of a boundary: the pieces meet when these agree.
constexpr double kSide = 1e-12;

TEST(QuadrupedSwing, HorizontalPathIsContinuousInPositionAndVelocityAtQuarterAndThreeQuarters) {
  for (const Case& c : randomCases())
    for (double boundary : {0.25 * c.T, 0.75 * c.T}) {
      const AxisReference before = swingHorizontal(c.x0, c.xd0, c.x_T, c.T, boundary - kSide);
      const AxisReference after = swingHorizontal(c.x0, c.xd0, c.x_T, c.T, boundary + kSide);
      EXPECT_NEAR(before.position, after.position, 1e-10) << "t = " << boundary << " of T = " << c.T;
      EXPECT_NEAR(before.velocity, after.velocity, 1e-8) << "t = " << boundary << " of T = " << c.T;
    }
}

TEST(QuadrupedSwing, VerticalPathIsContinuousInPositionAndVelocityAtHalfAndAtTouchdownTime) {
  for (const Case& c : randomCases())
    for (double boundary : {0.5 * c.T, c.T}) {
      const AxisReference before = swingVertical(c.z0, c.z_h, c.T, boundary - kSide);
      const AxisReference after = swingVertical(c.z0, c.z_h, c.T, boundary + kSide);
      EXPECT_NEAR(before.position, after.position, 1e-10);
      EXPECT_NEAR(before.velocity, after.velocity, 1e-8);
    }
}

TEST(QuadrupedSwing, PathsPassThroughThePaperPoints) {
  for (const Case& c : randomCases()) {
    // Eq 29: starts at x0 moving at xd0, back at x0 at T/4 moving at -xd0 (the slight pull-back),
    // at x_T at rest from 3T/4.
    const AxisReference start = swingHorizontal(c.x0, c.xd0, c.x_T, c.T, 0.0);
    EXPECT_NEAR(start.position, c.x0, 1e-12);
    EXPECT_NEAR(start.velocity, c.xd0, 1e-12);
    const AxisReference quarter = swingHorizontal(c.x0, c.xd0, c.x_T, c.T, 0.25 * c.T);
    EXPECT_NEAR(quarter.position, c.x0, 1e-12);
    EXPECT_NEAR(quarter.velocity, -c.xd0, 1e-12);
    for (double t : {0.75 * c.T, c.T, 2.0 * c.T}) {
      const AxisReference land = swingHorizontal(c.x0, c.xd0, c.x_T, c.T, t);
      EXPECT_NEAR(land.position, c.x_T, 1e-12);
      EXPECT_NEAR(land.velocity, 0.0, 1e-12);
    }
    // Eq 30: lifts from z0 at rest, apex z_h at rest at T/2, z0 again at T and still descending.
    const AxisReference lift = swingVertical(c.z0, c.z_h, c.T, 0.0);
    EXPECT_NEAR(lift.position, c.z0, 1e-12);
    EXPECT_NEAR(lift.velocity, 0.0, 1e-12);
    const AxisReference apex = swingVertical(c.z0, c.z_h, c.T, 0.5 * c.T);
    EXPECT_NEAR(apex.position, c.z_h, 1e-12);
    EXPECT_NEAR(apex.velocity, 0.0, 1e-12);
    const AxisReference down = swingVertical(c.z0, c.z_h, c.T, c.T);
    EXPECT_NEAR(down.position, c.z0, 1e-12);
    EXPECT_LT(down.velocity, 0.0);
    EXPECT_LT(swingVertical(c.z0, c.z_h, c.T, 1.2 * c.T).position, c.z0);  // Figure 4's late touchdown D3
  }
}

TEST(QuadrupedSwing, VelocityIsTheDerivativeOfPositionInsideEveryPiece) {
  const double h = 1e-6;
  for (const Case& c : randomCases())
    for (double s : {0.1, 0.2, 0.3, 0.45, 0.55, 0.7, 0.8, 0.95, 1.1}) {
      const double t = s * c.T;
      const double dx = (swingHorizontal(c.x0, c.xd0, c.x_T, c.T, t + h).position -
                         swingHorizontal(c.x0, c.xd0, c.x_T, c.T, t - h).position) / (2 * h);
      EXPECT_NEAR(swingHorizontal(c.x0, c.xd0, c.x_T, c.T, t).velocity, dx, 1e-6) << "t/T = " << s;
      const double dz = (swingVertical(c.z0, c.z_h, c.T, t + h).position - swingVertical(c.z0, c.z_h, c.T, t - h).position) / (2 * h);
      EXPECT_NEAR(swingVertical(c.z0, c.z_h, c.T, t).velocity, dz, 1e-6) << "t/T = " << s;
    }
}

TEST(QuadrupedSwing, TrajectoryPlansYLikeXAndZByEq30) {
  SwingTrajectory w;
  w.start_m = {0.3, 0.2, -0.6};
  w.start_velocity_m_s = {-0.5, 0.1, 0.3};  // the z rate is not used: eq 30 starts at rest
  w.target_m = {0.6, 0.15};
  w.apex_z_m = -0.48;
  w.duration_s = 0.4;
  for (double t : {0.0, 0.05, 0.1, 0.2, 0.33, 0.45}) {
    Eigen::Vector3d p, v;
    w.reference(t, &p, &v);
    EXPECT_DOUBLE_EQ(p.x(), swingHorizontal(0.3, -0.5, 0.6, 0.4, t).position);
    EXPECT_DOUBLE_EQ(p.y(), swingHorizontal(0.2, 0.1, 0.15, 0.4, t).position);
    EXPECT_DOUBLE_EQ(v.y(), swingHorizontal(0.2, 0.1, 0.15, 0.4, t).velocity);
    EXPECT_DOUBLE_EQ(p.z(), swingVertical(-0.6, -0.48, 0.4, t).position);
    EXPECT_DOUBLE_EQ(v.z(), swingVertical(-0.6, -0.48, 0.4, t).velocity);
  }
}

TEST(QuadrupedSwing, FootPlacementOfEqs27And28FromTheHip) {
  const QuadrupedGeometry g;
  // Front left hip at (0.45, 0.175): x_T = v_xd T_s / 2, y_T = v_y T_s / 2 + k_vy (v_y - v_yd).
  const Eigen::Vector2d p = footPlacement(g, Leg::FL, 0.5, 0.3, 0.25, 0.5, 0.05);
  EXPECT_NEAR(p.x(), 0.45 + 0.5 * 0.5 / 2, 1e-15);
  EXPECT_NEAR(p.y(), 0.175 + 0.3 * 0.5 / 2 + 0.05 * (0.3 - 0.25), 1e-15);
  const Eigen::Vector2d q = footPlacement(g, Leg::HR, 0.0, -0.1, 0.0, 0.25, 0.05);
  EXPECT_NEAR(q.x(), -0.45, 1e-15);
  EXPECT_NEAR(q.y(), -0.175 - 0.1 * 0.25 / 2 - 0.05 * 0.1, 1e-15);
}

}  // namespace
}  // namespace vmc
