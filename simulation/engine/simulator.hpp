#pragma once
// Runs a RobotSystem under its controller through time with one of the integrators of
// integrator.hpp and records a trace.
//
// Control modes:
//  sampled     the controller runs every control_period_s and its command is held (zero-order
//              hold, as on the robot's computer). The integrator stops exactly at each tick and
//              restarts there (the held torque jumps): free for ARKODE's one-step methods, a cold
//              start at order 1 for CVODE's BDF (which re-uses a Jacobian younger than
//              jacobian_max_age_s from the same contact mode). `naive` keeps the integrator's
//              history across the jumps instead (stops only): many error-test failures.
//  continuous  the controller's force law is evaluated inside the right-hand side; its discrete
//              state (state machine) still advances at the control ticks, with a restart only
//              when it changes.
// Contact touchdown / lift-off are located as roots and restart the integrator (the contact force
// law kinks there).

#include <functional>
#include <string>
#include <vector>

#include "simulation/engine/integrator.hpp"
#include "simulation/engine/robot_system.hpp"
#include "simulation/trace.hpp"

namespace vmc {

enum class ControlMode { kSampled, kContinuous };

/// The integrator a control mode runs when IntegratorOptions::method is empty: chosen by the
/// work-precision benchmark (benchmarks/simulation_benchmark.cpp).
std::string defaultIntegrator(ControlMode control);

/// The whole-run step budget when IntegratorOptions::max_total_steps is 0: generous against
/// every shipped scenario (the worst needs about 1/10 of it), small enough that a run the
/// integrator cannot finish ends in seconds.
long defaultStepBudget(double t_end_s);

struct SimulationOptions {
  double t_end_s = 5.0;
  ControlMode control = ControlMode::kSampled;
  double control_period_s = 0.001;
  /// MuJoCo engine only: its timestep (0: the control period); must divide the control period.
  double mujoco_timestep_s = 0.0;
  /// Ends the run as an integrator failure after this much wall-clock time (0: no limit).
  double max_wall_s = 0.0;
  double trace_period_s = 0.005;      ///< rounded to a multiple of the control period
  bool naive_sampling = false;        ///< sampled mode without restarts (benchmark reference)
  bool energy_audit = true;           ///< V and dV/dt in the trace (costs a few evaluations per row)
  IntegratorOptions integrator;
  std::function<void(double fraction_done)> progress;
  /// Ends the run early (not a failure) when it returns a reason, e.g. "fell: hip below 0.25 m".
  std::function<std::string(const PlantSnapshot&)> stop_condition;
  /// Extra trace columns from a snapshot (scenario-specific, e.g. body height above the ground).
  std::vector<std::string> extra_columns;
  std::function<std::vector<double>(const PlantSnapshot&)> extra_values;
  std::vector<std::string> trace_points;  ///< bodies or sites whose world x, y, z go in the trace
  /// Torques the actuators hold at t = 0 (one per actuator; empty: zero, at rest). CVODE engine.
  Eigen::VectorXd initial_torque_n_m;
};

void validate(const SimulationOptions& o);

struct ContactEvent {
  double t_s = 0.0;
  std::string site;
  bool touchdown = true;  ///< false: lift-off
};

struct SimulationResult {
  TraceTable trace;
  bool complete = false;       ///< reached t_end (or a stop condition) without integrator failure
  std::string failure;         ///< why it ended early: time and cause
  std::string stop_reason;     ///< set when the stop condition ended the run
  double t_end_s = 0.0;        ///< the end time asked for (SimulationOptions::t_end_s), s
  double t_reached_s = 0.0;
  double wall_s = 0.0;
  std::string integrator;      ///< the method that ran (integratorNames(), or "mujoco-euler")
  IntegratorStats stats;
  std::vector<ContactEvent> events;
};

/// Issue 9: a sampled (zero-order hold) servo whose gain double precision cannot carry through
/// the run. For actuated joint j alone, with the largest inertia I_j it can feel (the others locked:
/// H_jj, RobotSystem::jointInertia, so that the growth below is the least possible) and the
/// controller's sensitivities g_v = d tau_j / d theta'_j, g_q = d tau_j / d theta_j (by
/// differences at the initial sensors), the torque held over a period T turns the rate into
///   v_{k+1} = v_k + (T / I_j) (g_v v_k + g_q q_k),   so |v| grows by  rho_j = |1 + T g_v / I_j + T^2 g_q / I_j|
/// per tick (exact for g_q = 0). From round-off (eps = 2.2e-16 of 1 rad/s) the rate overflows
/// double precision (1.8e308) after n_j = ln(DBL_MAX / eps) / ln rho_j = 745.8 / ln rho_j ticks;
/// when that comes before the run's end no integrator can finish: throws ParameterError naming
/// the joint. (The loop is stable only for rho_j < 1, e.g. a rate gain below 2 I_j / T; the
/// bound here rejects only what must overflow, not every unstable loop.) Joints with a finite torque limit are exempt (the limit bounds the growth); so is
/// continuous control (no hold).
void requireRepresentableSampledLoop(RobotSystem& system, const Eigen::VectorXd& y0, const SimulationOptions& options);

SimulationResult simulate(RobotSystem& system, const Eigen::VectorXd& qpos0, const Eigen::VectorXd& qvel0,
                          const SimulationOptions& options);

}  // namespace vmc
