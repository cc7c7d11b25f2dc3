#include "cli/saturation_command.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/vector_option.hpp"
#include "io/checked_write.hpp"
#include "models/mechanisms/planar_legs.hpp"
#include "plots/plot_writer.hpp"
#include "reports/json_numbers.hpp"
#include "virtual_models/saturation.hpp"

namespace vmc::cli {

SaturationSingleLegCommand::SaturationSingleLegCommand(CLI::App& saturation) {
  app_ = saturation.add_subcommand(
      "single-leg",
      "Largest virtual force (f_z, f_theta) a limp-ankle leg can apply along a direction with knee and hip "
      "torque limits (thesis 6.1, map of eq 3.7). Defaults: Spring Turkey, 18 N m knees, 12 N m hips.");
  app_->add_option("--L1", tibia_, "tibia length L1 (m)")->capture_default_str();
  app_->add_option("--L2", femur_, "femur length L2 (m)")->capture_default_str();
  addVectorOption(*app_, "--joints", joints_, "a,k,h: ankle, knee, hip angles (rad); default: knee 0.6 rad, hip above the foot");
  addVectorOption(*app_, "--tau-max", tau_max_, "knee,hip torque limits (N m), default 18,12");
  addVectorOption(*app_, "--direction", direction_, "fz,ftheta: the direction of the force (N, N m), default 1,0 (vertical)");
  app_->add_flag("--json", json_, "print one JSON object");
  app_->add_option("--out", out_dir_, "also sweep the knee angle (hip above the foot) and plot the largest vertical force");
}

namespace {
void writeKneeSweep(const OutputDirectory& out, const PlanarLegGeometry& g, const LegTorqueLimits& limits) {
  std::vector<Row> rows;
  for (int i = 1; i < 400; ++i) {
    const double knee = M_PI * i / 400.0;
    const Eigen::Vector3d q(ankleForHipAboveFoot(g, knee), knee, 0.0);
    const double fz = singleLegLargestForce(g, q, limits, Eigen::Vector2d(1.0, 0.0));
    rows.push_back({knee, fz});
  }
  writeCsv(out, "vertical_force_limit.csv", {"knee_rad", "largest_fz_N"}, rows);
  renderFigures(out, {{"vertical_force_limit",
                       {{"Largest vertical body force, limp ankle, hip above the foot (knee " +
                             std::to_string(limits.knee_n_m).substr(0, 4) + " N m, hip " +
                             std::to_string(limits.hip_n_m).substr(0, 4) + " N m)",
                         "knee angle (rad)", "largest f_z (N)", false, true,
                         {{"vertical_force_limit.csv", 1, 2, "f_z max", "lines lw 2", "", 0}},
                         "set yrange [*:1e4]"}}}});
}
}  // namespace

int SaturationSingleLegCommand::run() {
  requireInRange("L1", tibia_, kLinkLengthRange);
  requireInRange("L2", femur_, kLinkLengthRange);
  const PlanarLegGeometry g{tibia_, femur_};
  const Eigen::Vector2d limits = requireCount("tau-max", tau_max_, 2, {0.0, kForceRange.hi, false, false, false, "N m"});
  const Eigen::Vector2d direction = requireCount("direction", direction_, 2, kForceRange);
  // stableNorm: (1e-200, 0) is a direction, though its squared norm underflows to zero.
  if (direction.stableNorm() == 0.0) throw ParameterError("direction", "must not be the zero vector");
  const Eigen::Vector2d unit = direction / direction.stableNorm();
  const Eigen::Vector3d q = joints_.empty() ? Eigen::Vector3d(ankleForHipAboveFoot(g, 0.6), 0.6, 0.0)
                                            : Eigen::Vector3d(requireCount("joints", joints_, 3, kJointAngleRange));
  LimpAnkleMap map;
  try {
    map = limpAnkleMap(g, q);
  } catch (const SingularConfiguration& e) {
    throw ParameterError("joints", e.what());
  }
  std::optional<OutputDirectory> out = openOutput(out_dir_);
  const LegTorqueLimits tau{limits(0), limits(1)};
  const double alpha = largestForceAlong(map.torque_map, limits, unit);
  nlohmann::json vertices = nlohmann::json::array();
  if (!map.conditioning.singular)
    for (const Eigen::VectorXd& v : forcePolytopeVertices(map.torque_map, limits)) vertices.push_back({v(0), v(1)});
  const Eigen::Vector2d force = unit * alpha;
  nlohmann::json j = {{"mechanism", "single-leg"},
                      {"joints", {q(0), q(1), q(2)}},
                      {"direction", {unit(0), unit(1)}},
                      {"largest_force", jsonNumber(alpha)},
                      {"force_at_limit", {jsonNumber(force(0)), jsonNumber(force(1))}},
                      {"torque_map", {{map.torque_map(0, 0), map.torque_map(0, 1)}, {map.torque_map(1, 0), map.torque_map(1, 1)}}},
                      {"vertices", vertices},
                      {"singular", !map.singularity.empty()},
                      {"singularity", map.singularity},
                      {"units", "largest_force along the unit direction (f_z N, f_theta N m); null = unbounded"}};
  std::ostringstream text;
  if (json_) text << j.dump() << "\n";
  else {
    text << std::setprecision(6) << "Single leg, limp ankle (thesis 3.7, 6.1): knee limit " << tau.knee_n_m
              << " N m, hip limit " << tau.hip_n_m << " N m\n  joints (a, k, h) = (" << q(0) << ", " << q(1) << ", "
              << q(2) << ") rad\n  largest force along (f_z, f_theta) = (" << unit(0) << ", "
              << unit(1) << "): " << alpha << "\n";
    if (!map.singularity.empty()) text << "  SINGULAR: " << map.singularity << "\n";
  }
  writeStdout(text.str());
  if (out) {
    out->writeFile("saturation.json", j.dump(2) + "\n");
    writeKneeSweep(*out, g, tau);
    out->commit();
    std::cerr << "vmc saturation: wrote results and plots to " << out->target().string() << "\n";
  }
  return 0;
}

}  // namespace vmc::cli
