// Thesis chapter 4 on the simulated foot: virtual model control rises onto the toes, blind inverse
// kinematics lifts the toes instead; and the controllers' pieces against their closed forms.
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "models/mechanisms/foot_kinematics.hpp"
#include "simulation/controllers/foot_controllers.hpp"
#include "simulation/scenarios/scenario_runner.hpp"
#include "simulation_test_support.hpp"

namespace vmc {
namespace {

using test::describe;
using test::metric;

const FootGeometry kLinks{};

double at(const TraceTable& t, size_t row, const std::string& column) { return t.rows[row][t.column(column)]; }

/// Sensors of the foot at rest: joint angles (toe, ankle), the root hinge's theta_f, switches.
Sensors footSensors(double t, double toe, double ankle, double foot, bool heel_down) {
  Sensors s;
  s.t_s = t;
  s.joint_angles_rad = Eigen::Vector2d(toe, ankle);
  s.joint_rates_rad_s = Eigen::Vector2d::Zero();
  s.body_pitch_rad = foot;
  s.foot_contact = {true, true, heel_down};
  return s;
}

const Eigen::Vector2d kAnkleOfFlatFoot(-0.1, 0.0);

/// Lean 0.6 rad forward about the ankle over 0.3-1.1 s, then rise to (0.13, 0.27) m over 0.9-2.9 s.
FootTopSchedule simpleSchedule() {
  FootTopSchedule s;
  s.start_m = kAnkleOfFlatFoot + 0.3 * Eigen::Vector2d(std::sin(0.2), std::cos(0.2));
  const Eigen::Vector2d over_ball = kAnkleOfFlatFoot + 0.3 * Eigen::Vector2d(std::sin(0.8), std::cos(0.8));
  s.moves = {{0.3, 0.8, over_ball, kAnkleOfFlatFoot}, {0.9, 2.0, Eigen::Vector2d(0.13, 0.27), std::nullopt}};
  return s;
}

/// Each scenario is simulated once for all the tests that read it.
const ScenarioRun& defaultRun(const std::string& name) {
  static std::map<std::string, ScenarioRun> runs;
  auto it = runs.find(name);
  if (it == runs.end()) it = runs.emplace(name, runScenario(findScenario(name), {})).first;
  return it->second;
}

// ----------------------------------------------------------------------------------------------
// The scenarios (thesis chapter 4)

TEST(FootScenarios, VirtualModelControlRisesOntoTheToes) {
  const ScenarioRun& run = defaultRun("foot-vmc");
  ASSERT_TRUE(run.sim.complete) << run.sim.failure;
  EXPECT_TRUE(run.pass) << describe(run);

  // "Up on its toes": at the end the heel is up, toe tip and ball carry the foot.
  const TraceTable& t = run.sim.trace;
  const size_t last = t.rows.size() - 1;
  EXPECT_GT(at(t, last, "heel_gap_m"), 0.03);
  EXPECT_LT(at(t, last, "toe_tip_gap_m"), 0.001);
  EXPECT_LT(at(t, last, "ball_gap_m"), 0.001);
  EXPECT_EQ(at(t, last, "state"), FootVmcController::kOnToes);
  // The toe tip never left the ground after the start, and the reaction frame switched to the toe.
  EXPECT_LE(metric(run, "toe_tip_gap_max_m"), 0.005);
  EXPECT_LT(metric(run, "t_toe_actuated_s"), metric(run, "t_heel_off_s"));
}

TEST(FootScenarios, OnTheToesTheToeJointTravelsAgainstItsTorque) {
  // Section 4.1: the virtual spring's toe torque "would seem to cause the toe angle to increase ...
  // however, the joint will indeed travel against the applied torque (decrease in angle), thereby
  // producing negative work".
  const ScenarioRun& run = defaultRun("foot-vmc");
  const TraceTable& t = run.sim.trace;
  int against = 0;
  double work = 0.0;
  for (size_t i = 1; i < t.rows.size(); ++i) {
    if (at(t, i, "state") != FootVmcController::kOnToes) continue;
    const double tau = at(t, i, "tau_toe"), rate = at(t, i, "qd_toe");
    EXPECT_GE(tau, -1e-9) << "the toe only presses its tip down, t = " << at(t, i, "t_s");
    if (tau > 0.05 && rate < -0.05) ++against;
    work += tau * rate * (at(t, i, "t_s") - at(t, i - 1, "t_s"));
  }
  EXPECT_GT(against, 50);  // > 0.25 s of rows at the 5 ms trace period
  EXPECT_LT(work, -0.05);  // net negative work on the toes (J)
  EXPECT_LT(metric(run, "toe_work_negative_j"), -0.05);
}

TEST(FootScenarios, BlindInverseKinematicsLiftsTheToes) {
  const ScenarioRun& run = defaultRun("foot-ik");
  ASSERT_TRUE(run.sim.complete) << run.sim.failure;
  EXPECT_TRUE(run.pass) << describe(run);  // pass: the failure of section 4.1 was reproduced

  const TraceTable& t = run.sim.trace;
  const size_t last = t.rows.size() - 1;
  EXPECT_GT(metric(run, "toe_tip_gap_max_m"), 0.02);   // toes up ...
  EXPECT_LT(metric(run, "heel_height_max_m"), 0.005);  // ... heel never up
  EXPECT_GT(metric(run, "top_error_final_m"), 0.1);
  // The toe servo reached its angle by turning the toe link up: theta_f follows theta_t.
  EXPECT_NEAR(at(t, last, "q_toe"), at(t, last, "q_set_toe"), 0.02);
  EXPECT_NEAR(at(t, last, "q_root_pitch"), at(t, last, "q_toe"), 0.02);
  // Its toe torque opposes the joint-angle error, the opposite sign of the virtual model's.
  double most_negative = 0.0;
  for (size_t i = 0; i < t.rows.size(); ++i) most_negative = std::min(most_negative, at(t, i, "tau_toe"));
  EXPECT_LT(most_negative, -0.005);
}

// ----------------------------------------------------------------------------------------------
// The controllers' pieces

TEST(FootControllers, InverseKinematicsInvertsEquation3_18) {
  for (double toe : {0.0, -0.3, -0.8})
    for (double ankle : {-1.2, -1.8, -2.4}) {
      const Eigen::Vector2d X = footChain(kLinks, Eigen::Vector2d(toe, ankle), 0.0).X;
      const Eigen::Vector2d q = footInverseKinematics(kLinks, Eigen::Vector2d(X(0), X(1)));
      EXPECT_NEAR(q(0), toe, 1e-9);
      EXPECT_NEAR(q(1), ankle, 1e-9);
    }
  EXPECT_THROW(footInverseKinematics(kLinks, Eigen::Vector2d(0.5, 0.0)), SingularConfiguration);
}

TEST(FootControllers, TopFromTheToeJointDependsOnlyOnBodyAndAnkleAngles) {
  // Eq 3.21 in theta_b = theta_f - theta_t - theta_a: the toe link rocking (theta_f and theta_t
  // turning together) moves neither the top nor its rate, nor the torque map.
  FootMeasurement a, b;
  a.angles = {-0.4, -1.9, 0.0};
  a.joint_rates_rad_s = Eigen::Vector2d(-0.5, 0.7);
  b = a;
  b.angles.toe_rad += 0.05;
  b.angles.foot_rad += 0.05;
  b.joint_rates_rad_s(0) += 3.0;
  b.foot_rate_rad_s += 3.0;
  const FootTopState sa = footTopState(kLinks, a), sb = footTopState(kLinks, b);
  EXPECT_LT((sa.X_m - sb.X_m).norm(), 1e-12);
  EXPECT_LT((sa.X_dot_m_s - sb.X_dot_m_s).norm(), 1e-12);
  const Eigen::Vector2d f(8.0, 25.0);
  EXPECT_LT((sa.J_O.transpose() * f - sb.J_O.transpose() * f).norm(), 1e-12);
  EXPECT_NEAR(a.body_rad(), a.angles.foot_rad - a.angles.toe_rad - a.angles.ankle_rad, 1e-15);
}

TEST(FootControllers, TopRateIsTheTimeDerivativeOfTheTop) {
  FootMeasurement m;
  m.angles = {-0.3, -2.0, 0.04};
  m.joint_rates_rad_s = Eigen::Vector2d(-0.6, 0.9);
  m.foot_rate_rad_s = 0.4;
  const double h = 1e-6;
  FootMeasurement later = m;
  later.angles.toe_rad += h * m.joint_rates_rad_s(0);
  later.angles.ankle_rad += h * m.joint_rates_rad_s(1);
  later.angles.foot_rad += h * m.foot_rate_rad_s;
  const Eigen::Vector2d numeric = (footTopState(kLinks, later).X_m - footTopState(kLinks, m).X_m) / h;
  EXPECT_LT((numeric - footTopState(kLinks, m).X_dot_m_s).norm(), 1e-5);
}

TEST(FootControllers, ScheduleIsSmoothAndTheLeanFollowsTheArcAboutTheAnkle) {
  const FootTopSchedule s = simpleSchedule();
  EXPECT_LT((s.position(0.0) - s.start_m).norm(), 1e-15);
  EXPECT_LT((s.position(5.0) - s.finalPosition()).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(s.endTime(), 2.9);
  for (double t = 0.31; t < 0.9; t += 0.05)  // before the rise starts: on the circle the top can follow
    EXPECT_NEAR((s.position(t) - kAnkleOfFlatFoot).norm(), 0.3, 1e-12);
  for (double t = 0.0; t < 3.2; t += 0.07) {
    const Eigen::Vector2d numeric = (s.position(t + 1e-6) - s.position(t - 1e-6)) / 2e-6;
    EXPECT_LT((numeric - s.velocity(t)).norm(), 1e-6) << "t = " << t;
  }
}

TEST(FootControllers, ToeUnactuatedOnTheHeelThenTheFullEquation3_24) {
  FootVmcGains gains;
  gains.toe_torque_min_n_m = -100.0;  // the toe window aside, to compare with J^T F
  gains.toe_torque_max_n_m = 100.0;
  FootVmcController vmc(kLinks, simpleSchedule(), gains);
  const double toe = -0.02, ankle = -2.2, foot = -0.02;
  Sensors s = footSensors(1.0, toe, ankle, foot, true);
  vmc.update(s);
  const Command heel = vmc.evaluate(s);
  FootMeasurement m = measureFoot(s, {});
  const FootTopState top = footTopState(kLinks, m);
  const Eigen::Vector2d force(heel.diagnostics[4], heel.diagnostics[5]);
  const Eigen::Vector2d full = top.J_O.transpose() * force;
  EXPECT_EQ(heel.torque_n_m(0), 0.0);                    // reaction frame at the ankle
  EXPECT_NEAR(heel.torque_n_m(1), full(1), 1e-12);        // the ankle's share of eq 3.24
  EXPECT_EQ(vmc.discreteState(), FootVmcController::kOnHeel);

  // The heel switch opens: the toe is actuated once it has stayed open for the debounce time.
  s.foot_contact[2] = false;
  EXPECT_FALSE(vmc.update(s));
  s.t_s += gains.heel_switch_debounce_s;
  EXPECT_TRUE(vmc.update(s));
  const Command toes = vmc.evaluate(s);
  const Eigen::Vector2d f2(toes.diagnostics[4], toes.diagnostics[5]);
  const Eigen::Vector2d full2 = footTopState(kLinks, measureFoot(s, {})).J_O.transpose() * f2;
  EXPECT_NEAR(toes.torque_n_m(0), full2(0), 1e-12);
  EXPECT_NEAR(toes.torque_n_m(1), full2(1), 1e-12);
  // One way: the heel touching again does not make the toe limp.
  s.foot_contact[2] = true;
  s.t_s += 1.0;
  EXPECT_FALSE(vmc.update(s));
  EXPECT_EQ(vmc.discreteState(), FootVmcController::kOnToes);
}

TEST(FootControllers, ToeWindowClipsTheVirtualModelsToeTorque) {
  FootVmcGains gains;  // window [0, 1] N m
  FootVmcController vmc(kLinks, simpleSchedule(), gains);
  Sensors s = footSensors(0.0, 0.0, -1.77, 0.0, false);
  vmc.update(s);
  s.t_s = 1.0;
  vmc.update(s);
  ASSERT_EQ(vmc.discreteState(), FootVmcController::kOnToes);
  for (double ankle : {-1.6, -2.0, -2.4}) {
    s.joint_angles_rad(1) = ankle;
    const Command c = vmc.evaluate(s);
    EXPECT_GE(c.torque_n_m(0), gains.toe_torque_min_n_m);
    EXPECT_LE(c.torque_n_m(0), gains.toe_torque_max_n_m);
    EXPECT_DOUBLE_EQ(c.torque_n_m(0), std::clamp(c.diagnostics[7], 0.0, 1.0));
  }
}

TEST(FootControllers, InverseKinematicsServoAimsAtTheGoalPoseAngles) {
  const FootTopSchedule schedule = simpleSchedule();
  const FootIkController ik(kLinks, schedule, FootIkGains{});
  const Eigen::Vector2d goal = footInverseKinematics(kLinks, schedule.finalPosition());
  EXPECT_LT((ik.jointSetPoint(10.0) - goal).norm(), 1e-12);
  EXPECT_LT((ik.jointSetPoint(0.0) - footInverseKinematics(kLinks, schedule.start_m)).norm(), 1e-12);
  // The toe is asked to turn the heel up from the start of the move: a negative toe torque.
  Sensors s = footSensors(1.5, 0.0, ik.jointSetPoint(1.5)(1), 0.0, true);
  EXPECT_LT(ik.evaluate(s).torque_n_m(0), 0.0);
}

}  // namespace
}  // namespace vmc
