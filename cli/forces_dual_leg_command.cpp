#include "cli/forces_dual_leg_command.hpp"

#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/vector_option.hpp"
#include "io/checked_write.hpp"
#include "models/mechanisms/planar_legs.hpp"
#include "models/parameter_error.hpp"

namespace vmc::cli {

DualLegCommand::DualLegCommand(CLI::App& forces) {
  app_ = forces.add_subcommand(
      "dual-leg",
      "Split a body wrench (f_x, f_z, f_theta) between two planar legs with limp ankles and equal hip "
      "torques (thesis eqs 3.8-3.17); prints each leg's virtual force and the knee and hip torques.");
  app_->add_option("--L1", tibia_, "tibia length L1 (m)")->capture_default_str();
  app_->add_option("--L2", femur_, "femur length L2 (m)")->capture_default_str();
  addVectorOption(*app_, "--joints", joints_, "la,lk,lh,ra,rk,rh: ankle, knee, hip angles of the left and right leg (rad)")
      ->required();
  addVectorOption(*app_, "--wrench", wrench_, "fx,fz,ftheta: body force (N) and moment (N m), in {O}")->required();
  app_->add_flag("--json", json_, "print one JSON object");
}

int DualLegCommand::run() {
  requireInRange("L1", tibia_, kLinkLengthRange);
  requireInRange("L2", femur_, kLinkLengthRange);
  const Eigen::Matrix<double, 6, 1> q = requireCount("joints", joints_, 6, kJointAngleRange);
  const Eigen::Vector3d wrench = requireCount("wrench", wrench_, 3, kForceRange);
  DualLegResult r;
  try {
    r = dualLegForces({tibia_, femur_}, q, wrench);
  } catch (const SingularConfiguration& e) {
    throw ParameterError("joints", e.what());
  }
  const auto list = [](const auto& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  if (json_) {
    nlohmann::json j = {{"leg_forces", list(r.leg_forces)},
                        {"torques", list(r.torques)},
                        {"singular", !r.singularity.empty()},
                        {"singularity", r.singularity},
                        {"units", "forces N, moments and torques N m"}};
    writeStdout(j.dump() + "\n");
    return 0;
  }
  std::ostringstream text;
  text << std::setprecision(6) << "Dual leg (thesis 3.8-3.17), L1 = " << tibia_ << " m, L2 = " << femur_ << " m\n"
            << "  left  leg force  f_x = " << r.leg_forces(0) << " N, f_z = " << r.leg_forces(1)
            << " N, f_theta = " << r.leg_forces(2) << " N m\n"
            << "  right leg force  f_x = " << r.leg_forces(3) << " N, f_z = " << r.leg_forces(4)
            << " N, f_theta = " << r.leg_forces(5) << " N m\n"
            << "  torques  left knee " << r.torques(0) << ", left hip " << r.torques(1) << ", right knee "
            << r.torques(2) << ", right hip " << r.torques(3) << " N m (ankles limp: 0)\n";
  if (!r.singularity.empty()) text << "  SINGULAR: " << r.singularity << "\n";
  writeStdout(text.str());
  return 0;
}

}  // namespace vmc::cli
