#include "analysis/realisability/large_force_bandwidth.hpp"

#include <cmath>
#include <stdexcept>

namespace vmc {

double largeForceBandwidth(double motor_mass_kg, double spring_stiffness_n_per_m, double spring_damping_n_s_per_m,
                           double motor_force_limit_n, double force_amplitude_n) {
  if (!(motor_mass_kg > 0.0 && spring_stiffness_n_per_m > 0.0 && motor_force_limit_n > 0.0 && force_amplitude_n > 0.0 &&
        spring_damping_n_s_per_m >= 0.0))
    throw std::invalid_argument("largeForceBandwidth: needs M_m, k_s, F_sat, F > 0 and B_s >= 0");
  const double m = motor_mass_kg, k = spring_stiffness_n_per_m, b = spring_damping_n_s_per_m;
  const double rho = motor_force_limit_n / force_amplitude_n;
  // Scaled by k^2 so that the coefficients are O(1): u in units of k/m.
  const double qa = 1.0, qb = -(2.0 + (rho * rho - 1.0) * b * b / (k * m)), qc = 1.0 - rho * rho;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return 0.0;
  // The larger root without cancellation (qb < 0 whenever a positive root exists with qc > 0).
  const double root = (-qb + std::sqrt(disc)) / (2.0 * qa);
  if (!(root > 0.0)) return 0.0;
  return std::sqrt(root * k / m);
}

}  // namespace vmc
