#include "simulation/engine/robot_system.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "simulation/engine/configuration.hpp"

namespace vmc {

double externalWrenchForce(RobotData& data, int body, const Eigen::Matrix<double, 6, 1>& wrench, const Eigen::VectorXd& qvel,
                           Eigen::VectorXd& generalized_force, Eigen::VectorXd& scratch) {
  const mjModel* m = data.model().mj();
  mjData* d = data.mj();
  scratch.setZero(m->nv);
  mj_applyFT(m, d, wrench.data(), wrench.data() + 3, d->xipos + 3 * body, body, scratch.data());
  generalized_force += scratch;
  return scratch.dot(qvel);  // J^T w . q_dot = w . (J q_dot): the wrench's power
}

void matchActuatorsToController(std::vector<JointActuatorSpec>& actuators, const Controller& controller) {
  const std::vector<std::string> joints = controller.actuatedJoints();
  if (joints.size() != actuators.size())
    throw std::invalid_argument("controller drives " + std::to_string(joints.size()) + " joints but " +
                                std::to_string(actuators.size()) + " actuators are given");
  for (size_t i = 0; i < joints.size(); ++i) {
    if (actuators[i].joint.empty()) actuators[i].joint = joints[i];
    if (actuators[i].joint != joints[i])
      throw std::invalid_argument("actuator " + std::to_string(i) + " is for joint '" + actuators[i].joint +
                                  "', the controller expects '" + joints[i] + "'");
    validate(actuators[i]);
  }
}

RobotSystem::RobotSystem(RobotSetup setup, Controller& controller)
    : setup_(std::move(setup)), controller_(controller), data_(setup_.model) {
  const RobotModel& m = *setup_.model;
  nv_ = m.nv();
  matchActuatorsToController(setup_.actuators, controller_);
  const std::vector<std::string> joints = controller_.actuatedJoints();
  int next_state = 2 * nv_;
  for (size_t i = 0; i < joints.size(); ++i) {
    actuator_dof_.push_back(m.dofAddress(joints[i]));
    actuator_qpos_.push_back(m.qposAddress(joints[i]));
    actuator_state_.push_back(next_state);
    next_state += setup_.actuators[i].stateCount();
  }
  integrals_ = next_state;
  contacts_ = m.contactPoints(setup_.contact_sites);
  validate(setup_.contact);
  validate(setup_.ground);
  for (const ExternalWrench& w : setup_.external_wrenches) {
    if (!w.wrench) throw std::invalid_argument("external wrench on '" + w.body + "' has no function of time");
    wrench_body_.push_back(m.bodyId(w.body));
  }
  sensor_map_ = SensorMap::of(m, joints, setup_.pitch_joint, setup_.attitude_joint, setup_.contact_switch_threshold_n);
  anchor_ = Eigen::Map<const Eigen::VectorXd>(m.mj()->qpos0, m.nq());
  scratch_qpos_.resize(m.nq());
  scratch_qvel_.resize(nv_);
  scratch_force_.resize(nv_);
  scratch_wrench_force_.resize(nv_);
  scratch_jacobian_.resize(3, nv_);
  contact_forces_.resize(contacts_.size());
}

Eigen::VectorXd RobotSystem::qpos(const Eigen::VectorXd& y) const {
  return configurationFromOffset(model().mj(), anchor_, y.head(nv_));
}

bool RobotSystem::offsetLarge(const Eigen::VectorXd& y) const {
  const mjModel* m = model().mj();
  for (int j = 0; j < m->njnt; ++j) {
    const int rot = m->jnt_type[j] == mjJNT_FREE ? m->jnt_dofadr[j] + 3 : m->jnt_type[j] == mjJNT_BALL ? m->jnt_dofadr[j] : -1;
    if (rot >= 0 && y.segment<3>(rot).norm() > 0.5) return true;
  }
  return false;
}

Eigen::VectorXd RobotSystem::initialState(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel, const Eigen::VectorXd& torque) {
  anchor_ = qpos;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(stateSize());
  y.segment(nv_, nv_) = qvel;
  for (size_t i = 0; i < setup_.actuators.size(); ++i) {
    const double tau = torque.size() ? torque(i) : 0.0;
    actuatorInitialState(setup_.actuators[i], tau, qpos(actuator_qpos_[i]), qvel(actuator_dof_[i]), y.data() + actuator_state_[i]);
  }
  return y;
}

Eigen::VectorXd RobotSystem::recentre(const Eigen::VectorXd& y) {
  anchor_ = qpos(y);
  Eigen::VectorXd out = y;
  out.head(nv_).setZero();
  return out;
}

void RobotSystem::setKinematics(ConstState y, bool dynamics) {
  scratch_qpos_ = anchor_;
  mj_integratePos(model().mj(), scratch_qpos_.data(), y.data(), 1.0);  // the offset is y's head
  data_.setState(scratch_qpos_, y.segment(nv_, nv_), dynamics);
}

double RobotSystem::computeContactForces(const Eigen::VectorXd& qvel, Eigen::VectorXd* force) {
  const mjModel* m = model().mj();
  double power_w = 0.0;
  for (size_t c = 0; c < contacts_.size(); ++c) {
    mj_jacSite(m, data_.mj(), scratch_jacobian_.data(), nullptr, contacts_[c].site_id);
    const Eigen::Vector3d v = scratch_jacobian_ * qvel;
    contact_forces_[c] = groundContactForce(setup_.ground, setup_.contact, contacts_[c].radius_m, data_.sitePosition(contacts_[c].site_id), v);
    const ContactForce& f = contact_forces_[c];
    if (!force || !f.in_contact()) continue;
    force->noalias() += scratch_jacobian_.transpose() * f.force_n;
    power_w += f.force_n.dot(v);
  }
  return power_w;
}

double RobotSystem::applyExternalWrenches(double t, const Eigen::VectorXd& qvel, Eigen::VectorXd& force) {
  double power_w = 0.0;
  for (size_t i = 0; i < wrench_body_.size(); ++i) {
    power_w += externalWrenchForce(data_, wrench_body_[i], setup_.external_wrenches[i].wrench(t), qvel, force,
                                   scratch_wrench_force_);
  }
  return power_w;
}

std::vector<ContactForce> RobotSystem::contactForces() {
  scratch_qvel_ = Eigen::Map<const Eigen::VectorXd>(data_.mj()->qvel, nv_);
  computeContactForces(scratch_qvel_, nullptr);
  return contact_forces_;
}

PlantSnapshot RobotSystem::evaluate(double t, const Eigen::VectorXd& y, const Command* held) {
  setKinematics(y);
  PlantSnapshot p;
  p.qvel = y.segment(nv_, nv_);
  Eigen::VectorXd force = Eigen::VectorXd::Zero(nv_);
  p.contact_power_w = computeContactForces(p.qvel, &force);
  p.contacts = contact_forces_;
  p.sensors = sensor_map_.read(data_.mj(), t, p.contacts);
  p.command = held ? *held : controller_.evaluate(p.sensors);
  const int n = static_cast<int>(setup_.actuators.size());
  if (p.command.torque_n_m.size() != n)
    throw std::logic_error("controller returned " + std::to_string(p.command.torque_n_m.size()) + " torques for " +
                           std::to_string(n) + " joints");
  p.qpos = Eigen::Map<const Eigen::VectorXd>(data_.mj()->qpos, model().nq());
  p.limited_torque.resize(n);
  p.applied_torque.resize(n);
  p.saturated.assign(n, false);
  for (int i = 0; i < n; ++i) {
    const auto& a = setup_.actuators[i];
    const double theta = p.qpos(actuator_qpos_[i]), rate = p.qvel(actuator_dof_[i]);
    bool sat = false;
    p.limited_torque(i) = limitedCommand(a, p.command.torque_n_m(i), rate, &sat);
    p.saturated[i] = sat;
    const double* x = y.data() + actuator_state_[i];
    p.applied_torque(i) = actuatorTorque(a, x, p.limited_torque(i), theta);
    force(actuator_dof_[i]) += p.applied_torque(i);
    p.actuator_power_w += p.applied_torque(i) * rate;
    p.motor_power_w += motorPower(a, x, p.limited_torque(i), theta, rate);
    p.actuator_energy_j += actuatorStoredEnergy(a, x, p.limited_torque(i), theta);
  }
  p.external_power_w = applyExternalWrenches(t, p.qvel, force);
  p.kinetic_j = data_.kineticEnergy();
  p.gravity_potential_j = data_.gravityPotential();
  data_.computeAccelerations(force);
  p.qacc = Eigen::Map<const Eigen::VectorXd>(data_.mj()->qacc, nv_);
  return p;
}

bool RobotSystem::derivatives(double t, ConstState y, const Command* held, Eigen::Ref<Eigen::VectorXd> ydot,
                              std::string* failure) {
  if (!y.allFinite()) {
    if (failure) *failure = "non-finite state (NaN or inf) at t = " + std::to_string(t) + " s";
    return false;
  }
  setKinematics(y);
  const mjData* d = data_.mj();
  scratch_qvel_ = y.segment(nv_, nv_);
  scratch_force_.setZero();
  const double contact_power_w = computeContactForces(scratch_qvel_, &scratch_force_);
  applyExternalWrenches(t, scratch_qvel_, scratch_force_);
  Command evaluated;  // continuous control only: the controller's force law at this very state
  const Command* command = held;
  if (!command) {
    evaluated = controller_.evaluate(sensor_map_.read(d, t, contact_forces_));
    command = &evaluated;
  }
  const int n = static_cast<int>(setup_.actuators.size());
  if (command->torque_n_m.size() != n)
    throw std::logic_error("controller returned " + std::to_string(command->torque_n_m.size()) + " torques for " +
                           std::to_string(n) + " joints");
  double actuator_power_w = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto& a = setup_.actuators[i];
    const double theta = d->qpos[actuator_qpos_[i]], rate = scratch_qvel_(actuator_dof_[i]);
    const double limited = limitedCommand(a, command->torque_n_m(i), rate, nullptr);
    const double* x = y.data() + actuator_state_[i];
    const double tau = actuatorTorque(a, x, limited, theta);
    scratch_force_(actuator_dof_[i]) += tau;
    actuator_power_w += tau * rate;
    actuatorDerivative(a, x, limited, theta, rate, ydot.data() + actuator_state_[i]);
  }
  data_.computeAccelerations(scratch_force_);
  offsetRate(model().mj(), y.data(), scratch_qvel_.data(), ydot.data());
  ydot.segment(nv_, nv_) = Eigen::Map<const Eigen::VectorXd>(d->qacc, nv_);
  ydot(integrals_ + 0) = command->virtual_dissipation_w;
  ydot(integrals_ + 1) = actuator_power_w;
  ydot(integrals_ + 2) = contact_power_w;
  if (!ydot.segment(nv_, nv_).allFinite()) {
    if (failure) *failure = "non-finite accelerations at t = " + std::to_string(t) + " s";
    return false;
  }
  return true;
}

void RobotSystem::stiffJacobian(double t, ConstState y, const Command& held, Eigen::Ref<Eigen::MatrixXd> jac,
                                ConfigurationColumns configuration) {
  const mjModel* m = model().mj();
  const int n_act = stateSize() - kIntegrals - 2 * nv_;
  const bool closed_form = configuration == ConfigurationColumns::kClosedForm;
  if (closed_form) {
    jac.setZero();
  } else {
    // Configuration columns by forward differences of the right-hand side (nv evaluations): the
    // contact point's velocity J_c(q) q' moves with q, and through the friction's slope that is as
    // stiff as the friction itself; a closed form would need MuJoCo's dJ/dq, which 2.2 lacks.
    Eigen::VectorXd f0(stateSize()), f1(stateSize()), shifted = y;
    if (!derivatives(t, y, &held, f0, nullptr)) throw std::runtime_error("non-finite state");
    for (int j = 0; j < nv_; ++j) {
      const double inc = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1e-2, std::abs(y(j)));
      shifted(j) = y(j) + inc;
      if (!derivatives(t, shifted, &held, f1, nullptr)) throw std::runtime_error("non-finite state");
      jac.col(j) = (f1 - f0) / inc;
      shifted(j) = y(j);
    }
    jac.rightCols(stateSize() - nv_).setZero();
  }
  setKinematics(y);
  const mjData* d = data_.mj();
  scratch_qvel_ = y.segment(nv_, nv_);
  // Kinematic rows: d offset' / d qvel (the identity for hinges and slides).
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(nv_), column(nv_);
  for (int j = 0; j < nv_; ++j) {
    unit(j) = 1.0;
    offsetRate(m, y.data(), unit.data(), column.data());
    jac.block(0, nv_ + j, nv_, 1) = column;
    unit(j) = 0.0;
  }
  // [0 | K_v | B], then M^-1 of it: the acceleration rows of the velocity and actuator columns.
  // The energy integrals' rows matter too: the Newton convergence test weighs every component.
  Eigen::MatrixXd coupling = Eigen::MatrixXd::Zero(nv_, 2 * nv_ + n_act);
  auto contact_work = jac.row(integrals_ + 2);
  for (const auto& c : contacts_) {
    mj_jacSite(m, d, scratch_jacobian_.data(), nullptr, c.site_id);
    const Eigen::Vector3d v = scratch_jacobian_ * scratch_qvel_;
    const Eigen::Vector3d p = data_.sitePosition(c.site_id);
    const ContactJacobian cj = groundContactJacobian(setup_.ground, setup_.contact, c.radius_m, p, v);
    if (cj.d_velocity.isZero()) continue;
    const Eigen::Vector3d f = groundContactForce(setup_.ground, setup_.contact, c.radius_m, p, v).force_n;
    coupling.middleCols(nv_, nv_) += scratch_jacobian_.transpose() * cj.d_velocity * scratch_jacobian_;
    // d p_c / d offset = J_c at the anchor, where every restart re-centres the offset.
    if (closed_form) coupling.leftCols(nv_) += scratch_jacobian_.transpose() * cj.d_position * scratch_jacobian_;
    contact_work.segment(nv_, nv_) += (f.transpose() + v.transpose() * cj.d_velocity) * scratch_jacobian_;
  }
  for (size_t i = 0; i < setup_.actuators.size(); ++i) {
    const JointActuatorSpec& a = setup_.actuators[i];
    const int dof = actuator_dof_[i], first = actuator_state_[i], nx = a.stateCount();
    const double theta = d->qpos[actuator_qpos_[i]], rate = scratch_qvel_(dof);
    const double command = limitedCommand(a, held.torque_n_m(static_cast<int>(i)), rate, nullptr);
    Eigen::VectorXd x = y.segment(first, nx), base(nx), moved(nx);
    actuatorDerivative(a, x.data(), command, theta, rate, base.data());
    const double tau0 = actuatorTorque(a, x.data(), command, theta);
    // Forward differences of the actuator's own (cheap, pure) functions.
    auto step = [](double v) { return 1e-7 * std::max(1.0, std::abs(v)); };
    const double drate = step(rate);
    // Actuator work tau theta': its row.
    jac(integrals_ + 1, nv_ + dof) += tau0;
    actuatorDerivative(a, x.data(), command, theta, rate + drate, moved.data());
    jac.block(first, nv_ + dof, nx, 1) = (moved - base) / drate;
    if (closed_form) {  // the joint angle's column: a series spring's torque and its motor's force
      const double dtheta = step(theta);
      actuatorDerivative(a, x.data(), command, theta + dtheta, rate, moved.data());
      jac.block(first, dof, nx, 1) = (moved - base) / dtheta;
      coupling(dof, dof) += (actuatorTorque(a, x.data(), command, theta + dtheta) - tau0) / dtheta;
    }
    for (int k = 0; k < nx; ++k) {
      const double dx = step(x(k));
      x(k) += dx;
      const double dtau_dx = (actuatorTorque(a, x.data(), command, theta) - tau0) / dx;
      coupling(dof, first + k) += dtau_dx;
      jac(integrals_ + 1, first + k) += rate * dtau_dx;
      actuatorDerivative(a, x.data(), command, theta, rate, moved.data());
      jac.block(first, first + k, nx, 1) = (moved - base) / dx;
      x(k) -= dx;
    }
  }
  // Column-major: each column of `coupling` is one right-hand side of M x = b for mj_solveM.
  Eigen::MatrixXd accel(nv_, coupling.cols());
  mj_solveM(m, data_.mj(), accel.data(), coupling.data(), static_cast<int>(coupling.cols()));
  jac.block(nv_, nv_, nv_, nv_ + n_act) = accel.rightCols(nv_ + n_act);
  if (closed_form) jac.block(nv_, 0, nv_, nv_) = accel.leftCols(nv_);
}

void RobotSystem::roots(double, ConstState y, Eigen::Ref<Eigen::VectorXd> g) {
  setKinematics(y, /*dynamics=*/false);
  scratch_qvel_ = y.segment(nv_, nv_);
  computeContactForces(scratch_qvel_, nullptr);
  for (size_t c = 0; c < contact_forces_.size(); ++c) {
    g(2 * c) = contact_forces_[c].gap_m;
    g(2 * c + 1) = contact_forces_[c].normal_law_n;
  }
}

long RobotSystem::contactMode(double, ConstState y) {
  setKinematics(y, /*dynamics=*/false);
  scratch_qvel_ = y.segment(nv_, nv_);
  computeContactForces(scratch_qvel_, nullptr);
  long mode = 0;
  for (size_t c = 0; c < contact_forces_.size(); ++c)
    if (contact_forces_[c].in_contact()) mode |= 1L << c;
  return mode;
}

double RobotSystem::jointInertia(int actuator_index, ConstState y) {
  setKinematics(y);
  const int dof = actuator_dof_[actuator_index];
  return data_.massMatrix()(dof, dof);
}

Sensors RobotSystem::sensors(double t, ConstState y) {
  setKinematics(y, /*dynamics=*/false);
  return sensor_map_.read(data_.mj(), t, contactForces());
}

PlantSnapshot RobotSystem::snapshot(double t, const Eigen::VectorXd& y, const Command* held) { return evaluate(t, y, held); }

double RobotSystem::lyapunov(double t, const Eigen::VectorXd& y, const Command* held) {
  return lyapunov(evaluate(t, y, held), held);
}

double RobotSystem::lyapunov(const PlantSnapshot& p, const Command* held) const {
  // The virtual energies belong to the state, not to a held sample: evaluate them now.
  const double virtual_energy = held ? controller_.evaluate(p.sensors).virtual_energy_j : p.command.virtual_energy_j;
  return p.kinetic_j + p.gravity_potential_j + virtual_energy + p.actuator_energy_j;
}

double RobotSystem::lyapunovRate(double t, const Eigen::VectorXd& y, const Command* held) {
  Eigen::VectorXd ydot(stateSize());
  if (!derivatives(t, y, held, ydot, nullptr)) return std::nan("");
  const double h = 1e-6;
  return (lyapunov(t + h, y + h * ydot, held) - lyapunov(t - h, y - h * ydot, held)) / (2.0 * h);
}

}  // namespace vmc
