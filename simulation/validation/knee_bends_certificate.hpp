#pragma once
// Issue 12 part 3: the linear certificate of chapters 7-8 against the nonlinear robot, for Spring
// Turkey standing in double support on its SEAs (the knee-bends scenario with its set point held).
//
// The linear side (kneeBendsLinearProblem): the scenario's pose linearised with MuJoCo
// (mjcf_linearization.hpp) with both feet pinned, along the vertical virtual component's
// direction (the hip point {B}, world z): Lambda_z, D_z, K_z, and dq = Jbar dz. Each joint's SEA
// acts on its own joint, tau_j = G tau_d,j + Z theta_j (actuator.hpp); the vertical force the body
// feels from them is sum_j Jbar_j tau_j, so along z the actuator is the same G with
//   Z_z = S Z,   S = sum over the actuated joints of Jbar_j^2   (rad^2/m^2)
// (all joints carry the same SEA): an SEA of spring S k_s in the task coordinate. The virtual model
// is VM = k_z + b_z s; the x and pitch components are left out (they are soft and, through Jbar,
// free). This is the chapter-7 problem whose RHP crossing, small-gain bound and passivity limit
// parameter_limits.hpp predicts.
//
// The nonlinear side (measureGrowth): the full simulation (every DOF, compliant contact, SEA states,
// 1 kHz zero-order hold, torque and speed limits) started with a vertical kick of the body, and the
// growth rate sigma (1/s) of the height oscillation fitted to the logarithm of its peak deviation
// per window, over windows after the start transient and before an actuator first saturates (or
// the deviation passes kLinearAmplitude_m): a clipped torque bounds the growth in a limit cycle. sigma < 0: the oscillation dies out; > 0: it
// grows (or the robot falls). The simulated limit is where sigma changes sign (bisection).

#include <map>
#include <string>
#include <vector>

#include "analysis/realisability/parameter_limits.hpp"
#include "simulation/engine/simulator.hpp"
#include "simulation/linearization/mjcf_linearization.hpp"

namespace vmc {

struct KneeBendsLinearModel {
  MjcfLinearization linearization;   ///< along the hip point's z, feet pinned
  double reflection_rad2_per_m2 = 0;  ///< S
  double joint_sea_stiffness_n_m_per_rad = 0.0;  ///< k_s of each joint's SEA
  ActuatorModel task_actuator;       ///< G, S Z
  double k_z_n_per_m = 0.0, b_z_n_s_per_m = 0.0;  ///< the scenario's values
  /// The 1-DOF problem with the given vertical stiffness and damping.
  LinearVmcProblem problem(double k_z_n_per_m, double b_z_n_s_per_m) const;
};

/// Overrides: knee-bends parameters (ground_stiffness, mean_height, b_z, sea_bandwidth_hz ...);
/// amplitude is forced to 0. Throws ParameterError naming a bad override.
KneeBendsLinearModel kneeBendsLinearModel(const std::map<std::string, double>& overrides);

struct GrowthOptions {
  double t_end_s = 1.0;
  double kick_m_s = 0.005;    ///< initial vertical velocity of the body
  double settle_s = 0.15;     ///< start transient left out of the fit
  double window_s = 0.05;     ///< one peak per window
  ControlMode control = ControlMode::kSampled;
};

struct GrowthMeasurement {
  double parameter = 0.0;
  double growth_rate_1_s = 0.0;   ///< sigma, fitted
  double peak_deviation_m = 0.0;  ///< largest |z - mean| after the transient
  bool fell = false;              ///< the scenario's stop condition ended it (counts as unstable)
  bool complete = false;          ///< the integrator reached t_end (or the fall)
  std::string failure;
  int windows_fitted = 0;
  double saturated_at_s = -1.0;   ///< when an actuator first clipped its torque (-1: never); the fit ends there
  bool unstable() const { return fell || growth_rate_1_s > 0.0; }
};

constexpr double kLinearAmplitude_m = 0.01;
constexpr double kNeutralPole_rad_s = 0.1;

/// The state a stable run settles to: joint positions (qpos, nq) and actuator torques at its end.
struct SettledState {
  Eigen::VectorXd qpos, torque_n_m;
};
/// Runs knee-bends (set point held, SEAs, continuous control) for t_end_s and reads its last row.
SettledState settledState(const std::map<std::string, double>& overrides, const std::string& param, double value, double t_end_s);

/// A second, independent prediction: the whole simulation model (every DOF, the compliant contact
/// with its regularised friction, the SEA states, the controller inside the right-hand side, i.e.
/// continuous control) linearised about `at`, A = d ydot / dy by central differences (the energy
/// integrals left out); returns max Re(eig A) (1/s) over the poles with |s| >= kNeutralPole_rad_s. It has what the one-coordinate chapter-7 problem
/// leaves out (the ground, x and pitch, the legs' own dynamics) and nothing of the zero-order hold.
double fullModelGrowthRate(const std::map<std::string, double>& overrides, const std::string& param, double value,
                           const SettledState& at);

/// One run of knee-bends with `param` = value (and the overrides), SEAs on every joint.
GrowthMeasurement measureGrowth(const std::map<std::string, double>& overrides, const std::string& param, double value,
                                const GrowthOptions& options);

/// sigma fitted to log(peak |y - window mean|) per window (least squares), on (t, y) samples.
/// Windows with a peak below `floor` (numerical noise) or after the first above `cap` are left out.
double fitGrowthRate(const std::vector<double>& t, const std::vector<double>& y, double t0, double window_s, double floor,
                     double cap, int* windows_used = nullptr);

}  // namespace vmc
