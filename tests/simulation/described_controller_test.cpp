// Controllers described in TOML (config/controller_config, simulation/controllers/described_controller):
// the set-point functions, the implicit design constraints of the parallel split, Spring Turkey's
// knee bends re-expressed against the built-in C++ controller (torques and whole traces), the
// state machine, and the errors a controller file can make.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "config/controller_config.hpp"
#include "models/mechanisms/planar_legs.hpp"
#include "models/parameter_error.hpp"
#include "simulation/controllers/described_controller.hpp"
#include "simulation/controllers/spring_turkey_controllers.hpp"
#include "simulation/engine/sensor_map.hpp"
#include "simulation/scenarios/described_scenario.hpp"
#include "simulation/scenarios/scenario_runner.hpp"

namespace vmc {
namespace {

const std::string kExamples = std::string(VMC_SOURCE_DIR) + "/examples/";

TEST(TimeFunction, RampSinusoidPiecewiseValuesAndRates) {
  TimeFunction ramp;
  ramp.kind = TimeFunction::Kind::kRamp;
  ramp.from = 1.0, ramp.to = 3.0, ramp.t0_s = 1.0, ramp.t1_s = 2.0;
  EXPECT_DOUBLE_EQ(ramp.at(0.5), 1.0);
  EXPECT_DOUBLE_EQ(ramp.at(1.25), 1.5);
  EXPECT_DOUBLE_EQ(ramp.at(5.0), 3.0);
  EXPECT_DOUBLE_EQ(ramp.rate(1.5), 2.0);
  EXPECT_DOUBLE_EQ(ramp.rate(2.5), 0.0);
  TimeFunction sine;
  sine.kind = TimeFunction::Kind::kSinusoid;
  sine.mean = 0.4, sine.amplitude = 0.05, sine.period_s = 2.0, sine.phase_rad = 0.3;
  TimeFunction pwl;
  pwl.kind = TimeFunction::Kind::kPiecewiseLinear;
  pwl.times_s = {0.0, 1.0, 3.0};
  pwl.values = {0.15, 0.15, -0.05};
  EXPECT_DOUBLE_EQ(pwl.at(2.0), 0.05);
  EXPECT_DOUBLE_EQ(pwl.at(9.0), -0.05);
  for (const TimeFunction* f : {&ramp, &sine, &pwl})
    for (double t : {0.37, 1.4, 1.77, 2.2}) {  // the rate is the derivative of the value (away from kinks)
      const double h = 1e-6;
      EXPECT_NEAR(f->rate(t), (f->at(t + h) - f->at(t - h)) / (2 * h), 1e-6) << t;
    }
}

TEST(ParallelDistribution, ImplicitEqualTorqueConstraintGivesTheDualLegSplit) {
  // Eq 3.13 written implicitly (f_theta_l - f_theta_r = 0 over the stacked forces) must give the
  // same split as the explicit form dualLegProblem writes by hand.
  const PlanarLegGeometry g;
  Eigen::Matrix<double, 6, 1> q;
  q << -0.6, 1.1, -0.4, -0.3, 1.2, -0.8;
  ParallelProblem implicit = dualLegProblem(g, q);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(1, 6);
  D(0, 2) = 1.0;
  D(0, 5) = -1.0;
  implicit.design = explicitDesignConstraints(implicit, D);
  const Eigen::Vector3d F(12.0, 98.1, -3.0);
  const Eigen::VectorXd expected = distributeSquare(dualLegProblem(g, q), F), got = distributeSquare(implicit, F);
  EXPECT_LT((got - expected).norm(), 1e-10 * expected.norm());
}

SimulationDescription kneeBendsFile() { return readControllerFile(kExamples + "knee-bends/controller.toml"); }

TEST(DescribedController, KneeBendsTorquesEqualTheBuiltInController) {
  // The same body components from the same sensors, the kinematics from MuJoCo's copy of the MJCF
  // instead of the closed form, the split from the generic section 2.6 problem instead of eqs 3.8-3.17.
  const DescribedController described(RobotModel::load(kExamples + "knee-bends/robot.xml"), kneeBendsFile().controller);
  const KneeBendsController builtin(KneeBendsController::Parameters{});
  ASSERT_EQ(described.actuatedJoints(), builtin.actuatedJoints());
  std::srand(7);
  for (int trial = 0; trial < 20; ++trial) {
    Sensors s;
    auto noise = [] { return 0.1 * (2.0 * std::rand() / RAND_MAX - 1.0); };
    s.t_s = 0.3 * trial;
    s.joint_angles_rad = Eigen::Vector4d(-0.7 + noise(), 1.3 + noise(), -0.5 + noise(), 1.2 + noise());
    s.joint_rates_rad_s = Eigen::Vector4d(noise(), noise(), noise(), noise()) * 5.0;
    s.body_pitch_rad = noise();
    s.body_pitch_rate_rad_s = 3.0 * noise();
    const Command a = builtin.evaluate(s), b = described.evaluate(s);
    EXPECT_LT((a.torque_n_m - b.torque_n_m).norm(), 1e-9 * (1.0 + a.torque_n_m.norm())) << trial;
    EXPECT_NEAR(a.virtual_dissipation_w, b.virtual_dissipation_w, 1e-9);
  }
}

TEST(DescribedController, OneLimpAnkleLegWithFreeXIsTheThesisSingleLegMap) {
  // One path from the left foot with f_x left to the natural constraint (free_axes = ["x"]) is the
  // limp-ankle leg of eqs 3.6-3.7: [tau_k; tau_h] = T [f_z; f_theta].
  SimulationDescription d = kneeBendsFile();
  ComponentDescription& c = d.controller.components[1];  // the constant force
  c.from = {"left_foot"};
  c.equal_torques.clear();
  c.free_axes = {VirtualAxis::kX};
  c.force = {0.0, 60.0, 2.5};
  d.controller.components.erase(d.controller.components.begin());
  const DescribedController described(RobotModel::load(kExamples + "knee-bends/robot.xml"), d.controller);
  for (double pitch : {-0.1, 0.0, 0.15}) {
    Sensors s;
    s.joint_angles_rad = Eigen::Vector4d(-0.8, 1.4, 0.2, 0.9);
    s.joint_rates_rad_s = Eigen::Vector4d::Zero();
    s.body_pitch_rad = pitch;
    const Eigen::Vector3d thesis = thesisLegAngles({pitch, -0.8, 1.4});
    const Eigen::Vector2d knee_hip = limpAnkleMap(SpringTurkeyGeometry{}.planarLeg(), thesis).torque_map * Eigen::Vector2d(60.0, 2.5);
    const Command cmd = described.evaluate(s);
    EXPECT_NEAR(cmd.torque_n_m(0), knee_hip(1), 1e-9);  // left hip
    EXPECT_NEAR(cmd.torque_n_m(1), knee_hip(0), 1e-9);  // left knee
    EXPECT_EQ(cmd.torque_n_m(2), 0.0);
    EXPECT_EQ(cmd.torque_n_m(3), 0.0);
  }
}

std::vector<double> column(const TraceTable& t, const std::string& name) { return t.values(name); }

TEST(DescribedScenario, KneeBendsTraceMatchesTheBuiltInScenario) {
  const std::string dir = kExamples + "knee-bends/";
  const DescribedScenario described(dir + "robot.xml", kneeBendsFile(), "knee-bends-toml");
  ScenarioRunOptions o;
  o.t_end_s = 2.5;  // past the first set-point period (the start transient), a few seconds of CPU
  const ScenarioRun a = runScenario(findScenario("knee-bends"), o), b = runScenario(described, o);
  ASSERT_TRUE(a.sim.complete && b.sim.complete);
  ASSERT_EQ(a.sim.trace.rows.size(), b.sim.trace.rows.size());
  double worst_angle = 0.0, worst_torque = 0.0;
  for (const std::string& j : springTurkeyJoints()) {
    const auto qa = column(a.sim.trace, "q_" + j), qb = column(b.sim.trace, "q_" + j);
    const auto ta = column(a.sim.trace, "tau_" + j), tb = column(b.sim.trace, "tau_" + j);
    for (size_t i = 0; i < qa.size(); ++i) {
      worst_angle = std::max(worst_angle, std::abs(qa[i] - qb[i]));
      worst_torque = std::max(worst_torque, std::abs(ta[i] - tb[i]));
    }
  }
  std::ostringstream worst;
  worst << "angles " << worst_angle << " rad, torques " << worst_torque << " N m";
  RecordProperty("largest_difference", worst.str());
  // Integration accuracy: rtol 1e-6, atol 1e-6 (the built-in's tolerances, also the file's).
  EXPECT_LT(worst_angle, 1e-5) << "rad";  // measured: 5e-11 rad, 4e-9 N m (round-off: the integrator takes the same steps)
  EXPECT_LT(worst_torque, 1e-3) << "N m";
  // The height the example's spring measures is the built-in's minus the foot radius (0.01 m).
  const auto za = column(a.sim.trace, "z_m"), zb = column(b.sim.trace, "body_z_m");
  for (size_t i = 0; i < za.size(); i += 50) EXPECT_NEAR(za[i] - 0.01, zb[i], 1e-4);
}

TEST(DescribedScenario, ArmPressExampleSwitchesStatesAndPasses) {
  const std::string dir = kExamples + "arm-press/";
  const DescribedScenario arm(dir + "robot.xml", readControllerFile(dir + "controller.toml"), "arm-press");
  const ScenarioRun run = runScenario(arm, {});
  ASSERT_TRUE(run.sim.complete) << run.sim.failure;
  for (const Criterion& c : run.evaluation.criteria) EXPECT_TRUE(c.pass) << c.name << " = " << c.value << " (" << c.limit << ")";
  // approach -> press on the fingertip's switch, press -> lift 1.5 s later, lift -> done on the height.
  const auto state = run.sim.trace.values("state"), t = run.sim.trace.values("t_s");
  double t_press = -1.0, t_lift = -1.0;
  for (size_t i = 1; i < state.size(); ++i) {
    if (state[i] == 1 && state[i - 1] == 0) t_press = t[i];
    if (state[i] == 2 && state[i - 1] == 1) t_lift = t[i];
  }
  ASSERT_GT(t_press, 0.0);
  EXPECT_NEAR(t_lift - t_press, 1.5, 0.011);  // trace rows every 5 ms, transitions at 1 ms ticks
}

TEST(DescribedController, StatesZeroAndHoldTorquesAndSwitchOnTimeContactAndQuantities) {
  SimulationDescription d = readControllerFile(kExamples + "arm-press/controller.toml");
  ControllerDescription& c = d.controller;
  c.states = {{"a", {"reach"}, {}, {}, ""}, {"b", {"reach"}, {"wrist"}, {"elbow"}, ""}, {"c", {}, {}, {}, ""}};
  TransitionDescription t1;
  t1.from = "a", t1.to = "b", t1.after_s = 0.1;
  TransitionDescription t2;
  t2.from = "b", t2.to = "c", t2.quantity = "joint.shoulder", t2.above = 0.5;
  TransitionDescription t3;
  t3.from = "c", t3.to = "a", t3.contact = {"fingertip"};
  c.transitions = {t1, t2, t3};
  DescribedController ctl(RobotModel::load(kExamples + "arm-press/robot.xml"), c);
  Sensors s;
  s.joint_angles_rad = Eigen::Vector3d(-0.3, 1.0, 0.85);
  s.joint_rates_rad_s = Eigen::Vector3d::Zero();
  s.foot_contact = {false};
  const Command before = ctl.evaluate(s);
  ASSERT_GT(before.torque_n_m.cwiseAbs().minCoeff(), 1e-3);
  s.t_s = 0.05;
  EXPECT_FALSE(ctl.update(s));  // 0.05 s in state a
  s.t_s = 0.1;
  EXPECT_TRUE(ctl.update(s));
  EXPECT_EQ(ctl.discreteStateName(ctl.discreteState()), "b");
  s.joint_angles_rad = Eigen::Vector3d(0.1, 0.7, 0.3);  // moved: the elbow's held torque stays, the wrist's is zero
  const Command in_b = ctl.evaluate(s);
  EXPECT_EQ(in_b.torque_n_m(1), before.torque_n_m(1));
  EXPECT_EQ(in_b.torque_n_m(2), 0.0);
  EXPECT_NE(in_b.torque_n_m(0), before.torque_n_m(0));
  s.t_s = 0.2;
  EXPECT_FALSE(ctl.update(s));  // shoulder 0.1 rad, not above 0.5
  s.joint_angles_rad(0) = 0.6;
  EXPECT_TRUE(ctl.update(s));
  EXPECT_EQ(ctl.discreteState(), 2);
  EXPECT_EQ(ctl.evaluate(s).torque_n_m.norm(), 0.0);  // no component runs in c
  s.t_s = 0.3;
  EXPECT_FALSE(ctl.update(s));
  s.foot_contact = {true};
  EXPECT_TRUE(ctl.update(s));
  EXPECT_EQ(ctl.discreteState(), 0);
  // A component's rate is a sensed quantity too: the fingertip's x rate from the joint rates.
  s.joint_rates_rad_s = Eigen::Vector3d(0.5, 0.0, 0.0);
  const double h = 1e-6, x = ctl.quantity("component.reach.x", s);
  Sensors moved = s;
  moved.joint_angles_rad(0) += 0.5 * h;
  EXPECT_NEAR(ctl.quantity("component_rate.reach.x", s), (ctl.quantity("component.reach.x", moved) - x) / h, 1e-5);
}

/// The quadruped (free base: the IMU on the torso, 12 encoders) with one six-axis damper of unit
/// gains from `from` to `to`, whose force F = -X_dot reports the measured rate.
DescribedController rateProbe(const std::string& from, const std::string& to, bool in_reaction_frame) {
  const auto model = RobotModel::load("zhang_quadruped");
  ControllerDescription c;
  for (const std::string& j : model->jointNames())
    if (j != "root") c.actuators.push_back(JointActuatorSpec{j});
  c.imu_body = "torso";
  ComponentDescription probe;
  probe.name = "probe";
  probe.from = {from};
  probe.to = to;
  probe.in_reaction_frame = in_reaction_frame;
  probe.axes = {VirtualAxis::kX, VirtualAxis::kY, VirtualAxis::kZ, VirtualAxis::kRoll, VirtualAxis::kPitch, VirtualAxis::kYaw};
  probe.stiffness = std::vector<double>(6, 0.0);
  probe.damping = std::vector<double>(6, 1.0);
  probe.set_point = std::vector<TimeFunction>(6, TimeFunction::constant(0.0));
  c.components = {probe};
  return DescribedController(model, c);
}

TEST(DescribedController, AFreeBaseIsSeenThroughTheImuAndTheEncodersOnly) {
  // The 18-DOF quadruped: the controller's copy knows the trunk's attitude and gyro (IMU) and the
  // 12 joints, not the base's position or linear velocity; a component from a foot to the trunk
  // measures the same displacement and rate as the plant's own kinematics.
  const auto plant = RobotModel::load("zhang_quadruped");
  const DescribedController ctl = rateProbe("FL_foot", "torso", false);
  RobotData data(plant);
  std::srand(3);
  auto noise = [] { return 2.0 * std::rand() / RAND_MAX - 1.0; };
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(plant->nq()), v(plant->nv());
    for (int i = 0; i < q.size(); ++i) q(i) = 0.5 * noise();
    for (int i = 0; i < v.size(); ++i) v(i) = 2.0 * noise();
    q.segment<4>(3).normalize();
    data.setState(q, v, false);
    const SensorMap map = SensorMap::of(*plant, ctl.actuatedJoints(), "", "root", 1.0);
    const Command cmd = ctl.evaluate(map.read(data.mj(), 0.0, {}));
    const int trunk = plant->bodyId("torso"), foot = plant->siteId("FL_foot");
    const Eigen::Vector3d X = data.bodyPosition(trunk) - data.sitePosition(foot);
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jt(3, plant->nv()), jf(3, plant->nv()), jr(3, plant->nv());
    mj_jacBody(plant->mj(), data.mj(), jt.data(), jr.data(), trunk);
    mj_jacSite(plant->mj(), data.mj(), jf.data(), nullptr, foot);
    const Eigen::Vector3d X_dot = (jt - jf) * v, w = jr * v;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data.mj()->xmat + 9 * trunk);
    const Eigen::AngleAxisd rotation{Eigen::Matrix3d(R)};
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(cmd.diagnostics[k], X(k), 1e-12);                                   // probe_x_m ...
      EXPECT_NEAR(cmd.diagnostics[3 + k], rotation.angle() * rotation.axis()(k), 1e-9);  // probe_roll_rad ...
      EXPECT_NEAR(cmd.diagnostics[12 + k], -X_dot(k), 1e-9);                          // probe_Fx_n ...
      EXPECT_NEAR(cmd.diagnostics[15 + k], -w(k), 1e-9);                              // probe_Froll_n_m ...
    }
  }
}

TEST(DescribedController, AVirtualMassStartsAtTheFrameAndMovesTickByTick) {
  SimulationDescription d = readControllerFile(kExamples + "arm-press/controller.toml");
  ControllerDescription& c = d.controller;
  ComponentDescription mass;
  mass.name = "m";
  mass.kind = ComponentDescription::Kind::kVirtualMass;
  mass.from = {"world"};
  mass.to = "fingertip";
  mass.axes = {VirtualAxis::kX, VirtualAxis::kZ};
  mass.mass_kg = 2.0, mass.stiffness = {300.0}, mass.damping = {10.0};
  c.components = {mass};
  c.states.clear();
  c.transitions.clear();
  DescribedController ctl(RobotModel::load(kExamples + "arm-press/robot.xml"), c);
  Sensors s;
  s.joint_angles_rad = Eigen::Vector3d(-0.3, 1.0, 0.85);
  s.joint_rates_rad_s = Eigen::Vector3d::Zero();
  EXPECT_EQ(ctl.evaluate(s).torque_n_m.norm(), 0.0);  // not placed yet
  EXPECT_FALSE(ctl.update(s));                        // placed at rest at the fingertip: no force
  const Command at_rest = ctl.evaluate(s);
  EXPECT_LT(at_rest.torque_n_m.norm(), 1e-12);
  const Eigen::Vector2d tip(at_rest.diagnostics[0], at_rest.diagnostics[1]);
  // The fingertip moves (the shoulder turns 0.03 rad): the mass, left behind, pulls it back; the same VirtualMass
  // advanced alongside gives the force the torques realise.
  VirtualMass reference(2.0, 300.0, 10.0, tip, Eigen::Vector2d::Zero());
  s.joint_angles_rad(0) += 0.03;
  const Command moved = ctl.evaluate(s);
  const Eigen::Vector2d X(moved.diagnostics[0], moved.diagnostics[1]);
  for (int k = 1; k <= 3; ++k) {
    s.t_s = 0.001 * k;
    EXPECT_TRUE(ctl.update(s));
    reference.advance(X, Eigen::Vector2d::Zero(), 0.001);
  }
  const Command after = ctl.evaluate(s);
  const Eigen::VectorXd F = reference.force(X, Eigen::Vector2d::Zero(), 0.0);
  EXPECT_NEAR(after.diagnostics[2], reference.position()(0), 1e-12);  // m_x_mass_m
  EXPECT_NEAR(after.diagnostics[4], F(0), 1e-9);                      // m_Fx_n
  EXPECT_NEAR(after.diagnostics[5], F(1), 1e-9);
  EXPECT_GT(F(0) * (tip(0) - X(0)), 0.0);  // pulled back toward where it was
  EXPECT_GT(std::abs(F(0)), 1.0);
}

TEST(DescribedController, AxesInTheReactionFrameMoveWithIt) {
  // A foot from the trunk in the trunk's own axes: X = R^T (p_foot - p_trunk) and the relative
  // rotation; its rate (through J = R^T (J_B - J_A + [d]x J_A,rot)) against a difference in time.
  const auto plant = RobotModel::load("zhang_quadruped");
  const DescribedController ctl = rateProbe("torso", "FL_foot", true);
  RobotData data(plant);
  const SensorMap map = SensorMap::of(*plant, ctl.actuatedJoints(), "", "root", 1.0);
  std::srand(5);
  auto noise = [] { return 2.0 * std::rand() / RAND_MAX - 1.0; };
  Eigen::VectorXd q(plant->nq()), v(plant->nv());
  for (int i = 0; i < q.size(); ++i) q(i) = 0.5 * noise();
  for (int i = 0; i < v.size(); ++i) v(i) = 2.0 * noise();
  q.segment<4>(3).normalize();
  auto measured = [&](const Eigen::VectorXd& qq) {
    data.setState(qq, v, false);
    return ctl.evaluate(map.read(data.mj(), 0.0, {})).diagnostics;
  };
  const std::vector<double> d0 = measured(q);
  const int trunk = plant->bodyId("torso"), foot = plant->siteId("FL_foot");
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data.mj()->xmat + 9 * trunk);
  const Eigen::Vector3d X = R.transpose() * (data.sitePosition(foot) - data.bodyPosition(trunk));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d0[k], X(k), 1e-12);
  const double h = 1e-6;
  Eigen::VectorXd qp = q, qm = q;
  mj_integratePos(plant->mj(), qp.data(), v.data(), h);
  mj_integratePos(plant->mj(), qm.data(), v.data(), -h);
  const std::vector<double> dp = measured(qp), dm = measured(qm);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d0[12 + k], -(dp[k] - dm[k]) / (2 * h), 1e-6) << k;  // probe_F<axis> = -X_dot
  // Rotational rates are the relative angular velocity in {A}'s axes (a rotation vector's own
  // rate differs from it in 3-D), as torques need: R^T (w_B - w_A).
  data.setState(q, v, false);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> ja(3, plant->nv()), jb(3, plant->nv());
  mj_jacBody(plant->mj(), data.mj(), nullptr, ja.data(), trunk);
  mj_jacSite(plant->mj(), data.mj(), nullptr, jb.data(), foot);
  const Eigen::Vector3d w = R.transpose() * ((jb - ja) * v);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d0[15 + k], -w(k), 1e-9) << k;
}

/// Writes a controller file into a fresh temporary folder; returns its path.
std::string writeFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "vmc_described_controller_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kArm = R"(
[[actuator]]
joint = "shoulder"
[[actuator]]
joint = "elbow"
[[actuator]]
joint = "wrist"
)";

TEST(ControllerConfig, ErrorsNameTheKeyAndTheLine) {
  const std::string model = kExamples + "arm-press/robot.xml";
  auto error = [&](const std::string& text) {
    return errorOf([&] {
      const SimulationDescription d = readControllerFile(writeFile("c.toml", text));
      DescribedScenario(model, d, "t").build({});
    });
  };
  EXPECT_NE(error(kArm + "[[component]]\nname = \"a\"\ntype = \"spring_damper\"\nfrom = \"world\"\nto = \"hand\"\naxes = [\"x\"]\nstifness = 3\n")
                .find("[[component]] 'a' (line 8): stifness: unknown key"), std::string::npos);
  EXPECT_NE(error(kArm + "[[component]]\nname = \"a\"\ntype = \"spring_damper\"\nfrom = \"world\"\nto = \"hand\"\naxes = [\"x\"]\nstiffness = -3\n")
                .find("[[component]] 'a' (line 8): stiffness = -3 is invalid"), std::string::npos);
  EXPECT_NE(error(kArm + "[[component]]\nname = \"a\"\ntype = \"spring_damper\"\nfrom = \"wrld\"\nto = \"hand\"\naxes = [\"x\"]\n")
                .find("[[component]] 'a' (line 8): from: 'wrld' is neither a site nor a body"), std::string::npos);
  EXPECT_NE(error(kArm + "[[component]]\nname = \"a\"\ntype = \"spring_damper\"\nfrom = \"world\"\nto = \"hand\"\naxes = [\"x\", \"q\"]\n")
                .find("axes[1] = 'q' is invalid"), std::string::npos);
  EXPECT_NE(error("[[actuator]]\njoint = \"knee\"\n").find("[[actuator]] knee: joint: 'knee' is not a joint"), std::string::npos);
  EXPECT_NE(error(kArm + "[[actuator]]\njoint = \"elbow\"\n").find("is given twice"), std::string::npos);
  EXPECT_NE(error(kArm + "[[actuator]]\njoint = \"x\"\ntype = \"sea\"\nbw = 3\n").find("[[actuator]] 4 (line 8): bw: applies to type = \"bandlimited\" only"),
            std::string::npos);
  EXPECT_NE(error(kArm + "[[criterion]]\ncolumn = \"q_knee\"\nstatistic = \"max\"\nmax = 1\n").find("[[criterion]] 1 (line 8): column: 'q_knee' is not a trace column"),
            std::string::npos);
  EXPECT_NE(error(kArm + "[[state]]\nname = \"a\"\ncomponents = [\"b\"]\n").find("[[state]] 'a' (line 8): components: 'b' is not a [[component]]"),
            std::string::npos);
  EXPECT_NE(error(kArm + "[[state]]\nname = \"a\"\n[[transition]]\nfrom = \"a\"\nto = \"c\"\nafter = 1\n").find("[[transition]] 1 (line 10): to: 'c' is not a [[state]]"),
            std::string::npos);
  EXPECT_NE(error(kArm + "[[state]]\nname = \"a\"\n[[transition]]\nfrom = \"a\"\nto = \"a\"\ncontact = [\"fingertip\"]\n").find("'fingertip' has no contact switch"),
            std::string::npos);
  EXPECT_NE(error(kArm + "[simulation]\ninitial_qpos = [0, 0]\n").find("[simulation] (line 8) initial_qpos: has 2 values; the model has 3"),
            std::string::npos);
  EXPECT_NE(error(kArm + "[simulation]\nduration = 1\nmystery = 2\n").find("[simulation] (line 8) mystery: unknown key"), std::string::npos);
  const std::string mass = kArm + "[[component]]\nname = \"m\"\ntype = \"virtual_mass\"\nfrom = \"world\"\nto = \"fingertip\"\naxes = [\"x\"]\n";
  EXPECT_EQ(error(mass + "mass = 1.5\nstiffness = 100\n"), "(no error)");
  EXPECT_NE(error(mass + "stiffness = 100\n").find("[[component]] 'm' (line 8): mass: is missing"), std::string::npos);
  EXPECT_NE(error(kArm + "[[state]]\nname = \"a b\"\n").find("[[state]] 1 (line 8): name = 'a b' is invalid: must be letters"), std::string::npos);
  const std::string ramp = kArm + "[[component]]\nname = \"r\"\ntype = \"spring_damper\"\nfrom = \"world\"\nto = \"fingertip\"\naxes = [\"x\", \"z\"]\n";
  EXPECT_EQ(error(ramp + "set_point = [{ type = \"ramp\", from = 0.5, to = 0.6, t0 = 1, t1 = 2 }, 0.2]\n"), "(no error)");
  EXPECT_NE(error(ramp + "set_point = [{ type = \"ramp\", from = 0.5, to = 0.6, t0 = 2, t1 = 1 }, 0.2]\n").find("set_point[0].t1 = 1 is invalid: must be after t0"),
            std::string::npos);
  EXPECT_NE(error(ramp + "set_point = [0.5]\n").find("set_point: has 1 entries for 2 axes"), std::string::npos);
  EXPECT_NE(error(ramp + "stiffness = [1, 2, 3]\n").find("stiffness: has 3 values for 2 axes"), std::string::npos);
  EXPECT_NE(error(ramp + "equal_torques = [[\"elbow\"]]\n").find("equal_torques[0]: must be a pair"), std::string::npos);
  EXPECT_NE(error("x = [1,\n").find("malformed TOML at line 1"), std::string::npos);
}

TEST(ControllerConfig, RefusesComponentsTheSensorsCannotMeasureOrTheJointsCannotRealise) {
  const std::string model = kExamples + "knee-bends/robot.xml";
  SimulationDescription d = kneeBendsFile();
  // From the world to the torso: the boom's slides have no sensor.
  d.controller.components[0].from = {"world"};
  EXPECT_NE(errorOf([&] { DescribedController(RobotModel::load(model), d.controller); }).find("depends on joint 'root_x', which no sensor reads"),
            std::string::npos);
  // One leg alone crosses the limp point foot (the pitch hinge, read but not driven): its force
  // needs a free axis (eq 3.6), checked where the run starts.
  d = kneeBendsFile();
  d.controller.components[0].from = {"left_foot"};
  d.controller.components[0].equal_torques.clear();
  d.controller.components.pop_back();
  EXPECT_NE(errorOf([&] { DescribedScenario(model, d, "t").build({}); }).find("[[component]] 'body' (line 71): free_axes"), std::string::npos);
  d.controller.components[0].free_axes = {VirtualAxis::kX};
  EXPECT_EQ(errorOf([&] { DescribedScenario(model, d, "t").build({}); }), "(no error)");
}

TEST(DescribedController, AnEncoderOnlyJointIsSensedCarriesNoTorqueAndConstrainsThePath) {
  // The arm with a limp wrist: read by an encoder, driven by nothing. The fingertip's (x, z, pitch)
  // spring crosses it, so one axis must be left to the natural constraint (free_axes).
  SimulationDescription d = readControllerFile(kExamples + "arm-press/controller.toml");
  ControllerDescription& c = d.controller;
  c.actuators.pop_back();
  c.encoders = {"wrist"};
  c.states.clear();
  c.transitions.clear();
  c.components.erase(c.components.begin() + 4, c.components.end());  // gravity forces and "reach"
  c.components.erase(c.components.begin() + 2);                      // the hand's weight would turn the limp wrist
  const std::string model = kExamples + "arm-press/robot.xml";
  EXPECT_NE(errorOf([&] { DescribedScenario(model, d, "t").build({}); }).find("'reach' (line 72): free_axes"), std::string::npos);
  c.components.back().free_axes = {VirtualAxis::kPitch};
  const ScenarioSetup setup = DescribedScenario(model, d, "t").build({});
  ASSERT_EQ(setup.controller->actuatedJoints(), (std::vector<std::string>{"shoulder", "elbow", "wrist"}));
  Sensors s;
  s.joint_angles_rad = Eigen::Vector3d(-0.3, 1.0, 0.85);
  s.joint_rates_rad_s = Eigen::Vector3d(0.2, -0.1, 0.4);
  const Command cmd = setup.controller->evaluate(s);
  EXPECT_EQ(cmd.torque_n_m(2), 0.0);
  EXPECT_GT(cmd.torque_n_m.head<2>().norm(), 0.1);
}

}  // namespace
}  // namespace vmc
