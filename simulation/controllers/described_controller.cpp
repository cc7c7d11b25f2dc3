#include "simulation/controllers/described_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/parameter_error.hpp"
#include "virtual_models/parallel_distribution.hpp"

namespace vmc {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kColumnTolerance = 1e-9;  ///< a Jacobian column below this (m or rad per unit) is structurally zero

std::string unitOf(VirtualAxis a) { return isRotational(a) ? "rad" : "m"; }
std::string forceUnitOf(VirtualAxis a) { return isRotational(a) ? "n_m" : "n"; }
int axisIndex(VirtualAxis a) { return static_cast<int>(a) % 3; }

int find(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

struct DescribedController::Component {
  const ComponentDescription* d = nullptr;
  std::vector<Frame> from;
  Frame to;
  int n = 0;
  std::unique_ptr<VirtualComponent> law;      ///< the eq 2.8 force law (components.hpp)
  std::vector<int> free_axes;                 ///< indices into axes
  std::vector<std::pair<int, int>> equal_dofs;
  bool mass_started = false;  ///< a virtual mass is placed at {B}, at rest, at the first update

  VectorXd setPoint(double t) const {
    VectorXd x(n);
    for (int k = 0; k < n; ++k) x(k) = d->set_point.empty() ? 0.0 : d->set_point[k].at(t);
    return x;
  }
  VectorXd setPointRate(double t) const {
    VectorXd v = VectorXd::Zero(n);
    if (d->damper_follows_set_point)
      for (int k = 0; k < n && !d->set_point.empty(); ++k) v(k) = d->set_point[k].rate(t);
    return v;
  }
};

struct DescribedController::Measured {
  VectorXd X, X_dot;
  std::vector<MatrixXd> J;  ///< per path, n x nv: d X_i / d q
};

DescribedController::~DescribedController() = default;

DescribedController::DescribedController(std::shared_ptr<const RobotModel> model, ControllerDescription description)
    : model_(std::move(model)), d_(std::move(description)), data_(std::make_unique<RobotData>(model_)) {
  resolveSensors();
  resolveComponents();
  resolveStates();
  // Every component measurable from the sensors, at the model's reference pose (the split's
  // resolvability depends on the pose: requireResolvable, where a run starts).
  const mjModel* m = model_->mj();
  const std::vector<std::string> joints = actuatedJoints();
  Sensors s0;
  s0.joint_angles_rad.resize(static_cast<int>(joints.size()));
  s0.joint_rates_rad_s = VectorXd::Zero(static_cast<int>(joints.size()));
  for (size_t i = 0; i < joints.size(); ++i) s0.joint_angles_rad(i) = m->qpos0[joint_qpos_[i]];
  if (pitch_qpos_ >= 0) s0.body_pitch_rad = m->qpos0[pitch_qpos_];
  if (attitude_qpos_ >= 0) s0.body_attitude = Eigen::Map<const Eigen::Vector4d>(m->qpos0 + attitude_qpos_);
  loadSensors(s0);
  for (const auto& c : components_) checkSensed(*c);
}

/// Joints, encoders, the boom's pitch, the IMU and the contact switches, against the model.
void DescribedController::resolveSensors() {
  const mjModel* m = model_->mj();
  const int nv = m->nv;
  actuated_dof_.assign(nv, false);
  sensed_dof_.assign(nv, false);
  auto jointOf = [&](const std::string& field, const std::string& joint) {
    const int id = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
    if (id < 0) throw ParameterError(field, "'" + joint + "' is not a joint of " + model_->path() + " (joints: " + joined(model_->jointNames()) + ")");
    if (m->jnt_type[id] != mjJNT_HINGE && m->jnt_type[id] != mjJNT_SLIDE)
      throw ParameterError(field, "'" + joint + "' is not a hinge or slide joint (one encoder reads one angle)");
    return id;
  };
  std::vector<std::string> seen;
  for (const JointActuatorSpec& a : d_.actuators) {
    const int id = jointOf("[[actuator]] " + a.joint + ": joint", a.joint);
    if (find(seen, a.joint) >= 0) throw ParameterError("[[actuator]] " + a.joint + ": joint", "is given twice");
    seen.push_back(a.joint);
    actuated_dof_[m->jnt_dofadr[id]] = true;
  }
  for (const std::string& e : d_.encoders) {
    jointOf("[sensors] encoders", e);
    if (find(seen, e) >= 0) throw ParameterError("[sensors] encoders", "'" + e + "' is listed twice (every actuated joint has an encoder already)");
    seen.push_back(e);
  }
  for (const std::string& j : actuatedJoints()) {
    const int id = model_->jointId(j);
    joint_qpos_.push_back(m->jnt_qposadr[id]);
    joint_dof_.push_back(m->jnt_dofadr[id]);
    sensed_dof_[m->jnt_dofadr[id]] = true;
  }
  if (!d_.pitch_joint.empty()) {
    const int id = jointOf("[sensors] pitch_joint", d_.pitch_joint);
    if (m->jnt_type[id] != mjJNT_HINGE) throw ParameterError("[sensors] pitch_joint", "'" + d_.pitch_joint + "' must be a hinge");
    pitch_qpos_ = m->jnt_qposadr[id];
    pitch_dof_ = m->jnt_dofadr[id];
    sensed_dof_[pitch_dof_] = true;
  }
  if (!d_.imu_body.empty()) {
    const int body = mj_name2id(m, mjOBJ_BODY, d_.imu_body.c_str());
    if (body < 0) throw ParameterError("[sensors] imu_body", "'" + d_.imu_body + "' is not a body of " + model_->path());
    const int j = m->body_jntadr[body];
    if (j < 0 || m->jnt_type[j] != mjJNT_FREE)
      throw ParameterError("[sensors] imu_body", "'" + d_.imu_body + "' has no free joint (the IMU reads a floating base's attitude)");
    attitude_qpos_ = m->jnt_qposadr[j] + 3;
    attitude_dof_ = m->jnt_dofadr[j] + 3;
    for (int k = 0; k < 3; ++k) sensed_dof_[attitude_dof_ + k] = true;
  }
  for (const std::string& site : d_.contact_sites)
    if (mj_name2id(m, mjOBJ_SITE, site.c_str()) < 0)
      throw ParameterError("[sensors] contact_sites", "'" + site + "' is not a site of " + model_->path());
}

/// Each component's frames, free axes, design constraints and force law.
void DescribedController::resolveComponents() {
  const mjModel* m = model_->mj();
  auto frameOf = [&](const std::string& field, const std::string& name) {
    Frame f;
    if (name == "world") return f;
    if ((f.id = mj_name2id(m, mjOBJ_SITE, name.c_str())) >= 0) f.kind = 2;
    else if ((f.id = mj_name2id(m, mjOBJ_BODY, name.c_str())) >= 0) f.kind = 1;
    else throw ParameterError(field, "'" + name + "' is neither a site nor a body of " + model_->path() + " (nor \"world\")");
    return f;
  };
  auto dofOf = [&](const std::string& field, const std::string& joint) {
    const int id = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
    if (id < 0 || !actuated_dof_[m->jnt_dofadr[id]]) throw ParameterError(field, "'" + joint + "' is not an actuated joint ([[actuator]])");
    return m->jnt_dofadr[id];
  };
  std::vector<std::string> names;
  for (const ComponentDescription& cd : d_.components) {
    if (find(names, cd.name) >= 0) throw ParameterError(cd.where + "name", "'" + cd.name + "' is used twice");
    names.push_back(cd.name);
    auto c = std::make_unique<Component>();
    c->d = &cd;
    c->n = static_cast<int>(cd.axes.size());
    for (const std::string& f : cd.from) c->from.push_back(frameOf(cd.where + "from", f));
    c->to = frameOf(cd.where + "to", cd.to);
    for (VirtualAxis a : cd.free_axes) {
      const auto it = std::find(cd.axes.begin(), cd.axes.end(), a);
      if (it == cd.axes.end()) throw ParameterError(cd.where + "free_axes", "'" + axisName(a) + "' is not one of the component's axes");
      c->free_axes.push_back(static_cast<int>(it - cd.axes.begin()));
    }
    for (const auto& [a, b] : cd.equal_torques)
      c->equal_dofs.push_back({dofOf(cd.where + "equal_torques", a), dofOf(cd.where + "equal_torques", b)});
    switch (cd.kind) {
      case ComponentDescription::Kind::kSpringDamper: {
        const Component* self = c.get();
        SetPoint set{[self](double t) { return self->setPoint(t); }, [self](double t) { return self->setPointRate(t); }};
        c->law = std::make_unique<SpringDamper>(Eigen::Map<const VectorXd>(cd.stiffness.data(), c->n).asDiagonal().toDenseMatrix(),
                                                Eigen::Map<const VectorXd>(cd.damping.data(), c->n).asDiagonal().toDenseMatrix(), set);
        break;
      }
      case ComponentDescription::Kind::kPolynomialSpringDamper:
        // Evaluated on e = X - X_d(t), v = X_dot - X_d_dot(t) (see measure's caller): set point 0 here.
        c->law = std::make_unique<PolynomialSpringDamper>(c->n, cd.spring_coefficients, cd.damping_coefficients, VectorXd::Zero(c->n));
        break;
      case ComponentDescription::Kind::kConstantForce:
        c->law = std::make_unique<ConstantForce>(Eigen::Map<const VectorXd>(cd.force.data(), c->n));
        break;
      case ComponentDescription::Kind::kVirtualMass:  // placed at the first update (update())
        c->law = std::make_unique<VirtualMass>(cd.mass_kg, cd.stiffness.at(0), cd.damping.at(0), VectorXd::Zero(c->n), VectorXd::Zero(c->n));
        break;
    }
    components_.push_back(std::move(c));
  }
}

/// Which components each state runs, which joints it zeroes or holds; the transitions' names.
void DescribedController::resolveStates() {
  const std::vector<std::string> joints = actuatedJoints();
  std::vector<std::string> names;
  for (const ComponentDescription& cd : d_.components) names.push_back(cd.name);
  if (d_.states.empty()) {
    state_active_.push_back(std::vector<bool>(components_.size(), true));
    state_zero_.emplace_back();
    state_hold_.emplace_back();
  }
  std::vector<std::string> state_names;
  for (const StateDescription& s : d_.states) {
    if (find(state_names, s.name) >= 0) throw ParameterError(s.where + "name", "'" + s.name + "' is used twice");
    state_names.push_back(s.name);
    std::vector<bool> active(components_.size(), false);
    for (const std::string& c : s.components) {
      const int i = find(names, c);
      if (i < 0) throw ParameterError(s.where + "components", "'" + c + "' is not a [[component]] (components: " + joined(names) + ")");
      active[i] = true;
    }
    state_active_.push_back(active);
    auto jointIndices = [&](const std::string& key, const std::vector<std::string>& list) {
      std::vector<int> out;
      for (const std::string& j : list) {
        const int i = find(joints, j);
        if (i < 0) throw ParameterError(s.where + key, "'" + j + "' is not an actuated joint (" + joined(joints) + ")");
        out.push_back(i);
      }
      return out;
    };
    state_zero_.push_back(jointIndices("zero_torque", s.zero_torque));
    state_hold_.push_back(jointIndices("hold_torque", s.hold_torque));
  }
  for (const TransitionDescription& t : d_.transitions) {
    if (find(state_names, t.from) < 0) throw ParameterError(t.where + "from", "'" + t.from + "' is not a [[state]] (" + joined(state_names) + ")");
    if (find(state_names, t.to) < 0) throw ParameterError(t.where + "to", "'" + t.to + "' is not a [[state]] (" + joined(state_names) + ")");
    auto siteIndices = [&](const std::string& key, const std::vector<std::string>& list) {
      std::vector<int> out;
      for (const std::string& site : list) {
        const int i = find(d_.contact_sites, site);
        if (i < 0) throw ParameterError(t.where + key, "'" + site + "' has no contact switch ([sensors] contact_sites: " + joined(d_.contact_sites) + ")");
        out.push_back(i);
      }
      return out;
    };
    transition_contacts_.push_back(siteIndices("contact", t.contact));
    transition_no_contacts_.push_back(siteIndices("no_contact", t.no_contact));
    if (!t.quantity.empty()) {
      const std::vector<std::string> known = quantityNames();
      if (find(known, t.quantity) < 0) throw ParameterError(t.where + "quantity", "'" + t.quantity + "' is not a sensed quantity (" + joined(known) + ")");
    }
  }
  held_torque_ = VectorXd::Zero(static_cast<int>(joints.size()));
}

std::vector<std::string> DescribedController::actuatedJoints() const {
  std::vector<std::string> j;
  for (const auto& a : d_.actuators) j.push_back(a.joint);
  for (const auto& e : d_.encoders) j.push_back(e);
  return j;
}

std::vector<std::string> DescribedController::diagnosticNames() const {
  std::vector<std::string> n;
  for (const auto& c : components_) {
    for (VirtualAxis a : c->d->axes) n.push_back(c->d->name + "_" + axisName(a) + "_" + unitOf(a));
    const std::string second = c->d->kind == ComponentDescription::Kind::kVirtualMass ? "_mass_" : "_set_";
    if (c->d->kind != ComponentDescription::Kind::kConstantForce)
      for (VirtualAxis a : c->d->axes) n.push_back(c->d->name + "_" + axisName(a) + second + unitOf(a));
    for (VirtualAxis a : c->d->axes) n.push_back(c->d->name + "_F" + axisName(a) + "_" + forceUnitOf(a));
  }
  return n;
}

std::string DescribedController::discreteStateName(int state) const {
  if (d_.states.empty()) return "run";
  return state >= 0 && state < static_cast<int>(d_.states.size()) ? d_.states[state].name : std::to_string(state);
}

void DescribedController::loadSensors(const Sensors& s) const {
  const mjModel* m = model_->mj();
  VectorXd qpos = Eigen::Map<const VectorXd>(m->qpos0, m->nq), qvel = VectorXd::Zero(m->nv);
  for (size_t i = 0; i < joint_qpos_.size(); ++i) {
    qpos(joint_qpos_[i]) = s.joint_angles_rad(i);
    qvel(joint_dof_[i]) = s.joint_rates_rad_s(i);
  }
  if (pitch_qpos_ >= 0) {
    qpos(pitch_qpos_) = s.body_pitch_rad;
    qvel(pitch_dof_) = s.body_pitch_rate_rad_s;
  }
  if (attitude_qpos_ >= 0) {
    qpos.segment<4>(attitude_qpos_) = s.body_attitude;
    qvel.segment<3>(attitude_dof_) = s.body_gyro_rad_s;  // MuJoCo's free-joint rate is body-frame, as the gyro's
  }
  data_->setState(qpos, qvel, false);
}

DescribedController::Measured DescribedController::measure(const Component& c) const {
  const mjModel* m = model_->mj();
  const mjData* d = data_->mj();
  const int nv = m->nv, n = c.n;
  using RowJac = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
  auto frameState = [&](const Frame& f, Eigen::Vector3d& p, Eigen::Matrix3d& R, RowJac& jp, RowJac& jr) {
    jp.setZero(3, nv);
    jr.setZero(3, nv);
    p.setZero();
    R.setIdentity();
    if (f.kind == 1) {
      p = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * f.id);
      R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * f.id);
      mj_jacBody(m, d, jp.data(), jr.data(), f.id);
    } else if (f.kind == 2) {
      p = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * f.id);
      R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * f.id);
      mj_jacSite(m, d, jp.data(), jr.data(), f.id);
    }
  };
  Eigen::Vector3d pb, pa;
  Eigen::Matrix3d Rb, Ra;
  RowJac jpb, jrb, jpa, jra;
  frameState(c.to, pb, Rb, jpb, jrb);
  const VectorXd qvel = Eigen::Map<const VectorXd>(d->qvel, nv);
  Measured out;
  out.X = VectorXd::Zero(n);
  out.X_dot = VectorXd::Zero(n);
  for (const Frame& from : c.from) {
    frameState(from, pa, Ra, jpa, jra);
    // World axes: {B}'s rotation vector (exact for a planar robot's pitch), p_B - p_A. {A}'s axes:
    // the rotation vector of R_A^T R_B, R_A^T (p_B - p_A) and J = R_A^T (J_B - J_A + [d]x J_A,rot).
    const bool local = c.d->in_reaction_frame;
    const Eigen::Matrix3d R = local ? Ra : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d offset = pb - pa;
    const Eigen::AngleAxisd rotation(Eigen::Matrix3d(R.transpose() * Rb));
    const Eigen::Vector3d angles = rotation.angle() * rotation.axis(), position = R.transpose() * offset;
    Eigen::Matrix3d cross;
    cross << 0.0, -offset.z(), offset.y(), offset.z(), 0.0, -offset.x(), -offset.y(), offset.x(), 0.0;
    const MatrixXd jp = R.transpose() * (local ? MatrixXd(jpb - jpa + cross * jra) : MatrixXd(jpb - jpa));
    const MatrixXd jr = R.transpose() * (local ? MatrixXd(jrb - jra) : MatrixXd(jrb));
    MatrixXd J(n, nv);
    VectorXd X(n);
    for (int k = 0; k < n; ++k) {
      const VirtualAxis a = c.d->axes[k];
      const int i = axisIndex(a);
      X(k) = isRotational(a) ? angles(i) : position(i);
      J.row(k) = isRotational(a) ? jr.row(i) : jp.row(i);
    }
    out.X += X / static_cast<double>(c.from.size());
    out.X_dot += J * qvel / static_cast<double>(c.from.size());
    out.J.push_back(std::move(J));
  }
  return out;
}

void DescribedController::checkSensed(const Component& c) const {
  const mjModel* m = model_->mj();
  const Measured ms = measure(c);
  for (size_t i = 0; i < ms.J.size(); ++i)
    for (int v = 0; v < m->nv; ++v)
      if (!sensed_dof_[v] && ms.J[i].col(v).norm() > kColumnTolerance) {
        const char* joint = mj_id2name(m, mjOBJ_JOINT, m->dof_jntid[v]);
        throw ParameterError(c.d->where + "from", "'" + c.d->to + "' from '" + c.d->from[i] + "' depends on joint '" +
                                                      std::string(joint ? joint : "?") +
                                                      "', which no sensor reads (add it to [sensors] encoders, pitch_joint or imu_body)");
      }
}

// The force must be resolvable: for one path, a free axis per unactuated joint it crosses; for
// several, design constraints that leave one solution (or fewer, the minimum-norm split).
void DescribedController::requireResolvable(const Sensors& sensors) const {
  const mjModel* m = model_->mj();
  loadSensors(sensors);
  for (const auto& cp : components_) {
    const Component& c = *cp;
    const Measured ms = measure(c);
    const VectorXd f = pathForces(c, ms, VectorXd::Ones(c.n));
    if (!f.allFinite() || (f.size() == 0 && c.n > 0)) {
      int unactuated = 0;
      for (int v = 0; v < m->nv; ++v)
        if (!actuated_dof_[v] && ms.J[0].col(v).norm() > kColumnTolerance) ++unactuated;
      throw ParameterError(c.d->where + (c.from.size() == 1 ? "free_axes" : "equal_torques"),
                           "the force cannot be split over its path" + std::string(c.from.size() > 1 ? "s" : "") + " at the initial pose: " +
                               std::to_string(unactuated) + " unactuated joint(s) on " + (c.from.size() > 1 ? "each path" : "the path") +
                               (c.from.size() == 1 ? " need as many free_axes (the axes whose force they decide, eq 3.6)"
                                                   : " and " + std::to_string(c.equal_dofs.size()) +
                                                         " design constraint(s) must leave exactly one solution or fewer constraints than redundancies (eqs 2.12-2.23), "
                                                           "away from a singular pose"));
    }
  }
}

/// The stacked path forces [f_1; ...; f_p] for the component's force F (section 2.6), or an empty
/// vector where they cannot be resolved (the description is inconsistent, or the pose singular).
VectorXd DescribedController::pathForces(const Component& c, const Measured& ms, const VectorXd& F) const {
  const int nv = model_->nv(), n = c.n, p = static_cast<int>(c.from.size());
  ParallelProblem problem;
  problem.n = n;
  for (int i = 0; i < p; ++i) {
    std::vector<int> dofs;
    for (int v = 0; v < nv; ++v)
      if (!actuated_dof_[v] && ms.J[i].col(v).norm() > kColumnTolerance) dofs.push_back(v);
    ParallelPath path;
    path.natural.resize(static_cast<int>(dofs.size()), n);
    for (size_t r = 0; r < dofs.size(); ++r) path.natural.row(r) = ms.J[i].col(dofs[r]).transpose();  // tau_unactuated = 0
    if (c.free_axes.size() == dofs.size()) {
      path.constrained_components = c.free_axes;
    } else if (p > 1 && !dofs.empty()) {
      const Eigen::FullPivLU<MatrixXd> lu(path.natural);
      for (size_t r = 0; r < dofs.size(); ++r) path.constrained_components.push_back(lu.permutationQ().indices()(r));
      std::sort(path.constrained_components.begin(), path.constrained_components.end());
    } else if (!dofs.empty()) {
      return VectorXd();
    }
    problem.paths.push_back(std::move(path));
  }
  try {
    if (p == 1) {
      if (problem.paths[0].natural.rows() == 0) return F;
      VectorXd fa(problem.unconstrainedCount());
      for (int k = 0, j = 0; k < n; ++k)
        if (std::find(c.free_axes.begin(), c.free_axes.end(), k) == c.free_axes.end()) fa(j++) = F(k);
      return forcesFromUnconstrained(problem, fa);
    }
    MatrixXd D = MatrixXd::Zero(static_cast<int>(c.equal_dofs.size()), p * n);
    for (size_t r = 0; r < c.equal_dofs.size(); ++r)
      for (int i = 0; i < p; ++i)
        D.row(r).segment(i * n, n) = (ms.J[i].col(c.equal_dofs[r].first) - ms.J[i].col(c.equal_dofs[r].second)).transpose();
    problem.design = explicitDesignConstraints(problem, D);
    const int s = static_cast<int>(c.equal_dofs.size()), r = problem.redundancy();
    if (s == r) return distributeSquare(problem, F);
    if (s < r) return distributePseudoInverse(problem, F);
  } catch (const std::exception&) {  // singular at this pose (the robot has fallen) or inconsistent
  }
  return VectorXd();
}

Command DescribedController::evaluate(const Sensors& s) const { return evaluateIn(state_, s); }

Command DescribedController::evaluateIn(int state, const Sensors& s) const {
  loadSensors(s);
  const int nv = model_->nv();
  VectorXd tau_dofs = VectorXd::Zero(nv);
  Command cmd;
  for (size_t ci = 0; ci < components_.size(); ++ci) {
    const Component& c = *components_[ci];
    const Measured ms = measure(c);
    const bool active = state_active_[state][ci];
    VectorXd F = VectorXd::Zero(c.n), set = c.setPoint(s.t_s);
    const bool unplaced_mass = c.d->kind == ComponentDescription::Kind::kVirtualMass && !c.mass_started;
    if (active && !unplaced_mass) {
      if (c.d->kind == ComponentDescription::Kind::kPolynomialSpringDamper) {
        const VectorXd e = ms.X - set, v = ms.X_dot - c.setPointRate(s.t_s);
        F = c.law->force(e, v, s.t_s);
        cmd.virtual_energy_j += c.law->storedEnergy(e, s.t_s);
        cmd.virtual_dissipation_w += c.law->dissipatedPower(e, v, s.t_s);
      } else {
        F = c.law->force(ms.X, ms.X_dot, s.t_s);
        cmd.virtual_energy_j += c.law->storedEnergy(ms.X, s.t_s);
        cmd.virtual_dissipation_w += c.law->dissipatedPower(ms.X, ms.X_dot, s.t_s);
      }
      const VectorXd f = pathForces(c, ms, F);
      for (size_t i = 0; i < ms.J.size() && f.size() > 0; ++i) tau_dofs += ms.J[i].transpose() * f.segment(i * c.n, c.n);  // eq 2.7
    }
    for (int k = 0; k < c.n; ++k) cmd.diagnostics.push_back(ms.X(k));
    if (c.d->kind == ComponentDescription::Kind::kVirtualMass) {
      const VectorXd& p = static_cast<const VirtualMass&>(*c.law).position();
      for (int k = 0; k < c.n; ++k) cmd.diagnostics.push_back(c.mass_started ? p(k) : ms.X(k));
    } else if (c.d->kind != ComponentDescription::Kind::kConstantForce) {
      for (int k = 0; k < c.n; ++k) cmd.diagnostics.push_back(set(k));
    }
    for (int k = 0; k < c.n; ++k) cmd.diagnostics.push_back(F(k));
  }
  const int nj = static_cast<int>(joint_dof_.size()), na = static_cast<int>(d_.actuators.size());
  cmd.torque_n_m = VectorXd::Zero(nj);
  for (int i = 0; i < na; ++i) cmd.torque_n_m(i) = tau_dofs(joint_dof_[i]);  // encoder-only joints stay at 0
  for (int i : state_zero_[state]) cmd.torque_n_m(i) = 0.0;
  for (int i : state_hold_[state]) cmd.torque_n_m(i) = held_torque_(i);
  return cmd;
}

std::vector<std::string> DescribedController::quantityNames() const {
  std::vector<std::string> q;
  for (const std::string& j : actuatedJoints()) q.insert(q.end(), {"joint." + j, "joint_rate." + j});
  if (pitch_qpos_ >= 0) q.insert(q.end(), {"pitch", "pitch_rate"});
  for (const ComponentDescription& c : d_.components)
    for (VirtualAxis a : c.axes) q.insert(q.end(), {"component." + c.name + "." + axisName(a), "component_rate." + c.name + "." + axisName(a)});
  return q;
}

double DescribedController::quantity(const std::string& name, const Sensors& s) const {
  const std::vector<std::string> joints = actuatedJoints();
  for (size_t i = 0; i < joints.size(); ++i) {
    if (name == "joint." + joints[i]) return s.joint_angles_rad(i);
    if (name == "joint_rate." + joints[i]) return s.joint_rates_rad_s(i);
  }
  if (name == "pitch") return s.body_pitch_rad;
  if (name == "pitch_rate") return s.body_pitch_rate_rad_s;
  for (const auto& c : components_)
    for (int k = 0; k < c->n; ++k)
      for (const bool rate : {false, true})
        if (name == (rate ? "component_rate." : "component.") + c->d->name + "." + axisName(c->d->axes[k])) {
          loadSensors(s);
          const Measured ms = measure(*c);
          return rate ? ms.X_dot(k) : ms.X(k);
        }
  throw ParameterError("quantity", "'" + name + "' is not a sensed quantity (" + joined(quantityNames()) + ")");
}

bool DescribedController::conditionsHold(const TransitionDescription& t, const Sensors& s) const {
  const size_t index = &t - d_.transitions.data();
  for (int i : transition_contacts_[index])
    if (i >= static_cast<int>(s.foot_contact.size()) || !s.foot_contact[i]) return false;
  for (int i : transition_no_contacts_[index])
    if (i < static_cast<int>(s.foot_contact.size()) && s.foot_contact[i]) return false;
  if (s.t_s - state_entered_s_ < t.after_s - 1e-12) return false;
  if (!t.quantity.empty()) {
    const double q = quantity(t.quantity, s);
    if (!(q > t.above && q < t.below)) return false;
  }
  return true;
}

bool DescribedController::update(const Sensors& s) {
  // Virtual masses: placed at rest where {B} is at the first tick, then advanced tick by tick
  // (semi-implicit Euler, VirtualMass::advance) while their state runs them; their force then
  // jumps at each tick, so the integrator restarts.
  bool moved = false;
  const double dt = s.t_s - last_update_s_;
  last_update_s_ = s.t_s;
  for (size_t ci = 0; ci < components_.size(); ++ci) {
    Component& c = *components_[ci];
    if (c.d->kind != ComponentDescription::Kind::kVirtualMass) continue;
    loadSensors(s);
    const Measured ms = measure(c);
    if (!c.mass_started) {
      c.law = std::make_unique<VirtualMass>(c.d->mass_kg, c.d->stiffness[0], c.d->damping[0], ms.X, VectorXd::Zero(c.n));
      c.mass_started = true;
    } else if (state_active_[state_][ci] && dt > 0.0) {
      c.law->advance(ms.X, ms.X_dot, dt);
      moved = true;
    }
  }
  if (d_.states.empty()) return moved;
  for (const TransitionDescription& t : d_.transitions) {
    if (t.from != d_.states[state_].name || !conditionsHold(t, s)) continue;
    const Command before = evaluateIn(state_, s);  // held joints keep the torque they had at the switch
    for (int k = 0; k < held_torque_.size(); ++k) held_torque_(k) = before.torque_n_m(k);
    for (size_t i = 0; i < d_.states.size(); ++i)
      if (d_.states[i].name == t.to) state_ = static_cast<int>(i);
    state_entered_s_ = s.t_s;
    return true;
  }
  return moved;
}

}  // namespace vmc
