#include "models/mechanisms/planar_legs.hpp"

#include <cmath>

#include "virtual_models/saturation.hpp"

namespace vmc {

using Eigen::Matrix2d;
using Eigen::Vector3d;

SerialChain singleLegChain(const PlanarLegGeometry& g, const Vector3d& q) {
  const double l1 = g.tibia_m, l2 = g.femur_m, a = q(0), ak = q(0) + q(1);
  SerialChain c;
  c.X = Vector3d(-l1 * std::sin(a) - l2 * std::sin(ak), l1 * std::cos(a) + l2 * std::cos(ak), -q(2) - q(1) - q(0));
  c.J = Eigen::Matrix3d();
  // Eq 3.2 (checked against finite differences of 3.1 in the tests).
  c.J << -l1 * std::cos(a) - l2 * std::cos(ak), -l2 * std::cos(ak), 0.0,  //
      -l1 * std::sin(a) - l2 * std::sin(ak), -l2 * std::sin(ak), 0.0,    //
      -1.0, -1.0, -1.0;
  c.R_OA = Eigen::Matrix3d::Identity();
  return c;
}

namespace {
/// Singularities shared by the planar legs, named in the leg's own terms.
bool kneeExtended(double knee_rad) { return std::abs(std::sin(knee_rad)) < 1e-9; }
}  // namespace

LimpAnkleMap limpAnkleMap(const PlanarLegGeometry& g, const Vector3d& q) {
  const SerialChain c = singleLegChain(g, q);
  const Eigen::Matrix3d jt = c.J.transpose();  // rows: tau_a, tau_k, tau_h (eq 3.5)
  // tau_a = 0: jt(0,0) f_x + jt(0,1) f_z + jt(0,2) f_theta = 0, with jt(0,0) = -z (eq 3.6).
  if (std::abs(jt(0, 0)) < 1e-12 * (g.tibia_m + g.femur_m))
    throw SingularConfiguration("hip level with the foot (z = 0): the limp ankle leaves f_x unresolved");
  LimpAnkleMap m;
  m.fx_from_fz_ftheta = -jt.block<1, 2>(0, 1) / jt(0, 0);
  // [tau_k; tau_h] = jt(1:2, 0) f_x + jt(1:2, 1:2) [f_z; f_theta]   (eq 3.7)
  m.torque_map = jt.block<2, 1>(1, 0) * m.fx_from_fz_ftheta + jt.block<2, 2>(1, 1);
  m.conditioning = conditioning(m.torque_map);
  if (m.conditioning.singular || kneeExtended(q(1)))
    m.singularity = kneeExtended(q(1)) ? "knee fully extended (theta_k = 0)" : "torque map singular";
  return m;
}

double ankleForHipAboveFoot(const PlanarLegGeometry& g, double knee) {
  // L1 sin(a) + L2 sin(a + k) = 0  <=>  tan(a) = -L2 sin(k) / (L1 + L2 cos(k))
  return std::atan2(-g.femur_m * std::sin(knee), g.tibia_m + g.femur_m * std::cos(knee));
}

double singleLegLargestForce(const PlanarLegGeometry& g, const Vector3d& q, const LegTorqueLimits& limits,
                             const Eigen::Vector2d& direction) {
  const LimpAnkleMap m = limpAnkleMap(g, q);
  return largestForceAlong(m.torque_map, Eigen::Vector2d(limits.knee_n_m, limits.hip_n_m), direction);
}

ParallelProblem dualLegProblem(const PlanarLegGeometry& g, const Eigen::Matrix<double, 6, 1>& q) {
  ParallelProblem p;
  p.n = 3;
  for (int leg = 0; leg < 2; ++leg) {
    const SerialChain c = singleLegChain(g, q.segment<3>(3 * leg));
    // Natural constraint (3.11 / 3.12): tau_ankle = first row of J^T times f = 0; f_x is the CFS.
    p.paths.push_back({c.J.transpose().row(0), {0}});
  }
  // Design constraint (3.13) f_theta_l = f_theta_r, over f^a = (f_zl, f_thetal, f_zr, f_thetar):
  // f_thetar (index 3) = 0 - B (f_zl, f_thetal, f_zr) with B = (0, -1, 0).
  p.design.dependent = {3};
  p.design.B = Eigen::RowVector3d(0.0, -1.0, 0.0);
  p.design.c = Eigen::VectorXd::Zero(1);
  return p;
}

DualLegResult dualLegForces(const PlanarLegGeometry& g, const Eigen::Matrix<double, 6, 1>& q, const Vector3d& wrench) {
  const SerialChain left = singleLegChain(g, q.segment<3>(0)), right = singleLegChain(g, q.segment<3>(3));
  // E = CB - AD (3.16) = z_l x_r - z_r x_l: zero when both feet and the hip are collinear.
  const double e = left.X(1) * right.X(0) - right.X(1) * left.X(0);
  const double scale = std::pow(g.tibia_m + g.femur_m, 2);
  if (std::abs(e) < 1e-9 * scale) throw SingularConfiguration("feet and hip collinear (E = CB - AD = 0, eq 3.16)");
  const ParallelProblem problem = dualLegProblem(g, q);
  DualLegResult r;
  r.leg_forces = distributeSquare(problem, wrench);
  // Columns of the map: the forces for unit wrenches, through eq 3.9 (tau = blockdiag(J^T) f).
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd f = distributeSquare(problem, Vector3d::Unit(k));
    const Vector3d tl = left.J.transpose() * f.head<3>(), tr = right.J.transpose() * f.tail<3>();
    r.torque_map.col(k) << tl(1), tl(2), tr(1), tr(2);
  }
  r.torques = r.torque_map * wrench;
  r.conditioning = conditioning(r.torque_map);
  if (kneeExtended(q(1))) r.singularity = "left knee fully extended (theta_lk = 0)";
  else if (kneeExtended(q(4))) r.singularity = "right knee fully extended (theta_rk = 0)";
  else if (r.conditioning.singular) r.singularity = "torque map singular";
  return r;
}

SerialChain footChain(const FootGeometry& g, const Eigen::Vector2d& q, double foot_angle) {
  const double l1 = g.toe_to_ankle_m, l2 = g.ankle_to_body_m, t = q(0), ta = q(0) + q(1);
  SerialChain c;
  c.X = Eigen::Vector2d(-l2 * std::cos(ta) - l1 * std::cos(t), -l2 * std::sin(ta) - l1 * std::sin(t));  // 3.18
  c.J = Matrix2d();
  c.J << l2 * std::sin(ta) + l1 * std::sin(t), l2 * std::sin(ta),  // 3.19
      -l2 * std::cos(ta) - l1 * std::cos(t), -l2 * std::cos(ta);
  c.R_OA = Matrix2d();
  c.R_OA << std::cos(foot_angle), std::sin(foot_angle), -std::sin(foot_angle), std::cos(foot_angle);  // 3.20
  return c;
}

}  // namespace vmc
