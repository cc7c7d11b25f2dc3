#include "simulation/engine/simulator.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "models/parameter_error.hpp"
#include "simulation/engine/trace_recorder.hpp"

namespace vmc {

void validate(const SimulationOptions& o) {
  requirePositive("t_end", o.t_end_s, "simulated time, s");
  requirePositive("control_period", o.control_period_s, "s");
  requirePositive("trace_period", o.trace_period_s, "s");
  validate(o.integrator);
}

SimulationResult simulate(RobotSystem& sys, const Eigen::VectorXd& qpos0, const Eigen::VectorXd& qvel0,
                          const SimulationOptions& o) {
  validate(o);
  const auto wall_start = std::chrono::steady_clock::now();
  SimulationResult result;
  TraceRecorder recorder(sys.setup(), sys.controller(), o.trace_points, o.extra_columns);
  const bool sampled = o.control == ControlMode::kSampled;
  Command held;
  const Command* const held_or_null = sampled ? &held : nullptr;  // continuous: evaluate inside the RHS

  CvodeIntegrator* integrator_ptr = nullptr;
  auto rhs = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) -> int {
    std::string failure;
    try {
      if (sys.derivatives(t, y, held_or_null, ydot, &failure)) return 0;
    } catch (const std::exception& e) {
      failure = std::string(e.what()) + " at t = " + std::to_string(t) + " s";
    }
    integrator_ptr->setFailure(failure);
    return 1;
  };
  auto roots = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& g) {
    try {
      sys.roots(t, y, g);
    } catch (const std::exception&) {
      g.setOnes();
    }
  };
  CvodeIntegrator integrator(sys.stateSize(), sys.rootCount(), rhs, roots, o.integrator);
  integrator_ptr = &integrator;

  Eigen::VectorXd y = sys.initialState(qpos0, qvel0, Eigen::VectorXd());
  const long ticks = std::lround(o.t_end_s / o.control_period_s);
  const long trace_every = std::max(1L, std::lround(o.trace_period_s / o.control_period_s));
  const long progress_every = std::max(1L, ticks / 100);
  // A cached Jacobian is only reused within one contact set and one controller state.
  const auto mode = [&](double t, const Eigen::VectorXd& state) {
    return sys.contactMode(t, state) + 1024L * sys.controller().discreteState();
  };
  auto restart = [&](double t) {
    y = sys.recentre(integrator.state());
    integrator.restart(t, y, mode(t, y));
  };
  integrator.restart(0.0, y, mode(0.0, y));

  bool ok = true;
  for (long k = 0; k <= ticks && ok; ++k) {
    const double t_k = k * o.control_period_s;
    Eigen::VectorXd y_k = integrator.state();
    try {
      const Sensors s = sys.sensors(t_k, y_k);
      const bool changed = sys.controller().update(s);
      if (sampled) held = sys.controller().evaluate(s);  // the sensors do not depend on the discrete state
      const bool jump = (sampled && !o.naive_sampling && k > 0) || (changed && !(sampled && o.naive_sampling));
      if (jump || sys.offsetLarge(y_k)) restart(t_k);
      if (k % trace_every == 0 || k == ticks) {
        const Eigen::VectorXd& y_now = integrator.state();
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
      const CvodeIntegrator::Result r = integrator.advance(t_next, sampled);
      if (r.status == CvodeIntegrator::Status::kFailed) {
        std::ostringstream when;
        when << std::setprecision(9) << r.t;
        result.failure = "integrator failed at t = " + when.str() + " s: " + r.failure;
        result.t_reached_s = r.t;
        ok = false;
        break;
      }
      if (r.status == CvodeIntegrator::Status::kReached) break;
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
  result.stats = integrator.stats();
  result.trace = recorder.take();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (o.progress) o.progress(1.0);
  return result;
}

}  // namespace vmc
