#include "simulation/controllers/foot_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vmc {

namespace {

/// Minimum-jerk blend s(u) = 10 u^3 - 15 u^4 + 6 u^5 on [0, 1] and ds/du.
double blend(double u) { return u * u * u * (10.0 + u * (-15.0 + 6.0 * u)); }
double blendRate(double u) { return 30.0 * u * u * (1.0 - u) * (1.0 - u); }

/// How far (0..1) through a move of that start and duration time t is; a duration of 0 is a step.
double progress(double start_s, double duration_s, double t) {
  if (!(duration_s > 0.0)) return t >= start_s ? 1.0 : 0.0;
  return std::clamp((t - start_s) / duration_s, 0.0, 1.0);
}

Eigen::Vector2d toEigen2(const Eigen::VectorXd& v) { return Eigen::Vector2d(v(0), v(1)); }

/// d R_OA / d theta_f of eq 3.20.
Eigen::Matrix2d footRotationRate(double theta_f) {
  Eigen::Matrix2d d;
  d << -std::sin(theta_f), std::cos(theta_f), -std::cos(theta_f), -std::sin(theta_f);
  return d;
}

/// The point a fraction s of the way through a move from `from`, and its derivative d/ds.
struct PathPoint {
  Eigen::Vector2d p, dp_ds;
};
PathPoint alongMove(const FootTopSchedule::Move& m, const Eigen::Vector2d& from, double s) {
  if (!m.pivot_m) return {from + s * (m.to_m - from), m.to_m - from};
  const Eigen::Vector2d a = from - *m.pivot_m, b = m.to_m - *m.pivot_m;
  const double r0 = a.norm(), r1 = b.norm(), th0 = std::atan2(a.y(), a.x());
  const double dth = std::remainder(std::atan2(b.y(), b.x()) - th0, 2.0 * M_PI);
  const double r = r0 + s * (r1 - r0), th = th0 + s * dth;
  const Eigen::Vector2d radial(std::cos(th), std::sin(th)), tangential(-std::sin(th), std::cos(th));
  return {*m.pivot_m + r * radial, (r1 - r0) * radial + r * dth * tangential};
}

}  // namespace

void FootTopSchedule::validate() const {
  for (size_t i = 0; i < moves.size(); ++i)
    if (!(moves[i].duration_s >= 0.0) || !std::isfinite(moves[i].start_s) || !std::isfinite(moves[i].duration_s))
      throw std::invalid_argument("set-point move " + std::to_string(i) + " needs a finite start and a duration >= 0 s");
}

// Moves superpose: each adds its own displacement from the target of the move before it, so a
// move may start before the previous one has ended and the set point stays smooth.
Eigen::Vector2d FootTopSchedule::position(double t) const {
  Eigen::Vector2d p = start_m, from = start_m;
  for (const Move& m : moves) {
    p += alongMove(m, from, blend(progress(m.start_s, m.duration_s, t))).p - from;
    from = m.to_m;
  }
  return p;
}

Eigen::Vector2d FootTopSchedule::velocity(double t) const {
  Eigen::Vector2d v = Eigen::Vector2d::Zero(), from = start_m;
  for (const Move& m : moves) {
    if (m.duration_s > 0.0 && t > m.start_s && t < m.start_s + m.duration_s) {
      const double u = (t - m.start_s) / m.duration_s;
      v += alongMove(m, from, blend(u)).dp_ds * blendRate(u) / m.duration_s;
    }
    from = m.to_m;
  }
  return v;
}

double FootTopSchedule::endTime() const {
  double end = 0.0;
  for (const Move& m : moves) end = std::max(end, m.start_s + m.duration_s);
  return end;
}

SetPoint FootTopSchedule::setPoint() const {
  const FootTopSchedule copy = *this;
  return {[copy](double t) { return Eigen::VectorXd(copy.position(t)); },
          [copy](double t) { return Eigen::VectorXd(copy.velocity(t)); }};
}

FootMeasurement measureFoot(const Sensors& s, const FootContactSwitches& switches) {
  if (s.joint_angles_rad.size() < 2 || s.joint_rates_rad_s.size() < 2)
    throw std::invalid_argument("foot controller needs the toe and ankle joint angles and rates");
  const int needed = std::max({switches.toe_tip, switches.ball, switches.heel}) + 1;
  if (static_cast<int>(s.foot_contact.size()) < needed)
    throw std::invalid_argument("foot controller needs " + std::to_string(needed) + " contact switches, got " +
                                std::to_string(s.foot_contact.size()));
  FootMeasurement m;
  m.angles.toe_rad = s.joint_angles_rad(0);
  m.angles.ankle_rad = s.joint_angles_rad(1);
  // The pitch sensor is foot.xml's root hinge on the toe link: it reads theta_f itself. A real
  // robot's gyroscope on the upper link reads theta_b (and theta_b'); the controller would then form
  // theta_f = theta_b + theta_t + theta_a (after eq 3.24). Either way it knows the same three angles.
  m.angles.foot_rad = s.body_pitch_rad;
  m.joint_rates_rad_s = Eigen::Vector2d(s.joint_rates_rad_s(0), s.joint_rates_rad_s(1));
  m.foot_rate_rad_s = s.body_pitch_rate_rad_s;
  m.heel_down = s.foot_contact[switches.heel];
  return m;
}

FootTopState footTopState(const FootGeometry& g, const FootMeasurement& m) {
  const SerialChain chain = footChain(g, m.angles.toeAnkle(), m.angles.foot_rad);
  FootTopState s;
  s.X_m = toEigen2(chain.R_OA * chain.X);  // eq 3.21
  s.J_O = chain.jacobianInO();             // eq 3.22
  // The damper needs the true relative velocity of {B} from {A}: the toe link {A} itself turns
  // (theta_f') while it rocks on its contacts. With that term X and X' depend on theta_b, theta_a
  // and their rates only (eq 3.21 in theta_b), so the 50 g toe link rocking on the ground, fast
  // next to the 1 kHz control, does not feed back through the damper.
  s.X_dot_m_s = s.J_O * m.joint_rates_rad_s + footRotationRate(m.angles.foot_rad) * toEigen2(chain.X) * m.foot_rate_rad_s;
  return s;
}

Eigen::Vector2d footInverseKinematics(const FootGeometry& g, const Eigen::Vector2d& X) {
  const double l1 = g.toe_to_ankle_m, l2 = g.ankle_to_body_m;
  const double cos_a = (X.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (!(std::abs(cos_a) <= 1.0))
    throw SingularConfiguration("foot top at (" + std::to_string(X.x()) + ", " + std::to_string(X.y()) +
                                ") m is out of reach of the toe and ankle");
  const double ankle = -std::acos(cos_a);  // the branch with the upper link above the foot
  // -X = Rot(theta_t) (L1 + L2 cos theta_a, L2 sin theta_a) by eq 3.18.
  const double toe = std::atan2(-X.y(), -X.x()) - std::atan2(l2 * std::sin(ankle), l1 + l2 * std::cos(ankle));
  return {std::remainder(toe, 2.0 * M_PI), ankle};
}

// ---------------------------------------------------------------------------------------------
// Virtual model control

FootVmcController::FootVmcController(FootGeometry geometry, FootTopSchedule schedule, FootVmcGains gains,
                                     FootContactSwitches switches)
    : geometry_(geometry),
      schedule_(schedule),
      gains_(gains),
      switches_(switches),
      spring_(Eigen::Vector2d(gains.k_x_n_per_m, gains.k_z_n_per_m).asDiagonal().toDenseMatrix(),
              Eigen::Vector2d(gains.b_x_n_s_per_m, gains.b_z_n_s_per_m).asDiagonal().toDenseMatrix(), schedule.setPoint()),
      gravity_(Eigen::Vector2d(0.0, gains.gravity_force_n)) {
  schedule_.validate();
}

std::vector<std::string> FootVmcController::diagnosticNames() const {
  return {"x_m", "z_m", "x_set_m", "z_set_m", "F_x_n", "F_z_n", "toe_actuated", "tau_toe_vm_n_m"};
}

Command FootVmcController::evaluate(const Sensors& sensors) const {
  const double t = sensors.t_s;
  const FootTopState top = footTopState(geometry_, measureFoot(sensors, switches_));
  // Section 4.2: x and z spring-dampers plus the constant vertical force, all in {O}.
  const Eigen::Vector2d force =
      toEigen2(spring_.force(top.X_m, top.X_dot_m_s, t)) + toEigen2(gravity_.force(top.X_m, top.X_dot_m_s, t));
  Eigen::Vector2d tau = top.J_O.transpose() * force;  // eq 3.24
  const bool toe_actuated = state_ == kOnToes;
  // On the heel the reaction frame is the ankle: no toe torque, which projects the virtual force
  // onto the line perpendicular to the upper link (the ankle torque alone realises that part).
  const double toe_vm = toe_actuated ? tau(0) : 0.0;
  tau(0) = toe_actuated ? std::clamp(toe_vm, gains_.toe_torque_min_n_m, gains_.toe_torque_max_n_m) : 0.0;

  Command c;
  c.torque_n_m = tau;
  c.virtual_energy_j = spring_.storedEnergy(top.X_m, t) + gravity_.storedEnergy(top.X_m, t);
  c.virtual_dissipation_w = spring_.dissipatedPower(top.X_m, top.X_dot_m_s, t);
  const Eigen::Vector2d set = schedule_.position(t);
  c.diagnostics = {top.X_m.x(), top.X_m.y(), set.x(), set.y(), force.x(), force.y(), toe_actuated ? 1.0 : 0.0, toe_vm};
  return c;
}

bool FootVmcController::update(const Sensors& sensors) {
  // One way, as section 4.2 tells it: once the centre of pressure has passed the toe joint the toe
  // stays actuated. Switching back whenever the heel brushes the ground makes the two reaction
  // frames fight at the boundary: the toe-frame model pushes the heel down, the ankle-frame model
  // (no toe torque) lets the weight, already ahead of the ball, roll the foot off it again.
  if (state_ == kOnToes || measureFoot(sensors, switches_).heel_down) {
    heel_open_since_s_ = std::numeric_limits<double>::quiet_NaN();
    return false;
  }
  if (std::isnan(heel_open_since_s_)) heel_open_since_s_ = sensors.t_s;
  if (sensors.t_s - heel_open_since_s_ < gains_.heel_switch_debounce_s) return false;
  state_ = kOnToes;
  return true;
}

std::string FootVmcController::discreteStateName(int state) const {
  return state == kOnToes ? "on toes (toe actuated)" : "on heel (toe unactuated)";
}

// ---------------------------------------------------------------------------------------------
// Blind inverse kinematics

FootIkController::FootIkController(FootGeometry geometry, FootTopSchedule schedule, FootIkGains gains, FootIkTarget target)
    : geometry_(geometry), schedule_(schedule), gains_(gains), target_(target) {
  schedule_.validate();
  q_start_ = footInverseKinematics(geometry_, schedule_.start_m);
  q_goal_ = footInverseKinematics(geometry_, schedule_.finalPosition());
  // Throw now, not mid-run, when the path leaves the reach of the two links.
  const int samples = 200;
  for (int i = 0; i <= samples; ++i) jointSetPoint(schedule_.endTime() * i / samples);
}

std::vector<std::string> FootIkController::diagnosticNames() const {
  return {"q_set_toe", "q_set_ankle", "x_m", "z_m", "x_set_m", "z_set_m"};
}

double FootIkController::moveStart() const { return schedule_.moves.empty() ? 0.0 : schedule_.moves.front().start_s; }

Eigen::Vector2d FootIkController::jointSetPoint(double t) const {
  if (target_ == FootIkTarget::kCartesianPath) return footInverseKinematics(geometry_, schedule_.position(t));
  return q_start_ + blend(progress(moveStart(), schedule_.endTime() - moveStart(), t)) * (q_goal_ - q_start_);
}

Eigen::Vector2d FootIkController::jointSetPointRate(double t) const {
  if (target_ == FootIkTarget::kGoalPose) {
    const double duration = schedule_.endTime() - moveStart();
    if (!(duration > 0.0) || t <= moveStart() || t >= moveStart() + duration) return Eigen::Vector2d::Zero();
    return blendRate((t - moveStart()) / duration) / duration * (q_goal_ - q_start_);
  }
  // theta' = J^-1 X' with {A} level, the same assumption as the inverse kinematics itself.
  const Eigen::Matrix2d j = footChain(geometry_, jointSetPoint(t), 0.0).J;
  return j.partialPivLu().solve(schedule_.velocity(t));
}

Command FootIkController::evaluate(const Sensors& sensors) const {
  const double t = sensors.t_s;
  const FootMeasurement m = measureFoot(sensors, FootContactSwitches{});
  const Eigen::Vector2d q(m.angles.toe_rad, m.angles.ankle_rad);
  const Eigen::Vector2d q_set = jointSetPoint(t), e = q_set - q, e_dot = jointSetPointRate(t) - m.joint_rates_rad_s;
  const Eigen::Vector2d kp(gains_.kp_toe_n_m_per_rad, gains_.kp_ankle_n_m_per_rad);
  const Eigen::Vector2d kd(gains_.kd_toe_n_m_s_per_rad, gains_.kd_ankle_n_m_s_per_rad);

  Command c;
  c.torque_n_m = kp.cwiseProduct(e) + kd.cwiseProduct(e_dot);  // each joint on its own
  // The joint PD loops are virtual torsional spring-dampers: their chapter-5 terms.
  c.virtual_energy_j = 0.5 * kp.dot(e.cwiseProduct(e));
  c.virtual_dissipation_w = kd.dot(e_dot.cwiseProduct(e_dot));
  const FootTopState top = footTopState(geometry_, m);
  const Eigen::Vector2d set = toEigen2(footChain(geometry_, q_set, 0.0).X);  // eq 3.18, toe link level
  c.diagnostics = {q_set(0), q_set(1), top.X_m.x(), top.X_m.y(), set.x(), set.y()};
  return c;
}

}  // namespace vmc
