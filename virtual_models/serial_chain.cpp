#include "virtual_models/serial_chain.hpp"

namespace vmc {

Eigen::VectorXd jointTorques(const SerialChain& chain, const Eigen::VectorXd& force_in_O) {
  return chain.J.transpose() * (chain.R_OA.transpose() * force_in_O);
}

Admissibility admissibility(const Eigen::MatrixXd& jacobian_in_o, const Eigen::VectorXd& force, double rel_tol) {
  Admissibility a;
  // Orthogonal projection on the column space of J via a rank-revealing QR.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(jacobian_in_o);
  qr.setThreshold(rel_tol);
  const Eigen::MatrixXd q = qr.householderQ();
  const Eigen::MatrixXd basis = q.leftCols(qr.rank());
  a.realised = basis * (basis.transpose() * force);
  a.lost = force - a.realised;
  const double norm = force.norm();
  a.lost_fraction = norm > 0.0 ? a.lost.norm() / norm : 0.0;
  a.admissible = a.lost_fraction <= std::sqrt(rel_tol);
  return a;
}

Conditioning conditioning(const Eigen::MatrixXd& map, double rel_tol) {
  Conditioning c;
  if (map.size() == 0) return c;
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(map).singularValues();
  c.sigma_max = sv(0);
  c.sigma_min = sv(sv.size() - 1);
  for (int i = 0; i < sv.size(); ++i) c.rank += sv(i) > rel_tol * c.sigma_max ? 1 : 0;
  c.singular = c.sigma_max == 0.0 || c.sigma_min <= rel_tol * c.sigma_max ||
               std::min(map.rows(), map.cols()) > c.rank;
  return c;
}

}  // namespace vmc
