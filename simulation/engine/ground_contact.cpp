#include "simulation/engine/ground_contact.hpp"

#include <algorithm>
#include <cmath>

#include "models/parameter_error.hpp"

namespace vmc {

double GroundProfile::height(double x) const {
  double h = std::tan(slope_rad) * x;
  for (const auto& s : steps)
    if (x >= s.x_m) h += s.rise_m;
  for (const auto& r : ramps) h += r.rise_m * std::clamp((x - r.x_m) / r.length_m, 0.0, 1.0);
  return h;
}

double GroundProfile::gradient(double x) const {
  double g = std::tan(slope_rad);
  for (const auto& r : ramps)
    if (x >= r.x_m && x < r.x_m + r.length_m) g += r.rise_m / r.length_m;
  return g;
}

Eigen::Vector3d GroundProfile::normal(double x) const {
  // (-dh/dx, 0, 1) normalised: for a constant slope a, (-sin a, 0, cos a).
  const double g = gradient(x);
  return Eigen::Vector3d(-g, 0.0, 1.0) / std::sqrt(1.0 + g * g);
}

void validate(const GroundProfile& g) {
  if (!std::isfinite(g.slope_rad)) throw ParameterError("ground.slope", g.slope_rad, "must be a finite number (rad)");
  for (size_t i = 0; i < g.steps.size(); ++i)
    if (!std::isfinite(g.steps[i].x_m) || !std::isfinite(g.steps[i].rise_m))
      throw ParameterError("ground.steps[" + std::to_string(i) + "]", "x and rise must be finite numbers (m)");
  for (size_t i = 0; i < g.ramps.size(); ++i) {
    const std::string f = "ground.ramps[" + std::to_string(i) + "]";
    if (!std::isfinite(g.ramps[i].x_m) || !std::isfinite(g.ramps[i].rise_m)) throw ParameterError(f, "x and rise must be finite numbers (m)");
    requirePositive(f + ".length", g.ramps[i].length_m, "m");
  }
}

double ContactParameters::damping() const {
  const double log_e = std::log(restitution);
  const double zeta = -log_e / std::sqrt(M_PI * M_PI + log_e * log_e);
  return 2.0 * zeta * std::sqrt(stiffness_n_per_m * reference_mass_kg);
}

void validate(const ContactParameters& p) {
  requirePositive("contact.stiffness", p.stiffness_n_per_m, "ground stiffness, N/m");
  requirePositive("contact.reference_mass", p.reference_mass_kg, "contact reference mass, kg");
  requireNonNegative("contact.friction", p.friction_coefficient, "Coulomb friction coefficient");
  requirePositive("contact.slip_velocity", p.slip_velocity_m_s, "friction regularization speed, m/s");
  if (!(p.restitution > 0.0 && p.restitution <= 1.0))
    throw ParameterError("contact.restitution", p.restitution, "must be in (0, 1]");
}

ContactForce groundContactForce(const GroundProfile& ground, const ContactParameters& p, double radius,
                                const Eigen::Vector3d& pos, const Eigen::Vector3d& vel) {
  ContactForce f;
  const Eigen::Vector3d n = ground.normal(pos.x());
  // Gap measured along the normal from the local ground plane.
  f.gap_m = (pos.z() - ground.height(pos.x())) * n.z() - radius;
  const double penetration_rate = -vel.dot(n);
  f.normal_law_n = p.stiffness_n_per_m * (-f.gap_m) + p.damping() * penetration_rate;
  if (f.gap_m >= 0.0 || f.normal_law_n <= 0.0) return f;
  f.normal_n = f.normal_law_n;
  const Eigen::Vector3d v_t = vel - vel.dot(n) * n;
  const double reg = std::sqrt(v_t.squaredNorm() + p.slip_velocity_m_s * p.slip_velocity_m_s);
  f.force_n = f.normal_n * n - p.friction_coefficient * f.normal_n * v_t / reg;
  return f;
}

ContactJacobian groundContactJacobian(const GroundProfile& ground, const ContactParameters& p, double radius,
                                      const Eigen::Vector3d& pos, const Eigen::Vector3d& vel) {
  ContactJacobian j;
  const ContactForce f = groundContactForce(ground, p, radius, pos, vel);
  if (!f.in_contact()) return j;
  const Eigen::Vector3d n = ground.normal(pos.x());
  const Eigen::Matrix3d projection = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Vector3d v_t = projection * vel;
  const double rho = std::sqrt(v_t.squaredNorm() + p.slip_velocity_m_s * p.slip_velocity_m_s);
  const Eigen::Vector3d direction = n - p.friction_coefficient * v_t / rho;
  j.d_position = -p.stiffness_n_per_m * direction * n.transpose();
  j.d_velocity = -p.damping() * direction * n.transpose() -
                 p.friction_coefficient * f.normal_n *
                     (Eigen::Matrix3d::Identity() / rho - v_t * v_t.transpose() / (rho * rho * rho)) * projection;
  return j;
}

}  // namespace vmc
