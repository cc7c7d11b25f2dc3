// Spring Turkey (thesis chapter 9) end to end through runScenario, all on the robot's 20 Hz series
// elastic actuators by default: knee bends (section 9.2), Stupid Walking as the thesis ran it (section 9.3: no speed control),
// and the walking extension with speed control (section 9.4's future work) at two commanded
// speeds; plus the mass-centre estimate the speed control's inverted pendulum is measured with.
//
// Run times (Release, one core of a shared two-core machine): knee bends ~1 s (sampled, 6 s),
// Stupid Walking ~2 s (sampled, 8 s), each walking run ~3-6 s (continuous control, 60 s).
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "models/parameter_error.hpp"
#include "simulation/controllers/spring_turkey_controllers.hpp"
#include "simulation/scenarios/scenario_runner.hpp"
#include "simulation_test_support.hpp"

namespace vmc {
namespace {

using test::describe;
using test::metric;

Sensors legSensors(double pitch, const Eigen::Vector4d& q, const Eigen::Vector4d& q_dot, double pitch_rate) {
  Sensors s;
  s.body_pitch_rad = pitch;
  s.body_pitch_rate_rad_s = pitch_rate;
  s.joint_angles_rad = q;
  s.joint_rates_rad_s = q_dot;
  return s;
}

// ------------------------------------------------------------------ the mass-centre estimate

TEST(SpringTurkeyMassCentre, StraightLegsPutItOnTheHipLineBelowTheTorsoCentre) {
  // Torso 8 kg 5 cm above the hip, 0.5 kg links at mid-length of 0.30 m thighs and shins:
  // z = (8 * 0.05 - 2 * 0.5 * (0.15 + 0.45)) / 10 = -0.02 m.
  const SpringTurkeyGeometry g;
  const SpringTurkeyBodyEstimate b = estimateBody(g, legSensors(0.0, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), 0.0));
  EXPECT_NEAR(b.com_from_hip_m(0), 0.0, 1e-12);
  EXPECT_NEAR(b.com_from_hip_m(1), -0.02, 1e-12);
  EXPECT_NEAR(b.com_rate_m_s.norm(), 0.0, 1e-12);
}

TEST(SpringTurkeyMassCentre, RateIsTheDerivativeOfThePosition) {
  const SpringTurkeyGeometry g;
  const Eigen::Vector4d q(0.3, 0.6, -0.4, 0.2), q_dot(1.5, -2.0, 3.0, 0.7);
  const double pitch = 0.1, pitch_rate = -0.8, h = 1e-6;
  const SpringTurkeyBodyEstimate b = estimateBody(g, legSensors(pitch, q, q_dot, pitch_rate));
  const SpringTurkeyBodyEstimate plus = estimateBody(g, legSensors(pitch + h * pitch_rate, q + h * q_dot, q_dot, pitch_rate));
  const SpringTurkeyBodyEstimate minus = estimateBody(g, legSensors(pitch - h * pitch_rate, q - h * q_dot, q_dot, pitch_rate));
  const Eigen::Vector2d numeric = (plus.com_from_hip_m - minus.com_from_hip_m) / (2.0 * h);
  EXPECT_NEAR((b.com_rate_m_s - numeric).norm(), 0.0, 1e-7);
}

// ------------------------------------------------------------------ the scenarios

TEST(SpringTurkeyScenarios, KneeBendsFollowTheSetPointOnSeriesElasticActuators) {
  const ScenarioRun run = runScenario(findScenario("knee-bends"), {});  // default: sea, sampled at 1 kHz
  ASSERT_TRUE(run.pass) << describe(run);
  EXPECT_GE(metric(run, "cycles"), 2.9);
  EXPECT_NEAR(metric(run, "height_swing_ratio"), 1.0, 0.05);
  EXPECT_LT(metric(run, "x_dev_max"), 0.015);
  EXPECT_LT(metric(run, "pitch_max"), 0.01);
  EXPECT_LT(metric(run, "foot_slip_max"), 0.005);
}

TEST(SpringTurkeyScenarios, StupidWalkingWalksTheThesisStepsOnItsSeriesElasticActuators) {
  // Section 9.3 on the robot's own actuators: 20 Hz SEAs, 12 N m hips, 18 N m knees, sampled at 1 kHz.
  const ScenarioRun run = runScenario(findScenario("stupid-walking"), {});
  EXPECT_EQ(run.actuator, "sea");
  ASSERT_TRUE(run.pass) << describe(run);
  EXPECT_GE(metric(run, "steps"), 10);  // the thesis: 8 steps in 5 s
  EXPECT_NEAR(metric(run, "mean_speed"), 0.6, 0.05);
  EXPECT_LT(metric(run, "height_dev_max"), 0.03);
  EXPECT_LT(metric(run, "pitch_max"), 0.05);
  EXPECT_GT(metric(run, "knee_saturated_fraction"), 0.0);  // "the knee actuators occasionally became saturated"
  EXPECT_LT(metric(run, "knee_saturated_fraction"), 0.1);
  // No speed control: the double-support force is the constant 6.5 N push (zero in single support).
  std::set<double> pushes;
  const TraceTable& t = run.sim.trace;
  for (const auto& row : t.rows) pushes.insert(row[t.column("push_n")]);
  EXPECT_EQ(pushes, (std::set<double>{0.0, 6.5}));
}

TEST(SpringTurkeyScenarios, StupidWalkingOnSeasSurvivesTheStartAndTheGround) {
  // The defaults were chosen by their worst case over these perturbations (README): each walks.
  for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{
           {"initial_speed", 0.32}, {"initial_speed", 0.48}, {"friction", 0.6}, {"friction", 1.0}}) {
    ScenarioRunOptions o;
    o.control = ControlMode::kContinuous;  // 0.4 s wall each
    o.overrides = {{name, value}};
    const ScenarioRun run = runScenario(findScenario("stupid-walking"), o);
    EXPECT_TRUE(run.pass) << name << " = " << value << describe(run);
  }
}

TEST(SpringTurkeyScenarios, StupidWalkingIsTunedToItsActuatorsAndHasNothingToRecoverWith) {
  // The README's fragility, as the thesis found it ("extremely dependent on initial conditions,
  // ground conditions, etc."): the SEA-tuned parameters do not walk on other actuators, and the
  // robust tune's perturbations that walking survives make Stupid Walking fail.
  const auto run = [](const std::string& actuator, const std::map<std::string, double>& overrides) {
    ScenarioRunOptions o;
    o.actuator = actuator;
    o.control = ControlMode::kContinuous;
    o.overrides = overrides;
    return runScenario(findScenario("stupid-walking"), o);
  };
  const ScenarioRun ideal = run("ideal", {});
  EXPECT_FALSE(ideal.pass);
  EXPECT_LE(metric(ideal, "steps"), 6);
  EXPECT_FALSE(run("", {{"sea_bandwidth_hz", 30.0}}).pass);
  EXPECT_FALSE(run("", {{"sea_bandwidth_hz", 60.0}}).pass);
  EXPECT_FALSE(run("", {{"shove_impulse", 2.0}}).sim.stop_reason.empty()) << "a 2 N s push at 3 s: falls";
  EXPECT_FALSE(run("", {{"shove_impulse", -2.0}}).sim.stop_reason.empty());
  EXPECT_GT(metric(run("", {{"torso_mass_scale", 1.1}}), "height_dev_max"), 0.04);
}

class WalkingAtCommandedSpeed : public ::testing::TestWithParam<double> {};

TEST_P(WalkingAtCommandedSpeed, WalksAHundredStepsAtTheCommand) {
  ScenarioRunOptions o;
  o.control = ControlMode::kContinuous;  // 0.3 s wall per simulated second sampled, ~0.07 continuous
  o.t_end_s = 60.0;                      // about 110 steps
  o.overrides = {{"speed_command", GetParam()}};
  const ScenarioRun run = runScenario(findScenario("walking"), o);
  ASSERT_TRUE(run.pass) << describe(run);
  EXPECT_GE(metric(run, "steps"), 100);
  EXPECT_LT(std::abs(metric(run, "speed_error")), 0.01);
  EXPECT_LT(metric(run, "height_dev_max"), 0.02);
  EXPECT_LT(metric(run, "pitch_max"), 0.05);
}

INSTANTIATE_TEST_SUITE_P(SpringTurkeyScenarios, WalkingAtCommandedSpeed, ::testing::Values(0.5, 0.7));

/// A run with the force law inside the ODE (~0.07 s wall per simulated second) on `actuator`.
ScenarioRunOptions continuousRun(const std::string& actuator, double t_end_s) {
  ScenarioRunOptions o;
  o.actuator = actuator;
  o.control = ControlMode::kContinuous;
  o.t_end_s = t_end_s;
  return o;
}

TEST(SpringTurkeyScenarios, WalkingKeepsItsSpeedOnIdealActuatorsToo) {
  // The default is the 20 Hz SEAs (the cases above); the same gains walk on ideal torque sources.
  const ScenarioRun run = runScenario(findScenario("walking"), continuousRun("ideal", 60.0));
  ASSERT_TRUE(run.pass) << describe(run);
  EXPECT_LT(std::abs(metric(run, "speed_error")), 0.01);
}

/// The step criterion of a run, by its name's start.
const Criterion& stepCriterionOf(const ScenarioRun& run) {
  for (const Criterion& c : run.evaluation.criteria)
    if (c.name.rfind("steps", 0) == 0) return c;
  throw std::out_of_range("no step criterion");
}

TEST(SpringTurkeyScenarios, StepCriteriaScaleWithTheSimulatedTime) {
  // Issue 12: walking's 100 steps are asked of a 70 s run; a 20 s run is judged at the same rate
  // (ceil(100 * 20 / 70) = 29 steps), not failed for lacking 100.
  ScenarioRunOptions o = continuousRun("sea", 20.0);
  const ScenarioRun walk = runScenario(findScenario("walking"), o);
  EXPECT_EQ(stepCriterionOf(walk).limit, ">= 29");
  EXPECT_GE(metric(walk, "steps"), 29);
  EXPECT_TRUE(walk.pass) << describe(walk);
  // The duration parameter scales it the same way, and so does a stupid-walking run of 3 s (8 per 8 s).
  o.t_end_s = 0.0;
  o.overrides = {{"duration", 3.0}};
  o.actuator = "";
  EXPECT_EQ(stepCriterionOf(runScenario(findScenario("stupid-walking"), o)).limit, ">= 3");
  o.t_end_s = 0.5;
  EXPECT_EQ(stepCriterionOf(runScenario(findScenario("stupid-walking"), o)).limit, ">= 1");
}

TEST(SpringTurkeyScenarios, WalkingNeedsSevenHertzAndFourFifthsOfTheThesisTorques) {
  // The boundary configs/sweep-sea-walking-limits.toml maps (README): a 20 s walk at 0.6 m/s on
  // SEAs passes at 7 Hz and falls at 5 Hz; passes at 0.8 of the 12 / 18 N m limits, not at 0.7.
  const auto walks = [](double bandwidth_hz, double torque_scale) {
    ScenarioRunOptions o = continuousRun("", 20.0);
    o.overrides = {{"sea_bandwidth_hz", bandwidth_hz}, {"torque_limit_scale", torque_scale}};
    return runScenario(findScenario("walking"), o).pass;
  };
  EXPECT_TRUE(walks(7.0, 1.0));
  EXPECT_FALSE(walks(5.0, 1.0));
  EXPECT_TRUE(walks(20.0, 0.8));
  EXPECT_FALSE(walks(20.0, 0.7));
}

TEST(SpringTurkeyScenarios, WalkingRejectsAPendulumThatCannotPassTheFoot) {
  try {
    findScenario("walking").build(withOverrides(findScenario("walking").parameters(), {{"entry_ratio", 1.2}}));
    FAIL() << "entry_ratio 1.2 accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("entry_ratio"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vmc
