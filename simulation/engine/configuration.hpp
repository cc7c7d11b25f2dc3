#pragma once
// Configuration coordinates an ODE integrator can carry without drift.
//
// A floating base's orientation lives in qpos as a unit quaternion (nq != nv). Integrating its
// four components lets the norm drift and adds a constraint the integrator knows nothing about.
// Instead the integrator carries an offset delta (nv numbers) in the tangent space of an anchor
// configuration:  qpos = anchor (+) delta  (MuJoCo's mj_integratePos: translation added,
// orientation  R = R_anchor Exp(delta_rot)  with delta_rot in the body frame). The anchor is
// re-centred whenever the integrator restarts, so delta stays small and the quaternion is unit to
// round-off by construction. Hinge and slide joints are plain: qpos = anchor + delta.

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

namespace vmc {

/// qpos = anchor (+) offset.
Eigen::VectorXd configurationFromOffset(const mjModel* m, const Eigen::VectorXd& anchor_qpos,
                                        const Eigen::VectorXd& offset);

/// d(offset)/dt for joint velocities qvel: qvel itself for hinge, slide and the translation of a
/// free joint; for a rotation (ball or free joint) omega_body = J_r(delta) d(delta)/dt, so
/// d(delta)/dt = J_r^-1(delta) omega with J_r the right Jacobian of SO(3).
Eigen::VectorXd offsetRate(const mjModel* m, const Eigen::VectorXd& offset, const Eigen::VectorXd& qvel);
/// The same into rate (nv numbers), allocating nothing: the right-hand side's path.
void offsetRate(const mjModel* m, const double* offset, const double* qvel, double* rate);

/// J_r^-1(phi) = I + 1/2 [phi]x + (1/theta^2 - (1 + cos theta) / (2 theta sin theta)) [phi]x^2.
Eigen::Matrix3d inverseRightJacobianSO3(const Eigen::Vector3d& phi);

}  // namespace vmc
