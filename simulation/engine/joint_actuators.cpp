#include "simulation/engine/joint_actuators.hpp"

#include <algorithm>
#include <cmath>

#include "models/parameter_error.hpp"

namespace vmc {

ActuatorKind parseActuatorKind(const std::string& field, const std::string& text) {
  if (text == "ideal") return ActuatorKind::kIdeal;
  if (text == "sea") return ActuatorKind::kSea;
  if (text == "bandlimited") return ActuatorKind::kBandlimited;
  throw ParameterError(field + " = '" + text + "'", "must be ideal, sea or bandlimited");
}

std::string actuatorKindName(ActuatorKind k) {
  switch (k) {
    case ActuatorKind::kIdeal: return "ideal";
    case ActuatorKind::kSea: return "sea";
    case ActuatorKind::kBandlimited: return "bandlimited";
  }
  return "?";
}

int JointActuatorSpec::stateCount() const {
  switch (kind) {
    case ActuatorKind::kIdeal: return 0;
    case ActuatorKind::kSea: return 2;
    case ActuatorKind::kBandlimited: return 1;
  }
  return 0;
}

ActuatorModel JointActuatorSpec::linearModel() const {
  switch (kind) {
    case ActuatorKind::kSea:
      return seaPhysical(seaPhysicalFromNormalized(sea_spring_n_m_per_rad, sea_natural_frequency_rad_s,
                                                   sea_damping_ratio, sea_motor_inertia_kg_m2));
    case ActuatorKind::kBandlimited: return bandlimitedTorqueSource(bandwidth_rad_s);
    case ActuatorKind::kIdeal: break;
  }
  return idealTorqueSource();
}

namespace {
/// A limit is a number > 0; +infinity means no limit.
void requireLimit(const std::string& field, double value, const std::string& unit) {
  if (!(value > 0.0)) throw ParameterError(field, value, "must be > 0 (" + unit + "; infinity: no limit)");
}
}  // namespace

void validate(const JointActuatorSpec& s) {
  const std::string f = "actuator." + s.joint + ".";
  requireLimit(f + "torque_limit", s.torque_limit_n_m, "N m");
  requireLimit(f + "velocity_limit", s.velocity_limit_rad_s, "rad/s");
  if (s.kind == ActuatorKind::kSea) s.linearModel();  // validates k_s, w_n, zeta_n, M_m and K_p > -1
  if (s.kind == ActuatorKind::kBandlimited) requirePositive(f + "bandwidth", s.bandwidth_rad_s, "rad/s");
}

namespace {
struct SeaGains {
  double ks, mm, kp, kd;
};
SeaGains seaGains(const JointActuatorSpec& s) {
  const SeaPhysicalParameters p = seaPhysicalFromNormalized(s.sea_spring_n_m_per_rad, s.sea_natural_frequency_rad_s,
                                                            s.sea_damping_ratio, s.sea_motor_inertia_kg_m2);
  return {p.spring_stiffness_n_per_m, p.motor_mass_kg, p.compensator_kp, p.compensator_kd_s};
}
double seaMotorRate(const SeaGains& g, const double* x, double command) { return (x[1] + g.kd * command) / g.mm; }
}  // namespace

double limitedCommand(const JointActuatorSpec& s, double tau_d, double rate, bool* saturated) {
  double limit = s.torque_limit_n_m;
  if (std::isfinite(s.velocity_limit_rad_s) && tau_d * rate > 0.0)
    limit *= std::clamp(2.0 * (1.0 - std::abs(rate) / s.velocity_limit_rad_s), 0.0, 1.0);
  const double out = std::clamp(tau_d, -limit, limit);
  if (saturated) *saturated = out != tau_d;
  return out;
}

double actuatorTorque(const JointActuatorSpec& s, const double* x, double command, double theta) {
  switch (s.kind) {
    case ActuatorKind::kIdeal: return command;
    case ActuatorKind::kBandlimited: return x[0];
    case ActuatorKind::kSea: return seaGains(s).ks * (x[0] - theta);
  }
  return 0.0;
}

void actuatorDerivative(const JointActuatorSpec& s, const double* x, double command, double theta, double theta_dot,
                        double* xd) {
  switch (s.kind) {
    case ActuatorKind::kIdeal: return;
    case ActuatorKind::kBandlimited: xd[0] = s.bandwidth_rad_s * (command - x[0]); return;
    case ActuatorKind::kSea: {
      const SeaGains g = seaGains(s);
      const double vm = seaMotorRate(g, x, command);
      const double spring = g.ks * (x[0] - theta);
      xd[0] = vm;
      xd[1] = (1.0 + g.kp) * (command - spring) - g.kd * g.ks * (vm - theta_dot);
      return;
    }
  }
}

void actuatorInitialState(const JointActuatorSpec& s, double tau, double theta, double theta_dot, double* x) {
  switch (s.kind) {
    case ActuatorKind::kIdeal: return;
    case ActuatorKind::kBandlimited: x[0] = tau; return;
    case ActuatorKind::kSea: {
      const SeaGains g = seaGains(s);
      x[0] = theta + tau / g.ks;
      x[1] = g.mm * theta_dot - g.kd * tau;
      return;
    }
  }
}

double actuatorStoredEnergy(const JointActuatorSpec& s, const double* x, double command, double theta) {
  if (s.kind != ActuatorKind::kSea) return 0.0;
  const SeaGains g = seaGains(s);
  const double stretch = x[0] - theta, vm = seaMotorRate(g, x, command);
  return 0.5 * g.ks * stretch * stretch + 0.5 * g.mm * vm * vm;
}

double motorPower(const JointActuatorSpec& s, const double* x, double command, double theta, double theta_dot) {
  if (s.kind != ActuatorKind::kSea) return actuatorTorque(s, x, command, theta) * theta_dot;
  const SeaGains g = seaGains(s);
  const double vm = seaMotorRate(g, x, command), spring = g.ks * (x[0] - theta);
  // F_m = M_m x_m'' + F_l; x_m'' from the state equations.
  double xd[2] = {0.0, 0.0};
  actuatorDerivative(s, x, command, theta, theta_dot, xd);
  const double am = (xd[1]) / g.mm;  // d/dt (w + K_d F_d)/M_m with F_d held
  return (g.mm * am + spring) * vm;
}

}  // namespace vmc
