#pragma once
// A virtual model controller as data: what `vmc sim --model robot.xml --controller controller.toml`
// runs on a user's robot (config/controller_config reads the TOML into these plain structs;
// described_controller.hpp turns them into a Controller; described_scenario.hpp into a run).
//
// The language is the thesis's (chapter 2): a component acts between reaction frames {A} (MJCF
// bodies or sites, or "world") and an action frame {B}; its generalized displacement X has the
// listed axes: x, y, z the world-frame position of {B} from {A}, roll, pitch, yaw the rotation of
// {B} about the world x, y, z axes (the reaction frame stays parallel to the world, as a point
// foot's {A} does in chapter 3; or, with frame = "from", in {A}'s own axes). With several reaction frames X is measured from their mean and the
// force is split over one serial path per frame (section 2.6, eqs 2.11-2.23): the natural
// constraints are the unactuated joints each path crosses, the design constraints the joints whose
// torques the user makes equal (Spring Turkey's equal hip torques, eq 3.13).

#include <limits>
#include <string>
#include <vector>

#include "simulation/engine/ground_contact.hpp"
#include "simulation/engine/joint_actuators.hpp"

namespace vmc {

/// One axis of a set point as a function of time (s); value and rate in the axis's unit (m, rad).
struct TimeFunction {
  enum class Kind { kConstant, kRamp, kSinusoid, kPiecewiseLinear };
  Kind kind = Kind::kConstant;
  double value = 0.0;                                  ///< constant
  double from = 0.0, to = 0.0, t0_s = 0.0, t1_s = 1.0; ///< ramp: from until t0, linear to `to` at t1, then held
  double mean = 0.0, amplitude = 0.0, period_s = 1.0, phase_rad = 0.0;  ///< mean + amplitude sin(2 pi t / period + phase)
  std::vector<double> times_s, values;                 ///< piecewise linear through (t_i, v_i), held outside

  double at(double t_s) const;
  double rate(double t_s) const;  ///< d/dt (0 at the kinks' far sides and outside the ramp)
  static TimeFunction constant(double v) {
    TimeFunction f;
    f.value = v;
    return f;
  }
};

enum class VirtualAxis { kX, kY, kZ, kRoll, kPitch, kYaw };
bool isRotational(VirtualAxis a);
std::string axisName(VirtualAxis a);  ///< "x", ..., "yaw"

struct ComponentDescription {
  enum class Kind { kSpringDamper, kPolynomialSpringDamper, kConstantForce, kVirtualMass };
  std::string name;
  Kind kind = Kind::kSpringDamper;
  std::vector<std::string> from;  ///< reaction frames; "world" is the world frame
  std::string to;                 ///< action frame
  std::vector<VirtualAxis> axes;
  std::vector<double> stiffness, damping;       ///< per axis (N/m, N s/m; N m/rad, N m s/rad)
  /// Polynomial: F = -sum_k spring[k] e^(k+1) - sum_k damper[k] v^(k+1) on every axis (odd powers only).
  std::vector<double> spring_coefficients, damping_coefficients;
  std::vector<double> force;                    ///< constant force per axis (N, N m)
  /// Virtual mass (components.hpp VirtualMass): a mass (kg, or kg m^2 on rotational axes) tied to
  /// {B} by a spring-damper (stiffness[0], damping[0]), starting at rest where {B} is.
  double mass_kg = 0.0;
  std::vector<TimeFunction> set_point;          ///< per axis (springs)
  bool damper_follows_set_point = true;         ///< eq 2.9's X_d_dot; false: dampers act against X_dot alone
  /// Axes in {A}'s own frame instead of the world's (one reaction frame): X = R_A^T (p_B - p_A) and
  /// the rotation vector of R_A^T R_B, so that a swing leg's set point moves with the body;
  /// J = R_A^T (J_B - J_A + [p_B - p_A]x J_A,rot) (d/dt R_A^T d = R_A^T (d' + d x w_A)).
  bool in_reaction_frame = false;
  /// Axes whose force the natural constraints decide instead of the component (the CFS of eq
  /// 2.15: f_x of a limp-ankle leg, eq 3.6). Needed for one path crossing unactuated joints.
  std::vector<VirtualAxis> free_axes;
  std::vector<std::pair<std::string, std::string>> equal_torques;  ///< design constraints: tau_a = tau_b
  std::string where;  ///< how messages name it: "[[component]] 'height' (line 12): "
};

/// A state of the state machine: the components it runs and the joints whose torque it zeroes or
/// holds at the value it had when the state was entered.
struct StateDescription {
  std::string name;
  std::vector<std::string> components;
  std::vector<std::string> zero_torque, hold_torque;
  std::string where;
};

/// A transition fires at a control tick when every condition it lists holds (first match in file order).
struct TransitionDescription {
  std::string from, to;
  std::vector<std::string> contact, no_contact;  ///< contact switches (sites) closed / open
  double after_s = 0.0;                          ///< time in the state at least this
  std::string quantity;                          ///< "" or a sensed quantity (DescribedController::quantityNames)
  double above = -std::numeric_limits<double>::infinity(), below = std::numeric_limits<double>::infinity();
  std::string where;
};

/// A threshold on a trace statistic: pass/fail as the built-in scenarios' criteria.
struct CriterionDescription {
  std::string name;
  std::string column;     ///< a trace column (simulation/trace.hpp), e.g. "q_left_knee", "height_z_m"
  std::string statistic;  ///< max, min, mean, max_abs, rms, final, range
  double from_s = 0.0, to_s = std::numeric_limits<double>::infinity();
  double min = -std::numeric_limits<double>::infinity(), max = std::numeric_limits<double>::infinity();
  std::string where;
};

struct ControllerDescription {
  std::vector<JointActuatorSpec> actuators;       ///< the driven joints, in order
  std::vector<std::string> encoders;              ///< sensed joints without an actuator (torque always 0)
  std::string pitch_joint;                        ///< boom hinge read as the pitch sensor ("" none)
  std::string imu_body;                           ///< body with a free joint: attitude and gyro ("" none)
  std::vector<std::string> contact_sites;         ///< contact points with switches
  double contact_threshold_n = 1.0;
  std::vector<ComponentDescription> components;
  std::vector<StateDescription> states;           ///< empty: one state running every component
  std::vector<TransitionDescription> transitions;
};

/// How the run is set up: initial state, duration, contact, integrator, judged by criteria.
struct RunDescription {
  double duration_s = 5.0;
  std::vector<double> initial_qpos, initial_qvel;  ///< empty: the model's qpos0 / zero
  std::string keyframe;                            ///< or an MJCF keyframe's qpos
  ContactParameters contact;
  double relative_tolerance = 0.0, absolute_tolerance = 0.0;  ///< 0: the engine's defaults
  std::vector<std::string> trace_points;
  std::vector<CriterionDescription> criteria;
  std::string where = "[simulation] ";  ///< how messages name the [simulation] table (with its line)
};

struct SimulationDescription {
  ControllerDescription controller;
  RunDescription run;
};

}  // namespace vmc
