// examples/cmake-consumer: a program outside vmc's source tree that links the installed library
// (find_package(vmc), vmc::simulation), writes its own virtual model controller against the public
// Controller interface and runs it on its own MJCF robot (robot.xml: one planar leg under a torso
// held upright by a boom).
//
// The controller is Pratt's virtual model control (thesis eq 2.7, tau = J^T F): a virtual spring
// and damper between the foot and the hip in x and z, a feed-forward of the robot's weight, and
// the leg links' own gravity torques. It reads only the two joint encoders and computes the
// kinematics in closed form (the rule of vmc's built-in controllers: never the simulator's state).
// The set point makes knee bends: h_set(t) = h0 - (A/2)(1 - cos w t), then holds h0.
//
// What it checks (exit 0 and "PASS", else exit 1 and "FAIL"):
//  1. at rest at the end, the hip is at the set point (the spring is relaxed because the
//     feed-forward is exact) and the ground carries the whole weight m g;
//  2. during the bends the height error has the amplitude the virtual model predicts: with the
//     weight compensated, the torso is a mass m on the virtual spring k and damper b, so
//     e = h_set - h follows E / H_set = (m s^2 + b s) / (m s^2 + b s + k) at s = j w
//     (m is the whole robot; the legs, 4 % of it, also turn: hence a 5 % tolerance).
//
// Usage: one_leg_knee_bends [robot.xml]

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "simulation/controllers/controller.hpp"
#include "simulation/engine/robot_model.hpp"
#include "simulation/engine/robot_system.hpp"
#include "simulation/engine/simulator.hpp"
#include "vmc_version.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity_m_s2 = 9.81;
constexpr double kLink_m = 0.25;         ///< thigh and shin length (robot.xml)
constexpr double kLinkMass_kg = 0.1;     ///< each, centre of mass at mid-length

/// Hip relative to the foot, r = (x, z), and its Jacobian dr/dq for q = (hip, knee); robot.xml's
/// header gives the foot relative to the hip, r is its negative.
struct LegKinematics {
  Eigen::Vector2d r;
  Eigen::Matrix2d jacobian;
};

LegKinematics legKinematics(double q_hip, double q_knee) {
  const double s1 = std::sin(q_hip), c1 = std::cos(q_hip);
  const double s12 = std::sin(q_hip + q_knee), c12 = std::cos(q_hip + q_knee);
  LegKinematics k;
  k.r << kLink_m * (s1 + s12), kLink_m * (c1 + c12);
  k.jacobian << kLink_m * (c1 + c12), kLink_m * c12,
                -kLink_m * (s1 + s12), -kLink_m * s12;
  return k;
}

/// Torques that hold the leg links against gravity with the hip fixed: dU_legs/dq with
/// U_legs = m g (z_thigh + z_shin), z_thigh = -L/2 cos q1, z_shin = -(L cos q1 + L/2 cos(q1 + q2)).
Eigen::Vector2d legGravityTorques(double q_hip, double q_knee) {
  const double mg = kLinkMass_kg * kGravity_m_s2;
  const double s1 = std::sin(q_hip), s12 = std::sin(q_hip + q_knee);
  return Eigen::Vector2d(mg * (0.5 * kLink_m * s1 + kLink_m * s1 + 0.5 * kLink_m * s12), mg * 0.5 * kLink_m * s12);
}

struct KneeBends {
  double h0_m = 0.44;           ///< standing hip height above the foot centre
  double amplitude_m = 0.08;    ///< depth of a bend (A)
  double frequency_hz = 0.5;
  double bends_until_s = 4.0;   ///< then hold h0
  double setPoint(double t_s) const {
    if (t_s >= bends_until_s) return h0_m;
    return h0_m - 0.5 * amplitude_m * (1.0 - std::cos(2.0 * kPi * frequency_hz * t_s));
  }
};

/// The user's own controller: nothing vmc-specific but the interface.
class OneLegVirtualModel : public vmc::Controller {
 public:
  OneLegVirtualModel(double mass_kg, KneeBends bends) : mass_kg_(mass_kg), bends_(bends) {}

  double stiffness_z_n_per_m = 1000.0, damping_z_n_s_per_m = 100.0;
  double stiffness_x_n_per_m = 500.0, damping_x_n_s_per_m = 70.0;

  std::vector<std::string> actuatedJoints() const override { return {"hip", "knee"}; }
  std::vector<std::string> diagnosticNames() const override { return {"F_x_n", "F_z_n", "h_set_m"}; }

  vmc::Command evaluate(const vmc::Sensors& s) const override {
    const double q1 = s.joint_angles_rad(0), q2 = s.joint_angles_rad(1);
    const LegKinematics k = legKinematics(q1, q2);
    const Eigen::Vector2d rate = k.jacobian * s.joint_rates_rad_s;  // hip velocity (x, z) over the planted foot
    const double h_set = bends_.setPoint(s.t_s);
    const Eigen::Vector2d stretch(k.r(0), k.r(1) - h_set);  // (x: hip over the foot, z: height)
    const Eigen::Vector2d spring(-stiffness_x_n_per_m * stretch(0), -stiffness_z_n_per_m * stretch(1));
    const Eigen::Vector2d damper(-damping_x_n_s_per_m * rate(0), -damping_z_n_s_per_m * rate(1));
    const Eigen::Vector2d force = spring + damper + Eigen::Vector2d(0.0, mass_kg_ * kGravity_m_s2);

    vmc::Command c;
    c.torque_n_m = k.jacobian.transpose() * force + legGravityTorques(q1, q2);  // eq 2.7 + link gravity
    c.diagnostics = {force(0), force(1), h_set};
    c.virtual_energy_j = 0.5 * (stiffness_x_n_per_m * stretch(0) * stretch(0) + stiffness_z_n_per_m * stretch(1) * stretch(1));
    c.virtual_dissipation_w = damping_x_n_s_per_m * rate(0) * rate(0) + damping_z_n_s_per_m * rate(1) * rate(1);
    return c;
  }

 private:
  double mass_kg_;
  KneeBends bends_;
};

/// Joint angles (hip, knee) that put the foot under the hip at height h: knee bent forward.
Eigen::Vector2d standingPose(double h_m) {
  const double half = std::acos(h_m / (2.0 * kLink_m));
  return Eigen::Vector2d(-half, 2.0 * half);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string robot = argc > 1 ? argv[1] : ONE_LEG_ROBOT_XML;
    std::printf("vmc %s, robot %s\n", vmc::kVersion, robot.c_str());

    vmc::RobotSetup setup;
    setup.model = vmc::RobotModel::load(robot);
    const double mass_kg = setup.model->totalMass();
    setup.actuators = {vmc::JointActuatorSpec{}, vmc::JointActuatorSpec{}};  // ideal torque sources
    for (auto& a : setup.actuators) a.torque_limit_n_m = 40.0;
    setup.contact_sites = {"foot"};
    setup.contact.reference_mass_kg = mass_kg;

    const KneeBends bends;
    OneLegVirtualModel controller(mass_kg, bends);
    vmc::RobotSystem system(setup, controller);

    // Start at rest on the set point, the foot pressed in by the static penetration m g / k.
    const Eigen::Vector2d q = standingPose(bends.h0_m);
    const double foot_radius_m = 0.01, sink_m = mass_kg * kGravity_m_s2 / setup.contact.stiffness_n_per_m;
    const Eigen::Vector4d qpos0(0.0, bends.h0_m + foot_radius_m - sink_m, q(0), q(1));

    vmc::SimulationOptions options;
    options.t_end_s = bends.bends_until_s + 1.5;
    options.trace_period_s = 0.005;
    options.trace_points = {"torso", "foot"};
    const vmc::SimulationResult run = vmc::simulate(system, qpos0, Eigen::Vector4d::Zero(), options);
    if (!run.complete) {
      std::printf("FAIL: the simulation ended early: %s\n", run.failure.c_str());
      return 1;
    }

    // Measured by MuJoCo's kinematics (torso and foot positions), not the controller's closed form.
    const vmc::TraceTable& t = run.trace;
    const auto time = t.values("t_s"), torso_x = t.values("torso_x_m"), torso_z = t.values("torso_z_m");
    const auto foot_x = t.values("foot_x_m"), foot_z = t.values("foot_z_m"), h_set = t.values("h_set_m");
    const auto ground_n = t.values("foot_fz_n");
    double bend_error_m = 0.0, min_ground_n = ground_n.front();
    for (size_t i = 0; i < time.size(); ++i) {
      min_ground_n = std::min(min_ground_n, ground_n[i]);
      if (time[i] >= 2.0 && time[i] < bends.bends_until_s)  // the start's transient has decayed
        bend_error_m = std::max(bend_error_m, std::abs(h_set[i] - (torso_z[i] - foot_z[i])));
    }
    const size_t last = time.size() - 1;
    const double final_height_error_m = torso_z[last] - foot_z[last] - bends.h0_m;
    const double final_offset_m = torso_x[last] - foot_x[last];
    const double weight_n = mass_kg * kGravity_m_s2;

    const std::complex<double> s(0.0, 2.0 * kPi * bends.frequency_hz);
    const double m = mass_kg, b = controller.damping_z_n_s_per_m, k = controller.stiffness_z_n_per_m;
    const double predicted_error_m = 0.5 * bends.amplitude_m * std::abs((m * s * s + b * s) / (m * s * s + b * s + k));

    std::printf("robot mass %.3f kg, %zu trace rows, %ld integrator steps (%s), %.2f s wall\n", mass_kg, time.size(),
                run.stats.steps, run.integrator.c_str(), run.wall_s);
    std::printf("knee bends: peak height error %.2f mm, virtual model predicts %.2f mm\n", 1e3 * bend_error_m,
                1e3 * predicted_error_m);
    std::printf("at rest: height error %.4f mm, hip over foot %.4f mm, ground force %.3f N for weight %.3f N\n",
                1e3 * final_height_error_m, 1e3 * final_offset_m, ground_n[last], weight_n);
    std::printf("smallest ground force %.2f N (the foot never left the ground if > 0)\n", min_ground_n);

    const bool pass = std::abs(bend_error_m - predicted_error_m) < 0.05 * predicted_error_m &&
                      std::abs(final_height_error_m) < 1e-4 && std::abs(final_offset_m) < 1e-4 &&
                      std::abs(ground_n[last] - weight_n) < 1e-3 * weight_n && min_ground_n > 0.0;
    std::printf("%s\n", pass ? "PASS" : "FAIL");
    return pass ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "one_leg_knee_bends: %s\n", e.what());
    return 2;
  }
}
