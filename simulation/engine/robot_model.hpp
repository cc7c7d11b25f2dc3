#pragma once
// A robot's rigid-body model (MJCF, loaded by MuJoCo) and the per-evaluation data, split the way
// Pinocchio splits Model from Data: RobotModel is immutable and shared, RobotData is scratch
// space owned by one evaluator (one integrator, one thread).
//
// MuJoCo is used here only as a dynamics library: mass matrix, bias forces, Jacobians and
// kinematics. Its contact solver is switched off (the project's ground contact applies, see
// ground_contact.hpp) unless a caller asks for MuJoCo's own stepping (mujoco_stepper.hpp).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

namespace vmc {

/// A point that touches the ground: an MJCF site whose size is its contact radius (m).
struct ContactPointSpec {
  std::string site;
  int site_id = -1;
  double radius_m = 0.0;
};

class RobotModel {
 public:
  /// Loads an MJCF file. `name_or_path` is a path, or the stem of a file in the models folder
  /// (models/robots, or $VMC_MODELS_DIR), e.g. "spring_turkey". Throws std::runtime_error with
  /// MuJoCo's message when the file does not load.
  /// The model is the caller's own: a test may modify it through const_cast before sharing it.
  static std::shared_ptr<const RobotModel> load(const std::string& name_or_path, bool mujoco_contacts = false);
  /// The one immutable model of this file (same path, same flags, same modification time) for
  /// every caller in the process, loaded on first use: Pinocchio's shared Model. Sweeps and
  /// tuning stop re-reading the XML at every point (each run keeps its own RobotData). Never
  /// modify it; load() gives a private copy.
  static std::shared_ptr<const RobotModel> shared(const std::string& name_or_path, bool mujoco_contacts = false);
  /// A private copy (mj_copyModel, no XML) with MuJoCo's own stepping set: timestep and Euler.
  std::shared_ptr<const RobotModel> withNativeStepping(double timestep_s) const;
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const mjModel* mj() const { return m_; }
  const std::string& path() const { return path_; }
  /// No constraint can act (contacts off, no equality, joint limit, friction loss, tendon or MuJoCo
  /// actuator): qacc = M^-1 (qfrc_applied + passive - bias) exactly, and RobotData evaluates only
  /// the stages that need (kinematics, com, crb, factorM, com velocities, passive, rne).
  bool unconstrained() const { return unconstrained_; }
  int nq() const { return m_->nq; }
  int nv() const { return m_->nv; }
  double totalMass() const;

  /// Index of a joint's first DOF in qvel / first coordinate in qpos; throws naming the joint.
  int jointId(const std::string& joint) const;
  int dofAddress(const std::string& joint) const { return m_->jnt_dofadr[jointId(joint)]; }
  int qposAddress(const std::string& joint) const { return m_->jnt_qposadr[jointId(joint)]; }
  int siteId(const std::string& site) const;
  int bodyId(const std::string& body) const;
  std::vector<std::string> jointNames() const;
  std::vector<std::string> bodyNames() const;   ///< without the world body
  std::vector<std::string> siteNames() const;

  /// Contact points: the named sites (radius = site size).
  std::vector<ContactPointSpec> contactPoints(const std::vector<std::string>& sites) const;

 private:
  RobotModel(mjModel* m, std::string path);
  mjModel* m_;
  std::string path_;
  bool unconstrained_ = false;
};

/// Directory holding the MJCF models: $VMC_MODELS_DIR if set, else ../share/vmc/robots from the
/// running executable's folder when it exists (an installed vmc), else the source tree's
/// models/robots when it exists, else <configured prefix>/share/vmc/robots.
std::string modelsDirectory();

/// Scratch space for one evaluator of a RobotModel.
class RobotData {
 public:
  explicit RobotData(std::shared_ptr<const RobotModel> model);
  ~RobotData();
  RobotData(const RobotData&) = delete;
  RobotData& operator=(const RobotData&) = delete;

  const RobotModel& model() const { return *model_; }
  mjData* mj() { return d_; }
  const mjData* mj() const { return d_; }

  /// Sets qpos/qvel and computes position- and velocity-dependent quantities (kinematics, com,
  /// mass matrix factor, bias forces): after this, Jacobians, sitePosition and massMatrix are valid.
  /// Allocates nothing. dynamics = false (unconstrained models): kinematics and com only, enough
  /// for positions and Jacobians (contact gaps, velocities, sensors), not for the mass matrix or
  /// bias forces; about half the cost.
  void setState(Eigen::Ref<const Eigen::VectorXd> qpos, Eigen::Ref<const Eigen::VectorXd> qvel, bool dynamics = true);
  /// qacc = M^-1 (qfrc_applied - bias) for generalized forces (nv), after setState.
  Eigen::VectorXd accelerations(const Eigen::VectorXd& generalized_force);
  /// The same into mj()->qacc, allocating nothing.
  void computeAccelerations(Eigen::Ref<const Eigen::VectorXd> generalized_force);

  Eigen::MatrixXd massMatrix() const;                   ///< H(q), nv x nv (after setState)
  Eigen::VectorXd biasForces() const;                   ///< C(q, qd) qd + g(q) (after setState)
  Eigen::Vector3d sitePosition(int site) const;         ///< world frame (m)
  Eigen::Vector3d bodyPosition(int body) const;         ///< body frame origin, world (m)
  Eigen::MatrixXd siteJacobian(int site) const;         ///< 3 x nv translational, world frame
  double kineticEnergy() const;                         ///< 1/2 qd^T H qd (J)
  double gravityPotential() const;                      ///< sum m_i g^T ... (J), zero at z = 0

 private:
  std::shared_ptr<const RobotModel> model_;
  mjData* d_;
  Eigen::VectorXd smooth_force_;  ///< scratch: qfrc_applied + passive - bias
};

}  // namespace vmc
