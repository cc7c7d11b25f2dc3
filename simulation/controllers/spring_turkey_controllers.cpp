#include "simulation/controllers/spring_turkey_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "virtual_models/components.hpp"

namespace vmc {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Vector3d thesisAngleRates(const Sensors& s, int leg) {
  return thesisLegAnglesJacobian() *
         Eigen::Vector3d(s.body_pitch_rate_rad_s, s.joint_rates_rad_s(2 * leg), s.joint_rates_rad_s(2 * leg + 1));
}

/// Body wrench (f_x, f_z, f_theta) on {B}: the SpringDamper of eq 2.9 plus constant forces, with
/// its stored energy and dissipation for the chapter-5 audit.
struct BodyWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double energy_j = 0.0, dissipation_w = 0.0;
};
BodyWrench bodyWrench(const BodyComponents& c, const Eigen::Vector3d& X, const Eigen::Vector3d& X_dot,
                      const Eigen::Vector3d& X_set, const Eigen::Vector3d& constant_force) {
  const SpringDamper spring(Eigen::Vector3d(c.k_x_n_per_m, c.k_z_n_per_m, c.k_pitch_n_m_per_rad).asDiagonal().toDenseMatrix(),
                            Eigen::Vector3d(c.b_x_n_s_per_m, c.b_z_n_s_per_m, c.b_pitch_n_m_s_per_rad).asDiagonal().toDenseMatrix(),
                            SetPoint::constant(X_set));
  const ConstantForce push(constant_force);
  BodyWrench w;
  w.force = spring.force(X, X_dot, 0.0) + push.force(X, X_dot, 0.0);
  w.energy_j = spring.storedEnergy(X, 0.0) + push.storedEnergy(X, 0.0);
  w.dissipation_w = spring.dissipatedPower(X, X_dot, 0.0);
  return w;
}

/// Eqs 3.8-3.17: the body wrench split over both legs (limp ankles, equal hip torques), in
/// springTurkeyJoints() order. Zero torques where the split is singular (feet and hip collinear:
/// the robot has fallen).
Eigen::Vector4d doubleSupportTorques(const SpringTurkeyGeometry& g, const SpringTurkeyBodyEstimate& b, const Eigen::Vector3d& wrench) {
  Eigen::Matrix<double, 6, 1> joints;
  joints << b.thesis_angles[0], b.thesis_angles[1];
  try {
    const DualLegResult r = dualLegForces(g.planarLeg(), joints, wrench);
    return Eigen::Vector4d(r.torques(1), r.torques(0), r.torques(3), r.torques(2));  // (lk, lh, rk, rh) -> hip, knee
  } catch (const SingularConfiguration&) {
    return Eigen::Vector4d::Zero();
  }
}

/// Eqs 3.6-3.7: the stance leg's knee and hip torques for (f_z, f_theta); f_x follows.
Eigen::Vector2d singleSupportTorques(const SpringTurkeyGeometry& g, const SpringTurkeyBodyEstimate& b, int leg, double f_z,
                                     double f_theta) {
  try {
    const LimpAnkleMap m = limpAnkleMap(g.planarLeg(), b.thesis_angles[leg]);
    const Eigen::Vector2d knee_hip = m.torque_map * Eigen::Vector2d(f_z, f_theta);
    return Eigen::Vector2d(knee_hip(1), knee_hip(0));  // hip, knee
  } catch (const SingularConfiguration&) {
    return Eigen::Vector2d::Zero();
  }
}

/// Mass centre from the hip (world x, z) and its rate: the torso's above the hip, each link's at
/// mid-length. A link at absolute angle phi (clockwise from straight down) points along
/// (-sin phi, -cos phi) (models/mechanisms/spring_turkey.cpp).
void massCentre(const SpringTurkeyGeometry& g, const Sensors& s, SpringTurkeyBodyEstimate* b) {
  const double p = s.body_pitch_rad, p_dot = s.body_pitch_rate_rad_s;
  const double mass_kg = g.torso_mass_kg + 2.0 * (g.thigh_mass_kg + g.shin_mass_kg);
  Eigen::Vector2d moment = g.torso_mass_kg * g.torso_com_above_hip_m * Eigen::Vector2d(std::sin(p), std::cos(p));
  Eigen::Vector2d rate = g.torso_mass_kg * g.torso_com_above_hip_m * p_dot * Eigen::Vector2d(std::cos(p), -std::sin(p));
  for (int leg = 0; leg < 2; ++leg) {
    const double phi1 = p + s.joint_angles_rad(2 * leg), phi2 = phi1 + s.joint_angles_rad(2 * leg + 1);
    const double phi1_dot = p_dot + s.joint_rates_rad_s(2 * leg), phi2_dot = phi1_dot + s.joint_rates_rad_s(2 * leg + 1);
    const Eigen::Vector2d d1(-std::sin(phi1), -std::cos(phi1)), d2(-std::sin(phi2), -std::cos(phi2));
    const Eigen::Vector2d d1_dot = phi1_dot * Eigen::Vector2d(-std::cos(phi1), std::sin(phi1));
    const Eigen::Vector2d d2_dot = phi2_dot * Eigen::Vector2d(-std::cos(phi2), std::sin(phi2));
    moment += g.thigh_mass_kg * 0.5 * g.thigh_m * d1 + g.shin_mass_kg * (g.thigh_m * d1 + 0.5 * g.shin_m * d2);
    rate += g.thigh_mass_kg * 0.5 * g.thigh_m * d1_dot + g.shin_mass_kg * (g.thigh_m * d1_dot + 0.5 * g.shin_m * d2_dot);
  }
  b->com_from_hip_m = moment / mass_kg;
  b->com_rate_m_s = rate / mass_kg;
}

double smoothStep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}
}  // namespace

std::vector<std::string> springTurkeyJoints() { return {"left_hip", "left_knee", "right_hip", "right_knee"}; }

SpringTurkeyBodyEstimate estimateBody(const SpringTurkeyGeometry& g, const Sensors& s) {
  SpringTurkeyBodyEstimate b;
  for (int leg = 0; leg < 2; ++leg) {
    const SpringTurkeyLegJoints q{s.body_pitch_rad, s.joint_angles_rad(2 * leg), s.joint_angles_rad(2 * leg + 1)};
    b.leg[leg] = springTurkeyLegChain(g, q.pitch_rad, q.hip_rad, q.knee_rad);
    b.thesis_angles[leg] = thesisLegAngles(q);
    b.X[leg] = b.leg[leg].X;
    b.X_dot[leg] = b.leg[leg].J * thesisAngleRates(s, leg);
  }
  massCentre(g, s, &b);
  return b;
}

// ---------------------------------------------------------------- knee bends (section 9.2)

std::vector<std::string> KneeBendsController::diagnosticNames() const {
  return {"x_m", "z_m", "pitch_rad", "x_set_m", "z_set_m", "pitch_set_rad", "F_x_n", "F_z_n", "F_theta_n_m"};
}

double KneeBendsController::heightSetPoint(double t) const {
  return p_.mean_height_m + p_.amplitude_m * std::sin(2.0 * M_PI * t / p_.period_s);
}

Command KneeBendsController::evaluate(const Sensors& s) const {
  const SpringTurkeyBodyEstimate b = estimateBody(p_.geometry, s);
  // Body from the midpoint of the feet; height above the ground (the foot point is a radius up).
  Eigen::Vector3d X = 0.5 * (b.X[0] + b.X[1]), X_dot = 0.5 * (b.X_dot[0] + b.X_dot[1]);
  X(1) += p_.geometry.foot_radius_m;
  const Eigen::Vector3d X_set(0.0, heightSetPoint(s.t_s), 0.0);
  const BodyWrench w = bodyWrench(p_.body, X, X_dot, X_set, Eigen::Vector3d(0.0, p_.body.gravity_force_n, 0.0));
  Command c;
  c.torque_n_m = doubleSupportTorques(p_.geometry, b, w.force);
  c.virtual_energy_j = w.energy_j;
  c.virtual_dissipation_w = w.dissipation_w;
  c.diagnostics = {X(0), X(1), X(2), X_set(0), X_set(1), X_set(2), w.force(0), w.force(1), w.force(2)};
  return c;
}

// ---------------------------------------------------------------- walking (section 9.3)

std::string walkStateName(WalkState s) {
  switch (s) {
    case WalkState::kDoubleSupport: return "DOUBLE_SUPPORT";
    case WalkState::kLeftSupport: return "LEFT_SUPPORT";
    case WalkState::kLeftSupport2: return "LEFT_SUPPORT2";
    case WalkState::kRightSupport: return "RIGHT_SUPPORT";
    case WalkState::kRightSupport2: return "RIGHT_SUPPORT2";
  }
  return "?";
}

WalkingController::WalkingController(Parameters p) : p_(p), state_(p.initial_state) {
  next_support_ = WalkState::kLeftSupport;
  target_speed_m_s_ = step_speed_m_s_ = p_.speed.command_m_s;
  planned_stride_m_ = p_.stride_m;
  last_support_ = supportLeg();
}

std::vector<std::string> WalkingController::diagnosticNames() const {
  return {"x_m", "z_m", "pitch_rad", "z_set_m", "pitch_set_rad", "F_x_n", "F_z_n", "F_theta_n_m",
          "q_set_left_hip", "q_set_left_knee", "q_set_right_hip", "q_set_right_knee", "speed_m_s", "stride_m", "push_n",
          "target_speed_m_s", "step_speed_m_s"};
}

int WalkingController::supportLeg() const {
  switch (state_) {
    case WalkState::kLeftSupport:
    case WalkState::kLeftSupport2: return 0;
    case WalkState::kRightSupport:
    case WalkState::kRightSupport2: return 1;
    case WalkState::kDoubleSupport: break;
  }
  return -1;
}

int WalkingController::frontLeg() const { return next_support_ == WalkState::kLeftSupport ? 0 : 1; }

double WalkingController::omega_rad_s() const { return std::sqrt(9.81 / p_.height_m); }

double WalkingController::entryDistance_m() const {
  if (!p_.speed.enabled) return p_.over_foot_m;
  return std::clamp(p_.speed.entry_ratio * p_.speed.command_m_s / omega_rad_s(), 0.02, 0.15);
}

double WalkingController::exitDistance_m() const {
  // Stupid walking: a fraction of the stride past the entry point. Speed control: symmetric.
  if (!p_.speed.enabled) return p_.single_support_fraction * p_.stride_m - p_.over_foot_m;
  return entryDistance_m();
}

double WalkingController::strideNow(const SpringTurkeyBodyEstimate& b) const {
  if (!p_.speed.enabled) return p_.stride_m;
  if (state_ != WalkState::kLeftSupport && state_ != WalkState::kRightSupport) return planned_stride_m_;
  // Foot placement: single support ends with the mass centre a past the support foot, and double
  // support should last its nominal time at the speed the body has now before the mass centre
  // is a behind the new foot: a fast body steps further and gets as long to brake in.
  const double v_cmd = p_.speed.command_m_s, v = std::clamp(speedEstimate(b), 0.5 * v_cmd, v_cmd + 0.5);
  return exitDistance_m() + entryDistance_m() + v * p_.speed.double_support_time_s;
}

double WalkingController::strideAim(const SpringTurkeyBodyEstimate& b) const { return strideNow(b) + stride_trim_m_; }

double WalkingController::progress_m(const SpringTurkeyBodyEstimate& b, int leg) const {
  return b.X[leg](0) + (p_.speed.enabled ? b.com_from_hip_m(0) : 0.0);
}

double WalkingController::progressRate_m_s(const SpringTurkeyBodyEstimate& b, int leg) const {
  return b.X_dot[leg](0) + (p_.speed.enabled ? b.com_rate_m_s(0) : 0.0);
}

double WalkingController::speedEstimate(const SpringTurkeyBodyEstimate& b) const {
  // In double support the rear foot is the planted one (the front foot may still be settling).
  const int leg = supportLeg();
  return progressRate_m_s(b, leg >= 0 ? leg : 1 - frontLeg());
}

double WalkingController::pushNow(const SpringTurkeyBodyEstimate& b) const {
  if (!p_.speed.enabled) return p_.push_force_n;
  // The damper to the frame moving at the target speed, plus the constant push (eq 2.9).
  const double f = p_.push_force_n + p_.speed.damping_n_s_per_m * (target_speed_m_s_ - speedEstimate(b));
  return std::clamp(f, -p_.speed.push_limit_n, p_.speed.push_limit_n);
}

bool WalkingController::readyForSingleSupport(const SpringTurkeyBodyEstimate& b) const {
  const double x = progress_m(b, frontLeg());  // from the front foot: negative behind it
  if (x < -entryDistance_m()) return false;
  if (!p_.speed.enabled) return true;
  // Orbital energy of the inverted pendulum about the front foot: enough to pass over it.
  const double v = speedEstimate(b), w = omega_rad_s(), v_min = p_.speed.apex_speed_min_m_s;
  return x >= 0.0 || v * v - w * w * x * x >= v_min * v_min;
}

void WalkingController::enterSingleSupport(const Sensors& s, const SpringTurkeyBodyEstimate& b, int front) {
  const int back = 1 - front;
  swing_start_ = (b.X[front] - b.X[back]).head<2>();  // swing foot from the support foot
  swing_start_known_ = true;
  if (!p_.speed.enabled) return;
  // Leg odometry: the body from the old support foot, then the new foot from the body.
  const double body_x = support_foot_x_m_ + progress_m(b, back);
  support_foot_x_m_ = body_x - progress_m(b, front);
  if (have_entry_ && s.t_s > last_entry_t_s_) {
    // The stride that landed (both feet down and still) against the one planned.
    const double landed_m = -swing_start_(0);
    stride_trim_m_ = std::clamp(stride_trim_m_ + p_.speed.stride_gain * (planned_stride_m_ - landed_m), -0.1, 0.1);
    step_speed_m_s_ = (body_x - last_entry_x_m_) / (s.t_s - last_entry_t_s_);
    const double v_cmd = p_.speed.command_m_s;
    target_speed_m_s_ =
        std::clamp(target_speed_m_s_ + p_.speed.speed_gain * (v_cmd - step_speed_m_s_), 0.7 * v_cmd, 1.5 * v_cmd);
  }
  have_entry_ = true;
  last_entry_t_s_ = s.t_s;
  last_entry_x_m_ = body_x;
}

bool WalkingController::update(const Sensors& s) {
  const SpringTurkeyBodyEstimate b = estimateBody(p_.geometry, s);
  const WalkState before = state_;
  const int leg = supportLeg();
  if (p_.speed.enabled && !swing_start_known_ && leg >= 0) {  // a walk started in single support:
    swing_start_ = (b.X[leg] - b.X[1 - leg]).head<2>();        // the swing begins where the foot is
    swing_start_known_ = true;
  }
  switch (state_) {
    case WalkState::kDoubleSupport:
      if (readyForSingleSupport(b)) {  // body nearly over the front foot
        enterSingleSupport(s, b, frontLeg());
        state_ = next_support_;
      }
      break;
    case WalkState::kLeftSupport:
    case WalkState::kRightSupport:
      if (progress_m(b, leg) >= exitDistance_m()) {  // body away from the support foot
        planned_stride_m_ = strideNow(b);  // the swing foot's aim from now until it lands
        state_ = leg == 0 ? WalkState::kLeftSupport2 : WalkState::kRightSupport2;
      }
      break;
    case WalkState::kLeftSupport2:
    case WalkState::kRightSupport2: {
      // Without foot switches (Spring Turkey) wait the delay; with them wait for the switch.
      const bool landed = s.foot_contact.size() == 2 && s.foot_contact[1 - leg];
      const double wait_s = p_.touchdown_by_switch ? p_.touchdown_timeout_s : p_.limp_delay_s;
      if ((p_.touchdown_by_switch && landed) || s.t_s - state_entered_s_ >= wait_s) {
        state_ = WalkState::kDoubleSupport;
        next_support_ = leg == 0 ? WalkState::kRightSupport : WalkState::kLeftSupport;
      }
      break;
    }
  }
  if (state_ == before) return false;
  state_entered_s_ = s.t_s;
  const int now = supportLeg();
  if (now >= 0 && last_support_ >= 0 && now != last_support_) ++transitions_;
  if (now >= 0) last_support_ = now;
  return true;
}

namespace {
/// The swing foot's path from the support foot, and its derivative in the phase: from where it
/// lifted to one stride ahead, lifted by the clearance (section 9.3); the walking extension ends
/// it `press` below the ground so the foot lands at the aim instead of swinging past it.
struct SwingPath {
  Eigen::Vector2d position, per_phase;
};
SwingPath swingPath(const Eigen::Vector2d& start, double stride_m, double clearance_m, double press_m, double phase) {
  const double s = std::clamp(phase, 0.0, 1.0), lift = 2.5 * std::sin(M_PI * s);
  const double ds = 6.0 * s * (1.0 - s);  // d smoothStep / d phase
  SwingPath p;
  p.position = Eigen::Vector2d(start(0) + (stride_m - start(0)) * smoothStep(s),
                               clearance_m * std::min(1.0, lift) - press_m * smoothStep(s));
  p.per_phase = Eigen::Vector2d((stride_m - start(0)) * ds,
                                (lift < 1.0 ? clearance_m * 2.5 * M_PI * std::cos(M_PI * s) : 0.0) - press_m * ds);
  return p;
}
}  // namespace

/// The swing leg's joint spring-dampers to inverse-kinematics set points on the swing path, phased
/// by the body's progress over the support foot (section 9.3). With swing_set_point_rate the
/// dampers act relative to the set point's own rate (eq 2.9 with a moving set point), so the leg
/// follows the path instead of lagging it. Returns the swing hip and knee torques.
Eigen::Vector2d WalkingController::swingTorques(const Sensors& s, const SpringTurkeyBodyEstimate& b, int leg,
                                                Eigen::Vector4d* q_set, Command* c) const {
  const int swing = 1 - leg;
  const double entry_m = entryDistance_m(), span_m = std::max(1e-3, exitDistance_m() + entry_m);
  // Phased by the hip, not the mass centre: the swing leg moves the mass centre itself.
  const double phase = (b.X[leg](0) + entry_m) / span_m;
  const SwingPath path = swingPath(swing_start_, strideAim(b), p_.swing_clearance_m, p_.swing_press_m, phase);
  Eigen::Vector2d foot_from_hip = path.position - b.X[leg].head<2>();
  const double reach = 0.98 * (p_.geometry.thigh_m + p_.geometry.shin_m);
  if (foot_from_hip.norm() > reach) foot_from_hip *= reach / foot_from_hip.norm();
  SpringTurkeyHipKnee set{s.joint_angles_rad(2 * swing), s.joint_angles_rad(2 * swing + 1)};
  try {
    set = springTurkeyLegInverseKinematics(p_.geometry, s.body_pitch_rad, foot_from_hip);
  } catch (const SingularConfiguration&) {
  }
  (*q_set)(2 * swing) = set.hip_rad;
  (*q_set)(2 * swing + 1) = set.knee_rad;
  Eigen::Vector2d q_set_rate = Eigen::Vector2d::Zero();
  if (p_.swing_set_point_rate && phase > 0.0 && phase < 1.0) {
    // d(foot - hip)/dt of the set point: the path's rate minus the hip's, through the leg Jacobian.
    const Eigen::Vector2d rate = path.per_phase * b.X_dot[leg](0) / span_m - b.X_dot[leg].head<2>();
    const Eigen::Matrix<double, 2, 3> J =
        springTurkeyFootJacobian(p_.geometry, {s.body_pitch_rad, set.hip_rad, set.knee_rad});
    const Eigen::Matrix2d J_hk = J.rightCols<2>();
    if (std::abs(J_hk.determinant()) > 1e-3) q_set_rate = J_hk.inverse() * (rate - J.col(0) * s.body_pitch_rate_rad_s);
  }
  Eigen::Vector2d tau;
  for (int j = 0; j < 2; ++j) {
    const int i = 2 * swing + j;
    const double e = (*q_set)(i) - s.joint_angles_rad(i), e_rate = q_set_rate(j) - s.joint_rates_rad_s(i);
    tau(j) = p_.swing_kp_n_m_per_rad * e + p_.swing_kd_n_m_s_per_rad * e_rate;
    c->virtual_energy_j += 0.5 * p_.swing_kp_n_m_per_rad * e * e;
    c->virtual_dissipation_w += p_.swing_kd_n_m_s_per_rad * e_rate * e_rate;
  }
  return tau;
}

Command WalkingController::evaluate(const Sensors& s) const {
  const SpringTurkeyBodyEstimate b = estimateBody(p_.geometry, s);
  const int leg = supportLeg();
  const bool double_support = leg < 0;
  const int ref = double_support ? frontLeg() : leg;  // reference foot
  Eigen::Vector3d X = b.X[ref], X_dot = b.X_dot[ref];
  // The rates from the planted rear foot: the front one may still bounce after touchdown.
  if (double_support && p_.speed.enabled) X_dot = b.X_dot[1 - ref];
  X(1) += p_.geometry.foot_radius_m;
  const double v = speedEstimate(b);
  const double push = double_support ? pushNow(b) : 0.0;
  BodyComponents body = p_.body;
  body.k_x_n_per_m = body.b_x_n_s_per_m = 0.0;  // the push (and its damper, pushNow) is the only x component
  const Eigen::Vector3d X_set(X(0), p_.height_m, 0.0);
  const BodyWrench w = bodyWrench(body, X, X_dot, X_set, Eigen::Vector3d(push, body.gravity_force_n, 0.0));

  Command c;
  c.torque_n_m = Eigen::Vector4d::Zero();
  c.virtual_energy_j = w.energy_j;
  c.virtual_dissipation_w = w.dissipation_w;
  if (double_support && p_.speed.enabled) c.virtual_dissipation_w += (push - p_.push_force_n) * (target_speed_m_s_ - v);
  Eigen::Vector4d q_set = Eigen::Vector4d::Constant(kNaN);
  if (double_support) {
    c.torque_n_m = doubleSupportTorques(p_.geometry, b, w.force);
  } else {
    const int swing = 1 - leg;
    double swing_hip_torque = 0.0;
    const bool swinging = state_ == WalkState::kLeftSupport || state_ == WalkState::kRightSupport;
    if (swinging || p_.touchdown_by_switch) {  // with switches SUPPORT2 holds the landing set point
      c.torque_n_m.segment<2>(2 * swing) = swingTorques(s, b, leg, &q_set, &c);
      swing_hip_torque = c.torque_n_m(2 * swing);
    }
    // The swing hip's reaction turns the torso by -tau; the stance leg makes up for it.
    c.torque_n_m.segment<2>(2 * leg) = singleSupportTorques(p_.geometry, b, leg, w.force(1), w.force(2) + swing_hip_torque);
  }
  c.diagnostics = {X(0), X(1), X(2), X_set(1), X_set(2), w.force(0), w.force(1), w.force(2),
                   q_set(0), q_set(1), q_set(2), q_set(3), v, strideAim(b), push, target_speed_m_s_, step_speed_m_s_};
  return c;
}

}  // namespace vmc
