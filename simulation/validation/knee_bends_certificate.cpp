#include "simulation/validation/knee_bends_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "models/parameter_error.hpp"
#include "simulation/scenarios/scenario.hpp"

namespace vmc {

namespace {

const Scenario& kneeBends() { return findScenario("knee-bends"); }

/// The scenario's setup with the set point held (amplitude 0) and SEAs on every joint.
ScenarioSetup standingSetup(std::map<std::string, double> overrides) {
  overrides["amplitude"] = 0.0;
  ScenarioSetup s = kneeBends().build(withOverrides(kneeBends().parameters(), overrides));
  for (JointActuatorSpec& a : s.robot.actuators) a.kind = ActuatorKind::kSea;
  return s;
}

/// The SEAs start holding the controller's first command, so the run starts near equilibrium:
/// from rest (zero torque) the robot would first drop, a transient far larger than the kick.
void holdFirstCommand(RobotSystem& system, ScenarioSetup& s) {
  const Eigen::VectorXd y0 = system.initialState(s.qpos0, Eigen::VectorXd::Zero(s.qvel0.size()), Eigen::VectorXd());
  s.options.initial_torque_n_m = s.controller->evaluate(system.sensors(0.0, y0)).torque_n_m;
}

}  // namespace

LinearVmcProblem KneeBendsLinearModel::problem(double k_z, double b_z) const {
  LinearVmcProblem p;
  p.robot = {linearization.mass, linearization.damping, linearization.stiffness};
  p.virtual_model = {Eigen::MatrixXd::Constant(1, 1, k_z), Eigen::MatrixXd::Constant(1, 1, b_z)};
  p.actuators = {task_actuator};
  return p;
}

KneeBendsLinearModel kneeBendsLinearModel(const std::map<std::string, double>& overrides) {
  ScenarioSetup s = standingSetup(overrides);
  const RobotModel& model = *s.robot.model;
  MjcfLinearizationRequest r;
  r.qpos = s.qpos0;
  r.joints = model.jointNames();
  r.pinned_sites = s.robot.contact_sites;
  r.frame = "torso";  // its origin is the hip point {B}, where the body components act
  r.directions = {Eigen::Vector3d::UnitZ()};
  KneeBendsLinearModel out;
  out.linearization = linearizeMjcf(s.robot.model, r);
  const JointActuatorSpec& first = s.robot.actuators.front();
  for (const JointActuatorSpec& a : s.robot.actuators) {
    if (a.sea_spring_n_m_per_rad != first.sea_spring_n_m_per_rad || a.sea_natural_frequency_rad_s != first.sea_natural_frequency_rad_s ||
        a.sea_damping_ratio != first.sea_damping_ratio || a.sea_motor_inertia_kg_m2 != first.sea_motor_inertia_kg_m2)
      throw std::logic_error("knee-bends certificate: the joints' SEAs differ; S Z needs one SEA for all");
    const int dof = model.dofAddress(a.joint);
    const auto at = std::find(out.linearization.dofs.begin(), out.linearization.dofs.end(), dof);
    const double jbar = out.linearization.task_to_joint(at - out.linearization.dofs.begin(), 0);
    out.reflection_rad2_per_m2 += jbar * jbar;
  }
  out.joint_sea_stiffness_n_m_per_rad = first.sea_spring_n_m_per_rad;
  const ActuatorModel joint = first.linearModel();
  out.task_actuator = {joint.name + " along z", joint.G, out.reflection_rad2_per_m2 * joint.Z};
  const ScenarioParameters p = withOverrides(kneeBends().parameters(), overrides);
  out.k_z_n_per_m = p.at("k_z").value;
  out.b_z_n_s_per_m = p.at("b_z").value;
  return out;
}

double fitGrowthRate(const std::vector<double>& t, const std::vector<double>& y, double t0, double window_s, double floor,
                     double cap, int* windows_used) {
  std::vector<double> tc, lp;
  size_t i = 0;
  while (i < t.size() && t[i] < t0) ++i;
  for (double start = t0; i < t.size(); start += window_s) {
    size_t end = i;
    while (end < t.size() && t[end] < start + window_s) ++end;
    if (end == t.size() && t.back() - start < 0.75 * window_s) break;  // a last partial window
    if (end - i < 3) break;
    double mean = 0.0;
    for (size_t k = i; k < end; ++k) mean += y[k];
    mean /= static_cast<double>(end - i);
    double peak = 0.0;
    for (size_t k = i; k < end; ++k) peak = std::max(peak, std::abs(y[k] - mean));
    if (peak > cap) break;
    if (peak > floor) tc.push_back(start + 0.5 * window_s), lp.push_back(std::log(peak));
    i = end;
  }
  if (windows_used) *windows_used = static_cast<int>(tc.size());
  if (tc.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mt = 0.0, ml = 0.0;
  for (size_t k = 0; k < tc.size(); ++k) mt += tc[k], ml += lp[k];
  mt /= tc.size(), ml /= tc.size();
  double num = 0.0, den = 0.0;
  for (size_t k = 0; k < tc.size(); ++k) num += (tc[k] - mt) * (lp[k] - ml), den += (tc[k] - mt) * (tc[k] - mt);
  return num / den;
}

GrowthMeasurement measureGrowth(const std::map<std::string, double>& overrides, const std::string& param, double value,
                                const GrowthOptions& o) {
  std::map<std::string, double> with = overrides;
  with[param] = value;
  ScenarioSetup s = standingSetup(with);
  s.qvel0(s.robot.model->dofAddress("root_z")) += o.kick_m_s;
  s.options.t_end_s = o.t_end_s;
  s.options.control = o.control;
  s.options.trace_period_s = 0.001;
  s.options.energy_audit = false;
  s.options.progress = nullptr;
  RobotSystem system(s.robot, *s.controller);
  holdFirstCommand(system, s);
  const SimulationResult r = simulate(system, s.qpos0, s.qvel0, s.options);
  GrowthMeasurement g;
  g.parameter = value;
  g.complete = r.complete;
  g.failure = r.failure;
  g.fell = !r.stop_reason.empty();
  const TraceTable& trace = r.trace;
  const std::vector<double> t = trace.values("t_s"), z = trace.values("z_m");
  double mean = 0.0;
  int n = 0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= o.settle_s) mean += z[k], ++n;
  if (n) mean /= n;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= o.settle_s) g.peak_deviation_m = std::max(g.peak_deviation_m, std::abs(z[k] - mean));
  // Fitted only while no actuator saturates: a clipped torque bounds the growth (a limit cycle), and
  // the linear model has no limits.
  size_t linear_end = t.size();
  for (const JointActuatorSpec& a : s.robot.actuators) {
    const std::vector<double> sat = trace.values("sat_" + a.joint);
    for (size_t k = 0; k < std::min(linear_end, sat.size()); ++k)
      if (sat[k] > 0.5) linear_end = k;
  }
  if (linear_end < t.size()) g.saturated_at_s = t[linear_end];
  const std::vector<double> t_lin(t.begin(), t.begin() + linear_end), z_lin(z.begin(), z.begin() + linear_end);
  g.growth_rate_1_s = fitGrowthRate(t_lin, z_lin, o.settle_s, o.window_s, 1e-9, kLinearAmplitude_m, &g.windows_fitted);
  // A run that left the linear range before two windows could be fitted grew (saturation or a fall).
  if (std::isnan(g.growth_rate_1_s) && (g.fell || g.peak_deviation_m > kLinearAmplitude_m || !g.complete || g.saturated_at_s >= 0.0))
    g.growth_rate_1_s = std::numeric_limits<double>::infinity();
  return g;
}

SettledState settledState(const std::map<std::string, double>& overrides, const std::string& param, double value, double t_end_s) {
  std::map<std::string, double> with = overrides;
  with[param] = value;
  ScenarioSetup s = standingSetup(with);
  s.options.t_end_s = t_end_s;
  s.options.control = ControlMode::kContinuous;
  s.options.energy_audit = false;
  RobotSystem system(s.robot, *s.controller);
  holdFirstCommand(system, s);
  const SimulationResult r = simulate(system, s.qpos0, s.qvel0, s.options);
  if (!r.complete || !r.stop_reason.empty() || r.trace.rows.empty())
    throw std::runtime_error("knee-bends did not settle at " + param + " = " + std::to_string(value) + ": " + r.failure + r.stop_reason);
  const std::vector<double>& last = r.trace.rows.back();
  SettledState out;
  const RobotModel& model = *s.robot.model;
  out.qpos.resize(model.nq());
  for (const std::string& j : model.jointNames()) out.qpos(model.qposAddress(j)) = last[r.trace.column("q_" + j)];
  out.torque_n_m.resize(s.robot.actuators.size());
  for (size_t i = 0; i < s.robot.actuators.size(); ++i) out.torque_n_m(i) = last[r.trace.column("tau_" + s.robot.actuators[i].joint)];
  return out;
}

double fullModelGrowthRate(const std::map<std::string, double>& overrides, const std::string& param, double value,
                           const SettledState& at) {
  std::map<std::string, double> with = overrides;
  with[param] = value;
  ScenarioSetup s = standingSetup(with);
  RobotSystem system(s.robot, *s.controller);
  const Eigen::VectorXd y = system.initialState(at.qpos, Eigen::VectorXd::Zero(s.robot.model->nv()), at.torque_n_m);
  const int n = system.integralIndex();  // the states before the energy integrals
  Eigen::MatrixXd a(n, n);
  Eigen::VectorXd plus(system.stateSize()), minus(system.stateSize());
  std::string failure;
  for (int i = 0; i < n; ++i) {
    const double h = 1e-7 * std::max(1.0, std::abs(y(i)));
    Eigen::VectorXd yp = y, ym = y;
    yp(i) += h, ym(i) -= h;
    if (!system.derivatives(0.0, yp, nullptr, plus, &failure) || !system.derivatives(0.0, ym, nullptr, minus, &failure))
      throw std::runtime_error("knee-bends linearisation: " + failure);
    a.col(i) = (plus.head(n) - minus.head(n)) / (2.0 * h);
  }
  const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
  // Neutral modes (|s| below kNeutralPole_rad_s) are left out: nothing holds the robot's place along
  // the ground (regularised friction is a damper), so its translation is a pole at 0 that the
  // differences put at +-1e-3.
  double growth = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < poles.size(); ++i)
    if (std::abs(poles(i)) >= kNeutralPole_rad_s) growth = std::max(growth, poles(i).real());
  return growth;
}

}  // namespace vmc
