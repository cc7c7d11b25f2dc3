#include "simulation/engine/simulator.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "models/parameter_error.hpp"
#include "simulation/engine/trace_recorder.hpp"

namespace vmc {

std::string defaultIntegrator(ControlMode control) { return control == ControlMode::kContinuous ? "cvode-bdf" : "dirk-esdirk43"; }

long defaultStepBudget(double t_end_s) { return std::max(100000L, std::lround(100000.0 * t_end_s)); }

void validate(const SimulationOptions& o) {
  requirePositive("t_end", o.t_end_s, "simulated time, s");
  requirePositive("control_period", o.control_period_s, "s");
  requirePositive("trace_period", o.trace_period_s, "s");
  requireNonNegative("max_wall", o.max_wall_s, "s, 0: no limit");
  requireNonNegative("timestep", o.mujoco_timestep_s, "s, 0: the control period");
  if (o.mujoco_timestep_s > 0.0) {
    const double steps = o.control_period_s / o.mujoco_timestep_s;
    if (o.mujoco_timestep_s > o.control_period_s || std::abs(steps - std::round(steps)) > 1e-9 * steps)
      throw ParameterError("timestep", o.mujoco_timestep_s,
                           "must divide the control period " + std::to_string(o.control_period_s) + " s (e.g. 0.001, 0.0005, 0.00025)");
  }
  validate(o.integrator);
}

namespace {
std::string timeText(double t_s) {
  std::ostringstream when;
  when << std::setprecision(9) << t_s;
  return when.str();
}
}  // namespace

void requireRepresentableSampledLoop(RobotSystem& sys, const Eigen::VectorXd& y0, const SimulationOptions& o) {
  if (o.control != ControlMode::kSampled) return;
  const double period = o.control_period_s, ticks = o.t_end_s / period;
  const Sensors s0 = sys.sensors(0.0, y0);
  const Eigen::VectorXd tau0 = sys.controller().evaluate(s0).torque_n_m;
  const auto& actuators = sys.setup().actuators;
  const std::vector<std::string> joints = sys.controller().actuatedJoints();
  for (int j = 0; j < static_cast<int>(actuators.size()) && j < tau0.size(); ++j) {
    if (std::isfinite(actuators[j].torque_limit_n_m)) continue;
    auto sensitivity = [&](bool rate) {
      Sensors s = s0;
      double& x = rate ? s.joint_rates_rad_s(j) : s.joint_angles_rad(j);
      const double h = 1e-6 * std::max(1.0, std::abs(x));
      x += h;
      return (sys.controller().evaluate(s).torque_n_m(j) - tau0(j)) / h;
    };
    const double g_v = sensitivity(true), g_q = sensitivity(false);
    const double inertia = sys.jointInertia(j, y0);
    const double rho = std::abs(1.0 + period * g_v / inertia + period * period * g_q / inertia);
    if (!(rho > 1.0)) continue;
    const double overflow_ticks =
        (std::log(std::numeric_limits<double>::max()) - std::log(std::numeric_limits<double>::epsilon())) / std::log(rho);
    if (overflow_ticks >= ticks) continue;
    std::ostringstream why;
    why << std::setprecision(3) << "with the joint's largest inertia I = " << inertia << " at the " << period * 1e3
        << " ms control period the held torque multiplies its rate by " << rho << " per tick (d tau/d theta = " << g_q
        << "): from round-off, double precision overflows after " << std::ceil(overflow_ticks) << " ticks ("
        << std::ceil(overflow_ticks) * period << " s), before the run ends at " << o.t_end_s
        << " s (the loop is stable only for rate gains below 2 I / T = " << 2.0 * inertia / period
        << "; a torque limit would bound the growth)";
    throw ParameterError("controller rate gain d tau/d theta' at joint '" + joints[j] + "'", g_v, why.str());
  }
}

SimulationResult simulate(RobotSystem& sys, const Eigen::VectorXd& qpos0, const Eigen::VectorXd& qvel0,
                          const SimulationOptions& o) {
  validate(o);
  const auto wall_start = std::chrono::steady_clock::now();
  SimulationResult result;
  result.t_end_s = o.t_end_s;
  TraceRecorder recorder(sys.setup(), sys.controller(), o.trace_points, o.extra_columns);
  const bool sampled = o.control == ControlMode::kSampled;
  Command held;
  const Command* const held_or_null = sampled ? &held : nullptr;  // continuous: evaluate inside the RHS

  IntegratorOptions io = o.integrator;
  if (io.method.empty()) io.method = defaultIntegrator(o.control);
  const long step_budget = io.max_total_steps > 0 ? io.max_total_steps : defaultStepBudget(o.t_end_s);
  // The wall-clock budget is checked inside the right-hand side (every 256 evaluations), so that
  // a run stuck in one control tick ends too.
  const bool wall_budget = o.max_wall_s > 0.0;
  long rhs_calls = 0;
  auto wallExceeded = [&] {
    return wall_budget && std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count() > o.max_wall_s;
  };
  std::unique_ptr<Integrator> integrator;
  auto rhs = [&](double t, Integrator::ConstState y, Integrator::StateRate ydot) -> int {
    std::string failure;
    try {
      if (wall_budget && ++rhs_calls % 256 == 0 && wallExceeded()) {
        failure = "the wall-clock budget of " + timeText(o.max_wall_s) + " s is used up (--max-wall)";
      } else if (sys.derivatives(t, y, held_or_null, ydot, &failure)) {
        return 0;
      }
    } catch (const std::exception& e) {
      failure = std::string(e.what()) + " at t = " + std::to_string(t) + " s";
    }
    integrator->setFailure(failure);
    return 1;
  };
  auto roots = [&](double t, Integrator::ConstState y, Integrator::StateRate g) {
    try {
      sys.roots(t, y, g);
    } catch (const std::exception&) {
      g.setOnes();
    }
  };
  // Sampled control holds the command: the stiff part of the Jacobian is the plant's alone and
  // costs about one right-hand side (RobotSystem::stiffJacobian). Continuous control has the
  // controller's feedback in the right-hand side: difference quotients see it.
  // A W-method takes the configuration columns in closed form too (no right-hand sides): measured
  // (work-precision benchmark, rosw-ros34pw2 at rtol 1e-4) 0.73 of the CPU on trot-omni's first
  // second and 0.92 on Stupid Walking's, at the same error within 15 %.
  Integrator::Jacobian jacobian;
  const auto columns = integratorInfo(io.method).any_jacobian ? RobotSystem::ConfigurationColumns::kClosedForm
                                                              : RobotSystem::ConfigurationColumns::kDifferences;
  if (sampled)
    jacobian = [&, columns](double t, Integrator::ConstState y, Eigen::Ref<Eigen::MatrixXd> jac) -> int {
      try {
        sys.stiffJacobian(t, y, held, jac, columns);
        return jac.allFinite() ? 0 : 1;
      } catch (const std::exception&) {
        return 1;
      }
    };
  integrator = makeIntegrator(sys.stateSize(), sys.rootCount(), rhs, roots, io, jacobian);
  result.integrator = integrator->name();

  Eigen::VectorXd y = sys.initialState(qpos0, qvel0, o.initial_torque_n_m);
  requireRepresentableSampledLoop(sys, y, o);
  const long ticks = std::lround(o.t_end_s / o.control_period_s);
  const long trace_every = std::max(1L, std::lround(o.trace_period_s / o.control_period_s));
  const long progress_every = std::max(1L, ticks / 100);
  // A cached Jacobian is only reused within one contact set and one controller state.
  const auto mode = [&](double t, const Eigen::VectorXd& state) {
    return sys.contactMode(t, state) + 1024L * sys.controller().discreteState();
  };
  auto restart = [&](double t) {
    y = sys.recentre(integrator->state());
    integrator->restart(t, y, mode(t, y));
  };
  integrator->restart(0.0, y, mode(0.0, y));

  bool ok = true;
  for (long k = 0; k <= ticks && ok; ++k) {
    const double t_k = k * o.control_period_s;
    const Eigen::VectorXd y_k = integrator->state();
    try {
      const Sensors s = sys.sensors(t_k, y_k);
      const bool changed = sys.controller().update(s);
      if (sampled) held = sys.controller().evaluate(s);  // the sensors do not depend on the discrete state
      const bool jump = (sampled && !o.naive_sampling && k > 0) || (changed && !(sampled && o.naive_sampling));
      if (jump || sys.offsetLarge(y_k)) restart(t_k);
      if (k % trace_every == 0 || k == ticks) {
        const Eigen::VectorXd& y_now = integrator->state();
        const PlantSnapshot p = sys.snapshot(t_k, y_now, held_or_null);
        const int ii = sys.integralIndex();
        const double v = o.energy_audit ? sys.lyapunov(p, held_or_null) : std::nan("");
        const double dv = o.energy_audit ? sys.lyapunovRate(t_k, y_now, held_or_null) : std::nan("");
        recorder.record(t_k, sys.controller().discreteState(), p, v, dv, {y_now(ii), y_now(ii + 1), y_now(ii + 2)},
                        o.extra_values ? o.extra_values(p) : std::vector<double>{});
        if (o.stop_condition) result.stop_reason = o.stop_condition(p);
      }
    } catch (const std::exception& e) {
      result.failure = std::string(e.what()) + " at t = " + std::to_string(t_k) + " s";
      ok = false;
      break;
    }
    result.t_reached_s = t_k;
    if (!result.stop_reason.empty()) break;
    if (o.progress && k % progress_every == 0) o.progress(static_cast<double>(k) / ticks);
    if (k == ticks) break;
    const double t_next = (k + 1) * o.control_period_s;
    while (true) {
      const long steps_left = step_budget - integrator->stats().steps;
      Integrator::Result r;
      if (steps_left <= 0) {
        r.status = Integrator::Status::kFailed;
        r.t = integrator->time();
      } else {
        r = integrator->advance(t_next, sampled, std::min(steps_left, io.max_steps_per_call));
      }
      if (r.status == Integrator::Status::kFailed) {
        // The budget is the cause when the steps are used up, whatever the library said.
        if (integrator->stats().steps >= step_budget)
          r.failure = "too much work: the run's budget of " + std::to_string(step_budget) + " integrator steps is used up " +
                      "(--max-total-steps; the default allows " + std::to_string(defaultStepBudget(1.0)) + " per simulated second)";
        result.failure = "integrator failed at t = " + timeText(r.t) + " s: " + r.failure;
        result.t_reached_s = r.t;
        ok = false;
        break;
      }
      if (r.status == Integrator::Status::kReached) break;
      const auto& sites = sys.setup().contact_sites;
      for (size_t i = 0; i < r.roots.size(); ++i) {
        if (r.roots[i] == 0) continue;
        const size_t point = i / 2;
        const bool gap_root = i % 2 == 0;
        // Touchdown: the gap falls through zero; lift-off: the normal law falls through zero.
        if (gap_root && r.roots[i] < 0) result.events.push_back({r.t, sites[point], true});
        if (!gap_root && r.roots[i] < 0) result.events.push_back({r.t, sites[point], false});
      }
      restart(r.t);
      if (r.t >= t_next) break;
    }
  }
  result.complete = ok;
  result.stats = integrator->stats();
  result.trace = recorder.take();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (o.progress) o.progress(1.0);
  return result;
}

}  // namespace vmc
