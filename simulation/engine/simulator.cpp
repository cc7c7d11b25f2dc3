#include "simulation/engine/simulator.hpp"

#include <chrono>
#include <cmath>

#include "models/parameter_error.hpp"

namespace vmc {

void validate(const SimulationOptions& o) {
  requirePositive("t_end", o.t_end_s, "simulated time, s");
  requirePositive("control_period", o.control_period_s, "s");
  requirePositive("trace_period", o.trace_period_s, "s");
  validate(o.integrator);
}

namespace {

/// Builds the trace's columns once and fills one row per recorded instant.
class TraceRecorder {
 public:
  TraceRecorder(RobotSystem& sys, const SimulationOptions& o) : sys_(sys), o_(o) {
    const mjModel* m = sys.model().mj();
    auto& c = trace_.columns;
    c = {"t_s", "state"};
    for (int j = 0; j < m->njnt; ++j) {
      const std::string n = mj_id2name(m, mjOBJ_JOINT, j) ? mj_id2name(m, mjOBJ_JOINT, j) : "joint" + std::to_string(j);
      const int nq = m->jnt_type[j] == mjJNT_FREE ? 7 : m->jnt_type[j] == mjJNT_BALL ? 4 : 1;
      const int nv = m->jnt_type[j] == mjJNT_FREE ? 6 : m->jnt_type[j] == mjJNT_BALL ? 3 : 1;
      for (int k = 0; k < nq; ++k) c.push_back("q_" + n + (nq > 1 ? "_" + std::to_string(k) : ""));
      for (int k = 0; k < nv; ++k) c.push_back("qd_" + n + (nv > 1 ? "_" + std::to_string(k) : ""));
    }
    for (const auto& a : sys.setup().actuators)
      for (const char* p : {"tau_d_", "tau_", "sat_"}) c.push_back(p + a.joint);
    for (const auto& d : sys.controller().diagnosticNames()) c.push_back(d);
    for (const auto& s : sys.setup().contact_sites)
      for (const char* p : {"_fx_n", "_fy_n", "_fz_n", "_gap_m"}) c.push_back(s + p);
    for (const auto& p : o.trace_points) {
      c.push_back(p + "_x_m");
      c.push_back(p + "_z_m");
      point_ids_.push_back(pointId(m, p));
    }
    for (const char* e : {"KE_j", "U_grav_j", "V_j", "dVdt_w", "dissipation_w", "power_actuators_w", "power_motor_w",
                          "power_contact_w", "E_dissipated_j", "W_actuators_j", "W_contact_j"})
      c.push_back(e);
    for (const auto& e : o.extra_columns) c.push_back(e);
  }

  void record(double t, const Eigen::VectorXd& y, const Command* held, const PlantSnapshot& p) {
    std::vector<double> r;
    r.reserve(trace_.columns.size());
    r.push_back(t);
    r.push_back(sys_.controller().discreteState());
    const mjModel* m = sys_.model().mj();
    for (int j = 0; j < m->njnt; ++j) {
      const int nq = m->jnt_type[j] == mjJNT_FREE ? 7 : m->jnt_type[j] == mjJNT_BALL ? 4 : 1;
      const int nv = m->jnt_type[j] == mjJNT_FREE ? 6 : m->jnt_type[j] == mjJNT_BALL ? 3 : 1;
      for (int k = 0; k < nq; ++k) r.push_back(p.qpos(m->jnt_qposadr[j] + k));
      for (int k = 0; k < nv; ++k) r.push_back(p.qvel(m->jnt_dofadr[j] + k));
    }
    for (size_t i = 0; i < sys_.setup().actuators.size(); ++i) {
      r.push_back(p.command.torque_n_m(i));
      r.push_back(p.applied_torque(i));
      r.push_back(p.saturated[i] ? 1.0 : 0.0);
    }
    for (double d : p.command.diagnostics) r.push_back(d);
    for (const auto& f : p.contacts) {
      r.insert(r.end(), {f.force_n.x(), f.force_n.y(), f.force_n.z(), f.gap_m});
    }
    // Positions for the stick figures: bodies' origins or sites, from a fresh kinematics pass.
    RobotData& data = scratch();
    data.setState(p.qpos, p.qvel);
    for (const auto& [is_site, id] : point_ids_) {
      const Eigen::Vector3d x = is_site ? data.sitePosition(id) : data.bodyPosition(id);
      r.push_back(x.x());
      r.push_back(x.z());
    }
    const double v = o_.energy_audit ? sys_.lyapunov(t, y, held) : std::nan("");
    const double dv = o_.energy_audit ? sys_.lyapunovRate(t, y, held) : std::nan("");
    const int ii = sys_.integralIndex();
    r.insert(r.end(), {p.kinetic_j, p.gravity_potential_j, v, dv, p.command.virtual_dissipation_w, p.actuator_power_w,
                       p.motor_power_w, p.contact_power_w, y(ii), y(ii + 1), y(ii + 2)});
    if (o_.extra_values) {
      const std::vector<double> extra = o_.extra_values(p);
      r.insert(r.end(), extra.begin(), extra.end());
    }
    trace_.rows.push_back(std::move(r));
  }

  TraceTable take() { return std::move(trace_); }

 private:
  static std::pair<bool, int> pointId(const mjModel* m, const std::string& name) {
    const int site = mj_name2id(m, mjOBJ_SITE, name.c_str());
    if (site >= 0) return {true, site};
    const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (body >= 0) return {false, body};
    throw ParameterError("trace point '" + name + "'", std::nan(""), "is neither a site nor a body of the model");
  }
  RobotData& scratch() {
    if (!scratch_) scratch_ = std::make_unique<RobotData>(RobotModel::load(sys_.model().path()));
    return *scratch_;
  }
  RobotSystem& sys_;
  const SimulationOptions& o_;
  TraceTable trace_;
  std::vector<std::pair<bool, int>> point_ids_;
  std::unique_ptr<RobotData> scratch_;
};

}  // namespace

SimulationResult simulate(RobotSystem& sys, const Eigen::VectorXd& qpos0, const Eigen::VectorXd& qvel0,
                          const SimulationOptions& o) {
  validate(o);
  const auto wall_start = std::chrono::steady_clock::now();
  SimulationResult result;
  TraceRecorder recorder(sys, o);
  const bool sampled = o.control == ControlMode::kSampled;
  Command held;
  bool have_held = false;

  CvodeIntegrator* integrator_ptr = nullptr;
  auto rhs = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) -> int {
    std::string failure;
    try {
      if (sys.derivatives(t, y, sampled ? &held : nullptr, ydot, &failure)) return 0;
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
  auto restart = [&](double t) {
    y = sys.recentre(integrator.state());
    integrator.restart(t, y, sys.contactMode(t, y) + 1024L * sys.controller().discreteState());
  };
  integrator.restart(0.0, y, sys.contactMode(0.0, y));

  bool ok = true;
  for (long k = 0; k <= ticks && ok; ++k) {
    const double t_k = k * o.control_period_s;
    Eigen::VectorXd y_k = integrator.state();
    try {
      const Sensors s = sys.sensors(t_k, y_k);
      const bool changed = sys.controller().update(s);
      if (sampled) {
        held = sys.controller().evaluate(sys.sensors(t_k, y_k));
        have_held = true;
      }
      const bool jump = (sampled && !o.naive_sampling && k > 0) || (changed && !(sampled && o.naive_sampling));
      if (jump || sys.offsetLarge(y_k)) restart(t_k);
      if (k % trace_every == 0 || k == ticks) {
        const PlantSnapshot p = sys.snapshot(t_k, integrator.state(), sampled ? &held : nullptr);
        recorder.record(t_k, integrator.state(), sampled ? &held : nullptr, p);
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
        result.failure = "integrator failed at t = " + std::to_string(r.t) + " s: " + r.failure;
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
  (void)have_held;
  result.complete = ok;
  result.stats = integrator.stats();
  result.trace = recorder.take();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (o.progress) o.progress(1.0);
  return result;
}

}  // namespace vmc
