// Spring Turkey experiments of thesis chapter 9 (knee bends, stupid walking) and the walking
// extension with speed control (the future work of section 9.4).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "models/parameter_error.hpp"
#include "simulation/controllers/spring_turkey_controllers.hpp"
#include "simulation/scenarios/scenario_factories.hpp"

namespace vmc {

namespace {

const SpringTurkeyGeometry kGeometry;

/// Section 9.1: SEAs at hips and knees (about 20 Hz force bandwidth), 12 N m at the hips and
/// 18 N m at the knees. The velocity limit is ours (the thesis gives none): 20 rad/s.
RobotSetup springTurkeyRobot(const ScenarioParameters& p) {
  RobotSetup r;
  r.model = RobotModel::shared("spring_turkey");
  r.contact_sites = {"left_foot", "right_foot"};
  r.pitch_joint = "root_pitch";
  r.contact.stiffness_n_per_m = p.at("ground_stiffness").value;
  r.contact.restitution = 0.2;
  r.contact.reference_mass_kg = 5.0;  // half the robot on each foot
  r.contact.friction_coefficient = p.at("friction").value;
  for (const std::string& joint : springTurkeyJoints()) {
    JointActuatorSpec a;
    a.joint = joint;
    const bool hip = joint.find("hip") != std::string::npos;
    a.torque_limit_n_m =
        p.at("torque_limit_scale").value * (hip ? p.at("hip_torque_limit").value : p.at("knee_torque_limit").value);
    a.velocity_limit_rad_s = 20.0;
    a.sea_natural_frequency_rad_s = 2.0 * M_PI * p.at("sea_bandwidth_hz").value;
    a.bandwidth_rad_s = a.sea_natural_frequency_rad_s;
    r.actuators.push_back(a);
  }
  return r;
}

ScenarioParameters robotParameters() {
  return {
      {"hip_torque_limit", {12.0, "N m", "hip actuator saturation (section 9.1)", 1e-6, 1e6}},
      {"knee_torque_limit", {18.0, "N m", "knee actuator saturation (section 9.1)", 1e-6, 1e6}},
      {"torque_limit_scale", {1.0, "-", "multiplies both torque limits (for sweeps of the limit)", 1e-6, 1e6}},
      {"sea_bandwidth_hz", {20.0, "Hz", "SEA natural frequency w_n / 2 pi (and the bandlimited source's bandwidth)"}},
      {"ground_stiffness", {2.0e4, "N/m", "ground contact normal stiffness"}},
      {"friction", {0.8, "-", "Coulomb friction coefficient of the feet"}},
  };
}

/// State vector (7 DOF: root_x, root_z, root_pitch, left hip/knee, right hip/knee) with each foot
/// point placed at (x, ground + radius - sink) relative to a hip at (0, hip_z).
Eigen::VectorXd standingPose(double hip_z, const Eigen::Vector2d& left_foot, const Eigen::Vector2d& right_foot) {
  const SpringTurkeyHipKnee l = springTurkeyLegInverseKinematics(kGeometry, 0.0, left_foot - Eigen::Vector2d(0.0, hip_z));
  const SpringTurkeyHipKnee r = springTurkeyLegInverseKinematics(kGeometry, 0.0, right_foot - Eigen::Vector2d(0.0, hip_z));
  Eigen::VectorXd q(7);
  q << 0.0, hip_z, 0.0, l.hip_rad, l.knee_rad, r.hip_rad, r.knee_rad;
  return q;
}

std::string fallCheck(const PlantSnapshot& s) {
  if (s.qpos(1) < 0.30) return "fell: hip below 0.30 m at x = " + std::to_string(s.qpos(0)) + " m";
  if (std::abs(s.qpos(2)) > 0.8) return "fell: torso pitch beyond 0.8 rad";
  return "";
}

std::vector<TracePanel> legPanels() {
  std::vector<TracePanel> panels;
  for (const std::string& j : springTurkeyJoints()) {
    panels.push_back({j + " torque", "torque (N m)", {{"tau_d_" + j, "desired", true}, {"tau_" + j, "actual", false}}});
    panels.push_back({j + " angle", "angle (rad)", {{"q_" + j, "actual", false}}});
  }
  return panels;
}

StickFigureSpec stickFigure(double period_s) {
  StickFigureSpec s;
  s.name = "stick_figure";
  s.chains = {{{"torso", "left_shin", "left_foot"}, true, "left leg"},
              {{"torso", "right_shin", "right_foot"}, false, "right leg"}};
  s.snapshot_period_s = period_s;
  s.traced_paths = {"torso", "left_foot", "right_foot"};
  return s;
}

const std::vector<std::string> kTracePoints = {"torso", "left_shin", "left_foot", "right_shin", "right_foot"};

/// Per-run statistics read back from the trace.
struct TraceStats {
  double duration_s = 0.0, saturated_fraction = 0.0, knee_saturated_fraction = 0.0;
  double max_abs(const TraceTable& t, const std::string& column, double after_s = 0.0) const {
    double m = 0.0;
    const int c = t.column(column);
    for (const auto& r : t.rows)
      if (r[0] >= after_s) m = std::max(m, std::abs(r[c]));
    return m;
  }
};
TraceStats traceStats(const TraceTable& t) {
  TraceStats s;
  if (t.rows.empty()) return s;
  s.duration_s = t.rows.back()[0];
  int any = 0, knee = 0;
  for (const auto& r : t.rows) {
    bool a = false, k = false;
    for (const std::string& j : springTurkeyJoints()) {
      const bool sat = r[t.column("sat_" + j)] > 0.5;
      a = a || sat;
      k = k || (sat && j.find("knee") != std::string::npos);
    }
    any += a;
    knee += k;
  }
  s.saturated_fraction = static_cast<double>(any) / t.rows.size();
  s.knee_saturated_fraction = static_cast<double>(knee) / t.rows.size();
  return s;
}

// ------------------------------------------------------------------------ knee bends (9.2)

class KneeBends : public Scenario {
 public:
  std::string name() const override { return "knee-bends"; }
  std::string summary() const override {
    return "Spring Turkey deep knee bends (thesis 9.2): sinusoidal vertical spring set point, horizontal and pitch spring-dampers";
  }
  ScenarioParameters parameters() const override {
    ScenarioParameters p = robotParameters();
    p.insert({{"mean_height", {0.45, "m", "hip height the set point oscillates about"}},
              {"amplitude", {0.05, "m", "set point amplitude"}},
              {"period", {2.0, "s", "set point period"}},
              {"k_z", {1500.0, "N/m", "vertical virtual spring"}},
              {"b_z", {150.0, "N s/m", "vertical virtual damper"}},
              {"k_x", {400.0, "N/m", "horizontal spring to the feet's midpoint"}},
              {"b_x", {60.0, "N s/m", "horizontal damper"}},
              {"k_pitch", {40.0, "N m/rad", "torsional spring on the pitch"}},
              {"b_pitch", {4.0, "N m s/rad", "torsional damper"}},
              {"gravity_force", {98.1, "N", "vertical virtual force countering gravity"}},
              {"feet_apart", {0.24, "m", "distance between the feet"}},
              {"duration", {6.0, "s", "simulated time"}}});
    return p;
  }
  ScenarioSetup build(const ScenarioParameters& p) const override {
    KneeBendsController::Parameters c;
    c.mean_height_m = p.at("mean_height").value;
    c.amplitude_m = p.at("amplitude").value;
    c.period_s = p.at("period").value;
    requirePositive("period", c.period_s, "s");
    requirePositive("mean_height", c.mean_height_m, "m");
    if (c.mean_height_m + std::abs(c.amplitude_m) > 0.98 * (kGeometry.thigh_m + kGeometry.shin_m))
      throw ParameterError("mean_height", c.mean_height_m, "plus the amplitude must stay below the legs' reach (0.59 m)");
    c.body = {p.at("k_x").value, p.at("b_x").value, p.at("k_z").value, p.at("b_z").value,
              p.at("k_pitch").value, p.at("b_pitch").value, p.at("gravity_force").value};
    ScenarioSetup s;
    s.robot = springTurkeyRobot(p);
    const double half = 0.5 * p.at("feet_apart").value, sink = 9.81 * kGeometry.total_mass_kg / 2 / s.robot.contact.stiffness_n_per_m;
    const double foot_z = kGeometry.foot_radius_m - sink;
    s.qpos0 = standingPose(c.mean_height_m - sink, {half, foot_z}, {-half, foot_z});
    s.qvel0 = Eigen::VectorXd::Zero(7);
    s.controller = std::make_unique<KneeBendsController>(c);
    s.default_actuator = "sea";
    s.options.t_end_s = p.at("duration").value;
    s.options.integrator.absolute_tolerance = 1e-6;
    s.options.trace_points = kTracePoints;
    s.options.stop_condition = fallCheck;
    const double amplitude = c.amplitude_m, period = c.period_s;
    s.evaluate = [amplitude, period](const SimulationResult& r) {
      const TraceTable& t = r.trace;
      const TraceStats st = traceStats(t);
      // Height swing after the first period (the start transient), against the set point's.
      double z_lo = 1e9, z_hi = -1e9;
      const int cz = t.column("z_m");
      for (const auto& row : t.rows)
        if (row[0] >= period) z_lo = std::min(z_lo, row[cz]), z_hi = std::max(z_hi, row[cz]);
      const double ratio = amplitude != 0.0 && z_hi > z_lo ? (z_hi - z_lo) / (2.0 * std::abs(amplitude)) : 0.0;
      double slip = 0.0;
      for (const std::string f : {"left_foot_x_m", "right_foot_x_m"})
        for (const auto& row : t.rows) slip = std::max(slip, std::abs(row[t.column(f)] - t.rows.front()[t.column(f)]));
      ScenarioEvaluation e;
      const double x_dev = st.max_abs(t, "x_m"), pitch = st.max_abs(t, "q_root_pitch");
      e.criteria = {within("height swing / set point swing (after the first period)", ratio, 0.7, 1.1),
                    atMost("horizontal deviation from the feet's midpoint", x_dev, 0.02, "m"),
                    atMost("pitch magnitude", pitch, 0.1, "rad"),
                    atMost("foot slip", slip, 0.01, "m"),
                    atLeast("knee-bend cycles", st.duration_s / period, 2.0)};
      e.metrics = {{"cycles", st.duration_s / period}, {"height_swing_ratio", ratio}, {"x_dev_max", x_dev},
                   {"pitch_max", pitch}, {"foot_slip_max", slip}, {"saturated_fraction", st.saturated_fraction}};
      return e;
    };
    s.figures = {{"knee_bends", "Knee bends (thesis Figure 9-2)", 2,
                  [] {
                    std::vector<TracePanel> p = {
                        {"body x from the feet's midpoint", "x (m)", {{"x_set_m", "set point", true}, {"x_m", "x", false}}},
                        {"body height", "z (m)", {{"z_set_m", "set point", true}, {"z_m", "z", false}}},
                        {"pitch", "θ (rad)", {{"pitch_set_rad", "set point", true}, {"q_root_pitch", "θ", false}}},
                        {"virtual forces", "force (N, N m)", {{"F_x_n", "F_x", false}, {"F_z_n", "F_z", false}, {"F_theta_n_m", "F_θ", false}}}};
                    for (auto& l : legPanels()) p.push_back(l);
                    return p;
                  }()}};
    s.sticks = {stickFigure(0.5)};
    return s;
  }
};

// ------------------------------------------------------------------------ walking (9.3, beyond)

/// Parameters both walkers share: the body's virtual components and the swing leg's.
ScenarioParameters walkingParameters() {
  ScenarioParameters p = robotParameters();
  const WalkingController::Parameters d;
  p.insert({{"height", {d.height_m, "m", "nominal hip height (section 9.3: 52 cm)"}},
            {"push", {5.0, "N", "double-support horizontal force"}},
            {"swing_clearance", {d.swing_clearance_m, "m", "swing foot height at mid-swing"}},
            {"swing_kp", {d.swing_kp_n_m_per_rad, "N m/rad", "swing-leg joint springs"}},
            {"swing_kd", {d.swing_kd_n_m_s_per_rad, "N m s/rad", "swing-leg joint dampers"}},
            {"k_z", {d.body.k_z_n_per_m, "N/m", "vertical virtual spring"}},
            {"b_z", {d.body.b_z_n_s_per_m, "N s/m", "vertical virtual damper"}},
            {"k_pitch", {d.body.k_pitch_n_m_per_rad, "N m/rad", "torsional spring on the pitch"}},
            {"b_pitch", {d.body.b_pitch_n_m_s_per_rad, "N m s/rad", "torsional damper"}},
            {"gravity_force", {d.body.gravity_force_n, "N", "vertical virtual force: the robot's weight"}},
            {"initial_speed", {0.4, "m/s", "the slight push that starts the walk"}},
            // Perturbations the controller does not know of (robust tuning, issue 12).
            {"torso_mass_scale", {1.0, "-", "the torso's mass and inertia times this (the controller still assumes 98.1 N)", 0.1, 10.0}},
            {"shove_impulse", {0.0, "N s", "sagittal push on the torso (+x forward), a half-sine pulse"}},
            {"shove_time", {3.0, "s", "when the push starts (mid-walk)", 0.0, 1e6}},
            {"shove_duration", {0.1, "s", "the push's duration", 1e-3, 10.0}}});
  return p;
}

/// The model with the torso's mass and rotational inertia scaled (a private copy: the shared one
/// is never modified), and derived constants recomputed.
std::shared_ptr<const RobotModel> withTorsoMassScaled(const std::shared_ptr<const RobotModel>& shared, double scale) {
  if (scale == 1.0) return shared;
  std::shared_ptr<const RobotModel> own = RobotModel::load(shared->path());
  mjModel* m = const_cast<mjModel*>(own->mj());
  const int torso = own->bodyId("torso");
  m->body_mass[torso] *= scale;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * torso + k] *= scale;
  mjData* d = mj_makeData(m);
  mj_setConst(m, d);
  mj_deleteData(d);
  return own;
}

/// A sagittal half-sine push on the torso: peak = pi impulse / (2 duration).
ExternalWrench torsoShove(double impulse_n_s, double t0_s, double duration_s) {
  const double peak = M_PI * impulse_n_s / (2.0 * duration_s);
  return {"torso", [peak, t0_s, duration_s](double t) {
            Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
            if (t > t0_s && t < t0_s + duration_s) w(0) = peak * std::sin(M_PI * (t - t0_s) / duration_s);
            return w;
          }};
}

WalkingController::Parameters walkingController(const ScenarioParameters& p) {
  WalkingController::Parameters c;
  c.height_m = p.at("height").value;
  c.push_force_n = p.at("push").value;
  c.swing_clearance_m = p.at("swing_clearance").value;
  c.swing_kp_n_m_per_rad = p.at("swing_kp").value;
  c.swing_kd_n_m_s_per_rad = p.at("swing_kd").value;
  c.body.k_z_n_per_m = p.at("k_z").value;
  c.body.b_z_n_s_per_m = p.at("b_z").value;
  c.body.k_pitch_n_m_per_rad = p.at("k_pitch").value;
  c.body.b_pitch_n_m_s_per_rad = p.at("b_pitch").value;
  c.body.gravity_force_n = p.at("gravity_force").value;
  requirePositive("height", c.height_m, "m");
  if (c.height_m >= 0.98 * (kGeometry.thigh_m + kGeometry.shin_m))
    throw ParameterError("height", c.height_m, "must be below the legs' reach (0.59 m)");
  return c;
}

/// Stupid walking's own walking parameters (section 9.3: "nominal stride length and percent of
/// stride length spent in single support", found by trial and error as on the robot). The
/// defaults walk on the thesis's 20 Hz SEAs with its 12 / 18 N m limits: found by a machine search
/// (Latin hypercube, then each candidate judged by its worst case over initial push 0.32-0.48 m/s
/// and friction 0.6-1.0; README "Stupid Walking on the 20 Hz SEAs"): a long limp delay (110 ms:
/// the 20 Hz swing leg needs it to land before double support loads it), a short stride with
/// two thirds of it in single support, stiffer swing springs than the ideal-actuator walk, and
/// the swing path pressing 2 cm into the ground so the lagging foot lands instead of hovering.
ScenarioParameters stupidWalkingParameters() {
  ScenarioParameters p = walkingParameters();
  p["push"].value = 6.5;
  p["swing_kp"].value = 48.0;
  p["swing_kd"].value = 1.45;
  p.insert({{"stride", {0.315, "m", "nominal stride length"}},
            {"single_support_fraction", {0.67, "-", "fraction of the stride travelled in single support"}},
            {"over_foot", {0.14, "m", "single support starts when the body is this close behind the front foot"}},
            {"limp_delay", {0.11, "s", "SUPPORT2 delay with the swing leg limp"}},
            {"swing_set_point_rate", {0.0, "-", "1: swing dampers relative to the set point's rate (else to rest)"}},
            {"swing_press", {0.02, "m", "swing path ends this far below the ground"}}});
  return p;
}

WalkingController::Parameters stupidWalkingController(const ScenarioParameters& p) {
  WalkingController::Parameters c = walkingController(p);
  c.stride_m = p.at("stride").value;
  c.single_support_fraction = p.at("single_support_fraction").value;
  c.over_foot_m = p.at("over_foot").value;
  c.limp_delay_s = p.at("limp_delay").value;
  c.swing_set_point_rate = p.at("swing_set_point_rate").value != 0.0;
  c.swing_press_m = p.at("swing_press").value;
  requirePositive("stride", c.stride_m, "m");
  requireNonNegative("limp_delay", c.limp_delay_s, "s");
  if (!(c.single_support_fraction > 0.0 && c.single_support_fraction < 1.0))
    throw ParameterError("single_support_fraction", c.single_support_fraction, "must be in (0, 1)");
  return c;
}

/// The walking extension: the shared components plus speed control and the switches' touchdown.
WalkingController::Parameters speedControlledController(const ScenarioParameters& p) {
  WalkingController::Parameters c = walkingController(p);
  SpeedControl& v = c.speed;
  v.enabled = true;
  v.command_m_s = p.at("speed_command").value;
  v.damping_n_s_per_m = p.at("speed_damping").value;
  v.push_limit_n = p.at("push_limit").value;
  v.entry_ratio = p.at("entry_ratio").value;
  v.apex_speed_min_m_s = p.at("apex_speed_min").value;
  v.double_support_time_s = p.at("double_support_time").value;
  v.speed_gain = p.at("speed_gain").value;
  v.stride_gain = p.at("stride_gain").value;
  c.touchdown_by_switch = p.at("touchdown_by_switch").value != 0.0;
  c.touchdown_timeout_s = p.at("touchdown_timeout").value;
  c.swing_set_point_rate = p.at("swing_set_point_rate").value != 0.0;
  c.swing_press_m = p.at("swing_press").value;
  requirePositive("speed_command", v.command_m_s, "m/s");
  requireNonNegative("speed_damping", v.damping_n_s_per_m, "N s/m");
  requirePositive("push_limit", v.push_limit_n, "N");
  requireNonNegative("double_support_time", v.double_support_time_s, "s");
  requirePositive("touchdown_timeout", c.touchdown_timeout_s, "s");
  if (!(v.entry_ratio > 0.0 && v.entry_ratio < 1.0))
    throw ParameterError("entry_ratio", v.entry_ratio, "must be in (0, 1): the pendulum must pass over the foot");
  return c;
}

/// The walk's measured quantities: support transitions ("steps": left to right or right to left,
/// as section 9.3 counts them), speed, height and pitch excursions.
struct WalkStats {
  int steps = 0;
  double mean_speed = 0.0, steady_speed = 0.0, height_dev = 0.0, pitch_max = 0.0;
};
WalkStats walkStats(const TraceTable& t, double nominal_height, int steady_after_steps) {
  WalkStats w;
  if (t.rows.size() < 2) return w;
  const int cs = t.column("state"), cx = t.column("q_root_x"), cz = t.column("q_root_z"), cp = t.column("q_root_pitch");
  int last_leg = -1;
  double steady_t = -1.0, steady_x = 0.0;
  for (const auto& r : t.rows) {
    const int state = static_cast<int>(r[cs]);
    const int leg = state == 2 || state == 3 ? 0 : state == 4 || state == 5 ? 1 : -1;
    if (leg >= 0 && last_leg >= 0 && leg != last_leg) {
      ++w.steps;
      if (w.steps == steady_after_steps) steady_t = r[0], steady_x = r[cx];
    }
    if (leg >= 0) last_leg = leg;
    w.height_dev = std::max(w.height_dev, std::abs(r[cz] - nominal_height));
    w.pitch_max = std::max(w.pitch_max, std::abs(r[cp]));
  }
  const auto& first = t.rows.front();
  const auto& last = t.rows.back();
  w.mean_speed = (last[cx] - first[cx]) / std::max(1e-9, last[0] - first[0]);
  w.steady_speed = steady_t >= 0.0 ? (last[cx] - steady_x) / std::max(1e-9, last[0] - steady_t) : 0.0;
  return w;
}

/// The step criterion at the rate the default run asks for: `target` steps in `reference_s` of
/// simulated time (the scenario's default duration), scaled to the run's own end time t_end
/// (--t-end or the duration parameter), so a shorter run is judged at the same steps per second.
Criterion stepCriterion(int steps, double target, double reference_s, double t_end_s) {
  const double required = std::ceil(target * t_end_s / reference_s - 1e-9);
  std::ostringstream name;
  name << "steps (support transitions; " << target << " per " << reference_s << " s)";
  return atLeast(name.str(), steps, std::max(1.0, required));
}

/// Table 9.1's states by name, for the state-machine panel's axis.
std::vector<std::pair<int, std::string>> walkStateNames() {
  return {{static_cast<int>(WalkState::kDoubleSupport), "double support"},
          {static_cast<int>(WalkState::kLeftSupport), "left support"},
          {static_cast<int>(WalkState::kLeftSupport2), "left support 2"},
          {static_cast<int>(WalkState::kRightSupport), "right support"},
          {static_cast<int>(WalkState::kRightSupport2), "right support 2"}};
}

std::vector<TraceFigureSpec> walkingFigures(const std::string& name, const std::string& title, bool speed_control) {
  // Speed as the mass centre's, averaged over about one step (0.5-0.7 s here): the raw kinematic
  // estimate spikes at every impact.
  const double step_s = 0.6;
  std::vector<TracePanel> p = {
      {"body x", "x (m)", {{"q_root_x", "x", false}}},
      {"body height", "z (m)", {{"z_set_m", "set point", true}, {"q_root_z", "z", false}}},
      {"pitch", "θ (rad)", {{"pitch_set_rad", "set point", true}, {"q_root_pitch", "θ", false}}},
      {"virtual forces", "force (N, N m)", {{"F_x_n", "F_x", false}, {"F_z_n", "F_z", false}, {"F_theta_n_m", "F_θ", false}}},
      {"state machine (Table 9.1)", "", {{"state", "state", false}}, walkStateNames()},
      {"speed, mean over 0.6 s (about a step)", "v (m/s)", {{"speed_m_s", "mass centre", false, step_s}}}};
  if (speed_control)
    p.back().series = {{"speed_m_s", "mass centre, mean over 0.6 s", false, step_s},
                       {"target_speed_m_s", "damper frame", true},
                       {"step_speed_m_s", "per step (odometry)", true}};
  for (const std::string& j : springTurkeyJoints()) {
    p.push_back({j + " torque", "torque (N m)", {{"tau_d_" + j, "desired", true}, {"tau_" + j, "actual", false}}});
    p.push_back({j + " angle", "angle (rad)", {{"q_set_" + j, "swing set point", true}, {"q_" + j, "actual", false}}});
  }
  return {{name, title, 2, p}};
}

ScenarioSetup walkingSetup(const ScenarioParameters& p, WalkingController::Parameters c) {
  ScenarioSetup s;
  s.robot = springTurkeyRobot(p);
  s.robot.model = withTorsoMassScaled(s.robot.model, p.at("torso_mass_scale").value);
  if (p.at("shove_impulse").value != 0.0)
    s.robot.external_wrenches.push_back(torsoShove(p.at("shove_impulse").value, p.at("shove_time").value, p.at("shove_duration").value));
  // Single support on the left foot, a little ahead of the hip; the right foot just lifted behind.
  const double sink = 9.81 * kGeometry.total_mass_kg / s.robot.contact.stiffness_n_per_m;
  const double hip_z = c.height_m - sink;
  s.qpos0 = standingPose(hip_z, {0.05, kGeometry.foot_radius_m - sink}, {-0.22, kGeometry.foot_radius_m + 0.02});
  s.qvel0 = Eigen::VectorXd::Zero(7);
  s.qvel0(0) = p.at("initial_speed").value;
  c.initial_state = WalkState::kLeftSupport;
  s.controller = std::make_unique<WalkingController>(c);
  s.default_actuator = "ideal";
  s.options.integrator.absolute_tolerance = 1e-6;
  s.options.trace_points = kTracePoints;
  s.options.trace_period_s = 0.005;
  s.options.stop_condition = fallCheck;
  s.sticks = {stickFigure(0.5)};
  return s;
}

/// Default simulated times, which the step targets are stated for.
constexpr double kStupidWalkingDuration_s = 8.0, kWalkingDuration_s = 70.0;

class StupidWalking : public Scenario {
 public:
  std::string name() const override { return "stupid-walking"; }
  std::string summary() const override {
    return "Spring Turkey Stupid Walking (thesis 9.3, Table 9.1, Figure 9-4): >= 8 steps at about 0.6 m/s, no speed control";
  }
  ScenarioParameters parameters() const override {
    ScenarioParameters p = stupidWalkingParameters();
    p.insert({{"duration", {kStupidWalkingDuration_s, "s", "simulated time"}},
              {"target_steps", {8.0, "-", "steps to walk in 8 s (the thesis's 8); another run length scales it", 0.0, 1e6}}});
    return p;
  }
  ScenarioSetup build(const ScenarioParameters& p) const override {
    ScenarioSetup s = walkingSetup(p, stupidWalkingController(p));
    s.default_actuator = "sea";  // the thesis robot's 20 Hz SEAs (section 9.1)
    s.options.t_end_s = p.at("duration").value;
    const double height = p.at("height").value, target = p.at("target_steps").value;
    s.evaluate = [height, target](const SimulationResult& r) {
      const WalkStats w = walkStats(r.trace, height, 1);
      const TraceStats st = traceStats(r.trace);
      ScenarioEvaluation e;
      e.criteria = {stepCriterion(w.steps, target, kStupidWalkingDuration_s, r.t_end_s),
                    within("average speed", w.mean_speed, 0.5, 0.7, "m/s"),
                    atMost("height deviation from 52 cm", w.height_dev, 0.04, "m"),
                    atMost("pitch magnitude", w.pitch_max, 0.15, "rad"),
                    atMost("fell", r.stop_reason.empty() ? 0.0 : 1.0, 0.0)};
      e.metrics = {{"steps", w.steps}, {"mean_speed", w.mean_speed}, {"height_dev_max", w.height_dev},
                   {"pitch_max", w.pitch_max}, {"saturated_fraction", st.saturated_fraction},
                   {"knee_saturated_fraction", st.knee_saturated_fraction}, {"distance", w.mean_speed * st.duration_s}};
      return e;
    };
    s.figures = walkingFigures("stupid_walking", "Stupid Walking (thesis Figure 9-6)", false);
    return s;
  }
};

class Walking : public Scenario {
 public:
  std::string name() const override { return "walking"; }
  std::string summary() const override {
    return "Spring Turkey walking 100 steps at a commanded speed (thesis 9.4 future work): inverted-pendulum single "
           "support entered and left symmetrically, a double-support damper to the target speed, foot placement";
  }
  ScenarioParameters parameters() const override {
    ScenarioParameters p = walkingParameters();
    // The damper does the pushing (and the braking): no constant push on top.
    p["push"] = {0.0, "N", "constant double-support horizontal force, added to the speed damper's"};
    const SpeedControl d;
    p.insert({{"speed_command", {d.command_m_s, "m/s", "commanded walking speed"}},
              {"speed_damping", {d.damping_n_s_per_m, "N s/m", "double-support horizontal damper to a frame moving at the target speed"}},
              {"push_limit", {d.push_limit_n, "N", "bound on the double-support horizontal force"}},
              {"entry_ratio", {d.entry_ratio, "-", "omega a / v_cmd: single support from a behind to a ahead of the foot"}},
              {"apex_speed_min", {d.apex_speed_min_m_s, "m/s", "orbital-energy gate: enter single support only if the pendulum passes the foot this fast"}},
              {"double_support_time", {d.double_support_time_s, "s", "nominal double-support time (sets the stride)"}},
              {"speed_gain", {d.speed_gain, "-", "per-step correction of the target speed by the measured step speed"}},
              {"stride_gain", {d.stride_gain, "-", "per-step correction of the swing aim by the landing error"}},
              {"touchdown_by_switch", {1.0, "-", "1: leave SUPPORT2 on the foot switch (else after the delay)"}},
              {"touchdown_timeout", {0.2, "s", "with the switch: double support anyway after this"}},
              {"swing_set_point_rate", {1.0, "-", "1: swing dampers relative to the set point's rate"}},
              {"swing_press", {0.01, "m", "swing path ends this far below the ground"}},
              {"target_steps", {100.0, "-", "steps to walk in 70 s; another run length scales it", 0.0, 1e6}},
              {"duration", {kWalkingDuration_s, "s", "simulated time (about 130 steps)"}}});
    return p;
  }
  ScenarioSetup build(const ScenarioParameters& p) const override {
    const WalkingController::Parameters c = speedControlledController(p);
    const SpeedControl& v = c.speed;
    ScenarioSetup s = walkingSetup(p, c);
    s.default_actuator = "sea";  // the thesis robot's 20 Hz SEAs (section 9.1)
    s.options.t_end_s = p.at("duration").value;
    s.options.trace_period_s = 0.01;
    const double height = c.height_m, command = v.command_m_s, target = p.at("target_steps").value;
    s.evaluate = [height, command, target](const SimulationResult& r) {
      const WalkStats w = walkStats(r.trace, height, 10);
      const TraceStats st = traceStats(r.trace);
      ScenarioEvaluation e;
      e.criteria = {stepCriterion(w.steps, target, kWalkingDuration_s, r.t_end_s),
                    atMost("mean speed error |mean v - v_cmd|", std::abs(w.mean_speed - command), 0.05, "m/s"),
                    atMost("speed error after 10 steps |v - v_cmd|", std::abs(w.steady_speed - command), 0.05, "m/s"),
                    atMost("height deviation from nominal", w.height_dev, 0.05, "m"),
                    atMost("fell", r.stop_reason.empty() ? 0.0 : 1.0, 0.0)};
      e.metrics = {{"steps", w.steps}, {"mean_speed", w.mean_speed}, {"steady_speed", w.steady_speed},
                   {"speed_error", w.steady_speed - command}, {"height_dev_max", w.height_dev},
                   {"pitch_max", w.pitch_max}, {"saturated_fraction", st.saturated_fraction}};
      return e;
    };
    s.figures = walkingFigures("walking", "Walking with speed control", true);
    return s;
  }
};

}  // namespace

std::vector<std::unique_ptr<Scenario>> springTurkeyScenarios() {
  std::vector<std::unique_ptr<Scenario>> s;
  s.push_back(std::make_unique<KneeBends>());
  s.push_back(std::make_unique<StupidWalking>());
  s.push_back(std::make_unique<Walking>());
  return s;
}

}  // namespace vmc
