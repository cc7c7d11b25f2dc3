// Actuator-demand outputs (actuator_demand.hpp) against closed forms and an independent time
// integration of Figure 6-1's block diagram; the large-force bandwidth against Robinson's formula.

#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "analysis/realisability/actuator_demand.hpp"
#include "analysis/realisability/large_force_bandwidth.hpp"
#include "config/problem_config.hpp"
#include "models/linear/chapter8.hpp"
#include "models/parameter_error.hpp"
#include "sweeps/analyze_job.hpp"

namespace vmc {
namespace {

LinearVmcProblem pointMassProblem(double mr, double wv, double zv, const ActuatorModel& actuator) {
  Chapter8Parameters c;
  c.mr = mr, c.wv = wv, c.zv = zv;
  LinearVmcProblem p;
  p.robot = pointMassRobot(mr);
  p.virtual_model = chapter8VirtualModel(c);
  p.actuators = {actuator};
  return p;
}

SetPointReference step(double amplitude) { return {SetPointReference::Signal::kStep, amplitude, 0.0}; }

TEST(ActuatorDemand, IdealActuatorMatchesTheSecondOrderClosedForms) {
  const double mr = 2.0, wv = 10.0, zv = 0.3, a = 0.1;
  const PreparedProblem p(pointMassProblem(mr, wv, zv, idealTorqueSource()));
  const ActuatorDemand d = actuatorDemand(p.siso(), std::nullopt, step(a));
  // tau = m x'': largest at t = 0+, where x'' = k_v A / m.
  EXPECT_NEAR(d.peak_torque, mr * wv * wv * a, 1e-9 * mr * wv * wv * a);
  EXPECT_EQ(d.peak_spring_deflection, 0.0);
  // x' = A w / sqrt(1 - z^2) e^{-z w t} sin(w_d t), largest at w_d t = acos z.
  const double v_max = a * wv * std::exp(-zv * std::acos(zv) / std::sqrt(1.0 - zv * zv));
  EXPECT_NEAR(d.peak_motor_speed, v_max, 1e-9 * v_max);
  // Sine: the steady-state amplitude of tau / x_ref = m s^2 k_v / (m s^2 + b_v s + k_v).
  const double w = 7.0;
  const std::complex<double> s(0.0, w);
  const double gain = std::abs(mr * s * s * (mr * wv * wv) / (mr * s * s + 2.0 * zv * wv * mr * s + mr * wv * wv));
  const ActuatorDemand sine = actuatorDemand(p.siso(), std::nullopt, {SetPointReference::Signal::kSine, a, w});
  EXPECT_NEAR(sine.peak_torque, a * gain, 1e-12 * a * gain);
}

/// Figure 6-1 integrated directly (RK4): link x, motor x_m, spring F = k_s (x_m - x), motor force
/// F_m = tau_d + K_p (tau_d - F) + K_d d(tau_d - F)/dt, tau_d = k_v (A - x) - b_v x'. The step in
/// tau_d gives the motor an impulse K_d k_v A: its velocity starts at K_d k_v A / M_m.
struct Peaks {
  double torque = 0.0, deflection = 0.0, motor_speed = 0.0;
};
Peaks integrateSea(double mr, double kv, double bv, const SeaPhysicalParameters& sea, double a, double t_end, double dt) {
  const double ks = sea.spring_stiffness_n_per_m, mm = sea.motor_mass_kg, kp = sea.compensator_kp, kd = sea.compensator_kd_s;
  using State = std::array<double, 4>;  // x, x', x_m, x_m'
  const auto f = [&](const State& y) {
    const double spring = ks * (y[2] - y[0]);
    const double x_acc = spring / mr;
    const double tau_d = kv * (a - y[0]) - bv * y[1];
    const double tau_d_rate = -kv * y[1] - bv * x_acc, spring_rate = ks * (y[3] - y[1]);
    const double motor = tau_d + kp * (tau_d - spring) + kd * (tau_d_rate - spring_rate);
    return State{y[1], x_acc, y[3], (motor - spring) / mm};
  };
  State y{0.0, 0.0, 0.0, kd * kv * a / mm};
  Peaks peaks;
  for (double t = 0.0; t < t_end; t += dt) {
    const double spring = ks * (y[2] - y[0]);
    peaks.torque = std::max(peaks.torque, std::abs(spring));
    peaks.deflection = std::max(peaks.deflection, std::abs(y[2] - y[0]));
    peaks.motor_speed = std::max(peaks.motor_speed, std::abs(y[3]));
    const State k1 = f(y);
    State y2, y3, y4;
    for (int i = 0; i < 4; ++i) y2[i] = y[i] + 0.5 * dt * k1[i];
    const State k2 = f(y2);
    for (int i = 0; i < 4; ++i) y3[i] = y[i] + 0.5 * dt * k2[i];
    const State k3 = f(y3);
    for (int i = 0; i < 4; ++i) y4[i] = y[i] + dt * k3[i];
    const State k4 = f(y4);
    for (int i = 0; i < 4; ++i) y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return peaks;
}

TEST(ActuatorDemand, PhysicalSeaStepMatchesADirectIntegrationOfTheBlockDiagram) {
  const double mr = 0.2, wv = 40.0, zv = 0.7, a = 0.05;
  const SeaPhysicalParameters sea = seaPhysicalFromNormalized(300.0, 2.0 * M_PI * 20.0, 0.7071, 0.05);
  const PreparedProblem p(pointMassProblem(mr, wv, zv, seaPhysical(sea)));
  const ActuatorDemand d = actuatorDemand(p.siso(), SeaSpring{300.0, 0.0}, step(a));
  const Peaks sim = integrateSea(mr, mr * wv * wv, 2.0 * zv * wv * mr, sea, a, 1.0, 2e-6);
  EXPECT_NEAR(d.peak_torque, sim.torque, 1e-4 * sim.torque);
  EXPECT_NEAR(d.peak_spring_deflection, sim.deflection, 1e-4 * sim.deflection);
  EXPECT_NEAR(d.peak_motor_speed, sim.motor_speed, 1e-4 * sim.motor_speed);
  EXPECT_NEAR(d.peak_spring_deflection, d.peak_torque / 300.0, 1e-12);
}

TEST(LargeForceBandwidth, RobinsonsFormulaWithoutDampingAndTheQuadraticWithIt) {
  const double mm = 0.05, ks = 300.0, f_sat = 30.0, f = 18.0;
  EXPECT_NEAR(largeForceBandwidth(mm, ks, 0.0, f_sat, f), std::sqrt(ks * (1.0 + f_sat / f) / mm), 1e-12 * 100.0);
  // With damping the result is where |F_m| / |F| = F_sat / F, and beyond it the motor saturates.
  const double bs = 2.0, w = largeForceBandwidth(mm, ks, bs, f_sat, f);
  const auto ratio = [&](double x) {
    return std::abs(std::complex<double>(ks - mm * x * x, bs * x)) / std::abs(std::complex<double>(ks, bs * x));
  };
  EXPECT_NEAR(ratio(w), f_sat / f, 1e-12);
  EXPECT_GT(ratio(1.01 * w), f_sat / f);
  // More force than the motor's limit: only near the spring-mass resonance, and not at all when
  // the damper is too strong.
  EXPECT_GT(largeForceBandwidth(mm, ks, 0.0, 10.0, 18.0), std::sqrt(ks / mm));
  EXPECT_EQ(largeForceBandwidth(mm, ks, 50.0, 10.0, 18.0), 0.0);
  EXPECT_THROW(largeForceBandwidth(0.0, ks, 0.0, f_sat, f), std::invalid_argument);
}

TEST(ActuatorDemand, OutputsNeedTheirSettingsAndOneJoint) {
  ProblemConfig c = ProblemConfig::defaults();
  c.actuator = "sea";
  EXPECT_THROW(evaluateAnalyzeOutputs(c, {"peak_actuator_torque"}), ParameterError);
  AnalyzeOutputSettings settings;
  settings.reference = step(0.1);
  settings.large_force = LargeForceSettings{18.0, 30.0};
  EXPECT_GT(evaluateAnalyzeOutputs(c, {"peak_actuator_torque"}, settings)[0], 0.0);
  EXPECT_THROW(evaluateAnalyzeOutputs(c, {"large_force_bandwidth"}, settings), ParameterError);  // no motor mass
  c.actuator = "sea-physical";
  EXPECT_NEAR(evaluateAnalyzeOutputs(c, {"large_force_bandwidth"}, settings)[0],
              largeForceBandwidth(c["mm"], c["ks"], 0.0, 30.0, 18.0), 1e-12);
}

}  // namespace
}  // namespace vmc
