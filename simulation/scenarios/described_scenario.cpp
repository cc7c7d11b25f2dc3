#include "simulation/scenarios/described_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/parameter_error.hpp"
#include "simulation/controllers/described_controller.hpp"
#include "simulation/engine/sensor_map.hpp"
#include "simulation/engine/trace_recorder.hpp"

namespace vmc {

DescribedScenario::DescribedScenario(std::string model_path, SimulationDescription description, std::string name)
    : model_path_(std::move(model_path)), name_(std::move(name)), d_(std::move(description)) {}

double traceStatistic(const TraceTable& trace, const CriterionDescription& c) {
  const int col = trace.column(c.column);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0, squares = 0.0, last = std::nan("");
  int count = 0;
  for (const auto& row : trace.rows) {
    if (row[0] < c.from_s || row[0] > c.to_s) continue;
    const double v = row[col];
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
    squares += v * v;
    last = v;
    ++count;
  }
  if (count == 0) return std::nan("");
  if (c.statistic == "max") return hi;
  if (c.statistic == "min") return lo;
  if (c.statistic == "mean") return sum / count;
  if (c.statistic == "max_abs") return std::max(std::abs(lo), std::abs(hi));
  if (c.statistic == "rms") return std::sqrt(squares / count);
  if (c.statistic == "final") return last;
  return hi - lo;  // range
}

namespace {

Eigen::VectorXd initialVector(const std::string& field, const std::vector<double>& values, int size, const double* fallback) {
  if (values.empty()) return fallback ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(fallback, size)) : Eigen::VectorXd::Zero(size);
  if (static_cast<int>(values.size()) != size)
    throw ParameterError(field, "has " + std::to_string(values.size()) + " values; the model has " + std::to_string(size));
  return Eigen::Map<const Eigen::VectorXd>(values.data(), size);
}

/// Figures as data (plots/ draws them): each component's displacement against its set point (or
/// its force), each driven joint's desired and applied torque with the state, and a side-view
/// stick figure through the trace points in their order.
void describeFigures(const ControllerDescription& c, const std::vector<std::string>& trace_points, ScenarioSetup& s) {
  TraceFigureSpec components{"components", "Virtual components", 3, {}};
  for (const ComponentDescription& cd : c.components)
    for (VirtualAxis a : cd.axes) {
      const std::string unit = isRotational(a) ? "rad" : "m", axis = axisName(a), base = cd.name + "_" + axis;
      TracePanel panel{cd.name + " " + axis, axis + " (" + unit + ")", {{base + "_" + unit, axis, false}}};
      if (cd.kind == ComponentDescription::Kind::kSpringDamper || cd.kind == ComponentDescription::Kind::kPolynomialSpringDamper)
        panel.series.push_back({base + "_set_" + unit, "set point", true});
      if (cd.kind == ComponentDescription::Kind::kVirtualMass) panel.series.push_back({base + "_mass_" + unit, "virtual mass", true});
      components.panels.push_back(panel);
    }
  if (!components.panels.empty()) s.figures.push_back(components);
  TraceFigureSpec joints{"joints", "Joint torques and the state", 3, {}};
  for (const JointActuatorSpec& a : c.actuators)
    joints.panels.push_back({a.joint + " torque", "torque (N m)", {{"tau_d_" + a.joint, "desired", true}, {"tau_" + a.joint, "applied", false}}});
  TracePanel state{"state", "state", {{"state", "state", false}}};
  for (size_t i = 0; i < c.states.size(); ++i) state.state_names.push_back({static_cast<int>(i), c.states[i].name});
  joints.panels.push_back(state);
  s.figures.push_back(joints);
  if (trace_points.size() >= 2) {
    StickFigureSpec stick;
    stick.name = "stick_figure";
    stick.chains = {{trace_points, false, "robot"}};
    stick.traced_paths = {trace_points.back()};
    s.sticks = {stick};
  }
}

Criterion judge(const CriterionDescription& c, double value) {
  if (std::isfinite(c.min) && std::isfinite(c.max)) return within(c.name, value, c.min, c.max);
  if (std::isfinite(c.min)) return atLeast(c.name, value, c.min);
  return atMost(c.name, value, c.max);
}

}  // namespace

ScenarioSetup DescribedScenario::build(const ScenarioParameters&) const {
  ScenarioSetup s;
  s.robot.model = RobotModel::shared(model_path_);
  const mjModel* m = s.robot.model->mj();
  // The controller's own model and data: a separate load, never the plant's state.
  auto controller = std::make_unique<DescribedController>(RobotModel::load(model_path_), d_.controller);
  const ControllerDescription& c = d_.controller;
  s.robot.actuators = c.actuators;
  for (const std::string& e : c.encoders) {  // sensed only: an ideal actuator that is always commanded 0
    JointActuatorSpec a;
    a.joint = e;
    s.robot.actuators.push_back(a);
  }
  s.robot.contact_sites = c.contact_sites;
  s.robot.contact = d_.run.contact;
  s.robot.contact_switch_threshold_n = c.contact_threshold_n;
  s.robot.pitch_joint = c.pitch_joint;
  if (!c.imu_body.empty()) {  // DescribedController has checked that the body has a free joint
    const char* joint = mj_id2name(m, mjOBJ_JOINT, m->body_jntadr[s.robot.model->bodyId(c.imu_body)]);
    if (!joint) throw ParameterError("[sensors] imu_body", "'" + c.imu_body + "': its free joint needs a name in the MJCF");
    s.robot.attitude_joint = joint;
  }
  s.default_actuator = "";  // each [[actuator]] keeps its own type
  if (!d_.run.keyframe.empty()) {
    const int key = mj_name2id(m, mjOBJ_KEY, d_.run.keyframe.c_str());
    if (key < 0) throw ParameterError(d_.run.where + "keyframe", "'" + d_.run.keyframe + "' is not a keyframe of " + model_path_);
    s.qpos0 = Eigen::Map<const Eigen::VectorXd>(m->key_qpos + key * m->nq, m->nq);
  } else {
    s.qpos0 = initialVector(d_.run.where + "initial_qpos", d_.run.initial_qpos, m->nq, m->qpos0);
  }
  s.qvel0 = initialVector(d_.run.where + "initial_qvel", d_.run.initial_qvel, m->nv, nullptr);
  {  // the components' forces must be resolvable where the run starts, as its sensors read it
    RobotData start(s.robot.model);
    start.setState(s.qpos0, s.qvel0, false);
    const SensorMap sensors = SensorMap::of(*s.robot.model, controller->actuatedJoints(), s.robot.pitch_joint, s.robot.attitude_joint,
                                            s.robot.contact_switch_threshold_n);
    controller->requireResolvable(sensors.read(start.mj(), 0.0, {}));
  }
  s.controller = std::move(controller);
  s.options.t_end_s = d_.run.duration_s;
  if (d_.run.relative_tolerance > 0.0) s.options.integrator.relative_tolerance = d_.run.relative_tolerance;
  if (d_.run.absolute_tolerance > 0.0) s.options.integrator.absolute_tolerance = d_.run.absolute_tolerance;
  s.options.trace_points = d_.run.trace_points;

  // Every criterion names a column the trace will have: checked now, before any simulated second.
  matchActuatorsToController(s.robot.actuators, *s.controller);
  const TraceTable columns = TraceRecorder(s.robot, *s.controller, s.options.trace_points, {}).take();
  for (const CriterionDescription& k : d_.run.criteria)
    if (!columns.has(k.column)) {
      std::string known;
      for (const auto& name : columns.columns) known += (known.empty() ? "" : ", ") + name;
      throw ParameterError(k.where + "column", "'" + k.column + "' is not a trace column (" + known + ")");
    }
  describeFigures(c, s.options.trace_points, s);
  const std::vector<CriterionDescription> criteria = d_.run.criteria;
  s.evaluate = [criteria](const SimulationResult& r) {
    ScenarioEvaluation e;
    for (const CriterionDescription& k : criteria) {
      const double v = traceStatistic(r.trace, k);
      e.criteria.push_back(judge(k, v));
      e.metrics.push_back({k.statistic + "_" + k.column, v});
    }
    e.metrics.push_back({"duration_s", r.trace.rows.empty() ? 0.0 : r.trace.rows.back()[0]});
    return e;
  };
  return s;
}

}  // namespace vmc
