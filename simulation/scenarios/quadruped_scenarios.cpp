// The experiments of Zhang et al. 2016 (section 6) on the 18-DOF quadruped, and beyond them:
//   trot-omni     6.1, Figure 7: in place, forward, left, yaw, each pair, all three
//   trot-terrain  6.2, Figure 9: 0.5 m/s over a 0.1 m step up and down and a 0.3 rad slope up and down
//   trot-impact   6.3, Figure 11: an 88 kg m/s lateral impulse while trotting in place at T = 0.5 s
//   trot-speed    beyond: forward trot at one commanded speed (its --search finds the top speed)
//
// The controller sees only the robot's sensors (quadruped_trot_controller.hpp); the criteria are
// judged on the simulator's truth (extra trace columns *_true_*). Deviations from the paper, each
// measured, are listed in the README's quadruped section.
#include <algorithm>
#include <cmath>

#include "models/parameter_error.hpp"
#include "simulation/controllers/quadruped_estimator.hpp"
#include "simulation/controllers/quadruped_trot_controller.hpp"
#include "simulation/scenarios/scenario_factories.hpp"

namespace vmc {

namespace {

const QuadrupedGeometry kGeometry;
constexpr double kFootRadiusM = 0.02;  ///< the foot sites' size in zhang_quadruped.xml
constexpr double kRobotMassKg = 140.0;  ///< zhang_quadruped.xml: 100 + 4 (2 + 4 + 4)

double param(const ScenarioParameters& p, const std::string& name) { return p.at(name).value; }

// ------------------------------------------------------------------ robot, actuators, ground

ScenarioParameters robotParameters() {
  return {
      {"roll_torque_limit", {300.0, "N m", "hip roll actuators' saturation (ours: the paper gives none)"}},
      {"hip_torque_limit", {300.0, "N m", "hip pitch actuators' saturation (ours)"}},
      {"knee_torque_limit", {300.0, "N m", "knee actuators' saturation (ours)"}},
      {"actuator_bandwidth_hz", {20.0, "Hz", "bandlimited source's bandwidth and the SEA's w_n / 2 pi (--actuator)"}},
      {"sea_stiffness", {5000.0, "N m/rad", "SEA spring (--actuator sea)"}},
      {"sea_motor_inertia", {0.5, "kg m^2", "SEA motor inertia seen at the joint (--actuator sea)"}},
      {"ground_stiffness", {1.0e5, "N/m", "ground contact normal stiffness per foot"}},
      {"friction", {0.6, "-", "Coulomb friction coefficient (Table 2)"}},
      {"restitution", {0.5, "-", "coefficient of restitution (Table 2)"}},
  };
}

RobotSetup quadrupedRobot(const ScenarioParameters& p) {
  RobotSetup r;
  r.model = RobotModel::shared("zhang_quadruped");  // loaded once per process: sweeps and tuning build a scenario per point
  r.contact_sites = quadrupedFootSites();
  r.attitude_joint = "root";
  r.contact.stiffness_n_per_m = param(p, "ground_stiffness");
  r.contact.restitution = param(p, "restitution");
  r.contact.reference_mass_kg = kRobotMassKg / 2.0;  // a trot stands on two feet
  r.contact.friction_coefficient = param(p, "friction");
  r.contact_switch_threshold_n = 5.0;
  for (const std::string& joint : quadrupedJointNames()) {
    JointActuatorSpec a;
    a.joint = joint;
    const bool roll = joint.find("roll") != std::string::npos, knee = joint.find("knee") != std::string::npos;
    a.torque_limit_n_m = param(p, roll ? "roll_torque_limit" : knee ? "knee_torque_limit" : "hip_torque_limit");
    a.bandwidth_rad_s = 2.0 * M_PI * param(p, "actuator_bandwidth_hz");
    a.sea_natural_frequency_rad_s = a.bandwidth_rad_s;
    a.sea_spring_n_m_per_rad = param(p, "sea_stiffness");
    a.sea_motor_inertia_kg_m2 = param(p, "sea_motor_inertia");
    r.actuators.push_back(a);
  }
  return r;
}

// ------------------------------------------------------------------ controller

ScenarioParameters controllerParameters() {
  const TrotControllerParameters d;
  const TrotGains& k = d.gains;
  return {
      {"swing_time", {d.swing_time_s, "s", "T_f (Table 2)"}},
      {"stance_time", {d.stance_time_s, "s", "T_s (Table 2)"}},
      {"height", {d.height_m, "m", "h_d: torso centre above the support feet (eq 21, Table 2)"}},
      {"apex_z", {d.apex_z_m, "m", "z_h: swing foot apex in the body frame (Table 2)"}},
      {"mass", {kRobotMassKg, "kg", "mass the support legs carry in eqs 12-14 (paper: the torso's 100 kg)"}},
      {"stand_time", {d.stand_time_s, "s", "four-leg stand before the first swing"}},
      {"velocity_filter", {d.velocity_filter_s, "s", "time constant of the leg-odometry low-pass filter"}},
      {"switch_blend", {d.switch_blend_s, "s", "time constant blending out the jump of eqs 20-21 at a pair switch (ours; 0: none)"}},
      {"gravity_neutral_point", {1.0, "-", "1: eqs 27-28 measured from where gravity through the torso meets the feet's plane (ours); 0: from the hips"}},
      {"leg_gravity_compensation", {1.0, "-", "1: add the legs' gravity torques to eqs 19 and 37 (not in the paper); 0: off"}},
      {"max_acceleration", {d.max_acceleration_m_s2, "m/s^2", "rate limit of the speed commands"}},
      {"max_yaw_acceleration", {d.max_yaw_acceleration_rad_s2, "rad/s^2", "rate limit of the yaw-rate command"}},
      {"k_roll", {k.k_roll_n_m_per_rad, "N m/rad", "K_phi_x (eq 22)"}},
      {"b_roll", {k.b_roll_n_m_s_per_rad, "N m s/rad", "K_phi_x' (eq 22)"}},
      {"k_pitch", {k.k_pitch_n_m_per_rad, "N m/rad", "K_psi_y (eq 23)"}},
      {"b_pitch", {k.b_pitch_n_m_s_per_rad, "N m s/rad", "K_psi_y' (eq 23)"}},
      {"k_height", {k.k_height_n_per_m, "N/m", "K_h (eq 24)"}},
      {"b_height", {k.b_height_n_s_per_m, "N s/m", "K_h' (eq 24)"}},
      {"k_vx", {k.k_vx_n_s_per_m, "N s/m", "K_vx (eq 25)"}},
      {"k_wz", {k.k_wz_n_m_s_per_rad, "N m s/rad", "K_wz (eq 26)"}},
      {"k_vy", {k.k_vy_s, "s", "k_vy (eq 27; Table 2: 0.05)"}},
      {"swing_kx", {k.swing_k_n_per_m.x(), "N/m", "k_x (eqs 31, 34; Table 2: 100)"}},
      {"swing_ky", {k.swing_k_n_per_m.y(), "N/m", "k_y (eqs 32, 35)"}},
      {"swing_kz", {k.swing_k_n_per_m.z(), "N/m", "k_z until 3/4 T_f (eqs 33, 36)"}},
      {"swing_kz_landing", {k.swing_k_z_landing_n_per_m, "N/m", "k_z after 3/4 T_f"}},
      {"swing_bx", {k.swing_b_n_s_per_m.x(), "N s/m", "k_x' (eqs 31, 34)"}},
      {"swing_by", {k.swing_b_n_s_per_m.y(), "N s/m", "k_y' (eqs 32, 35)"}},
      {"swing_bz", {k.swing_b_n_s_per_m.z(), "N s/m", "k_z' (eqs 33, 36)"}},
  };
}

TrotControllerParameters trotController(const ScenarioParameters& p, std::vector<TrotCommand> commands) {
  TrotControllerParameters c;
  c.swing_time_s = param(p, "swing_time");
  c.stance_time_s = param(p, "stance_time");
  c.height_m = param(p, "height");
  c.apex_z_m = param(p, "apex_z");
  c.mass_kg = param(p, "mass");
  c.stand_time_s = param(p, "stand_time");
  c.velocity_filter_s = param(p, "velocity_filter");
  c.leg_gravity_compensation = param(p, "leg_gravity_compensation") != 0.0;
  c.gravity_neutral_point = param(p, "gravity_neutral_point") != 0.0;
  c.switch_blend_s = param(p, "switch_blend");
  c.max_acceleration_m_s2 = param(p, "max_acceleration");
  c.max_yaw_acceleration_rad_s2 = param(p, "max_yaw_acceleration");
  TrotGains& k = c.gains;
  k.k_roll_n_m_per_rad = param(p, "k_roll");
  k.b_roll_n_m_s_per_rad = param(p, "b_roll");
  k.k_pitch_n_m_per_rad = param(p, "k_pitch");
  k.b_pitch_n_m_s_per_rad = param(p, "b_pitch");
  k.k_height_n_per_m = param(p, "k_height");
  k.b_height_n_s_per_m = param(p, "b_height");
  k.k_vx_n_s_per_m = param(p, "k_vx");
  k.k_wz_n_m_s_per_rad = param(p, "k_wz");
  k.k_vy_s = param(p, "k_vy");
  k.swing_k_n_per_m = {param(p, "swing_kx"), param(p, "swing_ky"), param(p, "swing_kz")};
  k.swing_k_z_landing_n_per_m = param(p, "swing_kz_landing");
  k.swing_b_n_s_per_m = {param(p, "swing_bx"), param(p, "swing_by"), param(p, "swing_bz")};
  c.commands = std::move(commands);
  validate(c);
  return c;
}

// ------------------------------------------------------------------ initial state, truth, falls

/// Standing on four feet at the height h_d (eq 21), each foot under its roll hip, pressed into the
/// ground by its share of the weight.
Eigen::VectorXd standingPose(double height_m, double sink_m) {
  const double reach = height_m - kGeometry.h - kGeometry.a0;  // a1 c1 + a2 c12 with the foot under the hip
  const double hip = -std::acos(reach / (kGeometry.a1 + kGeometry.a2));
  Eigen::VectorXd q(19);
  q.head<7>() << 0.0, 0.0, height_m + kFootRadiusM - sink_m, 1.0, 0.0, 0.0, 0.0;
  for (int leg = 0; leg < 4; ++leg) q.segment<3>(7 + 3 * leg) = Eigen::Vector3d(0.0, hip, -2.0 * hip);
  return q;
}

/// Columns of the simulator's truth, for the criteria and the figures (never seen by the controller).
const std::vector<std::string> kTruthColumns = {"x_true_m", "y_true_m", "z_true_m", "roll_true_rad", "pitch_true_rad",
                                                "yaw_true_rad", "v_x_true_m_s", "v_y_true_m_s", "v_z_true_m_s",
                                                "w_z_true_rad_s", "height_true_m", "ground_z_m"};

std::vector<double> truthValues(const PlantSnapshot& s, const GroundProfile& ground) {
  const TorsoAttitude a = attitudeFromQuaternion(s.qpos.segment<4>(3));
  const Eigen::Vector3d v_world = s.qvel.head<3>();  // MuJoCo: a free joint's linear velocity is in the world frame
  const Eigen::Vector3d v = Eigen::AngleAxisd(-a.yaw_rad, Eigen::Vector3d::UnitZ()) * v_world;
  const Eigen::Vector3d w_world = a.R_WB * s.qvel.segment<3>(3);  // and its angular velocity in the body frame
  const double ground_z = ground.height(s.qpos(0));
  return {s.qpos(0), s.qpos(1), s.qpos(2), a.roll_rad, a.pitch_rad, a.yaw_rad, v.x(), v.y(), v.z(), w_world.z(),
          s.qpos(2) - ground_z - kFootRadiusM, ground_z};
}

std::string fallCheck(const PlantSnapshot& s, const GroundProfile& ground) {
  const TorsoAttitude a = attitudeFromQuaternion(s.qpos.segment<4>(3));
  if (s.qpos(2) - ground.height(s.qpos(0)) < 0.3) return "fell: torso below 0.3 m at t = " + std::to_string(s.sensors.t_s) + " s";
  if (std::abs(a.roll_rad) > 0.8 || std::abs(a.pitch_rad) > 0.8)
    return "fell: torso tilted beyond 0.8 rad at t = " + std::to_string(s.sensors.t_s) + " s";
  return "";
}

const std::vector<std::string> kTracePoints = {"torso", "FL_hip", "FR_hip", "HL_hip", "HR_hip", "FL_shank", "FR_shank",
                                               "HL_shank", "HR_shank", "FL_foot", "FR_foot", "HL_foot", "HR_foot"};

ScenarioSetup trotSetup(const ScenarioParameters& p, std::vector<TrotCommand> commands, double t_end_s) {
  ScenarioSetup s;
  s.robot = quadrupedRobot(p);
  const double sink = 9.81 * kRobotMassKg / 4.0 / s.robot.contact.stiffness_n_per_m;
  s.qpos0 = standingPose(param(p, "height"), sink);
  s.qvel0 = Eigen::VectorXd::Zero(18);
  s.controller = std::make_unique<QuadrupedTrotController>(trotController(p, std::move(commands)));
  s.default_actuator = "ideal";  // the paper's robot is hydraulic
  s.options.t_end_s = t_end_s;
  s.options.trace_period_s = 0.01;
  s.options.integrator.absolute_tolerance = 1e-6;
  s.options.trace_points = kTracePoints;
  const GroundProfile ground = s.robot.ground;
  s.options.stop_condition = [ground](const PlantSnapshot& snap) { return fallCheck(snap, ground); };
  s.options.extra_columns = kTruthColumns;
  s.options.extra_values = [ground](const PlantSnapshot& snap) { return truthValues(snap, ground); };
  return s;
}

// ------------------------------------------------------------------ measurements from the trace

struct Window {
  double t0 = 0.0, t1 = 0.0;
};

/// Mean of a column over rows with t in [t0, t1].
double meanOver(const TraceTable& t, const std::string& column, Window w) {
  const int c = t.column(column);
  double sum = 0.0;
  int n = 0;
  for (const auto& r : t.rows)
    if (r[0] >= w.t0 && r[0] <= w.t1) sum += r[c], ++n;
  return n ? sum / n : std::nan("");
}

double rmsAbout(const TraceTable& t, const std::string& column, double target, Window w) {
  const int c = t.column(column);
  double sum = 0.0;
  int n = 0;
  for (const auto& r : t.rows)
    if (r[0] >= w.t0 && r[0] <= w.t1) sum += (r[c] - target) * (r[c] - target), ++n;
  return n ? std::sqrt(sum / n) : std::nan("");
}

double maxAbs(const TraceTable& t, const std::string& column, double offset = 0.0, double after_s = 0.0) {
  const int c = t.column(column);
  double m = 0.0;
  for (const auto& r : t.rows)
    if (r[0] >= after_s) m = std::max(m, std::abs(r[c] - offset));
  return m;
}

/// Fraction of the samples with no foot on the ground (a flight phase: a flying trot has them).
double flightFraction(const TraceTable& t) {
  if (t.rows.empty()) return 0.0;
  std::vector<int> columns;
  for (const std::string& site : quadrupedFootSites()) columns.push_back(t.column(site + "_fz_n"));
  int flying = 0;
  for (const auto& r : t.rows) {
    bool any = false;
    for (int c : columns) any = any || r[c] != 0.0;
    flying += !any;
  }
  return static_cast<double>(flying) / t.rows.size();
}

std::vector<TracePanel> figure7Panels() {
  return {{"forward speed", "v_x (m/s)", {{"v_x_cmd_m_s", "command", true}, {"v_x_true_m_s", "measured", false}}},
          {"lateral speed", "v_y (m/s)", {{"v_y_cmd_m_s", "command", true}, {"v_y_true_m_s", "measured", false}}},
          {"yaw rate", "w_z (rad/s)", {{"w_z_cmd_rad_s", "command", true}, {"w_z_true_rad_s", "measured", false}}},
          {"roll", "phi_x (rad)", {{"roll_true_rad", "measured", false}}},
          {"pitch", "phi_y (rad)", {{"pitch_true_rad", "measured", false}}},
          {"height", "h (m)", {{"height_true_m", "measured", false}}}};
}

StickFigureSpec stickFigure(const std::string& name, bool top_view, double period_s) {
  StickFigureSpec s;
  s.name = name;
  s.top_view = top_view;
  s.snapshot_period_s = period_s;
  s.chains = {{{"FL_hip", "FR_hip", "HR_hip", "HL_hip", "FL_hip"}, false, "torso (roll hips)"}};
  for (const std::string leg : {"FL", "HL", "FR", "HR"})
    s.chains.push_back({{leg + "_hip", leg + "_shank", leg + "_foot"}, leg[1] == 'L', leg + " leg"});
  s.traced_paths = {"torso", "FL_foot", "HR_foot"};
  return s;
}

bool fell(const SimulationResult& r) { return r.stop_reason.rfind("fell", 0) == 0; }

// ------------------------------------------------------------------ trot-omni (6.1, Figure 7)

struct OmniSegment {
  std::string name;
  Eigen::Vector3d command;  ///< v_x, v_y, w_z
};
const std::vector<OmniSegment> kOmniSegments = {
    {"in place", {0.0, 0.0, 0.0}},        {"forward", {0.5, 0.0, 0.0}},         {"left", {0.0, 0.25, 0.0}},
    {"yaw", {0.0, 0.0, 0.25}},            {"forward+left", {0.5, 0.25, 0.0}},   {"forward+yaw", {0.5, 0.0, 0.25}},
    {"left+yaw", {0.0, 0.25, 0.25}},      {"forward+left+yaw", {0.5, 0.25, 0.25}}};

class TrotOmni : public Scenario {
 public:
  std::string name() const override { return "trot-omni"; }
  std::string summary() const override {
    return "Zhang 2016 section 6.1, Figure 7: trot in place, 0.5 m/s forward, 0.25 m/s left, 0.25 rad/s yaw, each pair, all three";
  }
  ScenarioParameters parameters() const override {
    ScenarioParameters p = robotParameters();
    p.merge(controllerParameters());
    p.insert({{"segment_duration", {10.0, "s", "duration of each of the 8 command segments"}},
              {"settle", {2.0, "s", "start of each segment left out of its criteria"}}});
    return p;
  }
  std::optional<ScenarioSearch> search() const override {
    return ScenarioSearch{"actuator_bandwidth_hz", 100.0, 1.0, 1.0, "min_bandwidth_hz", "bandlimited",
                          "the smallest first-order actuator bandwidth (Hz) at which every trot-omni criterion still holds"};
  }
  ScenarioSetup build(const ScenarioParameters& p) const override {
    const double seg = param(p, "segment_duration"), settle = param(p, "settle");
    requirePositive("segment_duration", seg, "s");
    requireNonNegative("settle", settle, "s");
    if (settle >= seg) throw ParameterError("settle", settle, "must be shorter than segment_duration");
    std::vector<TrotCommand> commands;
    for (size_t i = 0; i < kOmniSegments.size(); ++i) {
      const Eigen::Vector3d& c = kOmniSegments[i].command;
      commands.push_back({i * seg, c.x(), c.y(), c.z()});
    }
    ScenarioSetup s = trotSetup(p, commands, seg * kOmniSegments.size());
    const double height = param(p, "height");
    s.evaluate = [seg, settle, height](const SimulationResult& r) {
      const TraceTable& t = r.trace;
      ScenarioEvaluation e;
      const double t_end = t.rows.empty() ? 0.0 : t.rows.back()[0];
      for (size_t i = 0; i < kOmniSegments.size(); ++i) {
        const Window w{i * seg + settle, (i + 1) * seg};
        SegmentSummary m;
        m.name = kOmniSegments[i].name;
        m.t0_s = w.t0;
        m.t1_s = w.t1;
        m.command = kOmniSegments[i].command;
        const std::array<std::string, 3> cols = {"v_x_true_m_s", "v_y_true_m_s", "w_z_true_rad_s"};
        for (int k = 0; k < 3; ++k) {
          m.mean(k) = w.t1 <= t_end + 1e-9 ? meanOver(t, cols[k], w) : std::nan("");
          m.rms_error(k) = w.t1 <= t_end + 1e-9 ? rmsAbout(t, cols[k], m.command(k), w) : std::nan("");
        }
        const double limits[3] = {0.05, 0.08, 0.05};
        const char* what[3] = {"v_x", "v_y", "w_z"};
        const char* unit[3] = {"m/s", "m/s", "rad/s"};
        for (int k = 0; k < 3; ++k) {
          const double err = std::abs(m.mean(k) - m.command(k));
          e.criteria.push_back(atMost(m.name + ": |mean " + what[k] + " - command|", std::isfinite(err) ? err : HUGE_VAL,
                                      limits[k], unit[k]));
        }
        e.segments.push_back(m);
      }
      const double roll = maxAbs(t, "roll_true_rad"), pitch = maxAbs(t, "pitch_true_rad");
      const double height_dev = maxAbs(t, "height_true_m", height);
      e.criteria.push_back(atMost("|roll| over the run", roll, 0.1, "rad"));
      e.criteria.push_back(atMost("|pitch| over the run", pitch, 0.1, "rad"));
      e.criteria.push_back(atMost("|height - h_d| over the run", height_dev, 0.05, "m"));
      e.criteria.push_back(atMost("fell", fell(r) ? 1.0 : 0.0, 0.0));
      e.flags = {{"fell", fell(r)}};
      e.metrics = {{"roll_max", roll}, {"pitch_max", pitch}, {"height_dev_max", height_dev}, {"flight_fraction", flightFraction(t)}};
      return e;
    };
    s.figures = {{"trot_omni", "Omnidirectional trot (Zhang 2016 Figure 7): commands dashed, measured solid", 1, figure7Panels()}};
    StickFigureSpec top = stickFigure("stick_top", true, 5.0);
    top.window_s = seg * kOmniSegments.size();  // the whole omnidirectional path, seen from above
    s.sticks = {stickFigure("stick_side", false, 1.0), top};
    return s;
  }
};

// ------------------------------------------------------------------ trot-terrain (6.2, Figure 9)

/// Section 6.2's course along +x: a 0.1 m step up and, further on, down; then a 0.3 rad slope up,
/// a flat top, and the same slope down. Positions are parameters.
GroundProfile terrain(const ScenarioParameters& p) {
  GroundProfile g;
  const double rise = param(p, "step_height"), slope = param(p, "slope"), ramp = param(p, "ramp_length");
  g.steps = {{param(p, "step_up_x"), rise}, {param(p, "step_down_x"), -rise}};
  const double up = param(p, "slope_x"), top = param(p, "slope_top_length");
  g.ramps = {{up, ramp, ramp * std::tan(slope)}, {up + ramp + top, ramp, -ramp * std::tan(slope)}};
  return g;
}

double terrainEnd(const ScenarioParameters& p) {
  return param(p, "slope_x") + 2.0 * param(p, "ramp_length") + param(p, "slope_top_length");
}

class TrotTerrain : public Scenario {
 public:
  std::string name() const override { return "trot-terrain"; }
  std::string summary() const override {
    return "Zhang 2016 section 6.2, Figure 9: trot at 0.5 m/s over a 0.1 m step up and down and a 0.3 rad slope up and "
           "down, no terrain knowledge (z_h = -0.45 m around the step, as the paper's operator set it)";
  }
  ScenarioParameters parameters() const override {
    ScenarioParameters p = robotParameters();
    p.merge(controllerParameters());
    p.insert({{"speed", {0.5, "m/s", "forward speed command"}},
              {"step_height", {0.1, "m", "height of the step (up, then down)"}},
              {"step_up_x", {2.5, "m", "where the step up is (the torso starts at x = 0)"}},
              {"step_down_x", {5.0, "m", "where the step down is"}},
              {"slope", {0.3, "rad", "slope of the ramps"}},
              {"slope_x", {7.5, "m", "where the up-slope begins"}},
              {"ramp_length", {2.0, "m", "horizontal length of each ramp"}},
              {"slope_top_length", {1.5, "m", "flat top between the ramps"}},
              {"step_apex_z", {-0.45, "m", "z_h while crossing the step (the paper's -0.45 m)"}},
              {"step_apex_from", {3.0, "s", "the operator raises the swing (step_apex_z) from this time"}},
              {"step_apex_until", {14.0, "s", "and back to apex_z at this time"}},
              {"duration", {36.0, "s", "simulated time"}}});
    return p;
  }
  ScenarioSetup build(const ScenarioParameters& p) const override {
    const double v = param(p, "speed");
    requirePositive("speed", v, "m/s");
    requirePositive("ramp_length", param(p, "ramp_length"), "m");
    requireNonNegative("slope_top_length", param(p, "slope_top_length"), "m");
    if (!(std::abs(param(p, "slope")) < 0.6)) throw ParameterError("slope", param(p, "slope"), "must be within +-0.6 rad");
    if (!(param(p, "step_apex_until") >= param(p, "step_apex_from")))
      throw ParameterError("step_apex_until", param(p, "step_apex_until"), "must not be before step_apex_from");
    TrotCommand start{0.0, v, 0.0, 0.0};
    TrotCommand raised{param(p, "step_apex_from"), v, 0.0, 0.0, param(p, "step_apex_z")};
    TrotCommand lowered{param(p, "step_apex_until"), v, 0.0, 0.0};
    ScenarioSetup s = trotSetup(p, {start, raised, lowered}, param(p, "duration"));
    s.robot.ground = terrain(p);
    const GroundProfile ground = s.robot.ground;
    s.options.stop_condition = [ground](const PlantSnapshot& snap) { return fallCheck(snap, ground); };
    s.options.extra_columns.push_back("slope_true_rad");
    s.options.extra_values = [ground](const PlantSnapshot& snap) {
      std::vector<double> v = truthValues(snap, ground);
      v.push_back(std::atan(ground.gradient(snap.qpos(0))));
      return v;
    };
    const double end_x = terrainEnd(p), settle = 4.0;
    s.evaluate = [v, end_x, settle](const SimulationResult& r) {
      const TraceTable& t = r.trace;
      ScenarioEvaluation e;
      const double t_end = t.rows.empty() ? 0.0 : t.rows.back()[0];
      double hind_x = t.rows.empty() ? 0.0 : std::min(t.rows.back()[t.column("HL_foot_x_m")], t.rows.back()[t.column("HR_foot_x_m")]);
      const double roll = maxAbs(t, "roll_true_rad"), pitch = maxAbs(t, "pitch_true_rad");
      // The torso is controlled parallel to its feet (eq 20): on the slope it pitches with the ground.
      double pitch_rel = 0.0;
      const int cp = t.column("pitch_true_rad"), cs = t.column("slope_true_rad");
      for (const auto& row : t.rows) pitch_rel = std::max(pitch_rel, std::abs(row[cp] + row[cs]));
      const double speed = meanOver(t, "v_x_true_m_s", {settle, t_end});
      e.criteria = {atLeast("hind feet beyond the course's end (x of the last ramp's foot)", hind_x, end_x, "m"),
                    atMost("fell", fell(r) ? 1.0 : 0.0, 0.0),
                    atMost("|roll|", roll, 0.3, "rad"),
                    atMost("|pitch - ground slope| (torso parallel to the ground)", pitch_rel, 0.3, "rad"),
                    atMost("|mean speed - command| after the first 4 s", std::abs(speed - v), 0.1, "m/s")};
      e.flags = {{"fell", fell(r)}};
      e.metrics = {{"distance", t.rows.empty() ? 0.0 : t.rows.back()[t.column("x_true_m")]}, {"mean_speed", speed},
                   {"roll_max", roll}, {"pitch_max", pitch}, {"pitch_from_ground_max", pitch_rel},
                   {"hind_feet_x", hind_x}};
      return e;
    };
    std::vector<TracePanel> panels = {{"terrain under the torso", "z (m)", {{"ground_z_m", "ground", false}}}};
    for (const TracePanel& panel : figure7Panels()) panels.push_back(panel);
    s.figures = {{"trot_terrain", "Trot over a step and a slope (Zhang 2016 Figure 9): against the distance travelled", 1, panels,
                  "x_true_m", "torso x (m)"}};
    StickFigureSpec side = stickFigure("stick_side", false, 1.5);
    side.ground_column_or_empty = "ground_z_m";
    side.window_s = param(p, "duration");
    s.sticks = {side};
    return s;
  }
};

// ------------------------------------------------------------------ trot-impact (6.3, Figure 11)

class TrotImpact : public Scenario {
 public:
  std::string name() const override { return "trot-impact"; }
  std::string summary() const override {
    return "Zhang 2016 section 6.3, Figure 11: trotting in place at T_s = T_f = 0.25 s, an 88 kg m/s lateral impulse "
           "on the torso (a half-sine force pulse); back below 0.1 m/s lateral speed within 3 s";
  }
  ScenarioParameters parameters() const override {
    ScenarioParameters p = robotParameters();
    p.merge(controllerParameters());
    p["swing_time"].value = 0.25;  // section 6.3: a 2 Hz gait
    p["stance_time"].value = 0.25;
    p.insert({{"impulse", {88.0, "kg m/s", "lateral impulse (the paper's 20 kg pendulum at 4.4 m/s)"}},
              {"pulse_duration", {0.05, "s", "duration of the half-sine force pulse (peak = pi impulse / (2 duration))"}},
              {"impact_time", {4.0, "s", "when the pulse begins"}},
              {"recovery_limit", {3.0, "s", "|v_y| must stay below 0.1 m/s from this long after the impact"}},
              {"duration", {10.0, "s", "simulated time"}}});
    return p;
  }
  std::optional<ScenarioSearch> search() const override {
    return ScenarioSearch{"impulse", 88.0, 600.0, 4.0, "max_impulse_survived", "",
                          "the largest lateral impulse (kg m/s) after which the trot recovers by the criteria"};
  }
  ScenarioSetup build(const ScenarioParameters& p) const override {
    const double impulse = param(p, "impulse"), duration = param(p, "pulse_duration"), t_hit = param(p, "impact_time");
    requireNonNegative("impulse", impulse, "kg m/s");
    requirePositive("pulse_duration", duration, "s");
    requireNonNegative("impact_time", t_hit, "s");
    requirePositive("recovery_limit", param(p, "recovery_limit"), "s");
    if (param(p, "duration") < t_hit + duration + param(p, "recovery_limit"))
      throw ParameterError("duration", param(p, "duration"), "must cover the impact and the recovery limit after it");
    ScenarioSetup s = trotSetup(p, {}, param(p, "duration"));
    const double peak = M_PI * impulse / (2.0 * duration);  // integral of peak sin(pi t / T) over [0, T] = 2 peak T / pi
    s.robot.external_wrenches.push_back({"torso", [peak, t_hit, duration](double t) {
                                           Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
                                           if (t > t_hit && t < t_hit + duration) w(1) = peak * std::sin(M_PI * (t - t_hit) / duration);
                                           return w;
                                         }});
    const double limit = param(p, "recovery_limit");
    s.evaluate = [impulse, t_hit, limit](const SimulationResult& r) {
      const TraceTable& t = r.trace;
      ScenarioEvaluation e;
      const int cv = t.column("v_y_true_m_s");
      double last_fast = t_hit;  // the last sample after the impact with |v_y| >= 0.1 m/s
      for (const auto& row : t.rows)
        if (row[0] >= t_hit && std::abs(row[cv]) >= 0.1) last_fast = row[0];
      const bool reached_end = !t.rows.empty() && !fell(r);
      const double recovery = reached_end ? last_fast - t_hit : HUGE_VAL;
      const double roll_peak = maxAbs(t, "roll_true_rad", 0.0, t_hit), v_peak = maxAbs(t, "v_y_true_m_s", 0.0, t_hit);
      e.criteria = {atMost("fell", fell(r) ? 1.0 : 0.0, 0.0),
                    atMost("time after the impact until |v_y| stays below 0.1 m/s", recovery, limit, "s")};
      e.flags = {{"fell", fell(r)}};
      e.metrics = {{"impulse", impulse}, {"recovery_s", recovery}, {"roll_peak", roll_peak}, {"v_y_peak", v_peak},
                   {"roll_max", maxAbs(t, "roll_true_rad")}, {"pitch_max", maxAbs(t, "pitch_true_rad")}};
      return e;
    };
    s.options.extra_columns.push_back("push_y_n");
    const GroundProfile ground = s.robot.ground;
    const auto push = s.robot.external_wrenches.front().wrench;
    s.options.extra_values = [ground, push](const PlantSnapshot& snap) {
      std::vector<double> v = truthValues(snap, ground);
      v.push_back(push(snap.sensors.t_s)(1));
      return v;
    };
    std::vector<TracePanel> panels = {{"lateral push", "F_y (N)", {{"push_y_n", "pulse", false}}}};
    for (const TracePanel& panel : figure7Panels()) panels.push_back(panel);
    s.figures = {{"trot_impact", "Lateral impact while trotting in place (Zhang 2016 Figure 11)", 1, panels}};
    s.sticks = {stickFigure("stick_side", false, 0.5), stickFigure("stick_top", true, 0.5)};
    return s;
  }
};

// ------------------------------------------------------------------ trot-speed (beyond the paper)

class TrotSpeed : public Scenario {
 public:
  std::string name() const override { return "trot-speed"; }
  std::string summary() const override {
    return "beyond Zhang 2016: trot forward at one commanded speed; --search finds the top speed that still passes";
  }
  ScenarioParameters parameters() const override {
    ScenarioParameters p = robotParameters();
    p.merge(controllerParameters());
    p.insert({{"speed", {1.0, "m/s", "forward speed command"}},
              {"settle", {5.0, "s", "start of the run left out of the speed criterion"}},
              {"duration", {12.0, "s", "simulated time"}}});
    return p;
  }
  std::optional<ScenarioSearch> search() const override {
    return ScenarioSearch{"speed", 0.5, 3.0, 0.05, "top_speed", "",
                          "the fastest forward command (m/s) the trot follows within 0.05 m/s without falling"};
  }
  ScenarioSetup build(const ScenarioParameters& p) const override {
    const double v = param(p, "speed"), settle = param(p, "settle"), duration = param(p, "duration");
    requireNonNegative("speed", v, "m/s");
    if (!(settle >= 0.0 && settle < duration)) throw ParameterError("settle", settle, "must be in [0, duration)");
    ScenarioSetup s = trotSetup(p, {{0.0, v, 0.0, 0.0}}, duration);
    const double height = param(p, "height");
    s.evaluate = [v, settle, height](const SimulationResult& r) {
      const TraceTable& t = r.trace;
      ScenarioEvaluation e;
      const double t_end = t.rows.empty() ? 0.0 : t.rows.back()[0];
      const double mean = meanOver(t, "v_x_true_m_s", {settle, t_end});
      const double roll = maxAbs(t, "roll_true_rad"), pitch = maxAbs(t, "pitch_true_rad");
      e.criteria = {atMost("|mean v_x - command| after the settling time", std::isfinite(mean) ? std::abs(mean - v) : HUGE_VAL, 0.05, "m/s"),
                    atMost("|roll|", roll, 0.2, "rad"), atMost("|pitch|", pitch, 0.2, "rad"),
                    atMost("fell", fell(r) ? 1.0 : 0.0, 0.0)};
      e.flags = {{"fell", fell(r)}};
      e.metrics = {{"mean_speed", mean}, {"v_y_rms", rmsAbout(t, "v_y_true_m_s", 0.0, {settle, t_end})}, {"flight_fraction", flightFraction(t)},
                   {"roll_max", roll}, {"pitch_max", pitch}, {"height_dev_max", maxAbs(t, "height_true_m", height)}};
      return e;
    };
    s.figures = {{"trot_speed", "Forward trot at one commanded speed", 1, figure7Panels()}};
    s.sticks = {stickFigure("stick_side", false, 0.5)};
    return s;
  }
};

}  // namespace

std::vector<std::unique_ptr<Scenario>> quadrupedScenarios() {
  std::vector<std::unique_ptr<Scenario>> s;
  s.push_back(std::make_unique<TrotOmni>());
  s.push_back(std::make_unique<TrotTerrain>());
  s.push_back(std::make_unique<TrotImpact>());
  s.push_back(std::make_unique<TrotSpeed>());
  return s;
}

}  // namespace vmc
