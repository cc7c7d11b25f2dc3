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

/// Stupid Walking (section 9.3), and with speed control switched on the `walking` extension:
/// the double-support push modulated by the speed error and the stride by foot placement
/// (the thesis's future work, section 9.4).
class WalkingController : public Controller {
 public:
  struct Parameters {
    SpringTurkeyGeometry geometry;
    BodyComponents body{0.0, 0.0, 2000.0, 200.0, 40.0, 4.0, 98.1};
    double height_m = 0.52;               ///< nominal hip height above the ground (section 9.3)
    double stride_m = 0.36;               ///< nominal stride: swing foot lands this far ahead of the support foot
    double single_support_fraction = 0.5; ///< of the stride the body travels in single support
    double over_foot_m = 0.02;            ///< "body nearly over the foot": within this behind it
    double push_force_n = 12.0;           ///< double-support horizontal force
    double limp_delay_s = 0.04;           ///< LEFT/RIGHT_SUPPORT2: swing leg limp this long
    double swing_clearance_m = 0.05;      ///< swing foot height at mid-swing
    double swing_kp_n_m_per_rad = 40.0, swing_kd_n_m_s_per_rad = 1.2;
    // Speed control (the `walking` scenario); zero gains: stupid walking.
    double speed_command_m_s = 0.0;
    double push_gain_n_s_per_m = 0.0;     ///< push += gain (v_cmd - v)
    double placement_gain_s = 0.0;        ///< stride += gain (v - v_cmd)
    bool touchdown_by_switch = false;     ///< leave SUPPORT2 on the foot switch instead of the delay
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

 private:
  int supportLeg() const;      ///< 0 left, 1 right, -1 double support
  double strideNow() const;
  double pushNow() const;
  double speedEstimate(const SpringTurkeyBodyEstimate& b) const;

  Parameters p_;
  WalkState state_;
  WalkState next_support_;          ///< the single-support state double support leads to
  double state_entered_s_ = 0.0;
  double speed_at_step_m_s_ = 0.0;  ///< the speed estimate latched at the last transition
  Eigen::Vector2d swing_start_{0.0, 0.0};  ///< swing foot from the support foot when the swing began
  int transitions_ = 0;
  int last_support_ = -1;
};

}  // namespace vmc
