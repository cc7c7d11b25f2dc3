#include "models/actuators/actuator.hpp"

#include "models/parameter_error.hpp"

namespace vmc {

ActuatorModel::CommonDenominator ActuatorModel::commonDenominator() const {
  if (G.den().approxEqual(Z.den(), 1e-14)) return {G.den(), G.num(), Z.num()};
  return {G.den() * Z.den(), G.num() * Z.den(), Z.num() * G.den()};
}

ActuatorModel seaNormalized(double ks, double wn, double zn) {
  requirePositive("ks", ks, "spring stiffness, N/m");
  requirePositive("wn", wn, "actuator natural frequency, rad/s");
  requirePositive("zn", zn, "actuator damping ratio");
  const Polynomial den{wn * wn, 2.0 * zn * wn, 1.0};
  return {"sea", TransferFunction({wn * wn, 2.0 * zn * wn}, den), TransferFunction({0.0, 0.0, -ks}, den)};
}

ActuatorModel seaPhysical(const SeaPhysicalParameters& p) {
  requirePositive("mm", p.motor_mass_kg, "motor mass, kg");
  requirePositive("ks", p.spring_stiffness_n_per_m, "spring stiffness, N/m");
  requireNonNegative("bs", p.spring_damping_n_s_per_m, "spring damping, N s/m");
  requireNonNegative("kd", p.compensator_kd_s, "compensator derivative gain, s");
  if (!(p.compensator_kp > -1.0)) throw ParameterError("kp", p.compensator_kp, "must be > -1 (else 1 + K_p <= 0)");
  const Polynomial spring{p.spring_stiffness_n_per_m, p.spring_damping_n_s_per_m};
  const Polynomial one_plus_kc{1.0 + p.compensator_kp, p.compensator_kd_s};
  const Polynomial motor{0.0, 0.0, p.motor_mass_kg};
  const Polynomial loop = spring * one_plus_kc;
  const Polynomial den = motor + loop;
  return {"sea-physical", TransferFunction(loop, den), TransferFunction(-(spring * motor), den)};
}

SeaPhysicalParameters seaPhysicalFromNormalized(double ks, double wn, double zn, double mm) {
  requirePositive("ks", ks, "spring stiffness, N/m");
  requirePositive("wn", wn, "actuator natural frequency, rad/s");
  requirePositive("zn", zn, "actuator damping ratio");
  requirePositive("mm", mm, "motor mass, kg");
  SeaPhysicalParameters p;
  p.motor_mass_kg = mm;
  p.spring_stiffness_n_per_m = ks;
  p.compensator_kp = mm * wn * wn / ks - 1.0;
  p.compensator_kd_s = 2.0 * zn * wn * mm / ks;
  return p;
}

ActuatorModel idealTorqueSource() { return {"ideal", TransferFunction::gain(1.0), TransferFunction::gain(0.0)}; }

ActuatorModel bandlimitedTorqueSource(double bw) {
  requirePositive("bw", bw, "torque bandwidth, rad/s");
  const Polynomial den{bw, 1.0};
  return {"bandlimited", TransferFunction({bw}, den), TransferFunction(Polynomial{}, den)};
}

}  // namespace vmc
