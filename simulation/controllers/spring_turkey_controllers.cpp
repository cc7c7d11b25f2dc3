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
  speed_at_step_m_s_ = p_.speed_command_m_s;  // no correction before the first measured step
  last_support_ = supportLeg();
}

std::vector<std::string> WalkingController::diagnosticNames() const {
  return {"x_m", "z_m", "pitch_rad", "z_set_m", "pitch_set_rad", "F_x_n", "F_z_n", "F_theta_n_m",
          "q_set_left_hip", "q_set_left_knee", "q_set_right_hip", "q_set_right_knee", "speed_m_s", "stride_m", "push_n"};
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

double WalkingController::strideNow() const {
  return p_.stride_m + p_.placement_gain_s * (speed_at_step_m_s_ - p_.speed_command_m_s);
}

double WalkingController::pushNow() const {
  // Latched once per step from the speed at the last single-support entry (the slowest point of
  // the inverted-pendulum phase, measured at the same phase every step): a per-step speed loop.
  // Clamped to [0, 4 push]: never pull back, never more than the legs can hold.
  const double push = p_.push_force_n + p_.push_gain_n_s_per_m * (p_.speed_command_m_s - speed_at_step_m_s_);
  return std::clamp(push, 0.0, 4.0 * p_.push_force_n);
}

double WalkingController::speedEstimate(const SpringTurkeyBodyEstimate& b) const {
  const int leg = supportLeg();
  return leg >= 0 ? b.X_dot[leg](0) : 0.5 * (b.X_dot[0](0) + b.X_dot[1](0));
}

bool WalkingController::update(const Sensors& s) {
  const SpringTurkeyBodyEstimate b = estimateBody(p_.geometry, s);
  const WalkState before = state_;
  const int leg = supportLeg();
  const double v = speedEstimate(b);
  const double single_support_end_m = p_.single_support_fraction * strideNow() - p_.over_foot_m;
  switch (state_) {
    case WalkState::kDoubleSupport: {
      const int front = next_support_ == WalkState::kLeftSupport ? 0 : 1;
      if (b.X[front](0) >= -p_.over_foot_m) {  // body nearly over the front foot
        state_ = next_support_;
        speed_at_step_m_s_ = v;
        swing_start_ = (b.X[front] - b.X[1 - front]).head<2>();  // swing foot from the support foot
      }
      break;
    }
    case WalkState::kLeftSupport:
    case WalkState::kRightSupport:
      if (b.X[leg](0) >= single_support_end_m)  // body away from the support foot
        state_ = leg == 0 ? WalkState::kLeftSupport2 : WalkState::kRightSupport2;
      break;
    case WalkState::kLeftSupport2:
    case WalkState::kRightSupport2: {
      const bool landed = p_.touchdown_by_switch && s.foot_contact.size() == 2 && s.foot_contact[1 - leg];
      if (landed || s.t_s - state_entered_s_ >= p_.limp_delay_s) {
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

Command WalkingController::evaluate(const Sensors& s) const {
  const SpringTurkeyBodyEstimate b = estimateBody(p_.geometry, s);
  const int leg = supportLeg();
  const bool double_support = leg < 0;
  const int ref = double_support ? (next_support_ == WalkState::kLeftSupport ? 0 : 1) : leg;  // reference foot
  Eigen::Vector3d X = b.X[ref], X_dot = b.X_dot[ref];
  X(1) += p_.geometry.foot_radius_m;
  const double v = speedEstimate(b);
  const double push = double_support ? pushNow() : 0.0;
  BodyComponents body = p_.body;
  body.k_x_n_per_m = body.b_x_n_s_per_m = 0.0;  // no horizontal spring while walking
  const Eigen::Vector3d X_set(X(0), p_.height_m, 0.0);
  const BodyWrench w = bodyWrench(body, X, X_dot, X_set, Eigen::Vector3d(push, body.gravity_force_n, 0.0));

  Command c;
  c.torque_n_m = Eigen::Vector4d::Zero();
  c.virtual_energy_j = w.energy_j;
  c.virtual_dissipation_w = w.dissipation_w;
  Eigen::Vector4d q_set = Eigen::Vector4d::Constant(kNaN);
  if (double_support) {
    c.torque_n_m = doubleSupportTorques(p_.geometry, b, w.force);
  } else {
    const int swing = 1 - leg;
    double swing_hip_torque = 0.0;
    const bool swinging = state_ == WalkState::kLeftSupport || state_ == WalkState::kRightSupport;
    if (swinging) {
      // Swing foot target from the support foot: from where it lifted to one stride ahead, lifted
      // by the clearance, phased by the body's progress over the support foot (section 9.3).
      const double end_m = p_.single_support_fraction * strideNow() - p_.over_foot_m;
      const double phase = std::clamp((b.X[leg](0) + p_.over_foot_m) / std::max(1e-3, end_m + p_.over_foot_m), 0.0, 1.0);
      const double x_rel = swing_start_(0) + (strideNow() - swing_start_(0)) * smoothStep(phase);
      const double z_rel = p_.swing_clearance_m * std::min(1.0, 2.5 * std::sin(M_PI * phase));
      Eigen::Vector2d foot_from_hip = Eigen::Vector2d(x_rel, z_rel) - b.X[leg].head<2>();
      const double reach = 0.98 * (p_.geometry.thigh_m + p_.geometry.shin_m);
      if (foot_from_hip.norm() > reach) foot_from_hip *= reach / foot_from_hip.norm();
      SpringTurkeyHipKnee set{s.joint_angles_rad(2 * swing), s.joint_angles_rad(2 * swing + 1)};
      try {
        set = springTurkeyLegInverseKinematics(p_.geometry, s.body_pitch_rad, foot_from_hip);
      } catch (const SingularConfiguration&) {
      }
      q_set(2 * swing) = set.hip_rad;
      q_set(2 * swing + 1) = set.knee_rad;
      for (int j = 0; j < 2; ++j) {
        const int i = 2 * swing + j;
        const double e = q_set(i) - s.joint_angles_rad(i), rate = s.joint_rates_rad_s(i);
        c.torque_n_m(i) = p_.swing_kp_n_m_per_rad * e - p_.swing_kd_n_m_s_per_rad * rate;
        c.virtual_energy_j += 0.5 * p_.swing_kp_n_m_per_rad * e * e;
        c.virtual_dissipation_w += p_.swing_kd_n_m_s_per_rad * rate * rate;
      }
      swing_hip_torque = c.torque_n_m(2 * swing);
    }
    // The swing hip's reaction turns the torso by -tau; the stance leg makes up for it.
    c.torque_n_m.segment<2>(2 * leg) = singleSupportTorques(p_.geometry, b, leg, w.force(1), w.force(2) + swing_hip_torque);
  }
  c.diagnostics = {X(0), X(1), X(2), X_set(1), X_set(2), w.force(0), w.force(1), w.force(2),
                   q_set(0), q_set(1), q_set(2), q_set(3), v, strideNow(), push};
  return c;
}

}  // namespace vmc
