// Thesis chapter 4: the foot of section 3.3 goes from "back on its heel" to "up on its toes".
//   foot-vmc  virtual model control (section 4.2, Figure 4-2): it rises onto its toes.
//   foot-ik   blind joint-space inverse kinematics on the same task (section 4.1): it lifts its
//             toes instead and never gets onto them; its criteria pass when that failure is
//             reproduced.
//
// Both start at rest on a flat foot (heel, ball and toe tip at gap 0; the foot settles into its
// static penetration before anything moves), the upper link leaning heel_lean_rad forward so that
// the weight rests between heel and ball, near the heel. Goal ("up on its toes"): toe angle -0.6 rad
// (heel 5.6 cm up), upper link 45 degrees forward, top at (0.130, 0.269) m from the toe joint; the
// centre of mass is then 1.9 cm ahead of the toe joint, inside the 5 cm toe (toe torque 0.6 N m).
//
// The virtual model's set point (chosen by simulating foot.xml; the thesis gives no schedule):
//  1. lean: along the arc about the ankle (the only path the top can follow while the toe is limp)
//     to over_ball_lean_rad, where the weight lies ~1 cm ahead of the ball. The heel unloads, its
//     switch opens, the toe is actuated from then on (one way), eq 3.24's toe torque clipped to the
//     toe's support window [0, 1] N m (FootVmcGains).
//  2. rise: starting before the lean ends (the moves superpose), a straight minimum-jerk move to the
//     goal; the foot turns about the toe joint and the heel rises. It takes 2 s because only gravity
//     (the weight <= 5 cm ahead of the toe joint) turns the foot onto its toes: the toe torque can
//     only resist.
// A straight line from the heel pose to this goal never tips the weight past the ball (the pull
// points 41 degrees forward from the ankle, the weight needs 44); a step flings the foot over its
// toes; a straight line to a goal leaning far enough forward works, but its stretched spring asks
// the toe to pull on the ground at the heel-off (clipped by the toe window for ~0.2 s).
//
// The gravity force: with the foot flat, eq 3.24 gives tau_t = tau_a - L1 F_z exactly. When the heel
// lifts, the weight is over the ball, so tau_t should be ~0 while tau_a holds the upper link
// (m g L2/2 sin(lean) ~ 3 N m): F_z must then carry about the weight, ~30 N. F_g = the upper link's
// weight (29.4 N) gives F_z ~ 24 N there and tau_t ~ 0.9 N m, about what the toe can press; F_g =
// 14.7 N (exact gravity compensation of the upper link about the ankle) asks ~1.7 N m, which the toe
// window clips for 0.7 s. Without the window (a linear map of the virtual force) the foot flips.
//
// foot-ik servoes each joint from its initial angle to the goal pose's (eq 3.18 inverted with the
// toe link assumed level) over the same 0.3-2.9 s. Its toe servo must turn theta_t from 0 to -0.6
// rad while the weight is still behind the ball: the toe torque is negative, and the 50 g toe link
// turns up instead of the heel (theta_f follows theta_t) - section 4.1's failure. With
// ik_follow_path = 1 the servo follows the inverse kinematics of foot-vmc's Cartesian path instead,
// lean over the ball first; gravity then lifts the heel, the toe servo only brakes (positive toe
// torque, negative work) and the foot does get onto its toes: the failure needs the servo to be the
// one lifting the heel.

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/mechanisms/foot_kinematics.hpp"
#include "models/parameter_error.hpp"
#include "simulation/controllers/foot_controllers.hpp"
#include "simulation/scenarios/scenario_factories.hpp"

namespace vmc {

namespace {

const FootModelGeometry kFoot{};
const std::vector<std::string> kContactSites = {"toe_tip", "ball", "heel"};  // FootContactSwitches order
constexpr double kFallHeightM = 0.1;        ///< top of the upper link below this: the foot fell over
constexpr double kFlightHeightM = 0.45;     ///< above this (L1 + L2 + 5 cm): the foot left the ground

double param(const ScenarioParameters& p, const std::string& name) { return p.at(name).value; }

// ------------------------------------------------------------------------------------------------
// Parameters shared by both scenarios: the poses and the set-point timing.

void addTaskParameters(ScenarioParameters& p) {
  p["heel_lean_rad"] = {0.2, "rad", "initial forward lean of the upper link from vertical, foot flat (back on its heel)"};
  p["over_ball_lean_rad"] = {0.87, "rad",
                             "lean, foot still flat, that the first move pulls the top to: the weight then lies ~1 cm ahead of the ball"};
  p["toe_x_set_m"] = {0.130, "m", "goal x of the top of the upper link from the toe joint (up on its toes)"};
  p["toe_z_set_m"] = {0.269, "m", "goal z of the top of the upper link from the toe joint (up on its toes)"};
  p["lean_start_s"] = {0.3, "s", "start of the first move, leaning over the ball (the foot settles on its heel before)"};
  p["lean_duration_s"] = {0.8, "s", "duration of the lean (minimum-jerk; 0: a step)"};
  p["rise_start_s"] = {0.9, "s", "start of the second move, rising onto the toes (may overlap the lean: moves superpose)"};
  p["rise_duration_s"] = {2.0, "s", "duration of the rise (minimum-jerk; 0: a step)"};
}

/// The heel pose: toe and foot links flat on the ground (theta_t = theta_f = 0), upper link leaning
/// `lean` forward, i.e. theta_b = pi/2 + lean and theta_a = -theta_b. Contact spheres at gap 0.
Eigen::VectorXd heelPoseQpos(double lean_rad) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kFootNq);
  q(kFootRootZ) = kFoot.contact_radius_m;
  q(kFootAnkle) = -(M_PI / 2.0 + lean_rad);
  return q;
}

/// The top of the upper link from the toe joint with the foot flat and the upper link leaning `lean`.
Eigen::Vector2d flatFootTop(double lean_rad) {
  return footTopFromToeJoint(kFoot.links, footAnglesFromQpos(heelPoseQpos(lean_rad)));
}

/// The ankle from the toe joint with the foot flat: the pivot of the upper link on the heel.
Eigen::Vector2d ankleOfFlatFoot() { return Eigen::Vector2d(-kFoot.links.toe_to_ankle_m, 0.0); }

void requireLean(const std::string& name, double lean_rad) {
  if (!(lean_rad > 0.0 && lean_rad < 1.4)) throw ParameterError(name, lean_rad, "must be in (0, 1.4) rad (forward of vertical)");
}

/// Heel pose -> over the ball (foot flat: the top moves on the circle about the ankle, the only path
/// it can follow with the toe unactuated) -> toe pose (the whole foot turns about the toe joint).
FootTopSchedule taskSchedule(const ScenarioParameters& p) {
  requireLean("heel_lean_rad", param(p, "heel_lean_rad"));
  requireLean("over_ball_lean_rad", param(p, "over_ball_lean_rad"));
  for (const char* n : {"lean_start_s", "lean_duration_s", "rise_start_s", "rise_duration_s"}) requireNonNegative(n, param(p, n), "s");
  const Eigen::Vector2d toe(param(p, "toe_x_set_m"), param(p, "toe_z_set_m"));
  const double l1 = kFoot.links.toe_to_ankle_m, l2 = kFoot.links.ankle_to_body_m;
  if (!(toe.norm() > l2 - l1 && toe.norm() < l1 + l2) || !(toe.y() > 0.0))
    throw ParameterError("toe_z_set_m", toe.y(),
                         "the toe pose's top must lie above the toe joint at a distance in (L2 - L1, L1 + L2) = (0.2, 0.4) m");
  FootTopSchedule s;
  s.start_m = flatFootTop(param(p, "heel_lean_rad"));
  s.moves = {{param(p, "lean_start_s"), param(p, "lean_duration_s"), flatFootTop(param(p, "over_ball_lean_rad")), ankleOfFlatFoot()},
             {param(p, "rise_start_s"), param(p, "rise_duration_s"), toe, std::nullopt}};
  return s;
}

// ------------------------------------------------------------------------------------------------
// The robot and the run.

/// Series elastic actuators sized for the foot, not Spring Turkey's defaults (150 N m/rad spring,
/// 0.05 kg m^2 motor): the foot's torques are a few N m and its toe link weighs 50 g, so a 60 N m/rad
/// spring (0.05 rad at 3 N m) and a 0.005 kg m^2 motor, closed to the same 20 Hz, zeta 0.7.
JointActuatorSpec footActuator(const std::string& joint) {
  JointActuatorSpec a;
  a.joint = joint;
  a.sea_spring_n_m_per_rad = 60.0;
  a.sea_motor_inertia_kg_m2 = 0.005;
  return a;
}

RobotSetup footRobot() {
  RobotSetup r;
  r.model = RobotModel::shared("foot");
  r.actuators = {footActuator("toe"), footActuator("ankle")};
  r.contact_sites = kContactSites;
  r.contact.reference_mass_kg = r.model->totalMass();
  // The root hinge sits on the toe link and reads theta_f; see measureFoot for the gyroscope on
  // the upper link a real foot would carry and why the two are equivalent.
  r.pitch_joint = "root_pitch";
  return r;
}

/// World height of the top of the upper link (closed form, eq 3.21 plus the toe joint's height).
double topHeight(const Eigen::VectorXd& qpos) {
  return qpos(kFootRootZ) + footTopFromToeJoint(kFoot.links, footAnglesFromQpos(qpos)).y();
}

SimulationOptions footOptions(const RobotSetup& robot) {
  SimulationOptions o;
  o.t_end_s = 3.5;
  o.trace_points = {"toe_tip", "ball", "heel", "top"};
  o.stop_condition = [](const PlantSnapshot& p) {
    const double top = topHeight(p.qpos);
    if (top < kFallHeightM) return std::string("fell: top of the upper link below 0.1 m");
    if (top > kFlightHeightM) return std::string("flew: top of the upper link above 0.45 m (the foot left the ground)");
    return std::string();
  };
  // Joint power tau * theta': the chapter-4 claim is that on its toes the toe joint turns against
  // its torque (negative work).
  const int toe = robot.model->dofAddress("toe"), ankle = robot.model->dofAddress("ankle");
  o.extra_columns = {"toe_power_w", "ankle_power_w"};
  o.extra_values = [toe, ankle](const PlantSnapshot& p) {
    return std::vector<double>{p.applied_torque(0) * p.qvel(toe), p.applied_torque(1) * p.qvel(ankle)};
  };
  return o;
}

// ------------------------------------------------------------------------------------------------
// Measuring a run.

struct FootRunMeasures {
  double ran_to_end = 0.0;                 ///< 1 when no stop condition (fall, flight) ended the run
  double heel_height_final_m = 0.0, heel_height_max_m = 0.0;
  double toe_tip_gap_max_m = 0.0;          ///< from the set point's start on
  double top_error_final_m = 0.0;          ///< |top - set point| at the end
  double top_height_min_m = 0.0;
  double toe_work_negative_j = 0.0;        ///< integral of min(0, tau_toe theta_t')
  double toe_power_min_w = 0.0;
  double toe_torque_min_on_toes_n_m = std::numeric_limits<double>::quiet_NaN();  ///< while the toe is actuated
  /// Time the toe's support window clipped the virtual model's toe torque from below (it asked the
  /// toe to pull the ground) and from above (it asked for more than the toe can press).
  double toe_clipped_low_s = 0.0, toe_clipped_high_s = 0.0;
  double t_toe_actuated_s = std::numeric_limits<double>::quiet_NaN();  ///< the heel switch opened (foot-vmc)
  double t_heel_off_s = std::numeric_limits<double>::quiet_NaN();      ///< heel first 5 mm up
  double t_end_s = 0.0;
};

FootRunMeasures measureRun(const SimulationResult& r, double motion_start_s) {
  FootRunMeasures m;
  m.ran_to_end = r.complete && r.stop_reason.empty() ? 1.0 : 0.0;
  const TraceTable& t = r.trace;
  if (t.rows.empty()) return m;
  const int c_t = t.column("t_s"), c_heel = t.column("heel_gap_m"), c_toe = t.column("toe_tip_gap_m");
  const int c_top = t.column("top_z_m"), c_power = t.column("toe_power_w");
  const int c_state = t.column("state"), c_tau_toe = t.column("tau_toe"), c_tau_d_toe = t.column("tau_d_toe");
  const int c_vm = t.has("tau_toe_vm_n_m") ? t.column("tau_toe_vm_n_m") : -1;
  const int c_x = t.column("x_m"), c_z = t.column("z_m"), c_xs = t.column("x_set_m"), c_zs = t.column("z_set_m");
  m.top_height_min_m = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    m.heel_height_max_m = std::max(m.heel_height_max_m, row[c_heel]);
    if (row[c_t] >= motion_start_s) m.toe_tip_gap_max_m = std::max(m.toe_tip_gap_max_m, row[c_toe]);
    m.top_height_min_m = std::min(m.top_height_min_m, row[c_top]);
    m.toe_power_min_w = std::min(m.toe_power_min_w, row[c_power]);
    if (std::isnan(m.t_heel_off_s) && row[c_heel] > 0.005) m.t_heel_off_s = row[c_t];
    if (std::isnan(m.t_toe_actuated_s) && row[c_state] == FootVmcController::kOnToes) m.t_toe_actuated_s = row[c_t];
    if (row[c_state] == FootVmcController::kOnToes)
      m.toe_torque_min_on_toes_n_m = std::fmin(m.toe_torque_min_on_toes_n_m, row[c_tau_toe]);
    const double dt = i > 0 ? row[c_t] - t.rows[i - 1][c_t] : 0.0;
    m.toe_work_negative_j += std::min(0.0, row[c_power]) * dt;
    if (c_vm >= 0 && row[c_vm] < row[c_tau_d_toe] - 1e-9) m.toe_clipped_low_s += dt;
    if (c_vm >= 0 && row[c_vm] > row[c_tau_d_toe] + 1e-9) m.toe_clipped_high_s += dt;
  }
  const auto& last = t.rows.back();
  m.heel_height_final_m = last[c_heel];
  m.top_error_final_m = std::hypot(last[c_x] - last[c_xs], last[c_z] - last[c_zs]);
  m.t_end_s = last[c_t];
  return m;
}

std::vector<std::pair<std::string, double>> commonMetrics(const FootRunMeasures& m, const SimulationResult& r) {
  return {{"heel_height_final_m", m.heel_height_final_m},
          {"heel_height_max_m", m.heel_height_max_m},
          {"toe_tip_gap_max_m", m.toe_tip_gap_max_m},
          {"top_error_final_m", m.top_error_final_m},
          {"top_height_min_m", m.top_height_min_m},
          {"toe_work_negative_j", m.toe_work_negative_j},
          {"toe_power_min_w", m.toe_power_min_w},
          {"toe_torque_min_on_toes_n_m", m.toe_torque_min_on_toes_n_m},
          {"toe_clipped_low_s", m.toe_clipped_low_s},
          {"toe_clipped_high_s", m.toe_clipped_high_s},
          {"t_toe_actuated_s", m.t_toe_actuated_s},
          {"t_heel_off_s", m.t_heel_off_s},
          {"sim_time_s", m.t_end_s},
          {"wall_time_s", r.wall_s},
          {"integrator_steps", static_cast<double>(r.stats.steps)}};
}

// ------------------------------------------------------------------------------------------------
// Figures.

TracePanel panel(const std::string& title, const std::string& ylabel, std::vector<TraceSeries> series) {
  return {title, ylabel, std::move(series)};
}

std::vector<TracePanel> topPositionRow() {
  return {panel("x of the top from the toe joint", "x (m)", {{"x_m", "x"}, {"x_set_m", "set point", true}}),
          panel("z of the top from the toe joint", "z (m)", {{"z_m", "z"}, {"z_set_m", "set point", true}})};
}

/// with_toe_window: also the virtual model's toe torque before the toe's support window clips it.
std::vector<TracePanel> torqueRow(bool with_toe_window) {
  std::vector<TraceSeries> toe = {{"tau_d_toe", "desired", true}, {"tau_toe", "applied"}};
  if (with_toe_window) toe.push_back({"tau_toe_vm_n_m", "eq 3.24 before the toe window", true});
  return {panel("toe torque", "τ_t (N m)", toe),
          panel("ankle torque", "τ_a (N m)", {{"tau_d_ankle", "desired", true}, {"tau_ankle", "applied"}})};
}

std::vector<TracePanel> contactRow(bool with_toe_switch) {
  std::vector<TraceSeries> heights = {{"heel_gap_m", "heel"}, {"toe_tip_gap_m", "toe tip"}, {"ball_gap_m", "ball"}};
  std::vector<TraceSeries> power = {{"toe_power_w", "toe τ_t θ̇_t"}};
  if (with_toe_switch) power.push_back({"toe_actuated", "toe actuated (0/1)", true});
  return {panel("heights above the ground", "gap (m)", heights), panel("toe joint power (< 0: negative work)", "P (W)", power)};
}

TraceFigureSpec grid(const std::string& name, const std::string& title, std::vector<std::vector<TracePanel>> rows) {
  TraceFigureSpec f;
  f.name = name;
  f.title = title;
  f.columns = 2;
  for (auto& row : rows) f.panels.insert(f.panels.end(), row.begin(), row.end());
  return f;
}

StickFigureSpec footStick(const std::string& name) {
  StickFigureSpec s;
  s.name = name;
  s.chains = {{{"toe_tip", "ball", "heel", "top"}, false, "foot"}};
  s.snapshot_period_s = 0.25;
  s.traced_paths = {"top", "heel", "toe_tip"};
  return s;
}

// ------------------------------------------------------------------------------------------------
// foot-vmc

class FootVmcScenario : public Scenario {
 public:
  std::string name() const override { return "foot-vmc"; }
  std::string summary() const override {
    return "thesis ch. 4: the foot rises from its heel onto its toes under virtual spring-dampers (Figure 4-2)";
  }

  ScenarioParameters parameters() const override {
    ScenarioParameters p;
    addTaskParameters(p);
    const FootVmcGains g;
    p["k_x_n_per_m"] = {g.k_x_n_per_m, "N/m", "horizontal virtual spring on the top of the upper link"};
    p["b_x_n_s_per_m"] = {g.b_x_n_s_per_m, "N s/m", "horizontal virtual damper"};
    p["k_z_n_per_m"] = {g.k_z_n_per_m, "N/m", "vertical virtual spring"};
    p["b_z_n_s_per_m"] = {g.b_z_n_s_per_m, "N s/m", "vertical virtual damper"};
    p["gravity_force_n"] = {g.gravity_force_n, "N", "constant virtual vertical force at the top (the upper link's weight, 3 kg)"};
    p["toe_torque_min_n_m"] = {g.toe_torque_min_n_m, "N m", "lower end of the toe's support window (0: the toe can only press its tip down)"};
    p["toe_torque_max_n_m"] = {g.toe_torque_max_n_m, "N m",
                               "upper end of the toe's support window (toe length times the load on the toe, less a margin)"};
    p["heel_switch_debounce_s"] = {g.heel_switch_debounce_s, "s", "the heel switch must stay open this long before the toe is actuated"};
    return p;
  }

  ScenarioSetup build(const ScenarioParameters& p) const override {
    FootVmcGains g;
    g.k_x_n_per_m = nonNegative(p, "k_x_n_per_m", "N/m");
    g.b_x_n_s_per_m = nonNegative(p, "b_x_n_s_per_m", "N s/m");
    g.k_z_n_per_m = nonNegative(p, "k_z_n_per_m", "N/m");
    g.b_z_n_s_per_m = nonNegative(p, "b_z_n_s_per_m", "N s/m");
    g.gravity_force_n = param(p, "gravity_force_n");
    g.heel_switch_debounce_s = nonNegative(p, "heel_switch_debounce_s", "s");
    g.toe_torque_min_n_m = param(p, "toe_torque_min_n_m");
    g.toe_torque_max_n_m = param(p, "toe_torque_max_n_m");
    if (!(g.toe_torque_max_n_m > g.toe_torque_min_n_m))
      throw ParameterError("toe_torque_max_n_m", g.toe_torque_max_n_m, "must exceed toe_torque_min_n_m");
    const FootTopSchedule schedule = taskSchedule(p);

    ScenarioSetup s;
    s.robot = footRobot();
    s.controller = std::make_unique<FootVmcController>(kFoot.links, schedule, g);
    s.qpos0 = heelPoseQpos(param(p, "heel_lean_rad"));
    s.qvel0 = Eigen::VectorXd::Zero(kFootNq);
    s.options = footOptions(s.robot);
    const double start = schedule.moves.front().start_s;
    s.evaluate = [start](const SimulationResult& r) { return evaluate(r, start); };
    s.figures = {grid("foot_vmc", "Figure 4-2: the foot from its heel onto its toes, virtual model control",
                      {topPositionRow(),
                       {panel("virtual force F_x", "F_x (N)", {{"F_x_n", "F_x"}}),
                        panel("virtual force F_z", "F_z (N)", {{"F_z_n", "F_z"}})},
                       torqueRow(true), contactRow(true)})};
    s.sticks = {footStick("foot_vmc_stick")};
    return s;
  }

 private:
  static double nonNegative(const ScenarioParameters& p, const std::string& name, const std::string& unit) {
    requireNonNegative(name, param(p, name), unit);
    return param(p, name);
  }

  static ScenarioEvaluation evaluate(const SimulationResult& r, double motion_start_s) {
    const FootRunMeasures m = measureRun(r, motion_start_s);
    ScenarioEvaluation e;
    e.criteria = {
        atLeast("heel rose: final heel height", m.heel_height_final_m, 0.03, "m"),
        atMost("toe tip stayed on the ground: max toe-tip gap after the start", m.toe_tip_gap_max_m, 0.005, "m"),
        atMost("top reached its set point: final position error", m.top_error_final_m, 0.03, "m"),
        atLeast("no fall: lowest top of the upper link", m.top_height_min_m, 0.15, "m"),
        atLeast("ran to the end (no fall or flight stop)", m.ran_to_end, 1.0),
        atMost("toe turned against its torque (negative toe work, ch. 4)", m.toe_work_negative_j, -1e-3, "J"),
    };
    e.metrics = commonMetrics(m, r);
    return e;
  }
};

// ------------------------------------------------------------------------------------------------
// foot-ik

class FootIkScenario : public Scenario {
 public:
  std::string name() const override { return "foot-ik"; }
  std::string summary() const override {
    return "thesis ch. 4: blind joint-space inverse kinematics on the same task lifts the toes and fails (pass = failure reproduced)";
  }

  ScenarioParameters parameters() const override {
    ScenarioParameters p;
    addTaskParameters(p);
    const FootIkGains g;
    p["kp_toe_n_m_per_rad"] = {g.kp_toe_n_m_per_rad, "N m/rad", "toe joint servo stiffness"};
    p["kd_toe_n_m_s_per_rad"] = {g.kd_toe_n_m_s_per_rad, "N m s/rad", "toe joint servo damping"};
    p["kp_ankle_n_m_per_rad"] = {g.kp_ankle_n_m_per_rad, "N m/rad", "ankle joint servo stiffness"};
    p["kd_ankle_n_m_s_per_rad"] = {g.kd_ankle_n_m_s_per_rad, "N m s/rad", "ankle joint servo damping"};
    p["ik_follow_path"] = {0.0, "0/1",
                           "0: servo to the goal pose's angles (blind, section 4.1); 1: inverse kinematics of the whole "
                           "Cartesian path of foot-vmc, lean over the ball included"};
    return p;
  }

  ScenarioSetup build(const ScenarioParameters& p) const override {
    FootIkGains g;
    g.kp_toe_n_m_per_rad = positive(p, "kp_toe_n_m_per_rad", "N m/rad");
    g.kd_toe_n_m_s_per_rad = positive(p, "kd_toe_n_m_s_per_rad", "N m s/rad");
    g.kp_ankle_n_m_per_rad = positive(p, "kp_ankle_n_m_per_rad", "N m/rad");
    g.kd_ankle_n_m_s_per_rad = positive(p, "kd_ankle_n_m_s_per_rad", "N m s/rad");
    const FootTopSchedule schedule = taskSchedule(p);

    ScenarioSetup s;
    s.robot = footRobot();
    const double follow = param(p, "ik_follow_path");
    if (follow != 0.0 && follow != 1.0) throw ParameterError("ik_follow_path", follow, "must be 0 or 1");
    s.controller = std::make_unique<FootIkController>(kFoot.links, schedule, g,
                                                      follow == 1.0 ? FootIkTarget::kCartesianPath : FootIkTarget::kGoalPose);
    s.qpos0 = heelPoseQpos(param(p, "heel_lean_rad"));
    s.qvel0 = Eigen::VectorXd::Zero(kFootNq);
    s.options = footOptions(s.robot);
    const double start = schedule.moves.front().start_s;
    s.evaluate = [start](const SimulationResult& r) { return evaluate(r, start); };
    s.figures = {grid("foot_ik", "Chapter 4: blind inverse kinematics on the same task lifts the toes",
                      {topPositionRow(),
                       {panel("toe angle", "θ_t (rad)", {{"q_toe", "θ_t"}, {"q_set_toe", "IK set point", true}}),
                        panel("ankle angle", "θ_a (rad)", {{"q_ankle", "θ_a"}, {"q_set_ankle", "IK set point", true}})},
                       torqueRow(false), contactRow(false)})};
    s.sticks = {footStick("foot_ik_stick")};
    return s;
  }

 private:
  static double positive(const ScenarioParameters& p, const std::string& name, const std::string& unit) {
    requirePositive(name, param(p, name), unit);
    return param(p, name);
  }

  static ScenarioEvaluation evaluate(const SimulationResult& r, double motion_start_s) {
    const FootRunMeasures m = measureRun(r, motion_start_s);
    ScenarioEvaluation e;
    e.criteria = {
        atLeast("toe tip lifted (IK fails as thesis ch. 4): max toe-tip gap", m.toe_tip_gap_max_m, 0.01, "m"),
        atMost("heel stayed down (IK fails as thesis ch. 4): final heel height", m.heel_height_final_m, 0.01, "m"),
        atLeast("top missed its set point (IK fails as thesis ch. 4): final error", m.top_error_final_m, 0.05, "m"),
        atLeast("it only lifts its toes: ran to the end (no fall or flight stop)", m.ran_to_end, 1.0),
    };
    e.metrics = commonMetrics(m, r);
    return e;
  }
};

}  // namespace

std::vector<std::unique_ptr<Scenario>> footScenarios() {
  std::vector<std::unique_ptr<Scenario>> s;
  s.push_back(std::make_unique<FootVmcScenario>());
  s.push_back(std::make_unique<FootIkScenario>());
  return s;
}

}  // namespace vmc
