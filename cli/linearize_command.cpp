#include "cli/linearize_command.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/mjcf_pose_flags.hpp"
#include "cli/vector_option.hpp"
#include "config/problem_config.hpp"
#include "io/checked_write.hpp"
#include "io/output_path.hpp"
#include "io/toml_writer.hpp"
#include "models/parameter_error.hpp"
#include "simulation/linearization/mjcf_linearization.hpp"

namespace fs = std::filesystem;

namespace vmc::cli {

namespace {

/// The first line of every file `vmc linearize --out` writes: only such a file is replaced.
const std::string kMarker = "# vmc linearize:";

/// A diagonal matrix from one value (every coordinate) or one per coordinate.
Eigen::MatrixXd diagonalOption(const std::string& field, const std::vector<double>& values, int n, const std::string& unit) {
  if (values.empty()) return Eigen::MatrixXd::Zero(n, n);
  if (values.size() != 1 && static_cast<int>(values.size()) != n)
    throw ParameterError(field, "needs 1 value or " + std::to_string(n) + " (one per coordinate), got " + std::to_string(values.size()));
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const double v = values.size() == 1 ? values[0] : values[i];
    requireInRange(field, v, {0.0, 1e12, false, false, false, unit});
    m(i, i) = v;
  }
  return m;
}

std::string unitsOf(const MjcfLinearization& lin) {
  bool any_rotary = false, any_linear = false;
  for (bool r : lin.rotary) (r ? any_rotary : any_linear) = true;
  if (any_rotary && !any_linear) return "kg m^2, N m s/rad, N m/rad";
  if (any_linear && !any_rotary) return "kg, N s/m, N/m";
  return "mixed: kg m^2 and N m/rad on rotary rows, kg and N/m on linear rows";
}

nlohmann::json matrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

LinearizeCommand::LinearizeCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "linearize",
      "Linearise an MJCF robot at a pose with MuJoCo: joint-space mass matrix (mj_fullM), gravity stiffness "
      "(central differences of the bias forces, symmetrised, asymmetry reported), joint damping and springs from "
      "the MJCF; optionally along a frame's world directions (task-space inertia (J H^-1 J^T)^-1, with pinned "
      "sites as constraints). Prints a TOML problem with a [mimo] table that `vmc analyze --config` reads.");
  app_->add_option("model", model_, "the MJCF file (or the stem of one in models/robots, e.g. spring_turkey)")->required();
  pose_flags_.add(*app_);
  addVectorOption(*app_, "--kv", kv_, "virtual stiffness written as vm_stiffness: one value or one per coordinate (default 0)");
  addVectorOption(*app_, "--bv", bv_, "virtual damping written as vm_damping: one value or one per coordinate (default 0)");
  app_->add_option("--out", out_, "write the TOML problem to this file instead of stdout (only a file vmc linearize wrote is replaced)");
  app_->add_flag("--json", json_, "print one JSON object (matrices, coordinates, units, asymmetry) instead of the TOML");
}

int LinearizeCommand::run() {
  std::optional<OutputPath> target;
  if (app_->count("--out")) {
    target = resolveOutputPath(out_, "--out");
    if (fs::is_directory(target->absolute)) throw ParameterError("--out '" + out_ + "'", "is a folder; give a file name such as robot.toml");
    if (fs::exists(target->absolute)) {
      std::ifstream f(target->absolute);
      std::string first;
      std::getline(f, first);
      if (first.rfind(kMarker, 0) != 0)
        throw ParameterError("--out '" + out_ + "'", "exists and was not written by vmc linearize; it is left as it is");
    }
  }
  const std::shared_ptr<const RobotModel> model = loadMjcfModel("ROBOT.xml", model_);
  const MjcfLinearizationRequest request = pose_flags_.request(model->mj());
  const MjcfLinearization lin = linearizeMjcf(model, request);
  const int n = static_cast<int>(lin.coordinates.size());
  const std::string unit_k = lin.rotary[0] ? "N m/rad" : "N/m", unit_b = lin.rotary[0] ? "N m s/rad" : "N s/m";
  const Eigen::MatrixXd kv = diagonalOption("--kv", kv_, n, unit_k), bv = diagonalOption("--bv", bv_, n, unit_b);
  const double relative_asymmetry = lin.gravity_stiffness_norm > 0.0 ? lin.stiffness_asymmetry / lin.gravity_stiffness_norm : 0.0;

  if (json_) {
    nlohmann::json j;
    j["model"] = model_;
    j["coordinates"] = lin.coordinates;
    j["rotary"] = lin.rotary;
    j["units"] = unitsOf(lin);
    j["qpos"] = std::vector<double>(request.qpos.data(), request.qpos.data() + request.qpos.size());
    j["robot_mass"] = matrixJson(lin.mass);
    j["robot_damping"] = matrixJson(lin.damping);
    j["robot_stiffness"] = matrixJson(lin.stiffness);
    j["stiffness_asymmetry"] = lin.stiffness_asymmetry;
    j["stiffness_asymmetry_relative"] = relative_asymmetry;
    if (lin.task_space()) j["task_to_joint"] = matrixJson(lin.task_to_joint);
    writeStdout(j.dump() + "\n");
    if (!target) return 0;
  }
  std::ostringstream toml;
  toml << kMarker << " " << command_line_ << "\n";
  toml << "# The chapter-7 robot R(s) = (M s^2 + D s + K)^-1 of " << model_ << " linearised with MuJoCo at\n# qpos = [";
  for (int i = 0; i < request.qpos.size(); ++i) toml << (i ? ", " : "") << tomlFloat(request.qpos(i));
  toml << "]\n# coordinates: ";
  for (int i = 0; i < n; ++i) toml << (i ? ", " : "") << lin.coordinates[i] << (lin.rotary[i] ? " (rad)" : " (m)");
  toml << "\n# units: " << unitsOf(lin) << "\n";
  toml << "# gravity stiffness asymmetry before symmetrising: " << tomlFloat(lin.stiffness_asymmetry) << " (relative "
       << tomlFloat(relative_asymmetry) << ")\n";
  toml << "# The actuator keys (actuator, ks, wn, zn, ...) are vmc analyze's; add them here or give them as flags.\n";
  toml << "# Run: vmc analyze --config FILE\n\n[mimo]\n";
  toml << "robot_mass      = " << tomlMatrix(lin.mass) << "\n";
  toml << "robot_damping   = " << tomlMatrix(lin.damping) << "\n";
  toml << "robot_stiffness = " << tomlMatrix(lin.stiffness) << "\n";
  toml << "vm_stiffness    = " << tomlMatrix(kv) << "\n";
  toml << "vm_damping      = " << tomlMatrix(bv) << "\n";
  if (!target) {
    writeStdout(toml.str());
    return 0;
  }
  createParentFolders(*target);
  AtomicFile file(target->absolute);
  file.write(toml.str());
  file.commit();
  std::cerr << "vmc linearize: wrote " << out_ << "\n";
  return 0;
}

}  // namespace vmc::cli
