#include "simulation/engine/configuration.hpp"

#include <cmath>

namespace vmc {

Eigen::VectorXd configurationFromOffset(const mjModel* m, const Eigen::VectorXd& anchor, const Eigen::VectorXd& offset) {
  Eigen::VectorXd qpos = anchor;
  mj_integratePos(m, qpos.data(), offset.data(), 1.0);
  return qpos;
}

Eigen::Matrix3d inverseRightJacobianSO3(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  Eigen::Matrix3d hat;
  hat << 0, -phi.z(), phi.y(), phi.z(), 0, -phi.x(), -phi.y(), phi.x(), 0;
  // Series below 1e-4 rad: the closed form cancels catastrophically there.
  const double c = theta < 1e-4 ? 1.0 / 12.0 + theta * theta / 720.0
                                : 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() + 0.5 * hat + c * hat * hat;
}

Eigen::VectorXd offsetRate(const mjModel* m, const Eigen::VectorXd& offset, const Eigen::VectorXd& qvel) {
  Eigen::VectorXd rate(m->nv);
  offsetRate(m, offset.data(), qvel.data(), rate.data());
  return rate;
}

void offsetRate(const mjModel* m, const double* offset, const double* qvel, double* rate) {
  Eigen::Map<Eigen::VectorXd>(rate, m->nv) = Eigen::Map<const Eigen::VectorXd>(qvel, m->nv);
  for (int j = 0; j < m->njnt; ++j) {
    const int a = m->jnt_dofadr[j];
    int rot = -1;
    if (m->jnt_type[j] == mjJNT_FREE) rot = a + 3;
    if (m->jnt_type[j] == mjJNT_BALL) rot = a;
    if (rot < 0) continue;
    Eigen::Map<Eigen::Vector3d>(rate + rot) =
        inverseRightJacobianSO3(Eigen::Map<const Eigen::Vector3d>(offset + rot)) * Eigen::Map<const Eigen::Vector3d>(qvel + rot);
  }
}

}  // namespace vmc
