#pragma once
// The two controllers of thesis chapter 4 for the foot of section 3.3 (models/robots/foot.xml):
//
//  FootVmcController  virtual model control (section 4.2): a virtual spring-damper on x and one on z
//                     of the top of the upper link {B} from the toe joint {A} (world axes {O}), and a
//                     constant virtual vertical force against gravity, mapped to (toe, ankle) torques
//                     by eq 3.24. While the heel is down the toe is left unactuated (reaction frame at
//                     the ankle); once the heel contact switch opens - the centre of pressure has
//                     passed the toe joint - toe torque is applied too.
//  FootIkController   the "blind" inverse kinematics of section 4.1: the goal pose's top is turned
//                     into joint angles (eq 3.18 inverted, the toe link assumed level) and each joint
//                     is servoed to its angle by its own PD loop, the set points blended from the
//                     initial angles over the same time as the virtual model's set point moves
//                     (optionally: the inverse kinematics of that whole Cartesian path).
//
// Sensors (controller.hpp): joint angles and rates of (toe, ankle), the body pitch, the contact
// switches (toe_tip, ball, heel by default). The robot would measure the BODY angle theta_b of the
// upper link with a gyroscope; the simulated pitch sensor is the model's root hinge, which sits on
// the toe link and so reads theta_f directly. The two are the same information through the
// substitution after eq 3.24, theta_f = theta_b + theta_t + theta_a (see measureFoot).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "models/mechanisms/foot_kinematics.hpp"
#include "simulation/controllers/controller.hpp"
#include "virtual_models/components.hpp"

namespace vmc {

/// The set point of the top {B} from the toe joint {A}, world axes (m): held at start_m, then moved
/// to each move's target by a minimum-jerk blend (zero velocity and acceleration at both ends) over
/// its duration; a duration of 0 is a step. Moves superpose (each adds its displacement from the
/// previous move's target), so one may start before the previous one has ended. A move with a pivot
/// blends the polar angle and radius about it instead of the straight line: an arc about the ankle
/// is the path the top can follow while the foot is flat and the toe unactuated.
struct FootTopSchedule {
  struct Move {
    double start_s = 0.0, duration_s = 0.0;
    Eigen::Vector2d to_m = Eigen::Vector2d::Zero();
    std::optional<Eigen::Vector2d> pivot_m;
  };
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  std::vector<Move> moves;

  /// Throws std::invalid_argument for a negative or non-finite duration or start.
  void validate() const;
  Eigen::Vector2d position(double t_s) const;
  Eigen::Vector2d velocity(double t_s) const;
  Eigen::Vector2d finalPosition() const { return moves.empty() ? start_m : moves.back().to_m; }
  double endTime() const;     ///< when the last move ends
  SetPoint setPoint() const;  ///< for SpringDamper
};

/// Index of each contact switch in Sensors::foot_contact (the order of RobotSetup::contact_sites).
struct FootContactSwitches {
  int toe_tip = 0, ball = 1, heel = 2;
};

/// What the sensors say, in the thesis's angles.
struct FootMeasurement {
  FootAngles angles;                                      ///< theta_t, theta_a, theta_f
  Eigen::Vector2d joint_rates_rad_s = Eigen::Vector2d::Zero();  ///< theta_t', theta_a'
  double foot_rate_rad_s = 0.0;                           ///< theta_f'
  bool heel_down = true;
  double body_rad() const { return angles.body_rad(); }   ///< theta_b, what a gyroscope on the upper link reads
};

/// Joint order (toe, ankle); body_pitch is the root hinge reading theta_f (foot.xml). Throws
/// std::invalid_argument when the sensor vectors are too short.
FootMeasurement measureFoot(const Sensors& sensors, const FootContactSwitches& switches);

/// Top of the upper link from the toe joint in world axes, its full rate and the torque map.
struct FootTopState {
  Eigen::Vector2d X_m;        ///< eq 3.21
  Eigen::Vector2d X_dot_m_s;  ///< d/dt of eq 3.21: ^O J theta' + (d R_OA / d theta_f) X theta_f'
  Eigen::Matrix2d J_O;        ///< eq 3.22 (at fixed theta_f); tau = J_O^T F is eq 3.24
};
FootTopState footTopState(const FootGeometry& g, const FootMeasurement& m);

/// Eq 3.18 inverted with {A} level ({A} = {O}): the (theta_t, theta_a) that put the top at X, on the
/// branch sin(theta_a) < 0 (upper link above the foot, like the upright theta_a = -pi/2). Throws
/// SingularConfiguration when X is out of reach (|X| outside [|L2 - L1|, L1 + L2]).
Eigen::Vector2d footInverseKinematics(const FootGeometry& g, const Eigen::Vector2d& top_from_toe_m);

struct FootVmcGains {
  double k_x_n_per_m = 1500.0, b_x_n_s_per_m = 25.0;  ///< horizontal virtual spring-damper
  double k_z_n_per_m = 1500.0, b_z_n_s_per_m = 25.0;  ///< vertical virtual spring-damper
  /// Constant virtual vertical force at the top: the upper link's weight (foot.xml: 3 kg). At the
  /// moment the heel lifts it must carry about the whole weight (see foot_scenarios.cpp).
  double gravity_force_n = 3.0 * 9.81;
  double heel_switch_debounce_s = 0.01;  ///< the heel switch must stay open this long
  /// The toe's support window (not in the thesis): on its toes the foot stands on the 5 cm toe link
  /// alone, which can only press its tip down (tau_t >= 0; a negative toe torque lifts the 50 g toe
  /// link) and no harder than the load on it times its length (0.05 m x 32 N = 1.6 N m with the whole
  /// weight on it, less while the heel still carries some; beyond, the ball lifts). The virtual
  /// model's toe torque is clipped to [min, max]: virtual actuator saturation (section 6.1) imposed
  /// by the unilateral ground rather than by the motor.
  double toe_torque_min_n_m = 0.0;
  double toe_torque_max_n_m = 1.0;
};

/// Virtual model control of the foot, section 4.2 (see the file comment).
class FootVmcController : public Controller {
 public:
  enum State : int { kOnHeel = 0, kOnToes = 1 };

  FootVmcController(FootGeometry geometry, FootTopSchedule schedule, FootVmcGains gains,
                    FootContactSwitches switches = {});

  std::vector<std::string> actuatedJoints() const override { return {"toe", "ankle"}; }
  /// x_m, z_m, x_set_m, z_set_m, F_x_n, F_z_n, toe_actuated, tau_toe_vm_n_m (eq 3.24's toe torque
  /// before the support window; 0 while the toe is unactuated).
  std::vector<std::string> diagnosticNames() const override;
  Command evaluate(const Sensors& sensors) const override;
  /// On heel -> on toes once the heel switch has been open for the debounce time (one way).
  bool update(const Sensors& sensors) override;
  int discreteState() const override { return state_; }
  std::string discreteStateName(int state) const override;

 private:
  FootGeometry geometry_;
  FootTopSchedule schedule_;
  FootVmcGains gains_;
  FootContactSwitches switches_;
  SpringDamper spring_;
  ConstantForce gravity_;
  State state_ = kOnHeel;
  double heel_open_since_s_ = std::numeric_limits<double>::quiet_NaN();
};

struct FootIkGains {
  /// The toe gains must stay sampled-stable on the 50 g toe link alone (the failure lifts it off
  /// the ground): K_d T / I_toe << 2 with I_toe = 4.3e-5 kg m^2 at T = 1 ms.
  double kp_toe_n_m_per_rad = 20.0, kd_toe_n_m_s_per_rad = 0.01;
  double kp_ankle_n_m_per_rad = 60.0, kd_ankle_n_m_s_per_rad = 2.0;
};

/// Where the inverse kinematics takes its angles from.
enum class FootIkTarget {
  kGoalPose,        ///< the goal pose only, approached in joint space (section 4.1's blind servo)
  kCartesianPath,   ///< every point of the Cartesian set-point path
};

/// Joint-space servo to the inverse kinematics of the set point (section 4.1's local method).
class FootIkController : public Controller {
 public:
  FootIkController(FootGeometry geometry, FootTopSchedule schedule, FootIkGains gains,
                   FootIkTarget target = FootIkTarget::kGoalPose);

  std::vector<std::string> actuatedJoints() const override { return {"toe", "ankle"}; }
  /// q_set_toe, q_set_ankle, x_m, z_m, x_set_m, z_set_m (x_set, z_set: where the joint set points
  /// put the top if the toe link were level, eq 3.18).
  std::vector<std::string> diagnosticNames() const override;
  Command evaluate(const Sensors& sensors) const override;
  /// Joint set points (theta_t, theta_a) and their rates at time t.
  Eigen::Vector2d jointSetPoint(double t_s) const;
  Eigen::Vector2d jointSetPointRate(double t_s) const;

 private:
  double moveStart() const;

  FootGeometry geometry_;
  FootTopSchedule schedule_;
  FootIkGains gains_;
  FootIkTarget target_;
  Eigen::Vector2d q_start_, q_goal_;  ///< kGoalPose: joint angles of the initial and the goal top
};

}  // namespace vmc
