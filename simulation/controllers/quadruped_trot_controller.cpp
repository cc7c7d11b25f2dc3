#include "simulation/controllers/quadruped_trot_controller.hpp"

#include <algorithm>
#include <cmath>

#include "models/parameter_error.hpp"
#include "virtual_models/components.hpp"

namespace vmc {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::array<Leg, 4> kLegs = {Leg::FL, Leg::FR, Leg::HL, Leg::HR};
int index(Leg leg) { return static_cast<int>(leg); }

/// A rate limiter step: x moved toward target by at most rate dt.
double toward(double x, double target, double rate, double dt) {
  const double step = rate * dt;
  return std::isfinite(step) ? x + std::clamp(target - x, -step, step) : target;
}

/// The feet in {O_b} (eq 1) and their rates J q_dot (the derivative of body-frame coordinates).
struct LegKinematics {
  std::array<Eigen::Vector3d, 4> q, q_dot, p, v;
};
LegKinematics legKinematics(const QuadrupedGeometry& g, const Sensors& s) {
  LegKinematics k;
  for (Leg leg : kLegs) {
    const int i = index(leg);
    k.q[i] = legJoints(s, leg);
    k.q_dot[i] = legJointRates(s, leg);
    k.p[i] = footPosition(g, leg, k.q[i]);
    k.v[i] = legJacobian(g, leg, k.q[i]) * k.q_dot[i];
  }
  return k;
}

bool isFront(Leg leg) { return leg == Leg::FL || leg == Leg::FR; }

/// Eqs 20-21 over the support feet (one pair, or both while standing: the front and hind means)
/// and their rates.
struct SupportMeasures {
  double psi = 0.0, psi_dot = 0.0, h = 0.0, h_dot = 0.0;
};
SupportMeasures supportMeasures(const LegKinematics& legs, const std::vector<std::array<Leg, 2>>& pairs) {
  Eigen::Vector3d pf = Eigen::Vector3d::Zero(), ph = pf, vf = pf, vh = pf;
  for (const auto& pair : pairs)
    for (Leg leg : pair) {
      (isFront(leg) ? pf : ph) += legs.p[index(leg)] / pairs.size();
      (isFront(leg) ? vf : vh) += legs.v[index(leg)] / pairs.size();
    }
  SupportMeasures m;
  m.psi = pseudoPitch(pf, ph);
  const double dx = pf.x() - ph.x(), dz = pf.z() - ph.z();
  m.psi_dot = (dx * (vf.z() - vh.z()) - dz * (vf.x() - vh.x())) / std::max(1e-9, dx * dx + dz * dz);
  m.h = -(pf.z() + ph.z()) / 2.0;
  m.h_dot = -(vf.z() + vh.z()) / 2.0;
  return m;
}

std::vector<std::array<Leg, 2>> supportPairs(const TrotGait& gait) {
  if (gait.standing()) return {TrotGait::pairA(), TrotGait::pairB()};
  return {gait.supportPair()};
}
}  // namespace

void validate(const TrotControllerParameters& p) {
  validate(p.geometry);
  requirePositive("mass", p.mass_kg, "kg");
  requireNonNegative("gravity", p.gravity_m_s2, "m/s^2");
  requirePositive("swing_time", p.swing_time_s, "s");
  requirePositive("stance_time", p.stance_time_s, "s");
  requirePositive("height", p.height_m, "m");
  const double reach = p.geometry.h + p.geometry.a0 + p.geometry.a1 + p.geometry.a2;
  if (p.height_m >= 0.98 * reach) throw ParameterError("height", p.height_m, "must be below 98 % of the legs' reach (" + std::to_string(reach) + " m)");
  if (!(p.apex_z_m < 0.0 && -p.apex_z_m > p.geometry.h)) throw ParameterError("apex_z", p.apex_z_m, "must be below the hips (< -h, m)");
  requireNonNegative("stand_time", p.stand_time_s, "s");
  requirePositive("velocity_filter", p.velocity_filter_s, "s");
  requireNonNegative("switch_blend", p.switch_blend_s, "s");
  if (!(p.max_acceleration_m_s2 > 0.0)) throw ParameterError("max_acceleration", p.max_acceleration_m_s2, "must be > 0 (m/s^2; infinity: steps)");
  if (!(p.max_yaw_acceleration_rad_s2 > 0.0))
    throw ParameterError("max_yaw_acceleration", p.max_yaw_acceleration_rad_s2, "must be > 0 (rad/s^2; infinity: steps)");
  const TrotGains& k = p.gains;
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, double>>{{"k_roll", k.k_roll_n_m_per_rad}, {"b_roll", k.b_roll_n_m_s_per_rad},
                                                   {"k_pitch", k.k_pitch_n_m_per_rad}, {"b_pitch", k.b_pitch_n_m_s_per_rad},
                                                   {"k_height", k.k_height_n_per_m}, {"b_height", k.b_height_n_s_per_m},
                                                   {"k_vx", k.k_vx_n_s_per_m}, {"k_wz", k.k_wz_n_m_s_per_rad},
                                                   {"k_vy", k.k_vy_s}, {"swing_kx", k.swing_k_n_per_m.x()},
                                                   {"swing_ky", k.swing_k_n_per_m.y()}, {"swing_kz", k.swing_k_n_per_m.z()},
                                                   {"swing_bx", k.swing_b_n_s_per_m.x()}, {"swing_by", k.swing_b_n_s_per_m.y()},
                                                   {"swing_bz", k.swing_b_n_s_per_m.z()}, {"swing_kz_landing", k.swing_k_z_landing_n_per_m}})
    requireNonNegative(name, value, "gain");
  for (size_t i = 0; i < p.commands.size(); ++i) {
    const TrotCommand& c = p.commands[i];
    const std::string f = "commands[" + std::to_string(i) + "]";
    if (!std::isfinite(c.t_start_s) || (i > 0 && c.t_start_s < p.commands[i - 1].t_start_s))
      throw ParameterError(f + ".t_start", c.t_start_s, "must be finite and not before the previous command's");
    if (!std::isfinite(c.vx_m_s) || !std::isfinite(c.vy_m_s) || !std::isfinite(c.wz_rad_s))
      throw ParameterError(f, "speeds must be finite numbers");
    if (!std::isnan(c.apex_z_m) && !(c.apex_z_m < -p.geometry.h)) throw ParameterError(f + ".apex_z", c.apex_z_m, "must be below the hips (< -h, m)");
  }
}

std::vector<std::string> quadrupedJointNames() {
  std::vector<std::string> j;
  for (Leg leg : kLegs)
    for (const char* joint : {"_hip_roll", "_hip_pitch", "_knee"}) j.push_back(legName(leg) + joint);
  return j;
}

std::vector<std::string> quadrupedFootSites() {
  std::vector<std::string> s;
  for (Leg leg : kLegs) s.push_back(legName(leg) + "_foot");
  return s;
}

FootSpringResult footSpringDamper(const QuadrupedGeometry& g, Leg leg, const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot,
                                  const Eigen::Vector3d& p_set, const Eigen::Vector3d& v_set, const Eigen::Vector3d& k,
                                  const Eigen::Vector3d& b) {
  const SerialChain chain = legChain(g, leg, q);
  const Eigen::Vector3d v = chain.J * q_dot;
  const SpringDamper spring(k.asDiagonal().toDenseMatrix(), b.asDiagonal().toDenseMatrix(),
                            {[p_set](double) { return Eigen::VectorXd(p_set); }, [v_set](double) { return Eigen::VectorXd(v_set); }});
  FootSpringResult r;
  r.force_n = spring.force(chain.X, v, 0.0);
  r.torque_n_m = jointTorques(chain, r.force_n);  // eq 37 (eq 2.7 with {A} = {O_b})
  r.energy_j = spring.storedEnergy(chain.X, 0.0);
  r.dissipation_w = spring.dissipatedPower(chain.X, v, 0.0);
  return r;
}

QuadrupedTrotController::QuadrupedTrotController(TrotControllerParameters p)
    : p_(std::move(p)), gait_(p_.swing_time_s, p_.stand_time_s) {
  validate(p_);
  for (auto& h : hold_) h.setZero();
}

std::vector<std::string> QuadrupedTrotController::diagnosticNames() const {
  std::vector<std::string> n = {"v_x_est_m_s", "v_y_est_m_s", "v_z_est_m_s", "w_z_gyro_rad_s", "roll_rad", "pitch_rad",
                                "psi_y_rad", "h_m", "v_x_cmd_m_s", "v_y_cmd_m_s", "w_z_cmd_rad_s", "apex_z_m",
                                "F_x_n", "F_z_n", "T_x_n_m", "T_y_n_m", "T_z_n_m", "swing_t_s"};
  for (Leg leg : kLegs)
    for (const char* axis : {"_x_set_m", "_y_set_m", "_z_set_m"}) n.push_back(legName(leg) + axis);
  return n;
}

const TrotCommand& QuadrupedTrotController::scheduled(double t) const {
  static const TrotCommand in_place;
  const TrotCommand* now = &in_place;
  for (const TrotCommand& c : p_.commands)
    if (c.t_start_s <= t) now = &c;
  return *now;
}

double QuadrupedTrotController::apexNow(double t) const {
  const double z = scheduled(t).apex_z_m;
  return std::isnan(z) ? p_.apex_z_m : z;
}

Eigen::Vector2d QuadrupedTrotController::landingPoint(const Sensors& s, Leg leg) const {
  Eigen::Vector2d target =
      footPlacement(p_.geometry, leg, command_.x(), velocity_m_s_.y(), command_.y(), p_.stance_time_s, p_.gains.k_vy_s);
  if (p_.gravity_neutral_point) {
    const Eigen::Vector3d down = attitudeFromQuaternion(s.body_attitude).R_WB.transpose() * Eigen::Vector3d(0.0, 0.0, -1.0);
    if (down.z() < -0.5) target += p_.height_m / -down.z() * down.head<2>();  // within 60 degrees of the torso's -z
  }
  return target;
}

void QuadrupedTrotController::startSwing(const Sensors& s, Leg leg) {
  const Eigen::Vector3d q = legJoints(s, leg);
  SwingTrajectory& w = swing_[index(leg)];
  w.start_m = footPosition(p_.geometry, leg, q);
  w.start_velocity_m_s = legJacobian(p_.geometry, leg, q) * legJointRates(s, leg);
  w.target_m = landingPoint(s, leg);
  w.apex_z_m = apexNow(s.t_s);
  w.duration_s = p_.swing_time_s;
}

bool QuadrupedTrotController::update(const Sensors& s) {
  const double dt = std::isnan(last_update_s_) ? 0.0 : s.t_s - last_update_s_;
  const bool first = std::isnan(last_update_s_);
  last_update_s_ = s.t_s;
  std::array<bool, 4> contact{false, false, false, false};
  for (size_t i = 0; i < 4 && i < s.foot_contact.size(); ++i) contact[i] = s.foot_contact[i];

  // Leg odometry over the planted support feet (any closed foot if none), filtered.
  std::array<bool, 4> planted{};
  bool any = false;
  for (Leg leg : kLegs) any = any || (planted[index(leg)] = contact[index(leg)] && gait_.role(leg) == LegRole::kSupport);
  if (!any) planted = contact;
  if (const auto raw = legOdometry(p_.geometry, s, planted)) {
    if (first) velocity_m_s_ = *raw;
    else velocity_m_s_ += dt / (p_.velocity_filter_s + dt) * (*raw - velocity_m_s_);
  }

  // The operator's command, rate-limited.
  const TrotCommand& target = scheduled(s.t_s);
  command_.x() = toward(command_.x(), target.vx_m_s, p_.max_acceleration_m_s2, dt);
  command_.y() = toward(command_.y(), target.vy_m_s, p_.max_acceleration_m_s2, dt);
  command_.z() = toward(command_.z(), target.wz_rad_s, p_.max_yaw_acceleration_rad_s2, dt);

  std::array<LegRole, 4> before;
  for (Leg leg : kLegs) before[index(leg)] = gait_.role(leg);
  const std::vector<std::array<Leg, 2>> pairs_before = supportPairs(gait_);
  const bool changed = gait_.update(s.t_s, contact);
  if (gait_.switchedAt(s.t_s) && p_.switch_blend_s > 0.0) {
    // Bumpless transfer: eqs 20-21 from the new support pair start where the old pair's left off.
    const LegKinematics legs = legKinematics(p_.geometry, s);
    const SupportMeasures old_pair = supportMeasures(legs, pairs_before), new_pair = supportMeasures(legs, supportPairs(gait_));
    const double left = std::isnan(blend_start_s_) ? 0.0 : std::exp(-(s.t_s - blend_start_s_) / p_.switch_blend_s);
    psi_jump_rad_ = new_pair.psi - old_pair.psi + left * psi_jump_rad_;
    h_jump_m_ = new_pair.h - old_pair.h + left * h_jump_m_;
    blend_start_s_ = s.t_s;
  }
  for (Leg leg : kLegs) {
    const LegRole now = gait_.role(leg);
    if (gait_.switchedAt(s.t_s) && now == LegRole::kSwing) startSwing(s, leg);
    if (now == LegRole::kLanded && before[index(leg)] != LegRole::kLanded)
      hold_[index(leg)] = footPosition(p_.geometry, leg, legJoints(s, leg));  // stops where it touched down
    // Eq 27 from the lateral speed measured now, until the foot descends vertically (t > 3/4 T_f).
    if (now == LegRole::kSwing && gait_.swingTime(s.t_s) < 0.75 * p_.swing_time_s) swing_[index(leg)].target_m = landingPoint(s, leg);
  }
  return changed;
}

Command QuadrupedTrotController::evaluate(const Sensors& s) const {
  const QuadrupedGeometry& g = p_.geometry;
  const TrotGains& k = p_.gains;
  const TorsoAttitude att = attitudeFromQuaternion(s.body_attitude);
  const Eigen::Vector3d angle_rates = eulerRates(att, s.body_gyro_rad_s);
  const LegKinematics legs = legKinematics(g, s);

  // The support feet: one diagonal pair, or both while standing. Eqs 20-21 with the jump a pair
  // switch makes in them on uneven ground blended out (switch_blend_s).
  const std::vector<std::array<Leg, 2>> pairs = supportPairs(gait_);
  const SupportMeasures m = supportMeasures(legs, pairs);
  const double blend =
      p_.switch_blend_s > 0.0 && !std::isnan(blend_start_s_) ? std::exp(-(s.t_s - blend_start_s_) / p_.switch_blend_s) : 0.0;
  const double psi = m.psi - blend * psi_jump_rad_, psi_dot = m.psi_dot;
  const double h = m.h - blend * h_jump_m_, h_dot = m.h_dot;

  // Eqs 22-26 with the restoring sign (see the header).
  const double v_x = velocity_m_s_.x(), w_z = s.body_gyro_rad_s.z();
  Eigen::Matrix<double, 5, 1> wrench;
  wrench << k.k_vx_n_s_per_m * (command_.x() - v_x),                                       // F_x (25)
      -k.k_height_n_per_m * (h - p_.height_m) - k.b_height_n_s_per_m * h_dot,              // F_z (24)
      -k.k_roll_n_m_per_rad * att.roll_rad - k.b_roll_n_m_s_per_rad * angle_rates.x(),     // T_x (22)
      -k.k_pitch_n_m_per_rad * psi - k.b_pitch_n_m_s_per_rad * psi_dot,                    // T_y (23)
      k.k_wz_n_m_s_per_rad * (command_.z() - w_z);                                          // T_z (26)

  Command c;
  c.torque_n_m = Eigen::VectorXd::Zero(12);
  const double share = 1.0 / pairs.size();
  for (const auto& pair : pairs) {
    const Leg front = pair[0], hind = pair[1];  // pairA = (FL, HR), pairB = (FR, HL)
    try {
      const TrotSupportResult r = trotSupport(g, front, hind, legs.q[index(front)], legs.q[index(hind)], share * wrench,
                                              att.pitch_rad, share * p_.mass_kg, p_.gravity_m_s2);  // eqs 17-19
      c.torque_n_m.segment<3>(3 * index(front)) = r.torques.head<3>();
      c.torque_n_m.segment<3>(3 * index(hind)) = r.torques.tail<3>();
    } catch (const SingularConfiguration&) {
      // Feet in line with the body origin: no split exists (the robot has fallen); no torque.
    }
  }
  // Chapter 5 bookkeeping of the support components: springs (22)-(24), the weight's potential,
  // the dampers (22)-(26) (the velocity and yaw-rate forces are dampers to a moving frame).
  c.virtual_energy_j = 0.5 * k.k_roll_n_m_per_rad * att.roll_rad * att.roll_rad + 0.5 * k.k_pitch_n_m_per_rad * psi * psi +
                       0.5 * k.k_height_n_per_m * (h - p_.height_m) * (h - p_.height_m) - p_.mass_kg * p_.gravity_m_s2 * h;
  c.virtual_dissipation_w = k.b_roll_n_m_s_per_rad * angle_rates.x() * angle_rates.x() + k.b_pitch_n_m_s_per_rad * psi_dot * psi_dot +
                            k.b_height_n_s_per_m * h_dot * h_dot + k.k_vx_n_s_per_m * std::pow(v_x - command_.x(), 2) +
                            k.k_wz_n_m_s_per_rad * std::pow(w_z - command_.z(), 2);

  // The legs' own weight, which eqs 19 and 37 leave out.
  if (p_.leg_gravity_compensation) {
    const Eigen::Vector3d gravity_body = att.R_WB.transpose() * Eigen::Vector3d(0.0, 0.0, -p_.gravity_m_s2);
    for (Leg leg : kLegs)
      c.torque_n_m.segment<3>(3 * index(leg)) += legGravityTorques(g, p_.leg_masses, leg, legs.q[index(leg)], gravity_body);
  }

  // Swing legs: eqs 29-30 and the spring-dampers (31)-(37); landed feet hold where they touched.
  const double t = gait_.swingTime(s.t_s);
  Eigen::Vector3d stiffness = k.swing_k_n_per_m;
  if (t > 0.75 * p_.swing_time_s) stiffness.z() = k.swing_k_z_landing_n_per_m;  // Table 2's k_z switch
  const double z_lowest = -(g.h + g.a0 + 0.97 * (g.a1 + g.a2));  // the descent stops short of a straight leg
  std::array<Eigen::Vector3d, 4> set;
  for (auto& x : set) x.setConstant(kNaN);
  for (Leg leg : kLegs) {
    const LegRole role = gait_.role(leg);
    if (role == LegRole::kSupport) continue;
    Eigen::Vector3d p_set = hold_[index(leg)], v_set = Eigen::Vector3d::Zero();
    if (role == LegRole::kSwing) swing_[index(leg)].reference(t, &p_set, &v_set);
    if (p_set.z() < z_lowest) p_set.z() = z_lowest, v_set.z() = 0.0;
    const FootSpringResult r = footSpringDamper(g, leg, legs.q[index(leg)], legs.q_dot[index(leg)], p_set, v_set, stiffness,
                                                k.swing_b_n_s_per_m);
    c.torque_n_m.segment<3>(3 * index(leg)) = r.torque_n_m;
    c.virtual_energy_j += r.energy_j;
    c.virtual_dissipation_w += r.dissipation_w;
    set[index(leg)] = p_set;
  }

  c.diagnostics = {velocity_m_s_.x(), velocity_m_s_.y(), velocity_m_s_.z(), w_z, att.roll_rad, att.pitch_rad, psi, h,
                   command_.x(), command_.y(), command_.z(), apexNow(s.t_s),
                   wrench(0), wrench(1), wrench(2), wrench(3), wrench(4), gait_.standing() ? 0.0 : t};
  for (const auto& x : set) c.diagnostics.insert(c.diagnostics.end(), {x.x(), x.y(), x.z()});
  return c;
}

}  // namespace vmc
