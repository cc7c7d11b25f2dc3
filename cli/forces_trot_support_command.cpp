#include "cli/forces_trot_support_command.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/vector_option.hpp"
#include "io/checked_write.hpp"
#include "models/parameter_error.hpp"

namespace vmc::cli {

namespace {

void requireCount(const std::string& field, const std::vector<double>& v, std::size_t n, const std::string& what) {
  if (v.size() != n)
    throw ParameterError(field, "expected " + std::to_string(n) + " comma-separated values (" + what + "), got " +
                                    std::to_string(v.size()));
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%12.5g", v + 0.0);  // + 0.0: print -0 as 0
  return buf;
}

nlohmann::json array6(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return nlohmann::json::array({a(0), a(1), a(2), b(0), b(1), b(2)});
}

}  // namespace

TrotSupportCommand::TrotSupportCommand(CLI::App& forces) {
  app_ = forces.add_subcommand(
      "trot-support",
      "Support phase of a trotting quadruped (Zhang et al. 2016, eqs 1-21): for the diagonal support legs "
      "front,hind and a virtual torso wrench, the ground forces on both feet (eq 18, with f_F,y = f_H,y) and "
      "the joint torques (eq 19). Body frame: x forward, z up, y left, origin at the torso centre of mass. "
      "SI units, angles in rad; write negative values as --opt=-0.5 or --opt=0.1,-0.5. Default geometry: "
      "Table 1 of the paper.");
  app_->add_option("--legs", legs_, "diagonal support pair front,hind: FL,HR or FR,HL")
      ->delimiter(',')
      ->capture_default_str();
  app_->add_option("--joints", joints_,
                   "joint angles theta0,theta1,theta2 of the front leg then of the hind leg (6 values, rad)")
      ->delimiter(',')
      ->capture_default_str();
  app_->add_option("--wrench", wrench_,
                   "virtual torso wrench F_x,F_z,T_x,T_y,T_z (N, N m; net of ground forces and gravity)")
      ->delimiter(',')
      ->capture_default_str();
  app_->add_option("--pitch", pitch_, "torso pitch phi_y about y_b (rad, > 0: nose down)")->capture_default_str();
  app_->add_option("--mass", mass_, "torso mass M (kg)")->capture_default_str();
  app_->add_option("--g", g_, "gravitational acceleration (m/s^2)")->capture_default_str();
  app_->add_option("--a0", geometry_.a0, "hip link length (m)")->capture_default_str();
  app_->add_option("--a1", geometry_.a1, "thigh link length (m)")->capture_default_str();
  app_->add_option("--a2", geometry_.a2, "shank link length (m)")->capture_default_str();
  app_->add_option("--l", geometry_.l, "half the distance between front and hind roll hip joints (m)")
      ->capture_default_str();
  app_->add_option("--w", geometry_.w, "half the distance between left and right roll hip joints (m)")
      ->capture_default_str();
  app_->add_option("--h", geometry_.h, "vertical distance from the torso centre of mass to the roll hip joints (m)")
      ->capture_default_str();
  app_->add_flag("--json", json_, "print one JSON object instead of the table");
}

TrotSupportCommand::Inputs TrotSupportCommand::inputs() const {
  Inputs in;
  // Lengths from 1 mm to 100 m: a quadruped of any size, while det Q (a product of lengths, the
  // test for the feet-and-hips singularity) stays far above round-off. --w = 1e-308 made det Q
  // vanish and was reported as a singular joint configuration.
  const NumberRange offset{0.0, kLinkLengthRange.hi, false, false, false, "m"};
  requireInRange("a0", geometry_.a0, offset);
  requireInRange("a1", geometry_.a1, kLinkLengthRange);
  requireInRange("a2", geometry_.a2, kLinkLengthRange);
  requireInRange("l", geometry_.l, kLinkLengthRange);
  requireInRange("w", geometry_.w, kLinkLengthRange);
  requireInRange("h", geometry_.h, offset);
  requireInRange("mass", mass_, {0.0, 1e6, false, false, false, "kg"});
  requireInRange("g", g_, {0.0, 1e3, false, false, false, "m/s^2"});
  requireInRange("pitch", pitch_, {-M_PI, M_PI, false, false, false, "rad"});
  validate(geometry_);
  in.geometry = geometry_;
  if (legs_.size() != 2)
    throw ParameterError("legs", "expected 2 comma-separated legs front,hind (FL,HR or FR,HL), got " +
                                     std::to_string(legs_.size()));
  in.front = parseLeg(legs_[0], "legs");
  in.hind = parseLeg(legs_[1], "legs");
  requireCount("joints", joints_, 6, "theta0,theta1,theta2 of the front then the hind leg, rad");
  requireCount("wrench", wrench_, 5, "F_x,F_z,T_x,T_y,T_z in N and N m");
  in.joints_front = Eigen::Vector3d(joints_[0], joints_[1], joints_[2]);
  in.joints_hind = Eigen::Vector3d(joints_[3], joints_[4], joints_[5]);
  for (int i = 0; i < 5; ++i) in.wrench(i) = wrench_[static_cast<std::size_t>(i)];
  for (double v : wrench_) requireInRange("wrench", v, kForceRange);
  for (double v : joints_) requireInRange("joints", v, kJointAngleRange);
  in.pitch = pitch_;
  in.mass = mass_;
  in.g = g_;
  return in;
}

int TrotSupportCommand::run() {
  const Inputs in = inputs();
  TrotSupportResult r;
  try {
    r = trotSupport(in.geometry, in.front, in.hind, in.joints_front, in.joints_hind, in.wrench, in.pitch, in.mass,
                    in.g);
  } catch (const SingularConfiguration& e) {
    throw ParameterError("joints", e.what());
  }
  const std::string front = legName(in.front), hind = legName(in.hind);
  if (json_) {
    nlohmann::json j;
    j["legs"] = {front, hind};
    j["feet"] = array6(r.foot_front, r.foot_hind);
    j["det_Q"] = r.det_q;
    j["ground_forces"] = array6(r.ground_forces.head<3>(), r.ground_forces.tail<3>());
    j["torques"] = array6(r.torques.head<3>(), r.torques.tail<3>());
    j["pseudo_pitch"] = r.pseudo_pitch;
    j["height"] = r.height;
    writeStdout(j.dump() + "\n");
    return 0;
  }
  std::ostringstream o;
  o << "trot support, legs " << front << " (front) + " << hind << " (hind); body frame x forward, y left, z up\n";
  o << "rhs of eq 17: F_x - M g sin(phi_y) = " << r.rhs(0) << " N, F_z + M g cos(phi_y) = " << r.rhs(1)
    << " N, T = (" << r.rhs(2) << ", " << r.rhs(3) << ", " << r.rhs(4) << ") N m\n\n";
  o << "leg        " << "        x (m)" << "        y (m)" << "        z (m)" << "      f_x (N)" << "      f_y (N)"
    << "      f_z (N)" << " tau0 (N m)  " << " tau1 (N m)  " << " tau2 (N m)\n";
  const auto row = [&](const std::string& name, const Eigen::Vector3d& p, int k) {
    o << (name + "          ").substr(0, 10) << " " << fmt(p(0)) << " " << fmt(p(1)) << " " << fmt(p(2)) << " "
      << fmt(r.ground_forces(k)) << " " << fmt(r.ground_forces(k + 1)) << " " << fmt(r.ground_forces(k + 2)) << " "
      << fmt(r.torques(k)) << " " << fmt(r.torques(k + 1)) << " " << fmt(r.torques(k + 2)) << "\n";
  };
  row(front, r.foot_front, 0);
  row(hind, r.foot_hind, 3);
  o << "\n(f: ground reaction on the foot, eq 18; tau: joint torques, eq 19)\n";
  o << "det Q            " << fmt(r.det_q) << " m^2\n";
  o << "pseudo pitch     " << fmt(r.pseudo_pitch) << " rad (eq 20)\n";
  o << "height           " << fmt(r.height) << " m (eq 21)\n";
  writeStdout(o.str());
  return 0;
}

}  // namespace vmc::cli
