#include "virtual_models/saturation.hpp"

#include <cmath>
#include <stdexcept>

namespace vmc {

double largestForceAlong(const Eigen::MatrixXd& t, const Eigen::VectorXd& tau_max, const Eigen::VectorXd& u) {
  if (t.rows() != tau_max.size() || t.cols() != u.size())
    throw std::invalid_argument("saturation: torque map, limits and direction sizes do not fit");
  if ((tau_max.array() < 0.0).any()) throw std::invalid_argument("saturation: torque limits must be >= 0");
  const Eigen::VectorXd load = t * u;
  double alpha = HUGE_VAL;
  const double scale = t.norm() * u.norm();
  for (int i = 0; i < load.size(); ++i)
    if (std::abs(load(i)) > 1e-14 * scale) alpha = std::min(alpha, tau_max(i) / std::abs(load(i)));
  return alpha;
}

std::vector<Eigen::VectorXd> forcePolytopeVertices(const Eigen::MatrixXd& t, const Eigen::VectorXd& tau_max) {
  if (t.rows() != t.cols() || t.rows() != tau_max.size())
    throw std::invalid_argument("saturation: vertices need a square torque map");
  const auto lu = t.fullPivLu();
  if (!lu.isInvertible()) throw std::domain_error("saturation: the torque map is singular, the force set is unbounded");
  const int m = static_cast<int>(t.rows());
  std::vector<Eigen::VectorXd> vertices;
  for (int mask = 0; mask < (1 << m); ++mask) {
    Eigen::VectorXd corner = tau_max;
    for (int i = 0; i < m; ++i)
      if (mask & (1 << i)) corner(i) = -corner(i);
    vertices.push_back(lu.solve(corner));
  }
  return vertices;
}

}  // namespace vmc
