// The simulation engine against closed forms: energy conservation, the chapter-5 energy audit,
// contact event timing, drift-free orientation, and the SEA states against the analysis's G and Z.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "simulation_test_support.hpp"

#include "lti/frequency_response.hpp"
#include "simulation/engine/simulator.hpp"

namespace vmc {
namespace {

using test::NoController;

/// A Cartesian virtual spring-damper from a fixed point to the double pendulum's tip (thesis eq
/// 5.2 with linear k and b), mapped to torques through the closed-form Jacobian (2.7).
class TipSpringDamper : public Controller {
 public:
  double k = 40.0, b = 3.0;
  Eigen::Vector2d set_point{0.6, -1.2};
  std::vector<std::string> actuatedJoints() const override { return {"shoulder", "elbow"}; }
  Command evaluate(const Sensors& s) const override {
    const double q1 = s.joint_angles_rad(0), q12 = q1 + s.joint_angles_rad(1);
    // Tip (x, z) from the shoulder: links of 1 m hanging along -z, hinges turning -z toward -x.
    const Eigen::Vector2d tip(-std::sin(q1) - std::sin(q12), -std::cos(q1) - std::cos(q12));
    Eigen::Matrix2d j;
    j << -std::cos(q1) - std::cos(q12), -std::cos(q12), std::sin(q1) + std::sin(q12), std::sin(q12);
    const Eigen::Vector2d v = j * s.joint_rates_rad_s, stretch = tip - set_point;
    Command c;
    c.torque_n_m = j.transpose() * (-k * stretch - b * v);
    c.virtual_energy_j = 0.5 * k * stretch.squaredNorm();
    c.virtual_dissipation_w = b * v.squaredNorm();
    return c;
  }
};

std::shared_ptr<const RobotModel> zeroGravity(const std::string& name) {
  auto m = RobotModel::load(name);
  mjModel* mutable_model = const_cast<mjModel*>(m->mj());
  mutable_model->opt.gravity[0] = mutable_model->opt.gravity[1] = mutable_model->opt.gravity[2] = 0.0;
  return m;
}

SimulationOptions tightOptions(double t_end, ControlMode mode) {
  SimulationOptions o;
  o.t_end_s = t_end;
  o.control = mode;
  o.trace_period_s = 0.01;
  o.integrator.relative_tolerance = 1e-9;
  o.integrator.absolute_tolerance = 1e-11;
  return o;
}

double column(const TraceTable& t, size_t row, const std::string& name) { return t.rows[row][t.column(name)]; }

TEST(Engine, PassiveDoublePendulumConservesEnergy) {
  NoController none;
  RobotSetup setup;
  setup.model = RobotModel::load("double_pendulum");
  RobotSystem sys(setup, none);
  const SimulationResult r = simulate(sys, Eigen::Vector2d(1.2, -0.7), Eigen::Vector2d(0.0, 2.0), tightOptions(5.0, ControlMode::kContinuous));
  ASSERT_TRUE(r.complete) << r.failure;
  const double e0 = column(r.trace, 0, "KE_j") + column(r.trace, 0, "U_grav_j");
  double worst = 0.0, swing = 0.0;
  for (size_t i = 0; i < r.trace.rows.size(); ++i) {
    const double e = column(r.trace, i, "KE_j") + column(r.trace, i, "U_grav_j");
    worst = std::max(worst, std::abs(e - e0));
    swing = std::max(swing, column(r.trace, i, "KE_j"));
  }
  EXPECT_GT(swing, 5.0);  // it really moves: kinetic energy trades with potential
  EXPECT_LT(worst, 1e-6 * swing);
}

TEST(Engine, EnergyAuditIdentityWithIdealActuatorsAndPassiveComponents) {
  // Chapter 5, eq 5.9: with ideal actuators, passive virtual spring-dampers and no gravity,
  // dV/dt = -sum X'^T b X', pointwise and integrated.
  TipSpringDamper vmc;
  RobotSetup setup;
  setup.model = zeroGravity("double_pendulum");
  setup.actuators = {JointActuatorSpec{}, JointActuatorSpec{}};
  RobotSystem sys(setup, vmc);
  const SimulationResult r = simulate(sys, Eigen::Vector2d(0.3, 0.4), Eigen::Vector2d(1.0, -2.0), tightOptions(4.0, ControlMode::kContinuous));
  ASSERT_TRUE(r.complete) << r.failure;
  const double v0 = column(r.trace, 0, "V_j");
  double peak_dissipation = 0.0, worst_rate = 0.0, worst_balance = 0.0;
  for (size_t i = 0; i < r.trace.rows.size(); ++i) {
    const double diss = column(r.trace, i, "dissipation_w");
    peak_dissipation = std::max(peak_dissipation, diss);
    worst_rate = std::max(worst_rate, std::abs(column(r.trace, i, "dVdt_w") + diss));
    worst_balance = std::max(worst_balance, std::abs(column(r.trace, i, "V_j") - v0 + column(r.trace, i, "E_dissipated_j")));
  }
  EXPECT_GT(peak_dissipation, 1.0);
  EXPECT_LT(worst_rate, 1e-5 * peak_dissipation);
  EXPECT_LT(worst_balance, 1e-6 * v0);
  EXPECT_LT(column(r.trace, r.trace.rows.size() - 1, "V_j"), 0.5 * v0);  // it does dissipate
}

TEST(Engine, SampledControllerBreaksTheIdentityOnlyByTheHold) {
  // The same components through a 1 kHz zero-order hold: the balance no longer closes exactly
  // (the held torque does work the springs do not account for), but stays close.
  TipSpringDamper vmc;
  RobotSetup setup;
  setup.model = zeroGravity("double_pendulum");
  setup.actuators = {JointActuatorSpec{}, JointActuatorSpec{}};
  RobotSystem sys(setup, vmc);
  SimulationOptions o = tightOptions(2.0, ControlMode::kSampled);
  o.integrator.relative_tolerance = 1e-7;
  const SimulationResult r = simulate(sys, Eigen::Vector2d(0.3, 0.4), Eigen::Vector2d(1.0, -2.0), o);
  ASSERT_TRUE(r.complete) << r.failure;
  const size_t last = r.trace.rows.size() - 1;
  const double v0 = column(r.trace, 0, "V_j");
  const double imbalance = column(r.trace, last, "V_j") - v0 + column(r.trace, last, "E_dissipated_j");
  EXPECT_GT(std::abs(imbalance), 1e-7 * v0);
  EXPECT_LT(std::abs(imbalance), 2e-2 * v0);
  EXPECT_GT(r.stats.jacobian_reuses, 100);  // restarts at every tick reuse the cached Jacobian
}

TEST(Engine, BouncingBallContactEventsMatchClosedForm) {
  NoController none;
  RobotSetup setup;
  setup.model = RobotModel::load("ball");
  setup.contact_sites = {"contact"};
  setup.contact.stiffness_n_per_m = 1e4;
  setup.contact.restitution = 0.5;
  setup.contact.reference_mass_kg = 1.0;
  RobotSystem sys(setup, none);
  const double h = 0.5, r_ball = 0.05, g = 9.81;
  Eigen::VectorXd q(7), v = Eigen::VectorXd::Zero(6);
  q << 0, 0, h + r_ball, 1, 0, 0, 0;
  SimulationOptions o = tightOptions(0.45, ControlMode::kContinuous);
  const SimulationResult r = simulate(sys, q, v, o);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_GE(r.events.size(), 2u);
  const double t_touch = std::sqrt(2.0 * h / g);
  EXPECT_TRUE(r.events[0].touchdown);
  EXPECT_NEAR(r.events[0].t_s, t_touch, 1e-6);
  // In contact, penetration d obeys m d'' = m g - k d - c d', d(0) = 0, d'(0) = g t_touch; the
  // force k d + c d' returns to zero at lift-off (before d does: the contact never pulls).
  const double k = 1e4, c = setup.contact.damping(), w = std::sqrt(k), zeta = c / (2.0 * w), wd = w * std::sqrt(1 - zeta * zeta);
  const double ds = g / k, a = -ds, v1 = g * t_touch, b = (v1 + zeta * w * a) / wd;
  auto law = [&](double s) {
    const double e = std::exp(-zeta * w * s), cs = std::cos(wd * s), sn = std::sin(wd * s);
    const double d = ds + e * (a * cs + b * sn);
    const double dd = e * ((-zeta * w * a + wd * b) * cs + (-zeta * w * b - wd * a) * sn);
    return k * d + c * dd;
  };
  double lo = 1e-4, hi = M_PI / wd;  // the law is positive just after touchdown, negative by half a period
  for (int i = 0; i < 200; ++i) (law(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_FALSE(r.events[1].touchdown);
  EXPECT_NEAR(r.events[1].t_s - t_touch, lo, 1e-6);
  // Energy: the ground's work is all the energy the ball lost.
  const size_t last = r.trace.rows.size() - 1;
  const double e0 = column(r.trace, 0, "KE_j") + column(r.trace, 0, "U_grav_j");
  const double e1 = column(r.trace, last, "KE_j") + column(r.trace, last, "U_grav_j");
  EXPECT_LT(e1, e0 - 1.0);
  EXPECT_NEAR(e1 - e0, column(r.trace, last, "W_contact_j"), 1e-6 * e0);
}

TEST(Engine, FreeBodyOrientationStaysUnitAndConservesMomentum) {
  NoController none;
  RobotSetup setup;
  setup.model = RobotModel::load("tumbling_box");
  RobotSystem sys(setup, none);
  Eigen::VectorXd q(7), v(6);
  q << 0, 0, 0, 1, 0, 0, 0;
  v << 0.1, 0, 0, 0.05, 3.0, 0.02;  // near the intermediate axis: it tumbles
  const SimulationResult r = simulate(sys, q, v, tightOptions(8.0, ControlMode::kContinuous));
  ASSERT_TRUE(r.complete) << r.failure;
  const mjModel* m = setup.model->mj();
  const Eigen::Vector3d inertia(m->body_inertia[3], m->body_inertia[4], m->body_inertia[5]);
  auto momentum = [&](size_t row) {
    Eigen::Quaterniond quat(column(r.trace, row, "q_root_3"), column(r.trace, row, "q_root_4"), column(r.trace, row, "q_root_5"),
                            column(r.trace, row, "q_root_6"));
    const Eigen::Vector3d w(column(r.trace, row, "qd_root_3"), column(r.trace, row, "qd_root_4"), column(r.trace, row, "qd_root_5"));
    EXPECT_NEAR(quat.norm(), 1.0, 1e-12);
    return Eigen::Vector3d(quat.toRotationMatrix() * inertia.cwiseProduct(w));
  };
  const Eigen::Vector3d l0 = momentum(0);
  double flip = 0.0;
  for (size_t i = 0; i < r.trace.rows.size(); i += 10) {
    EXPECT_LT((momentum(i) - l0).norm(), 1e-6 * l0.norm()) << "t = " << column(r.trace, i, "t_s");
    EXPECT_NEAR(column(r.trace, i, "KE_j"), column(r.trace, 0, "KE_j"), 1e-6 * column(r.trace, 0, "KE_j"));
    flip = std::min(flip, column(r.trace, i, "qd_root_4"));
  }
  EXPECT_LT(flip, -1.0);  // the intermediate-axis spin really reverses (Dzhanibekov)
}

/// Integrates one actuator's own states with the joint position prescribed (RK4, fine steps).
double actuatorOutputAt(const JointActuatorSpec& a, double t_end, std::function<double(double)> command,
                        std::function<double(double)> theta, std::function<double(double)> theta_dot, double* peak_late) {
  const int n = a.stateCount();
  std::vector<double> x(n, 0.0), k1(n), k2(n), k3(n), k4(n), tmp(n);
  actuatorInitialState(a, 0.0, theta(0.0), theta_dot(0.0), x.data());
  const double dt = 1e-5;
  *peak_late = 0.0;
  auto f = [&](double t, const std::vector<double>& s, std::vector<double>& out) {
    actuatorDerivative(a, s.data(), command(t), theta(t), theta_dot(t), out.data());
  };
  double t = 0.0;
  for (; t < t_end - 0.5 * dt; t += dt) {
    f(t, x, k1);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * dt * k1[i];
    f(t + 0.5 * dt, tmp, k2);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * dt * k2[i];
    f(t + 0.5 * dt, tmp, k3);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + dt * k3[i];
    f(t + dt, tmp, k4);
    for (int i = 0; i < n; ++i) x[i] += dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (t > 0.5 * t_end) *peak_late = std::max(*peak_late, std::abs(actuatorTorque(a, x.data(), command(t + dt), theta(t + dt))));
  }
  return actuatorTorque(a, x.data(), command(t), theta(t));
}

TEST(Engine, SeaStatesRealiseTheAnalysedGAndZ) {
  JointActuatorSpec sea;
  sea.kind = ActuatorKind::kSea;
  const ActuatorModel lin = sea.linearModel();
  // Desired torque a sinusoid, joint held: steady-state amplitude |G(jw)|.
  for (double w : {20.0, 125.0, 400.0}) {
    double peak = 0.0;
    actuatorOutputAt(sea, 40.0 * 2 * M_PI / w + 0.3, [&](double t) { return std::sin(w * t); }, [](double) { return 0.0; },
                     [](double) { return 0.0; }, &peak);
    EXPECT_NEAR(peak, std::abs(lin.G(std::complex<double>(0.0, w))), 2e-3) << "w = " << w;
  }
  // Joint moved sinusoidally with no command: |Z(jw)| times the amplitude.
  for (double w : {20.0, 125.0, 400.0}) {
    const double amp = 0.01;
    double peak = 0.0;
    actuatorOutputAt(sea, 40.0 * 2 * M_PI / w + 0.3, [](double) { return 0.0; }, [&](double t) { return amp * std::sin(w * t); },
                     [&](double t) { return amp * w * std::cos(w * t); }, &peak);
    EXPECT_NEAR(peak, amp * std::abs(lin.Z(std::complex<double>(0.0, w))), 2e-3 * amp * sea.sea_spring_n_m_per_rad) << "w = " << w;
  }
}

TEST(Engine, SeaSaturatesWhereTheAnalysisDoes) {
  // Issue 12: the static limit of section 6.1 (|tau| <= tau_max, the analysis's saturation) is
  // the sim's too: a command beyond the limit is clipped before the SEA, which then settles on
  // the limit. Its transient overshoots the limit (G's zero and zeta = 0.7): the applied torque
  // exceeds tau_max for a few milliseconds, which the static analysis does not see.
  JointActuatorSpec sea;
  sea.kind = ActuatorKind::kSea;
  sea.torque_limit_n_m = 12.0;
  bool saturated = false;
  const double clipped = limitedCommand(sea, 30.0, 0.0, &saturated);
  EXPECT_TRUE(saturated);
  EXPECT_EQ(clipped, 12.0);
  const auto held = [](double) { return 0.0; };
  double peak = 0.0;
  EXPECT_NEAR(actuatorOutputAt(sea, 1.0, [&](double) { return clipped; }, held, held, &peak), 12.0, 1e-6);
  EXPECT_LT(peak, 12.0 + 1e-3);  // settled within the last half second
  double overshoot = 0.0;  // the peak over 25-50 ms, where the 20 Hz loop's first peak is
  actuatorOutputAt(sea, 0.05, [&](double) { return clipped; }, held, held, &overshoot);
  EXPECT_GT(overshoot, 12.0 * 1.01);
  EXPECT_LT(overshoot, 12.0 * 1.3);
}

TEST(Engine, RejectsBadContactParametersByName) {
  NoController none;
  RobotSetup setup;
  setup.model = RobotModel::load("ball");
  setup.contact_sites = {"contact"};
  setup.contact.restitution = 1.5;
  EXPECT_THROW(
      {
        try {
          RobotSystem sys(setup, none);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("contact.restitution"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  setup.contact.restitution = 0.5;
  setup.contact_sites = {"no_such_site"};
  EXPECT_THROW(RobotSystem(setup, none), std::runtime_error);
}

}  // namespace
}  // namespace vmc
