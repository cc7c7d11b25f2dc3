#pragma once
// Virtual model controllers for Spring Turkey (thesis chapter 9), written in the virtual model
// language of chapters 2-3: body components on the hip frame {B} relative to the support foot
// {A}, mapped to joint torques by the dual-leg split (eqs 3.8-3.17, limp point-foot ankles) in
// double support and the limp-ankle single leg (eqs 3.1-3.7) in single support; swing legs by
// joint-space spring-dampers (the thesis's "local virtual spring-dampers at each joint").
//
// Sensors: hip and knee angles and rates, boom pitch, foot switches (the walking extension only;
// stupid walking, like Spring Turkey, has none and uses a delay). Kinematics in closed form
// (models/mechanisms/spring_turkey.hpp), never the simulator's.

#include <string>
#include <vector>

#include "models/mechanisms/spring_turkey.hpp"
#include "simulation/controllers/controller.hpp"

namespace vmc {

/// Virtual components on the body (x, z, theta) in {O}, plus the feed-forward forces.
struct BodyComponents {
  double k_x_n_per_m = 0.0, b_x_n_s_per_m = 0.0;
  double k_z_n_per_m = 1500.0, b_z_n_s_per_m = 150.0;
  double k_pitch_n_m_per_rad = 40.0, b_pitch_n_m_s_per_rad = 4.0;
  double gravity_force_n = 98.1;  ///< virtual vertical force source: the robot's weight (section 9.3)
};

/// Leg joint order of every Spring Turkey controller.
std::vector<std::string> springTurkeyJoints();  // left_hip, left_knee, right_hip, right_knee

/// The body as each foot sees it, from the sensors: X = (x, z, theta) of the hip from the foot
/// (eq 3.1) and its rate, per leg.
struct SpringTurkeyBodyEstimate {
  SerialChain leg[2];
  Eigen::Vector3d thesis_angles[2];   ///< (theta_a, theta_k, theta_h) per leg
  Eigen::Vector3d X[2], X_dot[2];
  /// Mass centre from the hip and its rate (world x, z): the link masses of SpringTurkeyGeometry.
  Eigen::Vector2d com_from_hip_m = Eigen::Vector2d::Zero(), com_rate_m_s = Eigen::Vector2d::Zero();
};
SpringTurkeyBodyEstimate estimateBody(const SpringTurkeyGeometry& g, const Sensors& s);

/// Section 9.2: a vertical spring-damper with a sinusoidal set point plus a gravity force,
/// a horizontal spring-damper to the midpoint of the feet, a pitch spring-damper; double support.
class KneeBendsController : public Controller {
 public:
  struct Parameters {
    SpringTurkeyGeometry geometry;
    BodyComponents body{400.0, 60.0, 1500.0, 150.0, 40.0, 4.0, 98.1};
    double mean_height_m = 0.45;     ///< hip above the ground
    double amplitude_m = 0.05;
    double period_s = 2.0;
  };
  explicit KneeBendsController(Parameters p) : p_(p) {}
  std::vector<std::string> actuatedJoints() const override { return springTurkeyJoints(); }
  std::vector<std::string> diagnosticNames() const override;
  Command evaluate(const Sensors& s) const override;
  double heightSetPoint(double t_s) const;
  const Parameters& parameters() const { return p_; }

 private:
  Parameters p_;
};

/// The walking state machine of Figure 9-4 / Table 9.1.
enum class WalkState : int { kDoubleSupport = 1, kLeftSupport = 2, kLeftSupport2 = 3, kRightSupport = 4, kRightSupport2 = 5 };
std::string walkStateName(WalkState s);

/// Speed control for the `walking` extension (the future work of section 9.4), in the virtual
/// model language. Single support is an inverted pendulum over the limp-ankle point foot (f_x
/// follows from f_z and f_theta, eqs 3.6-3.7), so the speed is set where f_x is free, in double
/// support, and by where single support begins and ends; the pendulum is the mass centre's
/// (estimated from the joint angles and the link masses: the hip swings about it with the swing
/// leg), omega^2 = g / h, orbital energy E = v^2 / 2 - omega^2 x^2 / 2.
///  - Double support: a horizontal damper between the body and a frame moving at the target
///    speed (eq 2.9 with a moving set point) plus the constant push, bounded by push_limit, goes
///    through the dual-leg split (eqs 3.8-3.17) with the vertical and pitch components.
///  - Single support is symmetric: entered with the mass centre a = entry_ratio v_cmd / omega
///    behind the front foot and left a ahead of it, so the pendulum gives back the speed it got
///    (E conserved); entered only once E carries the body over the foot at apex_speed_min, so a
///    slow body is pushed longer instead of stalling on the foot.
///  - Foot placement: the swing foot aims 2 a + v T_ds ahead of the support foot, v the mass
///    centre's speed during the swing: a fast body steps further and has as long to brake in;
///    the aim is corrected per step by the measured landing error.
///  - Integral action, once per step: the damper's target speed += speed_gain (v_cmd - v_step),
///    v_step from leg odometry between single-support entries (the swing leg's reaction makes
///    the pendulum gain some energy, which the damper alone would leave as an offset).
/// Uses the foot switches: double support begins at touchdown (touchdown_by_switch).
struct SpeedControl {
  bool enabled = false;                    ///< off: stupid walking
  double command_m_s = 0.6;
  double damping_n_s_per_m = 80.0;         ///< double-support damper to the target-speed frame
  double push_limit_n = 25.0;              ///< |f_x| bound in double support
  double entry_ratio = 0.7;                ///< omega a / v_cmd: the pendulum's depth
  double apex_speed_min_m_s = 0.15;        ///< orbital-energy gate for entering single support
  double double_support_time_s = 0.2;      ///< nominal, sets the stride
  double speed_gain = 0.5;                 ///< target += gain (v_cmd - v_step), per step
  double stride_gain = 0.5;                ///< aim += gain (stride - landed), per step
};

/// Stupid Walking (section 9.3), and with speed control switched on the `walking` extension.
class WalkingController : public Controller {
 public:
  struct Parameters {
    SpringTurkeyGeometry geometry;
    BodyComponents body{0.0, 0.0, 2000.0, 200.0, 40.0, 4.0, 98.1};
    double height_m = 0.52;               ///< nominal hip height above the ground (section 9.3)
    double stride_m = 0.36;               ///< nominal stride: swing foot lands this far ahead of the support foot
    double single_support_fraction = 0.5; ///< of the stride the body travels in single support
    double over_foot_m = 0.02;            ///< "body nearly over the foot": within this behind it
    double push_force_n = 12.0;           ///< double-support horizontal force (speed control: added to the damper's)
    double limp_delay_s = 0.04;           ///< LEFT/RIGHT_SUPPORT2: swing leg limp this long
    double swing_clearance_m = 0.05;      ///< swing foot height at mid-swing
    double swing_kp_n_m_per_rad = 40.0, swing_kd_n_m_s_per_rad = 1.2;
    bool swing_set_point_rate = false;    ///< swing dampers relative to the set point's rate (not to rest)
    double swing_press_m = 0.0;           ///< swing path ends this far below the ground
    SpeedControl speed;
    bool touchdown_by_switch = false;     ///< leave SUPPORT2 on the foot switch instead of the delay,
                                          ///< the swing leg held on its landing set point meanwhile
    double touchdown_timeout_s = 0.2;     ///< with switches: double support anyway after this
    WalkState initial_state = WalkState::kLeftSupport;
  };
  explicit WalkingController(Parameters p);
  std::vector<std::string> actuatedJoints() const override { return springTurkeyJoints(); }
  std::vector<std::string> diagnosticNames() const override;
  Command evaluate(const Sensors& s) const override;
  bool update(const Sensors& s) override;
  int discreteState() const override { return static_cast<int>(state_); }
  std::string discreteStateName(int s) const override { return walkStateName(static_cast<WalkState>(s)); }

  int supportTransitions() const { return transitions_; }  ///< left <-> right support changes ("steps")
  const Parameters& parameters() const { return p_; }
  double targetSpeed_m_s() const { return target_speed_m_s_; }  ///< the double-support damper's frame speed
  double lastStepSpeed_m_s() const { return step_speed_m_s_; }  ///< odometry, between single-support entries

 private:
  int supportLeg() const;      ///< 0 left, 1 right, -1 double support
  int frontLeg() const;        ///< double support: the leg single support goes to next
  double omega_rad_s() const;  ///< linear inverted pendulum: sqrt(g / h)
  double entryDistance_m() const;  ///< single support begins with the body this far behind the front foot
  double exitDistance_m() const;   ///< and ends this far ahead of the support foot
  double strideNow(const SpringTurkeyBodyEstimate& b) const;  ///< the planned stride
  double strideAim(const SpringTurkeyBodyEstimate& b) const;  ///< the swing set point's (corrected for the landing error)
  double pushNow(const SpringTurkeyBodyEstimate& b) const;
  double speedEstimate(const SpringTurkeyBodyEstimate& b) const;
  /// The horizontal position (and rate) the state machine measures from foot `leg`: the hip's
  /// (stupid walking, as the thesis) or, with speed control, the mass centre's (the inverted
  /// pendulum's; the hip swings about it as the swing leg moves).
  double progress_m(const SpringTurkeyBodyEstimate& b, int leg) const;
  double progressRate_m_s(const SpringTurkeyBodyEstimate& b, int leg) const;
  bool readyForSingleSupport(const SpringTurkeyBodyEstimate& b) const;
  void enterSingleSupport(const Sensors& s, const SpringTurkeyBodyEstimate& b, int front);
  Eigen::Vector2d swingTorques(const Sensors& s, const SpringTurkeyBodyEstimate& b, int leg, Eigen::Vector4d* q_set,
                               Command* c) const;

  Parameters p_;
  WalkState state_;
  WalkState next_support_;          ///< the single-support state double support leads to
  double state_entered_s_ = 0.0;
  Eigen::Vector2d swing_start_{0.0, 0.0};  ///< swing foot from the support foot when the swing began
  bool swing_start_known_ = false;
  int transitions_ = 0;
  int last_support_ = -1;
  // Speed control: leg odometry (world x of the support foot, from the kinematics alone).
  double support_foot_x_m_ = 0.0;
  double last_entry_t_s_ = 0.0, last_entry_x_m_ = 0.0;
  bool have_entry_ = false;
  double target_speed_m_s_ = 0.0, step_speed_m_s_ = 0.0, stride_trim_m_ = 0.0;
  double planned_stride_m_ = 0.0;  ///< latched when single support ends
};

}  // namespace vmc
