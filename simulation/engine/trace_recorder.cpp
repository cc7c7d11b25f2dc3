#include "simulation/engine/trace_recorder.hpp"

#include <cmath>

#include "models/parameter_error.hpp"

namespace vmc {

namespace {
int jointQposCount(const mjModel* m, int j) { return m->jnt_type[j] == mjJNT_FREE ? 7 : m->jnt_type[j] == mjJNT_BALL ? 4 : 1; }
int jointDofCount(const mjModel* m, int j) { return m->jnt_type[j] == mjJNT_FREE ? 6 : m->jnt_type[j] == mjJNT_BALL ? 3 : 1; }

std::pair<bool, int> pointId(const mjModel* m, const std::string& name) {
  const int site = mj_name2id(m, mjOBJ_SITE, name.c_str());
  if (site >= 0) return {true, site};
  const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (body >= 0) return {false, body};
  throw ParameterError("trace point '" + name + "'", "is neither a site nor a body of the model");
}
}  // namespace

TraceRecorder::TraceRecorder(const RobotSetup& setup, const Controller& controller, const std::vector<std::string>& points,
                             const std::vector<std::string>& extra_columns)
    : setup_(setup), scratch_(std::make_unique<RobotData>(setup.model)) {
  const mjModel* m = setup.model->mj();
  auto& c = trace_.columns;
  c = {"t_s", "state"};
  for (int j = 0; j < m->njnt; ++j) {
    const char* raw = mj_id2name(m, mjOBJ_JOINT, j);
    const std::string n = raw ? raw : "joint" + std::to_string(j);
    const int nq = jointQposCount(m, j), nv = jointDofCount(m, j);
    for (int k = 0; k < nq; ++k) c.push_back("q_" + n + (nq > 1 ? "_" + std::to_string(k) : ""));
    for (int k = 0; k < nv; ++k) c.push_back("qd_" + n + (nv > 1 ? "_" + std::to_string(k) : ""));
  }
  for (const auto& a : setup.actuators)
    for (const char* p : {"tau_d_", "tau_", "sat_"}) c.push_back(p + a.joint);
  for (const auto& d : controller.diagnosticNames()) c.push_back(d);
  for (const auto& s : setup.contact_sites)
    for (const char* p : {"_fx_n", "_fy_n", "_fz_n", "_gap_m"}) c.push_back(s + p);
  for (const auto& p : points) {
    c.push_back(p + "_x_m");
    c.push_back(p + "_y_m");
    c.push_back(p + "_z_m");
    point_ids_.push_back(pointId(m, p));
  }
  for (const char* e : {"KE_j", "U_grav_j", "V_j", "dVdt_w", "dissipation_w", "power_actuators_w", "power_motor_w",
                        "power_contact_w", "power_external_w", "E_dissipated_j", "W_actuators_j", "W_contact_j"})
    c.push_back(e);
  for (const auto& e : extra_columns) c.push_back(e);
}

void TraceRecorder::record(double t, int discrete_state, const PlantSnapshot& p, double v, double dv,
                           const std::array<double, 3>& integrals, const std::vector<double>& extra) {
  std::vector<double> r;
  r.reserve(trace_.columns.size());
  r.push_back(t);
  r.push_back(discrete_state);
  const mjModel* m = setup_.model->mj();
  for (int j = 0; j < m->njnt; ++j) {
    for (int k = 0; k < jointQposCount(m, j); ++k) r.push_back(p.qpos(m->jnt_qposadr[j] + k));
    for (int k = 0; k < jointDofCount(m, j); ++k) r.push_back(p.qvel(m->jnt_dofadr[j] + k));
  }
  for (size_t i = 0; i < setup_.actuators.size(); ++i) {
    r.push_back(p.command.torque_n_m(i));
    r.push_back(p.applied_torque(i));
    r.push_back(p.saturated[i] ? 1.0 : 0.0);
  }
  for (double d : p.command.diagnostics) r.push_back(d);
  for (const auto& f : p.contacts) r.insert(r.end(), {f.force_n.x(), f.force_n.y(), f.force_n.z(), f.gap_m});
  // Stick-figure points from a kinematics pass of our own (the engine's data may be mid-step).
  scratch_->setState(p.qpos, p.qvel);
  for (const auto& [is_site, id] : point_ids_) {
    const Eigen::Vector3d x = is_site ? scratch_->sitePosition(id) : scratch_->bodyPosition(id);
    r.insert(r.end(), {x.x(), x.y(), x.z()});
  }
  r.insert(r.end(), {p.kinetic_j, p.gravity_potential_j, v, dv, p.command.virtual_dissipation_w, p.actuator_power_w,
                     p.motor_power_w, p.contact_power_w, p.external_power_w, integrals[0], integrals[1], integrals[2]});
  r.insert(r.end(), extra.begin(), extra.end());
  if (r.size() != trace_.columns.size())
    throw std::logic_error("trace row has " + std::to_string(r.size()) + " values for " + std::to_string(trace_.columns.size()) +
                           " columns (controller diagnostics or extra values of the wrong length)");
  trace_.rows.push_back(std::move(r));
}

}  // namespace vmc
