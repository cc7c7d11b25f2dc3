#include "simulation/linearization/mjcf_linearization.hpp"

#include <cmath>

#include "models/parameter_error.hpp"

namespace vmc {

namespace {

std::string listOf(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// K_g = d qfrc_bias / dq at qvel = 0, all nv DOFs, by central differences along each DOF.
Eigen::MatrixXd gravityStiffness(const std::shared_ptr<const RobotModel>& model, RobotData& data,
                                 const Eigen::VectorXd& q0, double h) {
  const mjModel* m = model->mj();
  const int nv = m->nv;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
  Eigen::MatrixXd k(nv, nv);
  Eigen::VectorXd q(m->nq), dv(nv);
  for (int i = 0; i < nv; ++i) {
    Eigen::VectorXd side[2];
    for (int s = 0; s < 2; ++s) {
      q = q0;
      dv.setZero();
      dv(i) = s == 0 ? h : -h;
      mj_integratePos(m, q.data(), dv.data(), 1.0);
      data.setState(q, zero);
      side[s] = data.biasForces();
    }
    k.col(i) = (side[0] - side[1]) / (2.0 * h);
  }
  return k;
}

/// The selected DOFs (qvel indices) and their names and kinds; every DOF when none is named.
void selectDofs(const RobotModel& model, const std::vector<std::string>& joints, MjcfLinearization& out) {
  const mjModel* m = model.mj();
  std::vector<std::string> names = joints;
  if (names.empty()) {
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) names.push_back(model.jointNames()[j]);
    if (static_cast<int>(names.size()) != m->njnt)
      throw ParameterError("--joints", "the model has free or ball joints: name the hinge and slide joints to keep");
  }
  for (const std::string& name : names) {
    const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (id < 0) throw ParameterError("--joints", "'" + name + "' is not a joint of the model (joints: " + listOf(model.jointNames()) + ")");
    if (m->jnt_type[id] != mjJNT_HINGE && m->jnt_type[id] != mjJNT_SLIDE)
      throw ParameterError("--joints", "'" + name + "' is a free or ball joint; only hinge and slide joints can be coordinates");
    for (int d : out.dofs)
      if (d == m->jnt_dofadr[id]) throw ParameterError("--joints", "'" + name + "' is named twice");
    out.dofs.push_back(m->jnt_dofadr[id]);
    out.coordinates.push_back(name);
    out.rotary.push_back(m->jnt_type[id] == mjJNT_HINGE);
  }
}

Eigen::MatrixXd rowsCols(const Eigen::MatrixXd& a, const std::vector<int>& idx) {
  Eigen::MatrixXd s(idx.size(), idx.size());
  for (size_t i = 0; i < idx.size(); ++i)
    for (size_t j = 0; j < idx.size(); ++j) s(i, j) = a(idx[i], idx[j]);
  return s;
}

Eigen::MatrixXd cols(const Eigen::MatrixXd& a, const std::vector<int>& idx) {
  Eigen::MatrixXd s(a.rows(), idx.size());
  for (size_t j = 0; j < idx.size(); ++j) s.col(j) = a.col(idx[j]);
  return s;
}

/// Translational Jacobian (3 x nv, world) of a site's or a body frame's origin; name is checked.
Eigen::MatrixXd pointJacobian(const RobotModel& model, RobotData& data, const std::string& name, const std::string& field) {
  const mjModel* m = model.mj();
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jac(3, m->nv);
  const int site = mj_name2id(m, mjOBJ_SITE, name.c_str());
  if (site >= 0) {
    mj_jacSite(m, data.mj(), jac.data(), nullptr, site);
    return jac;
  }
  const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (body >= 1) {
    mj_jacBody(m, data.mj(), jac.data(), nullptr, body);
    return jac;
  }
  throw ParameterError(field, "'" + name + "' is neither a site nor a body of the model (sites: " + listOf(model.siteNames()) +
                                  "; bodies: " + listOf(model.bodyNames()) + ")");
}

/// H_c^-1 = N (N^T H N)^-1 N^T with N the null space of the pinned sites' Jacobian (H^-1 without pins).
Eigen::MatrixXd constrainedInverseInertia(const Eigen::MatrixXd& h, const Eigen::MatrixXd& jc) {
  const int n = static_cast<int>(h.rows());
  if (jc.rows() == 0) return h.llt().solve(Eigen::MatrixXd::Identity(n, n));
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jc, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double tol = 1e-10 * std::max(1.0, sv.size() ? sv(0) : 0.0);
  int rank = 0;
  while (rank < sv.size() && sv(rank) > tol) ++rank;
  if (rank >= n) throw ParameterError("--pin", "the pinned sites leave the selected joints no freedom (rank " + std::to_string(rank) + ")");
  const Eigen::MatrixXd nullspace = svd.matrixV().rightCols(n - rank);
  const Eigen::MatrixXd reduced = nullspace.transpose() * h * nullspace;
  return nullspace * reduced.llt().solve(nullspace.transpose());
}

}  // namespace

MjcfLinearization linearizeMjcf(const std::shared_ptr<const RobotModel>& model, const MjcfLinearizationRequest& r) {
  const mjModel* m = model->mj();
  if (r.qpos.size() != m->nq)
    throw ParameterError("--pose", "has " + std::to_string(r.qpos.size()) + " numbers; the model's qpos has " + std::to_string(m->nq));
  if (!r.qpos.allFinite()) throw ParameterError("--pose", "contains a non-finite number");
  if (!(r.step > 0.0 && r.step < 1e-2)) throw ParameterError("--step", r.step, "must be in (0, 0.01) (rad or m)");
  MjcfLinearization out;
  selectDofs(*model, r.joints, out);
  if (out.dofs.empty()) throw ParameterError("--joints", "the model has no hinge or slide joint to linearise");

  RobotData data(model);
  const int nv = m->nv;
  const Eigen::MatrixXd k_gravity = gravityStiffness(model, data, r.qpos, r.step);
  data.setState(r.qpos, Eigen::VectorXd::Zero(nv));
  const Eigen::MatrixXd h_full = data.massMatrix();
  Eigen::MatrixXd d_full = Eigen::MatrixXd::Zero(nv, nv), k_full = Eigen::MatrixXd::Zero(nv, nv);
  for (int i = 0; i < nv; ++i) d_full(i, i) = m->dof_damping[i];
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) k_full(m->jnt_dofadr[j], m->jnt_dofadr[j]) = m->jnt_stiffness[j];

  const Eigen::MatrixXd kg = rowsCols(k_gravity, out.dofs);
  out.stiffness_asymmetry = 0.5 * (kg - kg.transpose()).norm();
  out.gravity_stiffness_norm = kg.norm();
  const Eigen::MatrixXd h = rowsCols(h_full, out.dofs), d = rowsCols(d_full, out.dofs);
  const Eigen::MatrixXd k = 0.5 * (kg + kg.transpose()) + rowsCols(k_full, out.dofs);

  Eigen::MatrixXd jc(0, out.dofs.size());
  for (const std::string& site : r.pinned_sites) {
    if (mj_name2id(m, mjOBJ_SITE, site.c_str()) < 0)
      throw ParameterError("--pin", "'" + site + "' is not a site of the model (sites: " + listOf(model->siteNames()) + ")");
    const Eigen::MatrixXd j = cols(pointJacobian(*model, data, site, "--pin"), out.dofs);
    Eigen::MatrixXd grown(jc.rows() + 3, jc.cols());
    grown << jc, j;
    jc = grown;
  }
  if (r.frame.empty()) {
    if (!r.pinned_sites.empty()) throw ParameterError("--pin", "needs --frame: pinned sites make the joint coordinates dependent");
    if (!r.directions.empty()) throw ParameterError("--direction", "needs --frame (the point the directions apply to)");
    out.mass = h, out.damping = d, out.stiffness = k;
    return out;
  }
  if (r.directions.empty()) throw ParameterError("--direction", "needs at least one direction with --frame, e.g. --direction z");
  const Eigen::MatrixXd jp = cols(pointJacobian(*model, data, r.frame, "--frame"), out.dofs);
  Eigen::MatrixXd j(r.directions.size(), out.dofs.size());
  const char* axis_names[] = {"x", "y", "z"};
  std::vector<std::string> task_names;
  for (size_t i = 0; i < r.directions.size(); ++i) {
    const Eigen::Vector3d& u = r.directions[i];
    if (!(u.allFinite() && u.norm() > 0.0)) throw ParameterError("--direction", "direction " + std::to_string(i + 1) + " is zero or not finite");
    j.row(i) = (u.normalized().transpose() * jp);
    std::string name = r.frame + ".";
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (u.normalized().isApprox(Eigen::Vector3d::Unit(a))) axis = a;
    if (axis >= 0) name += axis_names[axis];
    else name += "u" + std::to_string(i + 1);
    task_names.push_back(name);
  }
  const Eigen::MatrixXd hc_inv = constrainedInverseInertia(h, jc);
  const Eigen::MatrixXd lambda_inv = j * hc_inv * j.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(lambda_inv);
  if (!(eig.eigenvalues().minCoeff() > 1e-12 * std::max(1.0, eig.eigenvalues().maxCoeff())))
    throw ParameterError("--direction", "the frame cannot move independently along these directions with the selected joints "
                                        "(J H^-1 J^T is singular: a direction the joints cannot move, or two dependent directions)");
  const Eigen::MatrixXd lambda = lambda_inv.llt().solve(Eigen::MatrixXd::Identity(j.rows(), j.rows()));
  out.task_to_joint = hc_inv * j.transpose() * lambda;
  const Eigen::MatrixXd& jbar = out.task_to_joint;
  out.mass = 0.5 * (lambda + lambda.transpose());
  out.damping = jbar.transpose() * d * jbar;
  out.stiffness = jbar.transpose() * k * jbar;
  out.stiffness = 0.5 * (out.stiffness + out.stiffness.transpose());
  out.coordinates = task_names;
  out.rotary.assign(task_names.size(), false);
  return out;
}

}  // namespace vmc
