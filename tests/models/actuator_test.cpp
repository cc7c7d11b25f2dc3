// The SEA models of chapter 6: the physical block diagram (Figure 6-1) against eqs 6.2-6.3.

#include <random>

#include <gtest/gtest.h>

#include "models/actuators/actuator.hpp"
#include "models/parameter_error.hpp"

namespace vmc {
namespace {

/// Solves the three equations of Figure 6-1 directly at one complex s, independently of the
/// closed forms in actuator.cpp:  F_l = K (x_m - x_l),  M_m s^2 x_m = F_m - F_l,
/// F_m = F_d + K_c (F_d - F_l).  Returns F_l for the given F_d and x_l.
Complex loadForce(const SeaPhysicalParameters& p, Complex s, Complex f_d, Complex x_l) {
  const Complex k = p.spring_stiffness_n_per_m + p.spring_damping_n_s_per_m * s;
  const Complex kc = p.compensator_kp + p.compensator_kd_s * s;
  // Unknowns x_m, F_l:  F_l - K x_m = -K x_l ;  M s^2 x_m + (1 + K_c) F_l = (1 + K_c) F_d
  Eigen::Matrix2cd a;
  a << -k, 1.0, p.motor_mass_kg * s * s, 1.0 + kc;
  const Eigen::Vector2cd b(-k * x_l, (1.0 + kc) * f_d);
  return a.partialPivLu().solve(b)(1);
}

TEST(SeaActuator, PhysicalFormReducesToNormalizedEquations62And63) {
  const double ks = 10.0, wn = 30.0, zn = 0.7071;
  for (double mm : {0.01, 0.1, 2.0}) {
    const ActuatorModel physical = seaPhysical(seaPhysicalFromNormalized(ks, wn, zn, mm));
    const ActuatorModel normalized = seaNormalized(ks, wn, zn);
    // Same rational functions: equal coefficients once both denominators are monic.
    EXPECT_TRUE(physical.G.normalized().num().approxEqual(normalized.G.normalized().num(), 1e-12));
    EXPECT_TRUE(physical.G.normalized().den().approxEqual(normalized.G.normalized().den(), 1e-12));
    EXPECT_TRUE(physical.Z.normalized().num().approxEqual(normalized.Z.normalized().num(), 1e-12));
    EXPECT_TRUE(physical.Z.normalized().den().approxEqual(normalized.Z.normalized().den(), 1e-12));
  }
}

TEST(SeaActuator, ClosedFormsSolveTheBlockDiagramAtRandomFrequencies) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    SeaPhysicalParameters p;
    p.motor_mass_kg = u(rng);
    p.spring_stiffness_n_per_m = 100.0 * u(rng);
    p.spring_damping_n_s_per_m = (trial % 2) ? u(rng) : 0.0;  // half of them with spring damping
    p.compensator_kp = 5.0 * u(rng);
    p.compensator_kd_s = 0.1 * u(rng);
    const ActuatorModel sea = seaPhysical(p);
    const Complex s(-0.3 * u(rng), 20.0 * u(rng));
    EXPECT_NEAR(std::abs(sea.G(s) - loadForce(p, s, 1.0, 0.0)), 0.0, 1e-10 * std::abs(sea.G(s)));
    EXPECT_NEAR(std::abs(sea.Z(s) - loadForce(p, s, 0.0, 1.0)), 0.0, 1e-10 * std::abs(sea.Z(s)));
  }
}

TEST(SeaActuator, LooksLikeItsSpringToGroundAtHighFrequency) {
  const ActuatorModel sea = seaNormalized(10.0, 30.0, 0.7071);
  EXPECT_NEAR(sea.G.atFrequency(1e-4).real(), 1.0, 1e-9);   // perfect torque at DC
  EXPECT_NEAR(std::abs(sea.Z.atFrequency(1e-4)), 0.0, 1e-9);
  EXPECT_NEAR(sea.Z.atFrequency(1e6).real(), -10.0, 1e-3);  // Z -> -k_s: spring to ground
  EXPECT_LT(std::abs(sea.G.atFrequency(1e6)), 1e-4);        // G rolls off at -20 dB/dec
  EXPECT_NEAR(std::abs(sea.G.atFrequency(1e5)) / std::abs(sea.G.atFrequency(1e6)), 10.0, 1e-3);
}

TEST(SeaActuator, SpringDampingMakesTheImpedanceADamperToGround) {
  SeaPhysicalParameters p = seaPhysicalFromNormalized(10.0, 30.0, 0.7071, 0.1);
  p.spring_damping_n_s_per_m = 0.5;
  const ActuatorModel sea = seaPhysical(p);
  EXPECT_EQ(sea.Z.relativeDegree(), -1);
  const double w = 1e7;
  const double damper = p.spring_damping_n_s_per_m * p.motor_mass_kg /
                        (p.motor_mass_kg + p.spring_damping_n_s_per_m * p.compensator_kd_s);
  EXPECT_NEAR(sea.Z.atFrequency(w).imag() / w, -damper, 1e-6 * damper);
}

TEST(OtherActuators, IdealAndBandlimited) {
  const ActuatorModel ideal = idealTorqueSource();
  EXPECT_EQ(ideal.G.atFrequency(123.0), Complex(1.0));
  EXPECT_EQ(ideal.Z.atFrequency(123.0), Complex(0.0));
  const ActuatorModel lag = bandlimitedTorqueSource(40.0);
  EXPECT_NEAR(std::abs(lag.G.atFrequency(40.0)), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::arg(lag.G.atFrequency(40.0)), -M_PI / 4.0, 1e-12);
}

TEST(ActuatorParameters, InvalidValuesNameTheField) {
  try {
    seaNormalized(10.0, -3.0, 0.7);
    FAIL() << "negative bandwidth accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "wn");
    EXPECT_NE(std::string(e.what()).find("-3"), std::string::npos);
  }
  SeaPhysicalParameters p = seaPhysicalFromNormalized(10.0, 30.0, 0.7, 0.1);
  p.motor_mass_kg = -1.0;
  EXPECT_THROW(seaPhysical(p), ParameterError);
  EXPECT_THROW(bandlimitedTorqueSource(0.0), ParameterError);
  EXPECT_THROW(seaNormalized(NAN, 30.0, 0.7), ParameterError);
}

}  // namespace
}  // namespace vmc
