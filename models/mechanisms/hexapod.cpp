#include "models/mechanisms/hexapod.hpp"

#include <cmath>
#include <stdexcept>

namespace vmc {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(); }

Matrix3d cross(const Vector3d& r) {
  Matrix3d m;
  m << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return m;
}

}  // namespace

HexapodLegKinematics hexapodLegKinematics(double L, const Eigen::Vector2d& hip, const HexapodLegAngles& q) {
  HexapodLegKinematics k;
  const Vector3d down(0.0, 0.0, -L);
  const Matrix3d r_thigh = rotZ(q.hip2) * rotX(q.hip1);
  k.R_BA = r_thigh * rotX(q.knee);
  k.hip = Vector3d(hip.x(), hip.y(), 0.0);
  k.knee = k.hip + r_thigh * down;
  k.foot = k.knee + k.R_BA * down;
  k.X_position = -k.R_BA.transpose() * k.foot;
  return k;
}

Matrix63d hexapodLegJacobian(double L, const Eigen::Vector2d& hip, const HexapodLegAngles& q) {
  const HexapodLegKinematics k = hexapodLegKinematics(L, hip, q);
  // Joint axes (in {B}) and points on them, ordered as eq 3.25: knee, hip1, hip2.
  const Vector3d u_roll = rotZ(q.hip2) * Vector3d::UnitX();
  const std::array<Vector3d, 3> axis = {u_roll, u_roll, Vector3d::UnitZ()};
  const std::array<Vector3d, 3> point = {k.knee, k.hip, k.hip};
  Matrix63d j;
  for (int c = 0; c < 3; ++c) {
    // Foot fixed, joint c turned by +dtheta: the body turns by -dtheta about axis c through point c,
    // so its origin moves with -u x (0 - q) = u x q.
    j.block<3, 1>(0, c) = axis[c].cross(point[c]);
    j.block<3, 1>(3, c) = -axis[c];
  }
  return j;
}

SerialChain hexapodLegChain(double L, const Eigen::Vector2d& hip, const HexapodLegAngles& q) {
  const HexapodLegKinematics k = hexapodLegKinematics(L, hip, q);
  Eigen::MatrixXd r_oa = Eigen::MatrixXd::Zero(6, 6);
  r_oa.topLeftCorner(3, 3) = k.R_BA;
  r_oa.bottomRightCorner(3, 3) = k.R_BA;
  SerialChain chain;
  chain.R_OA = r_oa;
  chain.J = r_oa.transpose() * hexapodLegJacobian(L, hip, q);
  const Eigen::AngleAxisd rot(Matrix3d(k.R_BA.transpose()));
  chain.X.resize(6);
  chain.X << k.X_position, rot.angle() * rot.axis();
  return chain;
}

Eigen::Matrix<double, 3, 6> pointFootConstraints(const Vector3d& foot) {
  Eigen::Matrix<double, 3, 6> n;
  n << -cross(foot), Matrix3d::Identity();
  return n;
}

Matrix3d hexapodFootForceToTorque(double L, const Eigen::Vector2d& hip, const HexapodLegAngles& q) {
  const Vector3d foot = hexapodLegKinematics(L, hip, q).foot;
  Eigen::Matrix<double, 6, 3> basis;  // F = [f; r x f]
  basis << Matrix3d::Identity(), cross(foot);
  return hexapodLegJacobian(L, hip, q).transpose() * basis;
}

ParallelProblem hexapodTripodProblem(const HexapodGeometry& geometry, const TripodAngles& angles,
                                     bool include_eq_3_33) {
  if (!(geometry.L > 0.0)) throw std::invalid_argument("hexapod: link length L must be positive");
  ParallelProblem problem;
  problem.n = 6;
  for (int i = 0; i < 3; ++i) {
    const Conditioning c = conditioning(hexapodFootForceToTorque(geometry.L, geometry.hip[i], angles[i]));
    if (c.singular) {
      const std::string leg = "hexapod leg " + std::to_string(i + 1);
      const double ratio = c.sigma_max > 0.0 ? c.sigma_min / c.sigma_max : 0.0;
      if (std::abs(std::sin(angles[i].knee)) < 1e-6) throw SingularConfiguration(leg + " knee fully extended", ratio);
      throw SingularConfiguration(leg + " foot on the hip yaw axis", ratio);
    }
    ParallelPath path;
    path.natural = pointFootConstraints(hexapodLegKinematics(geometry.L, geometry.hip[i], angles[i]).foot);
    path.constrained_components = {3, 4, 5};  // CFS: n_x, n_y, n_z
    problem.paths.push_back(path);
  }
  // f^a = [f_x1 f_y1 f_z1 | f_x2 f_y2 f_z2 | f_x3 f_y3 f_z3] = indices 0..8.
  // RFS (dependent) in the thesis's order {f_x3, f_y3, f_y1}; the remaining f^a components, in
  // increasing order, are the MFS {f_x1, f_z1, f_x2, f_y2, f_z2, f_z3} (columns of B).
  // f_dep = c - B f_indep with c = 0:  f_x3 = f_x2 (3.31), f_y3 = f_y2 (3.32), f_y1 = 2 f_y2 (3.33).
  if (include_eq_3_33) {
    problem.design.dependent = {6, 7, 1};
    problem.design.B = Eigen::MatrixXd::Zero(3, 6);
    problem.design.B(0, 2) = -1.0;  // MFS column 2 = f_x2
    problem.design.B(1, 3) = -1.0;  // MFS column 3 = f_y2
    problem.design.B(2, 3) = -2.0;
    problem.design.c = Eigen::VectorXd::Zero(3);
  } else {
    // Independent components: f_x1 f_y1 f_z1 f_x2 f_y2 f_z2 f_z3 (indices 0-5, 8).
    problem.design.dependent = {6, 7};
    problem.design.B = Eigen::MatrixXd::Zero(2, 7);
    problem.design.B(0, 3) = -1.0;  // f_x2
    problem.design.B(1, 4) = -1.0;  // f_y2
    problem.design.c = Eigen::VectorXd::Zero(2);
  }
  return problem;
}

TripodForces hexapodTripodForces(const HexapodGeometry& geometry, const TripodAngles& angles, const Vector6d& F,
                                 DistributionMethod method, bool include_eq_3_33) {
  const ParallelProblem problem = hexapodTripodProblem(geometry, angles, include_eq_3_33);
  Eigen::VectorXd f;
  switch (method) {
    case DistributionMethod::Square: f = distributeSquare(problem, F); break;
    case DistributionMethod::Partitioned: f = distributePartitioned(problem, F); break;
    case DistributionMethod::PseudoInverse: f = distributePseudoInverse(problem, F); break;
  }
  TripodForces out;
  for (int i = 0; i < 3; ++i) {
    out.force[i] = f.segment<6>(6 * i);
    out.torque[i] = jointTorques(hexapodLegChain(geometry.L, geometry.hip[i], angles[i]), out.force[i]);
  }
  return out;
}

}  // namespace vmc
