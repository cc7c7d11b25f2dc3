// MuJoCo's native stepping (`vmc sim --engine mujoco`), the second opinion on the CVODE engine:
// free fall and contact on MuJoCo's soft contacts, agreement with the CVODE engine on a standing
// robot, the same trace contract, and failure reporting.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>

#include <gtest/gtest.h>

#include "simulation/engine/mujoco_stepper.hpp"
#include "simulation_test_support.hpp"

namespace vmc {
namespace {

using test::NoController;

/// Joint PD holding joints at a pose (Spring Turkey's legs by default); NaN torques after
/// `nan_after_s` (a broken controller, for the failure path).
class JointPd : public Controller {
 public:
  explicit JointPd(Eigen::VectorXd pose,
                   std::vector<std::string> joints = {"left_hip", "left_knee", "right_hip", "right_knee"})
      : pose_(std::move(pose)), joints_(std::move(joints)) {}
  double kp_n_m_per_rad = 200.0, kd_n_m_s_per_rad = 4.0;
  double nan_after_s = std::numeric_limits<double>::infinity();
  std::vector<std::string> actuatedJoints() const override { return joints_; }
  Command evaluate(const Sensors& s) const override {
    const Eigen::VectorXd error = s.joint_angles_rad - pose_;
    Command c;
    c.torque_n_m = -kp_n_m_per_rad * error - kd_n_m_s_per_rad * s.joint_rates_rad_s;
    if (s.t_s > nan_after_s) c.torque_n_m.setConstant(std::nan(""));
    c.virtual_energy_j = 0.5 * kp_n_m_per_rad * error.squaredNorm();
    c.virtual_dissipation_w = kd_n_m_s_per_rad * s.joint_rates_rad_s.squaredNorm();
    return c;
  }

 private:
  Eigen::VectorXd pose_;
  std::vector<std::string> joints_;
};

double column(const TraceTable& t, size_t row, const std::string& name) { return t.rows[row][t.column(name)]; }
double last(const TraceTable& t, const std::string& name) { return column(t, t.rows.size() - 1, name); }

RobotSetup ballSetup() {
  RobotSetup setup;
  setup.model = RobotModel::load("ball");
  setup.contact_sites = {"contact"};
  return setup;
}

/// Hip and knee angles putting a foot (sphere centre) at (dx, dz) from the hip with the torso
/// level, knee forward; link lengths read from the model (thigh: hip to knee, shin: knee to the
/// foot site), hinges turning +z toward +x.
Eigen::Vector2d legAngles(const mjModel* m, double dx_m, double dz_m) {
  const double thigh_m = -m->body_pos[3 * mj_name2id(m, mjOBJ_BODY, "left_shin") + 2];
  const double shin_m = -m->site_pos[3 * mj_name2id(m, mjOBJ_SITE, "left_foot") + 2];
  const double reach_m = std::hypot(dx_m, dz_m), line = std::atan2(-dx_m, -dz_m);
  const double knee = std::acos((reach_m * reach_m - thigh_m * thigh_m - shin_m * shin_m) / (2.0 * thigh_m * shin_m));
  return {line - std::atan2(shin_m * std::sin(knee), thigh_m + shin_m * std::cos(knee)), knee};
}

/// Spring Turkey standing, feet 0.1 m in front of and behind the hip at a 0.52 m hip height,
/// touching the floor; boom pitch sensed. (Both feet under the hip, as in the model's
/// crouch_52cm keyframe, make an inverted pendulum on one point that joint PD cannot hold.)
struct Standing {
  RobotSetup setup;
  Eigen::VectorXd qpos0, qvel0;
  Eigen::Vector4d legs;
};
Standing standing() {
  Standing s;
  s.setup.model = RobotModel::load("spring_turkey");
  s.setup.actuators.assign(4, JointActuatorSpec{});
  s.setup.contact_sites = {"left_foot", "right_foot"};
  s.setup.pitch_joint = "root_pitch";
  const mjModel* m = s.setup.model->mj();
  const double hip_m = 0.52, foot_radius_m = m->site_size[3 * mj_name2id(m, mjOBJ_SITE, "left_foot")];
  s.legs << legAngles(m, 0.1, foot_radius_m - hip_m), legAngles(m, -0.1, foot_radius_m - hip_m);
  s.qpos0.resize(7);
  s.qpos0 << 0.0, hip_m, 0.0, s.legs;
  s.qvel0 = Eigen::VectorXd::Zero(7);
  return s;
}

SimulationOptions options(double t_end_s) {
  SimulationOptions o;
  o.t_end_s = t_end_s;
  o.control_period_s = 0.001;
  o.trace_period_s = 0.005;
  return o;
}

TEST(MujocoStepper, DroppedBallTouchesDownOnTimeAndComesToRest) {
  NoController none;
  const double h = 0.5, r_ball = 0.05, g = 9.81;
  Eigen::VectorXd q(7);
  q << 0, 0, h + r_ball, 1, 0, 0, 0;
  const SimulationResult r = simulateMujoco(ballSetup(), none, q, Eigen::VectorXd::Zero(6), options(1.5));
  ASSERT_TRUE(r.complete) << r.failure;
  EXPECT_EQ(r.stats.steps, 1500);
  EXPECT_EQ(r.stats.rhs_evals, 1500);
  ASSERT_FALSE(r.events.empty());
  EXPECT_TRUE(r.events[0].touchdown);
  EXPECT_EQ(r.events[0].site, "contact");
  // Detected at the first step in contact: within one step plus MuJoCo's contact softness.
  const double t_touch = std::sqrt(2.0 * h / g);
  EXPECT_GE(r.events[0].t_s, t_touch - 0.001);
  EXPECT_LE(r.events[0].t_s, t_touch + 0.003);
  // At rest on the floor (soft contact: a little penetration), carried by the floor's push.
  EXPECT_NEAR(last(r.trace, "contact_gap_m"), 0.0, 3e-3);
  EXPECT_NEAR(last(r.trace, "q_root_2"), r_ball, 3e-3);
  EXPECT_LT(std::abs(last(r.trace, "qd_root_2")), 1e-2);
  EXPECT_NEAR(last(r.trace, "contact_fz_n"), 1.0 * g, 0.05 * g);
  EXPECT_NEAR(last(r.trace, "contact_fx_n"), 0.0, 1e-6);
  EXPECT_TRUE(std::isnan(last(r.trace, "dVdt_w")));
  // The contact's work accounts for the energy the ball lost (rectangle rule at the step's mean
  // velocity, which is what semi-implicit Euler's kinetic energy sees).
  const double e0 = column(r.trace, 0, "KE_j") + column(r.trace, 0, "U_grav_j");
  const double e1 = last(r.trace, "KE_j") + last(r.trace, "U_grav_j");
  EXPECT_LT(e1, e0 - 4.0);
  EXPECT_NEAR(e1 - e0, last(r.trace, "W_contact_j"), 5e-3 * (e0 - e1));
}

TEST(MujocoStepper, StandingSpringTurkeyAgreesWithTheCvodeEngine) {
  Standing st = standing();
  const SimulationOptions o = options(1.0);
  JointPd pd_mujoco(st.legs), pd_cvode(st.legs);
  const auto mujoco_start = std::chrono::steady_clock::now();
  const SimulationResult native = simulateMujoco(st.setup, pd_mujoco, st.qpos0, st.qvel0, o);
  const double mujoco_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - mujoco_start).count();
  ASSERT_TRUE(native.complete) << native.failure;
  RobotSystem sys(st.setup, pd_cvode);
  const SimulationResult cvode = simulate(sys, st.qpos0, st.qvel0, o);
  ASSERT_TRUE(cvode.complete) << cvode.failure;
  std::cout << "Spring Turkey standing, 1 s simulated: MuJoCo engine " << mujoco_wall_s * 1e3 << " ms wall ("
            << native.stats.steps << " steps), CVODE engine " << cvode.wall_s * 1e3 << " ms wall (" << cvode.stats.steps
            << " steps, " << cvode.stats.rhs_evals << " rhs evaluations)\n";
  EXPECT_EQ(native.trace.columns, cvode.trace.columns);  // one trace contract
  EXPECT_EQ(native.trace.rows.size(), cvode.trace.rows.size());
  const double z_native = last(native.trace, "q_root_z"), z_cvode = last(cvode.trace, "q_root_z");
  EXPECT_NEAR(z_native, z_cvode, 0.02);
  EXPECT_GT(z_native, 0.45);  // it stands
  EXPECT_NEAR(last(native.trace, "t_s"), 1.0, 1e-12);
  // Both feet carry the robot: about half of 10 kg each, pushing up.
  const double weight_n = st.setup.model->totalMass() * 9.81;
  EXPECT_NEAR(last(native.trace, "left_foot_fz_n") + last(native.trace, "right_foot_fz_n"), weight_n, 0.05 * weight_n);
  EXPECT_GT(last(native.trace, "left_foot_fz_n"), 0.3 * weight_n);
  EXPECT_GT(last(native.trace, "right_foot_fz_n"), 0.3 * weight_n);
  // The feet start touching: no touchdown or lift-off while standing still.
  EXPECT_TRUE(native.events.empty()) << native.events.size() << " events, first at t = " << native.events[0].t_s;
}

TEST(MujocoStepper, SeaActuatorsStandLikeTheCvodeEngine) {
  // The SEA states (2 pi 20 Hz force loop) advance in RK4 sub-steps inside each 1 ms step.
  Standing st = standing();
  for (auto& a : st.setup.actuators) a.kind = ActuatorKind::kSea;
  JointPd pd_mujoco(st.legs), pd_cvode(st.legs);
  const SimulationResult native = simulateMujoco(st.setup, pd_mujoco, st.qpos0, st.qvel0, options(0.5));
  ASSERT_TRUE(native.complete) << native.failure;
  RobotSystem sys(st.setup, pd_cvode);
  const SimulationResult cvode = simulate(sys, st.qpos0, st.qvel0, options(0.5));
  ASSERT_TRUE(cvode.complete) << cvode.failure;
  EXPECT_NEAR(last(native.trace, "q_root_z"), last(cvode.trace, "q_root_z"), 0.01);
  EXPECT_NEAR(last(native.trace, "tau_left_knee"), last(cvode.trace, "tau_left_knee"), 0.2 * std::abs(last(cvode.trace, "tau_left_knee")));
  EXPECT_GT(last(native.trace, "V_j"), 0.0);  // the SEA springs' energy is in V
}

TEST(MujocoStepper, SitesOnOneBodyReadTheirOwnGeoms) {
  // The foot model's toe link carries two contact spheres (ball, toe tip): each site reads its own.
  RobotSetup setup;
  setup.model = RobotModel::load("foot");
  setup.contact_sites = {"ball", "toe_tip", "heel"};
  setup.actuators.assign(1, JointActuatorSpec{});
  const mjModel* m = setup.model->mj();
  const int key = mj_name2id(m, mjOBJ_KEY, "flat");
  const Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(m->key_qpos + key * m->nq, m->nq);
  // Only the ankle holds the upper link upright; the 0.05 kg toe link (I ~ 4e-5 kg m^2) would make
  // any useful toe PD unstable under a 1 ms zero-order hold, so the toe joint is left free.
  JointPd hold(q0.tail<1>(), {"ankle"});
  hold.kp_n_m_per_rad = 100.0;
  hold.kd_n_m_s_per_rad = 0.5;
  const SimulationResult r = simulateMujoco(setup, hold, q0, Eigen::VectorXd::Zero(m->nv), options(0.3));
  ASSERT_TRUE(r.complete) << r.failure;
  const double ball = last(r.trace, "ball_fz_n"), tip = last(r.trace, "toe_tip_fz_n"), heel = last(r.trace, "heel_fz_n");
  const double weight_n = setup.model->totalMass() * 9.81;
  EXPECT_NEAR(ball + tip + heel, weight_n, 0.05 * weight_n);
  EXPECT_GT(heel, 0.8 * weight_n);  // the 3 kg upper link stands on the heel end
  EXPECT_GT(tip, 0.0);
  // A body's total given to both of its sites would make them equal at every row.
  double largest_difference_n = 0.0;
  for (size_t i = 0; i < r.trace.rows.size(); ++i)
    largest_difference_n = std::max(largest_difference_n, std::abs(column(r.trace, i, "ball_fz_n") - column(r.trace, i, "toe_tip_fz_n")));
  EXPECT_GT(largest_difference_n, 1.0);
}

TEST(MujocoStepper, RejectsAContactSiteWithoutAGeom) {
  RobotSetup setup;
  setup.model = RobotModel::load("foot");
  setup.contact_sites = {"top"};  // the upper link has no colliding geom
  NoController none;
  EXPECT_THROW(simulateMujoco(setup, none, Eigen::Map<const Eigen::VectorXd>(setup.model->mj()->qpos0, 5),
                              Eigen::VectorXd::Zero(5), options(0.01)),
               std::invalid_argument);
}

TEST(MujocoStepper, NonFiniteTorqueEndsTheRunWithTimeAndCause) {
  Standing st = standing();
  JointPd broken(st.legs);
  broken.nan_after_s = 0.1;
  const SimulationResult r = simulateMujoco(st.setup, broken, st.qpos0, st.qvel0, options(1.0));
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.failure.find("t = 0.10"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("qacc"), std::string::npos) << r.failure;
  EXPECT_FALSE(r.trace.rows.empty());
  EXPECT_NEAR(r.t_reached_s, 0.1, 2e-3);
  EXPECT_LT(last(r.trace, "t_s"), 0.1 + 1e-9);  // rows only from before the failure
}

TEST(MujocoStepper, StopConditionAndProgressAsTheCvodeEngine) {
  NoController none;
  Eigen::VectorXd q(7);
  q << 0, 0, 1.0, 1, 0, 0, 0;
  SimulationOptions o = options(1.0);
  double reported = -1.0;
  o.progress = [&](double f) { reported = f; };
  o.stop_condition = [](const PlantSnapshot& p) { return p.qpos(2) < 0.5 ? std::string("fell below 0.5 m") : std::string(); };
  o.extra_columns = {"z_twice_m"};
  o.extra_values = [](const PlantSnapshot& p) { return std::vector<double>{2.0 * p.qpos(2)}; };
  const SimulationResult r = simulateMujoco(ballSetup(), none, q, Eigen::VectorXd::Zero(6), o);
  EXPECT_TRUE(r.complete) << r.failure;
  EXPECT_EQ(r.stop_reason, "fell below 0.5 m");
  EXPECT_NEAR(r.t_reached_s, std::sqrt(2.0 * 0.5 / 9.81), 0.006);  // checked at trace rows (5 ms)
  EXPECT_DOUBLE_EQ(reported, 1.0);
  EXPECT_NEAR(last(r.trace, "z_twice_m"), 2.0 * last(r.trace, "q_root_2"), 1e-12);
}

TEST(MujocoStepper, RejectsAMismatchedActuatorList) {
  Standing st = standing();
  st.setup.actuators.pop_back();
  JointPd pd(st.legs);
  EXPECT_THROW(simulateMujoco(st.setup, pd, st.qpos0, st.qvel0, options(0.1)), std::invalid_argument);
}

}  // namespace
}  // namespace vmc
