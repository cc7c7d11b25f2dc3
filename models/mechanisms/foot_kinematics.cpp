#include "models/mechanisms/foot_kinematics.hpp"

#include <stdexcept>
#include <string>

namespace vmc {

FootAngles footAnglesFromQpos(const Eigen::VectorXd& qpos) {
  if (qpos.size() != kFootNq)
    throw std::invalid_argument("foot qpos needs " + std::to_string(kFootNq) + " entries, got " +
                                std::to_string(qpos.size()));
  FootAngles q;
  q.toe_rad = qpos(kFootToe);
  q.ankle_rad = qpos(kFootAnkle);
  q.foot_rad = qpos(kFootPitch);
  return q;
}

Eigen::Vector2d footTopFromToeJoint(const FootGeometry& g, const FootAngles& q) {
  const SerialChain c = footChain(g, q.toeAnkle(), q.foot_rad);
  return c.R_OA * c.X;  // eq 3.21 = eq 3.20 times eq 3.18
}

Eigen::Matrix2d footTopJacobianInWorld(const FootGeometry& g, const FootAngles& q) {
  return footChain(g, q.toeAnkle(), q.foot_rad).jacobianInO();  // eq 3.22
}

}  // namespace vmc
