// The trot controller in the loop, in short runs (the long acceptance runs of the paper's three
// experiments are in tests/acceptance/quadruped_trot_acceptance_test.cpp):
//  - the chapter-5 energy audit on the free-floating 18-DOF robot in zero gravity, with the swing
//    legs' passive foot spring-dampers (31)-(37) at fixed set points and ideal actuators;
//  - the leg-odometry velocity estimate against the simulator's truth while trotting;
//  - Table 2's k_z switch at 3/4 T_f, read back from the controller's torques;
//  - a few seconds of trotting in place and forward, through the Figure 6 state machine.
#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "simulation/controllers/quadruped_trot_controller.hpp"
#include "simulation/engine/simulator.hpp"
#include "simulation/scenarios/scenario_runner.hpp"
#include "simulation_test_support.hpp"

namespace vmc {
namespace {

using test::describe;
using test::metric;

const QuadrupedGeometry kG;
constexpr std::array<Leg, 4> kLegs = {Leg::FL, Leg::FR, Leg::HL, Leg::HR};

/// Every foot on a fixed-set-point spring-damper in the torso frame: passive, internal to the robot.
class FootSprings : public Controller {
 public:
  std::array<Eigen::Vector3d, 4> set;
  Eigen::Vector3d k{3000.0, 2000.0, 4000.0}, b{40.0, 30.0, 50.0};
  std::vector<std::string> actuatedJoints() const override { return quadrupedJointNames(); }
  Command evaluate(const Sensors& s) const override {
    Command c;
    c.torque_n_m = Eigen::VectorXd::Zero(12);
    for (Leg leg : kLegs) {
      const FootSpringResult r = footSpringDamper(kG, leg, legJoints(s, leg), legJointRates(s, leg), set[static_cast<int>(leg)],
                                                  Eigen::Vector3d::Zero(), k, b);
      c.torque_n_m.segment<3>(3 * static_cast<int>(leg)) = r.torque_n_m;
      c.virtual_energy_j += r.energy_j;
      c.virtual_dissipation_w += r.dissipation_w;
    }
    return c;
  }
};

double at(const TraceTable& t, size_t row, const std::string& c) { return t.rows[row][t.column(c)]; }

TEST(QuadrupedEnergyAudit, FreeFloatingRobotInZeroGravityObeysTheIdentity) {
  auto model = RobotModel::load("zhang_quadruped");
  mjModel* m = const_cast<mjModel*>(model->mj());
  m->opt.gravity[0] = m->opt.gravity[1] = m->opt.gravity[2] = 0.0;
  FootSprings springs;
  for (Leg leg : kLegs) springs.set[static_cast<int>(leg)] = footPosition(kG, leg, Eigen::Vector3d(0.1, -0.5, 1.1));
  RobotSetup setup;
  setup.model = model;
  setup.attitude_joint = "root";
  setup.actuators.assign(12, JointActuatorSpec{});  // ideal, unlimited
  RobotSystem sys(setup, springs);
  Eigen::VectorXd q(19), v(18);
  q << 0, 0, 1, 1, 0, 0, 0, 0.2, -0.9, 1.6, -0.1, -0.4, 0.9, 0.3, -1.1, 1.4, -0.25, -0.6, 1.2;
  v << 0.3, -0.2, 0.1, 0.5, -0.4, 0.8, 1.0, -2.0, 1.5, -1.0, 0.5, 2.0, 0.7, 1.2, -1.5, -0.3, 0.9, 0.4;
  SimulationOptions o;
  o.t_end_s = 2.0;
  o.control = ControlMode::kContinuous;
  o.trace_period_s = 0.01;
  o.integrator.relative_tolerance = 1e-9;
  o.integrator.absolute_tolerance = 1e-11;
  const SimulationResult r = simulate(sys, q, v, o);
  ASSERT_TRUE(r.complete) << r.failure;
  const TraceTable& t = r.trace;
  const double v0 = at(t, 0, "V_j");
  double peak = 0.0, worst_rate = 0.0, worst_balance = 0.0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    peak = std::max(peak, at(t, i, "dissipation_w"));
    worst_rate = std::max(worst_rate, std::abs(at(t, i, "dVdt_w") + at(t, i, "dissipation_w")));
    worst_balance = std::max(worst_balance, std::abs(at(t, i, "V_j") - v0 + at(t, i, "E_dissipated_j")));
  }
  EXPECT_GT(peak, 1.0);  // the dampers do work
  EXPECT_LT(worst_rate, 1e-5 * peak);
  EXPECT_LT(worst_balance, 1e-6 * v0);
  EXPECT_LT(at(t, t.rows.size() - 1, "V_j"), 0.7 * v0);
}

/// The torso's true velocity in its own frame, from the free joint's columns of the trace.
Eigen::Vector3d trueBodyVelocity(const TraceTable& t, size_t row) {
  const Eigen::Quaterniond q(at(t, row, "q_root_3"), at(t, row, "q_root_4"), at(t, row, "q_root_5"), at(t, row, "q_root_6"));
  const Eigen::Vector3d v_world(at(t, row, "qd_root_0"), at(t, row, "qd_root_1"), at(t, row, "qd_root_2"));
  return q.normalized().toRotationMatrix().transpose() * v_world;
}

TEST(QuadrupedEstimator, LegOdometryFollowsTheTrueTorsoVelocityWhileTrotting) {
  ScenarioRunOptions o;
  o.t_end_s = 5.0;
  o.overrides = {{"speed", 0.5}};
  const ScenarioRun run = runScenario(findScenario("trot-speed"), o);
  ASSERT_TRUE(run.sim.complete) << run.sim.failure;
  ASSERT_TRUE(run.sim.stop_reason.empty()) << run.sim.stop_reason;
  const TraceTable& t = run.sim.trace;
  double sum2[2] = {0, 0}, sum[2] = {0, 0}, moving = 0.0;
  int n = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    if (at(t, i, "t_s") < 1.5) continue;  // the stand and the first steps
    const Eigen::Vector3d truth = trueBodyVelocity(t, i);
    const double est[2] = {at(t, i, "v_x_est_m_s"), at(t, i, "v_y_est_m_s")};
    for (int k = 0; k < 2; ++k) sum2[k] += std::pow(est[k] - truth(k), 2), sum[k] += est[k] - truth(k);
    moving = std::max(moving, truth.x());
    ++n;
  }
  ASSERT_GT(n, 100);
  EXPECT_GT(moving, 0.4);  // it does trot forward
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(std::sqrt(sum2[k] / n), 0.06) << (k ? "v_y" : "v_x") << " RMS error";
    EXPECT_LT(std::abs(sum[k] / n), 0.02) << (k ? "v_y" : "v_x") << " mean error (bias)";
  }
}

TEST(QuadrupedController, SwingStiffnessInZIsSoftenedAfterThreeQuartersOfTheSwing) {
  TrotControllerParameters p;
  p.stand_time_s = 0.0;
  p.gains.swing_b_n_s_per_m.setZero();  // springs only: f = K (p_d - p), so K = f / (p_d - p)
  QuadrupedTrotController c(p);
  Sensors s;
  s.joint_angles_rad.resize(12);
  for (int leg = 0; leg < 4; ++leg) s.joint_angles_rad.segment<3>(3 * leg) = Eigen::Vector3d(0.05, -0.6, 1.3);
  s.joint_rates_rad_s = Eigen::VectorXd::Zero(12);
  s.foot_contact = {true, true, true, true};
  c.update(s);  // t = 0: pair A (FL, HR) lifts
  ASSERT_EQ(c.gait().phase(), TrotPhase::kSwingA);
  s.foot_contact = {false, true, true, false};
  const std::vector<std::string> names = c.diagnosticNames();
  auto column = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) - names.begin(); };
  for (const auto& [fraction, k_z] : {std::pair{0.3, 10000.0}, std::pair{0.74, 10000.0}, std::pair{0.76, 1000.0}, std::pair{0.9, 1000.0}}) {
    s.t_s = fraction * p.swing_time_s;
    c.update(s);
    const Command cmd = c.evaluate(s);
    const Eigen::Vector3d q = legJoints(s, Leg::FL);
    const Eigen::Vector3d force = legJacobian(kG, Leg::FL, q).transpose().fullPivLu().solve(Eigen::Vector3d(cmd.torque_n_m.head<3>()));
    const Eigen::Vector3d set(cmd.diagnostics[column("FL_x_set_m")], cmd.diagnostics[column("FL_y_set_m")], cmd.diagnostics[column("FL_z_set_m")]);
    const Eigen::Vector3d error = set - footPosition(kG, Leg::FL, q);
    ASSERT_GT(std::abs(error.z()), 1e-3) << "t/T_f = " << fraction;
    EXPECT_NEAR(force.z() / error.z(), k_z, 1e-6 * k_z) << "t/T_f = " << fraction;
    if (std::abs(error.y()) > 1e-3) {
      EXPECT_NEAR(force.y() / error.y(), 8000.0, 1e-3) << "t/T_f = " << fraction;
    }
  }
}

TEST(QuadrupedScenarios, TrotsInPlaceThroughTheStateMachine) {
  ScenarioRunOptions o;
  o.t_end_s = 4.0;
  const ScenarioRun run = runScenario(findScenario("trot-omni"), o);  // the first, in-place segment
  ASSERT_TRUE(run.sim.complete) << run.sim.failure;
  EXPECT_TRUE(run.sim.stop_reason.empty()) << describe(run);
  EXPECT_LT(metric(run, "roll_max"), 0.1);
  EXPECT_LT(metric(run, "pitch_max"), 0.1);
  EXPECT_LT(metric(run, "height_dev_max"), 0.05);
  // Every phase of Figure 6 appears, pairs alternate, and the gait steps about every T_f.
  const TraceTable& t = run.sim.trace;
  std::set<int> phases;
  int switches = 0, last = -1;
  for (const auto& row : t.rows) {
    const int phase = static_cast<int>(row[t.column("state")]);
    phases.insert(phase);
    const bool a = phase == 1 || phase == 2, b = phase == 3 || phase == 4;
    if ((a && last == 1) || (b && last == 0)) ++switches;
    if (a) last = 0;
    if (b) last = 1;
  }
  EXPECT_TRUE(phases.count(0) && phases.count(1) && phases.count(3)) << "stand, swing A, swing B";
  EXPECT_GE(switches, 5);  // 3.5 s of trotting at T_f = 0.5 s: ~7 swings
  EXPECT_LE(switches, 8);
}

TEST(QuadrupedScenarios, TerrainNeedsTheCvodeEngine) {
  ScenarioRunOptions o;
  o.engine = SimulationEngine::kMujoco;
  o.t_end_s = 0.01;
  EXPECT_THROW(runScenario(findScenario("trot-terrain"), o), std::invalid_argument);
}

TEST(QuadrupedScenarios, BadParametersAreNamed) {
  for (const auto& [scenario, name, value] :
       {std::tuple{"trot-omni", "height", 0.8}, std::tuple{"trot-omni", "swing_time", 0.0}, std::tuple{"trot-impact", "pulse_duration", -1.0},
        std::tuple{"trot-terrain", "ramp_length", 0.0}, std::tuple{"trot-omni", "k_height", -5.0}}) {
    const Scenario& s = findScenario(scenario);
    try {
      s.build(withOverrides(s.parameters(), {{name, value}}));
      ADD_FAILURE() << scenario << " accepted " << name << " = " << value;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vmc
