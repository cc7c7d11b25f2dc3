#pragma once
// The trot controller of Zhang et al. 2016 (sections 3-5, Figure 5) for the 18-DOF quadruped of
// models/robots/zhang_quadruped.xml, on the sensors that robot has (quadruped_estimator.hpp).
//
// Support legs (section 3): a virtual wrench on the torso's centre of mass,
//   T_x = -K_phi_x phi_x - K_phi_x' phi_x'           (22)   roll to zero
//   T_y = -K_psi_y psi_y - K_psi_y' psi_y'           (23)   pseudo-pitch (20): torso parallel to the feet
//   F_z = -K_h (h - h_d) - K_h' h'                   (24)   height (21) above the support feet
//   F_x = -K_vx (v_x - v_xd)                         (25)   forward speed
//   T_z = -K_wz (w_z - w_zd)                         (26)   yaw rate
// split over the two diagonal support feet by eq 17 (with f_F,y = f_H,y, gravity terms 12-14) and
// mapped to joint torques by eq 19 (models/mechanisms/quadruped_trot.hpp).
// Sign: the paper prints (22)-(26) and (31)-(36) as K (x - x_d) with the positive gains of Table 2;
// with F the net wrench on the torso (eqs 6-11) and tau = J^T f (37) every one of those would push
// away from its set point. We use the restoring sign throughout (the printed forms with the error
// read as x_d - x), which is what a spring-damper is.
//
// Swing legs (section 4): the foot follows eqs 29-30 from where it lifted off to the landing point of
// eqs 27-28 (re-planned from the measured lateral speed until 3/4 T_f, fixed after), pulled by a
// Cartesian spring-damper in {O_b} (31)-(36), tau = J^T f (37), with k_z softened after 3/4 T_f
// (Table 2). A landed foot holds where it touched down (section 5).
//
// Leg masses: each leg's gravity torques are added (leg_gravity_compensation; not in the paper).
//
// Gait: the Figure 6 state machine (quadruped_gait.hpp). Standing (four feet): each diagonal pair
// carries half of the wrench.
//
// Velocity: leg odometry (quadruped_estimator.hpp) over the support feet whose switches are closed
// (any closed foot when none is), low-pass filtered with time constant velocity_filter_s; held
// through a flight. Yaw rate: the gyro.
//
// Operator commands (v_xd, v_yd, w_zd, z_h) follow a schedule in time, as the paper's operator
// changed them; the speeds are rate-limited (max_acceleration, max_yaw_acceleration).

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "models/mechanisms/quadruped_swing.hpp"
#include "models/mechanisms/quadruped_trot.hpp"
#include "simulation/controllers/controller.hpp"
#include "simulation/controllers/quadruped_estimator.hpp"
#include "simulation/controllers/quadruped_gait.hpp"

namespace vmc {

/// Table 2 (the labels K_phi_y, K_psi_x of the printed table are the rate gains K_phi_x', K_psi_y'),
/// except two, each measured on trot-omni (README, quadruped section):
///  - k_x = 8000 N/m (Table 2: 100). With 100 N/m the swing feet land 6 cm behind their x_T: the
///    support shifts back, the front feet carry ~240 N more than the hind ones, and through eq 17's
///    T_x row (f_F,y = f_H,y) that load difference pushes the torso sideways every step (lateral
///    sway 0.114 m/s RMS in place; 0.042 with 8000 N/m, the k_y of Table 2).
///  - k_vy = 0.1 s (Table 2: 0.05). With 0.05 the lateral speed settles 0.079 m/s above a 0.25 m/s
///    command (0.148 while also turning): a few newtons of unmodelled lateral force against a soft
///    foot-placement gain.
struct TrotGains {
  double k_roll_n_m_per_rad = 10000.0, b_roll_n_m_s_per_rad = 800.0;    ///< K_phi_x, K_phi_x'
  double k_pitch_n_m_per_rad = 10000.0, b_pitch_n_m_s_per_rad = 800.0;  ///< K_psi_y, K_psi_y'
  double k_height_n_per_m = 8000.0, b_height_n_s_per_m = 800.0;         ///< K_h, K_h'
  double k_vx_n_s_per_m = 1000.0;                                       ///< K_vx
  double k_wz_n_m_s_per_rad = 1000.0;                                   ///< K_wz
  double k_vy_s = 0.1;                                                  ///< k_vy of eq 27 (Table 2: 0.05)
  Eigen::Vector3d swing_k_n_per_m{8000.0, 8000.0, 10000.0};             ///< k_x (Table 2: 100), k_y, k_z (t <= 3/4 T_f)
  Eigen::Vector3d swing_b_n_s_per_m{100.0, 100.0, 100.0};               ///< k_x', k_y', k_z'
  double swing_k_z_landing_n_per_m = 1000.0;                            ///< k_z for t > 3/4 T_f
};

/// From t_start on (until the next one), what the operator asks for.
struct TrotCommand {
  double t_start_s = 0.0;
  double vx_m_s = 0.0, vy_m_s = 0.0, wz_rad_s = 0.0;  ///< v_xd, v_yd in {O_b}; w_zd
  double apex_z_m = std::numeric_limits<double>::quiet_NaN();  ///< z_h; NaN: the controller's default
};

struct TrotControllerParameters {
  QuadrupedGeometry geometry;  ///< Table 1
  double mass_kg = 140.0;      ///< gravity compensation in (12)-(14): the whole robot (the paper: torso only)
  double gravity_m_s2 = 9.81;
  double swing_time_s = 0.5;   ///< T_f
  double stance_time_s = 0.5;  ///< T_s (foot placement, eqs 27-28)
  double height_m = 0.6;       ///< h_d
  double apex_z_m = -0.5;      ///< z_h
  double stand_time_s = 0.5;   ///< four-leg stand before the first swing
  double velocity_filter_s = 0.03;
  /// Eqs 27-28 measured from the neutral point where the gravity line through the torso's centre of
  /// mass meets the support plane z_b = -h_d (from the IMU: h_d (g_x, g_y) / -g_z in {O_b}) instead
  /// of from the hips (ours). The torso is held parallel to its feet (eq 20), so on a slope of angle
  /// a the hips' neutral point is h_d tan a uphill of the centre of mass (0.19 m at 0.3 rad): the
  /// hind feet then carry ~540 N more than the front ones and, the support being a diagonal, the
  /// T_x row of eq 17 turns that difference into a lateral force of w dF / h_d (~160 N), alternating
  /// in sign with the pairs, every step. Zero on level ground with a level torso.
  bool gravity_neutral_point = true;
  /// Time constant (s) over which the jump of eqs 20-21 at a pair switch is blended out (ours; 0:
  /// none). Eq 20 measures the pseudo-pitch from the support pair's feet: where the two pairs stand
  /// on different ground (a step, the ends of a ramp), it jumps at every switch - by 0.077 rad at the
  /// top of the 0.3 rad ramp, a 770 N m step in T_y (K_psi = 10 000), whose front/hind load shift the
  /// diagonal support turns into a lateral kick. Eq 21's height jumps likewise.
  double switch_blend_s = 0.1;
  double max_acceleration_m_s2 = 0.5;       ///< command rate limit of v_xd, v_yd
  double max_yaw_acceleration_rad_s2 = 0.5; ///< of w_zd
  /// Add each leg's gravity torques (legGravityTorques, Table 1 masses) to eqs 19 and 37: the
  /// paper's model neglects the 40 kg of legs; uncompensated, the stance legs' weight alone makes
  /// ~17 N of horizontal ground force per leg that eq 17 did not ask for (see the README).
  bool leg_gravity_compensation = true;
  QuadrupedLegMasses leg_masses;
  TrotGains gains;
  std::vector<TrotCommand> commands;  ///< empty: trot in place
};

/// Throws ParameterError naming the field.
void validate(const TrotControllerParameters& p);

/// Joint order of the controller: FL, FR, HL, HR, each (hip_roll, hip_pitch, knee).
std::vector<std::string> quadrupedJointNames();
/// The foot sites of the model, in Leg order.
std::vector<std::string> quadrupedFootSites();

/// A Cartesian spring-damper on one foot in {O_b} (eqs 31-36, eq 2.9): f = K (p_d - p) + B (v_d - v),
/// tau = J^T f (37); with its stored energy and dissipated power (chapter 5).
struct FootSpringResult {
  Eigen::Vector3d torque_n_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  double energy_j = 0.0, dissipation_w = 0.0;
};
FootSpringResult footSpringDamper(const QuadrupedGeometry& g, Leg leg, const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot,
                                  const Eigen::Vector3d& p_set, const Eigen::Vector3d& v_set, const Eigen::Vector3d& k,
                                  const Eigen::Vector3d& b);

class QuadrupedTrotController : public Controller {
 public:
  explicit QuadrupedTrotController(TrotControllerParameters p);

  std::vector<std::string> actuatedJoints() const override { return quadrupedJointNames(); }
  std::vector<std::string> diagnosticNames() const override;
  Command evaluate(const Sensors& s) const override;
  bool update(const Sensors& s) override;
  int discreteState() const override { return static_cast<int>(gait_.phase()); }
  std::string discreteStateName(int s) const override { return trotPhaseName(static_cast<TrotPhase>(s)); }

  const TrotGait& gait() const { return gait_; }
  const TrotControllerParameters& parameters() const { return p_; }
  /// The filtered leg-odometry velocity of the torso in {O_b} (m/s).
  const Eigen::Vector3d& velocityEstimate() const { return velocity_m_s_; }
  /// The rate-limited command now: (v_xd, v_yd, w_zd).
  const Eigen::Vector3d& command() const { return command_; }

 private:
  const TrotCommand& scheduled(double t_s) const;
  double apexNow(double t_s) const;
  void startSwing(const Sensors& s, Leg leg);
  Eigen::Vector2d landingPoint(const Sensors& s, Leg leg) const;

  TrotControllerParameters p_;
  TrotGait gait_;
  std::array<SwingTrajectory, 4> swing_;
  std::array<Eigen::Vector3d, 4> hold_;
  Eigen::Vector3d velocity_m_s_ = Eigen::Vector3d::Zero();
  double psi_jump_rad_ = 0.0, h_jump_m_ = 0.0;  ///< eqs 20-21's jump at the latest pair switch
  double blend_start_s_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();
  double last_update_s_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace vmc
