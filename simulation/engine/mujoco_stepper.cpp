#include "simulation/engine/mujoco_stepper.hpp"

#include "simulation/engine/sensor_map.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "simulation/engine/trace_recorder.hpp"

// One control period = one MuJoCo step, unpacked the way mj_step1 / mj_step2 are:
//   mj_step1                      kinematics, collision, constraint rows at t_k
//   solve(held torques)           accelerations and contact forces under the torque still applied
//                                 -> the contact switches read that force (what a switch reads at
//                                 the sample instant, before the new command reaches the motors)
//   controller update + evaluate  the new command (zero-order hold over the step)
//   solve(new torques)            the dynamics the step integrates; the trace snapshot reads it
//   mj_checkAcc, mj_Euler         MuJoCo's semi-implicit Euler (implicit in any joint damping)
// The second solve plus the integration is mj_step2, so the motion is MuJoCo's own stepping; the
// first costs one extra constraint solve per step (the position stage is shared).
//
// Why Euler: it is MuJoCo's default, what its soft-contact defaults (solref time constant 0.02 s
// >= 2 steps) are meant for, one dynamics evaluation per step, and the only integrator the split
// mj_step1 / mj_step2 stepping a sampled controller needs offers (mj_step2 treats RK4 as Euler).
// `implicit` only adds something for joint damping, which Euler already integrates implicitly
// and our models do not have; `implicitfast` does not exist in 2.2.2.

namespace vmc {

namespace {

/// The first NaN, inf or |x| > mjMAXVAL (1e10) in x, described, or "". The criterion of MuJoCo's
/// mj_checkPos / checkVel / checkAcc, checked first so that MuJoCo never gets to reset the data
/// (and append to MUJOCO_LOG.TXT in the working directory) on a state we already know is bad.
std::string badValues(const char* name, const mjtNum* x, int n, double t_s) {
  for (int i = 0; i < n; ++i)
    if (mju_isBad(x[i]))
      return std::string("bad ") + name + "[" + std::to_string(i) + "] = " + std::to_string(x[i]) +
             " (NaN, inf or beyond 1e10) at t = " + std::to_string(t_s) + " s";
  return "";
}

/// MuJoCo's own checks reset the data and count a warning: the only trace they leave (a
/// backstop behind badValues()).
struct WarningCounts {
  int qpos = 0, qvel = 0, qacc = 0;
  explicit WarningCounts(const mjData* d)
      : qpos(d->warning[mjWARN_BADQPOS].number), qvel(d->warning[mjWARN_BADQVEL].number),
        qacc(d->warning[mjWARN_BADQACC].number) {}
};

std::string timeText(double t_s) { return "t = " + std::to_string(t_s) + " s"; }

/// What MuJoCo's checks found since `before`, or "" when nothing.
std::string badValueReport(const mjData* d, const WarningCounts& before, double t_s) {
  const WarningCounts now(d);
  auto report = [&](const char* what, int warning, const char* index) {
    return std::string("MuJoCo found a bad ") + what + " (NaN, inf or beyond 1e10) at " + index + " " +
           std::to_string(d->warning[warning].lastinfo) + " at " + timeText(t_s) + " and reset its state";
  };
  if (now.qpos > before.qpos) return report("qpos", mjWARN_BADQPOS, "coordinate");
  if (now.qvel > before.qvel) return report("qvel", mjWARN_BADQVEL, "DOF");
  if (now.qacc > before.qacc) return report("qacc", mjWARN_BADQACC, "DOF");
  return "";
}

/// The setup with the model reloaded for native stepping and the actuators matched to the
/// controller (as RobotSystem matches them).
RobotSetup nativeSetup(const RobotSetup& setup, const Controller& controller, double timestep_s) {
  if (!setup.model) throw std::invalid_argument("simulateMujoco: the setup has no model");
  RobotSetup s = setup;
  s.model = RobotModel::shared(setup.model->path(), /*mujoco_contacts=*/true)->withNativeStepping(timestep_s);
  matchActuatorsToController(s.actuators, controller);
  return s;
}

/// RK4 sub-steps for an actuator over one step: at least 4, and enough that w h / n <= 0.5 for
/// its fastest mode (SEA force loop w_n, bandlimited w_b; 2 pi 20 Hz at 1 ms is 0.03 per sub-step).
int actuatorSubsteps(const JointActuatorSpec& a, double h_s) {
  double w = 0.0;
  if (a.kind == ActuatorKind::kSea) w = a.sea_natural_frequency_rad_s;
  if (a.kind == ActuatorKind::kBandlimited) w = a.bandwidth_rad_s;
  return std::max(4, static_cast<int>(std::ceil(w * h_s / 0.5)));
}

/// MuJoCo's plant: sensors, actuators and contact forces over one mjData.
class NativePlant {
 public:
  NativePlant(const RobotSetup& setup, const Eigen::VectorXd& qpos0, const Eigen::VectorXd& qvel0);

  /// Position and velocity stages at the current state; "" or why the state is bad.
  std::string beginStep(double t_s);
  /// Contact forces under the torques still applied, and the sensors they give.
  Sensors sensors(double t_s);
  /// Applies the command's torques, solves the dynamics the step integrates, reports them.
  PlantSnapshot snapshot(const Sensors& sensors, const Command& command);
  /// Actuator and contact power over the step about to be taken (after snapshot()), with the
  /// step's mean velocity v_k + h/2 qacc_k: the velocity semi-implicit Euler's kinetic-energy
  /// change sees, so the rectangle rule's work closes the energy balance to O(h^2) (with v_k
  /// alone, an impact's work is off by h f qacc / 2 per step: 7 % for the dropped ball).
  std::array<double, 2> stepPowers(const PlantSnapshot& p) const;
  /// Actuator states over the step (joint moving at its sampled rate), then MuJoCo's Euler step.
  std::string advance(const PlantSnapshot& p, double t_s);
  double timestep() const { return data_.model().mj()->opt.timestep; }

 private:
  void solve(const Eigen::VectorXd& joint_torque_n_m);
  Eigen::VectorXd appliedTorques(const Eigen::VectorXd& limited) const;
  void assignGeomsToSites();
  struct Wrench {
    Eigen::Vector3d force_n, torque_n_m;  ///< on geom2, world frame
    double normal_n = 0.0;
  };
  Wrench contactWrench(int contact) const;
  std::vector<ContactForce> contactForces() const;
  double contactPower(const Eigen::VectorXd& qvel) const;
  void advanceActuator(size_t i, double command, double theta, double rate);

  const RobotSetup& setup_;
  RobotData data_;
  std::vector<ContactPointSpec> contacts_;
  std::vector<int> geom_site_;  ///< per geom: the contact point (index in contacts_) it belongs to, or -1
  std::vector<int> actuator_dof_, actuator_qpos_, actuator_state_, wrench_body_;
  SensorMap sensor_map_;
  double t_s_ = 0.0;                ///< time of the step begun last (external wrenches are held over it)
  double external_power_w_ = 0.0;   ///< of the external wrenches, at the last solve()
  Eigen::VectorXd actuator_x_;     ///< all actuators' own states, concatenated
  Eigen::VectorXd held_command_;   ///< limited command of the previous step (zero before the first)
};

NativePlant::NativePlant(const RobotSetup& setup, const Eigen::VectorXd& qpos0, const Eigen::VectorXd& qvel0)
    : setup_(setup), data_(setup.model) {
  const RobotModel& model = *setup.model;
  const mjModel* m = model.mj();
  if (qpos0.size() != m->nq || qvel0.size() != m->nv)
    throw std::invalid_argument("initial state has " + std::to_string(qpos0.size()) + " positions and " +
                                std::to_string(qvel0.size()) + " velocities; the model needs " + std::to_string(m->nq) +
                                " and " + std::to_string(m->nv));
  int next = 0;
  for (const auto& a : setup.actuators) {
    actuator_dof_.push_back(model.dofAddress(a.joint));
    actuator_qpos_.push_back(model.qposAddress(a.joint));
    actuator_state_.push_back(next);
    next += a.stateCount();
  }
  contacts_ = model.contactPoints(setup.contact_sites);
  assignGeomsToSites();
  for (const ExternalWrench& w : setup.external_wrenches) {
    if (!w.wrench) throw std::invalid_argument("external wrench on '" + w.body + "' has no function of time");
    wrench_body_.push_back(model.bodyId(w.body));
  }
  std::vector<std::string> joints;
  for (const auto& a : setup.actuators) joints.push_back(a.joint);
  sensor_map_ = SensorMap::of(model, joints, setup.pitch_joint, setup.attitude_joint, setup.contact_switch_threshold_n);
  mjData* d = data_.mj();
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos0;
  Eigen::Map<Eigen::VectorXd>(d->qvel, m->nv) = qvel0;
  d->time = 0.0;
  actuator_x_ = Eigen::VectorXd::Zero(next);
  held_command_ = Eigen::VectorXd::Zero(static_cast<int>(setup.actuators.size()));
  for (size_t i = 0; i < setup.actuators.size(); ++i)  // at rest holding zero torque, as simulate()
    actuatorInitialState(setup.actuators[i], 0.0, qpos0(actuator_qpos_[i]), qvel0(actuator_dof_[i]),
                         actuator_x_.data() + actuator_state_[i]);
}

std::string NativePlant::beginStep(double t_s) {
  const mjModel* m = data_.model().mj();
  mjData* d = data_.mj();
  if (std::string bad = badValues("qpos", d->qpos, m->nq, t_s); !bad.empty()) return bad;
  if (std::string bad = badValues("qvel", d->qvel, m->nv, t_s); !bad.empty()) return bad;
  const WarningCounts before(d);
  mj_step1(m, d);
  t_s_ = t_s;
  return badValueReport(d, before, t_s);
}

void NativePlant::solve(const Eigen::VectorXd& joint_torque_n_m) {
  const mjModel* m = data_.model().mj();
  mjData* d = data_.mj();
  mju_zero(d->qfrc_applied, m->nv);  // MuJoCo never clears either
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  for (size_t i = 0; i < actuator_dof_.size(); ++i) d->qfrc_applied[actuator_dof_[i]] += joint_torque_n_m(i);
  // External wrenches at the step's start time, held over the step (as the controller's torques).
  external_power_w_ = 0.0;
  if (!wrench_body_.empty()) {
    Eigen::VectorXd force = Eigen::VectorXd::Zero(m->nv), scratch;
    const Eigen::VectorXd qvel = Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv);
    for (size_t i = 0; i < wrench_body_.size(); ++i)
      external_power_w_ += externalWrenchForce(data_, wrench_body_[i], setup_.external_wrenches[i].wrench(t_s_), qvel, force, scratch);
    Eigen::Map<Eigen::VectorXd>(d->qfrc_applied, m->nv) += force;
  }
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
}

Eigen::VectorXd NativePlant::appliedTorques(const Eigen::VectorXd& limited) const {
  const mjData* d = data_.mj();
  Eigen::VectorXd tau(limited.size());
  for (int i = 0; i < limited.size(); ++i)
    tau(i) = actuatorTorque(setup_.actuators[i], actuator_x_.data() + actuator_state_[i], limited(i),
                            d->qpos[actuator_qpos_[i]]);
  return tau;
}

/// Each colliding geom of a body that carries contact sites belongs to the site nearest its
/// centre (body frame): a body with one site collects all its geoms, a body with several (the
/// foot model's toe link: ball and toe tip) has each site read its own sphere.
void NativePlant::assignGeomsToSites() {
  const mjModel* m = data_.model().mj();
  geom_site_.assign(m->ngeom, -1);
  for (int g = 0; g < m->ngeom; ++g) {
    if (!(m->geom_contype[g] || m->geom_conaffinity[g])) continue;
    double nearest_m = std::numeric_limits<double>::infinity();
    for (size_t s = 0; s < contacts_.size(); ++s) {
      const int site = contacts_[s].site_id;
      if (m->site_bodyid[site] != m->geom_bodyid[g]) continue;
      const double distance_m = (Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * g) -
                                 Eigen::Map<const Eigen::Vector3d>(m->site_pos + 3 * site)).norm();
      if (distance_m < nearest_m) {
        nearest_m = distance_m;
        geom_site_[g] = static_cast<int>(s);
      }
    }
  }
  for (size_t s = 0; s < contacts_.size(); ++s)
    if (std::find(geom_site_.begin(), geom_site_.end(), static_cast<int>(s)) == geom_site_.end())
      throw std::invalid_argument("contact site '" + contacts_[s].site + "' has no colliding geom on its body: MuJoCo's " +
                                  "contacts can never press it");
}

/// mj_contactForce gives the force on geom2 in the contact frame (rows: the normal, from geom1
/// to geom2, then the two tangents); geom1 feels the opposite.
NativePlant::Wrench NativePlant::contactWrench(int contact) const {
  const mjData* d = data_.mj();
  const mjContact& c = d->contact[contact];
  if (c.efc_address < 0) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0};  // excluded
  mjtNum local[6];
  mj_contactForce(data_.model().mj(), d, contact, local);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(c.frame);
  return {frame.transpose() * Eigen::Map<const Eigen::Vector3d>(local),
          frame.transpose() * Eigen::Map<const Eigen::Vector3d>(local + 3), local[0]};
}

/// Per contact site: the sum over MuJoCo's contacts of its geoms (world frame, on the robot);
/// gap above the flat floor z = 0. normal_law_n has no separate meaning here: the normal force.
std::vector<ContactForce> NativePlant::contactForces() const {
  const mjData* d = data_.mj();
  std::vector<ContactForce> out(contacts_.size());
  for (int i = 0; i < d->ncon; ++i) {
    const int sites[2] = {geom_site_[d->contact[i].geom2], geom_site_[d->contact[i].geom1]};
    if (sites[0] < 0 && sites[1] < 0) continue;
    const Wrench w = contactWrench(i);
    for (int side = 0; side < 2; ++side) {
      if (sites[side] < 0) continue;
      out[sites[side]].force_n += (side == 0 ? 1.0 : -1.0) * w.force_n;
      out[sites[side]].normal_n += w.normal_n;
    }
  }
  for (size_t s = 0; s < contacts_.size(); ++s) {
    out[s].normal_law_n = out[s].normal_n;
    out[s].gap_m = d->site_xpos[3 * contacts_[s].site_id + 2] - contacts_[s].radius_m;
  }
  return out;
}

/// Power of every contact force and torque on the robot's bodies at the contact point, for a
/// velocity of the current configuration.
double NativePlant::contactPower(const Eigen::VectorXd& qvel) const {
  const mjModel* m = data_.model().mj();
  const mjData* d = data_.mj();
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jac_p(3, m->nv), jac_r(3, m->nv);
  double power = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const Wrench w = contactWrench(i);
    for (const auto& [geom, sign] : {std::pair{c.geom2, 1.0}, std::pair{c.geom1, -1.0}}) {
      const int body = m->geom_bodyid[geom];
      if (body == 0) continue;  // the world does not move
      mj_jac(m, d, jac_p.data(), jac_r.data(), c.pos, body);
      power += sign * (w.force_n.dot(jac_p * qvel) + w.torque_n_m.dot(jac_r * qvel));
    }
  }
  return power;
}

Sensors NativePlant::sensors(double t_s) {
  solve(appliedTorques(held_command_));
  return sensor_map_.read(data_.mj(), t_s, contactForces());
}

PlantSnapshot NativePlant::snapshot(const Sensors& sensors, const Command& command) {
  const RobotModel& model = data_.model();
  const mjData* d = data_.mj();
  const int n = static_cast<int>(setup_.actuators.size());
  if (command.torque_n_m.size() != n)
    throw std::logic_error("controller returned " + std::to_string(command.torque_n_m.size()) + " torques for " +
                           std::to_string(n) + " joints");
  PlantSnapshot p;
  p.sensors = sensors;
  p.command = command;
  p.qpos = Eigen::Map<const Eigen::VectorXd>(d->qpos, model.nq());
  p.qvel = Eigen::Map<const Eigen::VectorXd>(d->qvel, model.nv());
  p.limited_torque.resize(n);
  p.saturated.assign(n, false);
  for (int i = 0; i < n; ++i) {
    bool sat = false;
    p.limited_torque(i) = limitedCommand(setup_.actuators[i], command.torque_n_m(i), p.qvel(actuator_dof_[i]), &sat);
    p.saturated[i] = sat;
  }
  p.applied_torque = appliedTorques(p.limited_torque);
  for (int i = 0; i < n; ++i) {
    const auto& a = setup_.actuators[i];
    const double theta = p.qpos(actuator_qpos_[i]), rate = p.qvel(actuator_dof_[i]);
    const double* x = actuator_x_.data() + actuator_state_[i];
    p.actuator_power_w += p.applied_torque(i) * rate;
    p.motor_power_w += motorPower(a, x, p.limited_torque(i), theta, rate);
    p.actuator_energy_j += actuatorStoredEnergy(a, x, p.limited_torque(i), theta);
  }
  solve(p.applied_torque);
  p.external_power_w = external_power_w_;
  p.contacts = contactForces();
  p.contact_power_w = contactPower(p.qvel);
  p.kinetic_j = data_.kineticEnergy();  // qM from mj_step1, qvel at t_k
  p.gravity_potential_j = data_.gravityPotential();
  p.qacc = Eigen::Map<const Eigen::VectorXd>(d->qacc, model.nv());
  return p;
}

/// RK4 with the command held and the joint moving at its sampled rate: the actuator's force loop
/// (2 pi 20 Hz) is resolved inside the step; the rigid body sees the actuator torque of t_k held
/// over the step (an explicit, one-step-lagged coupling, as a sampled controller would impose).
void NativePlant::advanceActuator(size_t i, double command, double theta, double rate) {
  const JointActuatorSpec& a = setup_.actuators[i];
  const int n = a.stateCount();
  if (n == 0) return;
  const double h = timestep();
  const int substeps = actuatorSubsteps(a, h);
  const double dt = h / substeps;
  Eigen::Map<Eigen::VectorXd> x(actuator_x_.data() + actuator_state_[i], n);
  auto f = [&](double s, const Eigen::VectorXd& state) {
    Eigen::VectorXd rate_of_state(n);
    actuatorDerivative(a, state.data(), command, theta + rate * s, rate, rate_of_state.data());
    return rate_of_state;
  };
  for (int j = 0; j < substeps; ++j) {
    const double s = j * dt;
    const Eigen::VectorXd x0 = x;
    const Eigen::VectorXd k1 = f(s, x0);
    const Eigen::VectorXd k2 = f(s + 0.5 * dt, x0 + 0.5 * dt * k1);
    const Eigen::VectorXd k3 = f(s + 0.5 * dt, x0 + 0.5 * dt * k2);
    const Eigen::VectorXd k4 = f(s + dt, x0 + dt * k3);
    x = x0 + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
}

std::array<double, 2> NativePlant::stepPowers(const PlantSnapshot& p) const {
  const Eigen::VectorXd mean_qvel = p.qvel + 0.5 * timestep() * p.qacc;
  double actuator_w = 0.0;
  for (size_t i = 0; i < actuator_dof_.size(); ++i) actuator_w += p.applied_torque(i) * mean_qvel(actuator_dof_[i]);
  return {actuator_w, contactPower(mean_qvel)};
}

std::string NativePlant::advance(const PlantSnapshot& p, double t_s) {
  const mjModel* m = data_.model().mj();
  mjData* d = data_.mj();
  if (std::string bad = badValues("qacc", d->qacc, m->nv, t_s); !bad.empty()) {
    if (!p.applied_torque.allFinite())
      bad += ": the applied actuator torques are not finite (the controller's command " +
             std::string(p.command.torque_n_m.allFinite() ? "is finite)" : "is not)");
    return bad;
  }
  const WarningCounts before(d);
  mj_checkAcc(m, d);
  if (std::string bad = badValueReport(d, before, t_s); !bad.empty()) return bad;
  for (size_t i = 0; i < setup_.actuators.size(); ++i)
    advanceActuator(i, p.limited_torque(i), p.qpos(actuator_qpos_[i]), p.qvel(actuator_dof_[i]));
  held_command_ = p.limited_torque;
  mj_Euler(m, d);
  return "";
}

/// Touchdown / lift-off events from the contact switches' change since the previous step.
void recordSwitchEvents(const std::vector<bool>& before, const std::vector<bool>& now, double t_s,
                        const std::vector<std::string>& sites, std::vector<ContactEvent>& events) {
  for (size_t c = 0; c < now.size() && c < before.size(); ++c)
    if (now[c] != before[c]) events.push_back({t_s, sites[c], now[c]});
}

}  // namespace

SimulationResult simulateMujoco(const RobotSetup& setup_in, Controller& controller, const Eigen::VectorXd& qpos0,
                                const Eigen::VectorXd& qvel0, const SimulationOptions& o) {
  validate(o);
  const auto wall_start = std::chrono::steady_clock::now();
  const double period = o.control_period_s;
  const double h = o.mujoco_timestep_s > 0.0 ? o.mujoco_timestep_s : period;
  const long substeps = std::lround(period / h);  // validate(o): the timestep divides the period
  const RobotSetup setup = nativeSetup(setup_in, controller, h);
  NativePlant plant(setup, qpos0, qvel0);
  TraceRecorder recorder(setup, controller, o.trace_points, o.extra_columns);
  SimulationResult result;
  result.t_end_s = o.t_end_s;
  const long ticks = std::lround(o.t_end_s / period);
  const long trace_every = std::max(1L, std::lround(o.trace_period_s / period));
  const long progress_every = std::max(1L, ticks / 100);
  std::array<double, 3> integrals{0.0, 0.0, 0.0};  // dissipated, actuator work, contact work (J)
  std::vector<bool> switches;
  bool ok = true;
  auto fail = [&](const std::string& why) {
    result.failure = why;
    ok = false;
  };
  for (long k = 0; k <= ticks && ok; ++k) {
    const double t_k = k * period;
    try {
      if (std::string bad = plant.beginStep(t_k); !bad.empty()) {
        fail(bad);
        break;
      }
      const Sensors s = plant.sensors(t_k);
      controller.update(s);
      const Command command = controller.evaluate(s);
      PlantSnapshot p = plant.snapshot(s, command);
      if (k > 0) recordSwitchEvents(switches, s.foot_contact, t_k, setup.contact_sites, result.events);
      switches = s.foot_contact;
      if (k % trace_every == 0 || k == ticks) {
        // The command was evaluated at this very state: its virtual energy is the state's.
        const double v = o.energy_audit ? p.kinetic_j + p.gravity_potential_j + p.command.virtual_energy_j + p.actuator_energy_j
                                        : std::nan("");
        recorder.record(t_k, controller.discreteState(), p, v, std::nan(""), integrals,
                        o.extra_values ? o.extra_values(p) : std::vector<double>{});
        if (o.stop_condition) result.stop_reason = o.stop_condition(p);
      }
      result.t_reached_s = t_k;
      if (!result.stop_reason.empty() || k == ticks) break;
      if (o.progress && k % progress_every == 0) o.progress(static_cast<double>(k) / ticks);
      // MuJoCo's steps over the control period, the command held (zero-order hold).
      for (long j = 0; j < substeps && ok; ++j) {
        const double t_j = t_k + j * h;
        if (j > 0) {
          if (std::string bad = plant.beginStep(t_j); !bad.empty()) {
            fail(bad);
            break;
          }
          p = plant.snapshot(s, command);
        }
        const std::array<double, 2> step_powers_w = plant.stepPowers(p);
        if (std::string bad = plant.advance(p, t_j); !bad.empty()) {
          fail(bad);
          break;
        }
        // Rectangle rule over the step: the held command's dissipation, and the powers at the
        // step's mean velocity (stepPowers).
        integrals[0] += h * p.command.virtual_dissipation_w;
        integrals[1] += h * step_powers_w[0];
        integrals[2] += h * step_powers_w[1];
        ++result.stats.steps;
      }
    } catch (const std::exception& e) {
      fail(std::string(e.what()) + " at " + timeText(t_k));
      break;
    }
  }
  result.complete = ok;
  result.integrator = "mujoco-euler";
  result.stats.rhs_evals = result.stats.steps;  // one dynamics evaluation (mj_step) per step
  result.trace = recorder.take();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (o.progress) o.progress(1.0);
  return result;
}

}  // namespace vmc
