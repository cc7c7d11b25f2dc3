#pragma once
// Linearisation of an MJCF robot at a pose into the chapter-7 robot R(s) = (M s^2 + D s + K)^-1
// (models/linear/linear_vmc_problem.hpp), in joint coordinates or in the coordinates of a virtual
// component (a point of the robot along chosen world directions). Issue 13 part 2 (`vmc linearize`)
// and issue 12 part 3 (`vmc validate knee-bends`) share it.
//
// About a pose q0 held by the torques tau0 = bias(q0) (qvel = 0), MuJoCo's equations of motion
//   H(q) q'' + bias(q, q') + D_j q' + K_j (q - q_ref) = tau
// (bias = qfrc_bias: gravity and velocity products; D_j = dof_damping, K_j = jnt_stiffness from the
// MJCF, armature already inside H) linearise to
//   H(q0) dq'' + D_j dq' + (K_g + K_j) dq = d tau,   K_g = d bias / dq at q' = 0,
// the velocity products being quadratic in q'. K_g is the Hessian of the gravity potential, hence
// symmetric; it is taken by central differences of qfrc_bias (step h along each DOF, through
// mj_integratePos so that any joint type works), symmetrised, and the asymmetry ||K - K^T|| / 2
// before symmetrisation is reported as a check of the difference step (O(h^2) plus round-off).
// K_g > 0 is a restoring pendulum (m g l for one hanging down), K_g < 0 an inverted one.
//
// Joint space: the DOFs of the selected joints, every other DOF locked (the submatrices).
// Pinned sites (feet on a rigid ground): the translational velocity of each pinned site is zero,
// J_c dq' = 0; with N a basis of the null space of J_c (SVD, rank by tolerance) the constrained
// inverse inertia is H_c^-1 = N (N^T H N)^-1 N^T (Featherstone's constrained operational space).
// Task space (a point P, world directions u_i stacked into U): x = U^T p_P, Jacobian J = U^T J_P
// over the selected DOFs, and
//   Lambda = (J H_c^-1 J^T)^-1                                   (task-space inertia, Khatib)
//   Jbar   = H_c^-1 J^T Lambda        dynamically consistent inverse: dq = Jbar dx
//   D_x = Jbar^T D Jbar,  K_x = Jbar^T K Jbar
// (without pins H_c = H). For a square invertible J this is exactly J^-T (H, D, K) J^-1; for fewer
// directions than DOFs it is the dynamics along the directions with the remaining coordinates
// free (moving as the inertia makes them), which is how a virtual component sees the robot.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "simulation/engine/robot_model.hpp"

namespace vmc {

struct MjcfLinearizationRequest {
  Eigen::VectorXd qpos;                  ///< the pose (nq), e.g. from a keyframe or the user's --pose
  std::vector<std::string> joints;       ///< hinge or slide joints kept (the others locked); empty: all DOFs
  std::vector<std::string> pinned_sites; ///< sites held still in the world (translation), e.g. feet
  std::string frame;                     ///< site or body of the task point ("" = joint space)
  std::vector<Eigen::Vector3d> directions;  ///< world directions of the task coordinates (normalised here)
  double step = 1e-6;                    ///< central-difference step of K_g (rad or m)
};

struct MjcfLinearization {
  std::vector<std::string> coordinates;  ///< joint names, or "FRAME.x" style task names
  std::vector<bool> rotary;              ///< per coordinate: rad (true) or m (false)
  Eigen::MatrixXd mass;       ///< kg m^2 / kg (task: Lambda)
  Eigen::MatrixXd damping;    ///< N m s/rad / N s/m
  Eigen::MatrixXd stiffness;  ///< N m/rad / N/m, gravity plus MJCF springs, symmetrised
  double stiffness_asymmetry = 0.0;  ///< ||K_g - K_g^T||_F / 2 before symmetrisation, joint space (K's units)
  double gravity_stiffness_norm = 0.0;  ///< ||K_g||_F, joint space, the scale of the asymmetry
  std::vector<int> dofs;      ///< the selected DOFs (qvel indices), in coordinate order for joint space
  /// Task space only: dq = Jbar dx, rows the selected DOFs (dofs order), one column per direction.
  Eigen::MatrixXd task_to_joint;
  bool task_space() const { return task_to_joint.size() > 0; }
};

/// Throws ParameterError naming the field (joints, pinned sites, frame, directions, qpos) for a
/// name the model does not have, a joint that is not a hinge or slide, a pose of the wrong size,
/// a zero direction, or a task Jacobian whose rows are dependent (Lambda singular).
MjcfLinearization linearizeMjcf(const std::shared_ptr<const RobotModel>& model, const MjcfLinearizationRequest& request);

}  // namespace vmc
