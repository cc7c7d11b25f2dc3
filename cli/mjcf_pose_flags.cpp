#include "cli/mjcf_pose_flags.hpp"

#include <stdexcept>

#include "cli/vector_option.hpp"
#include "models/parameter_error.hpp"

namespace vmc::cli {

namespace {

const char* const kFlags[] = {"--pose", "--keyframe", "--joints", "--frame", "--direction", "--pin", "--step"};

Eigen::Vector3d parseDirection(const std::string& token) {
  if (token == "x") return Eigen::Vector3d::UnitX();
  if (token == "y") return Eigen::Vector3d::UnitY();
  if (token == "z") return Eigen::Vector3d::UnitZ();
  throw ParameterError("--direction", "'" + token + "' is not x, y or z (world axes, e.g. --direction x,z)");
}

}  // namespace

void MjcfPoseFlags::add(CLI::App& app) {
  addVectorOption(app, "--pose", pose, "qpos at which to linearise, nq comma-separated numbers (default: the model's qpos0)");
  app.add_option("--keyframe", keyframe, "take the pose from this MJCF keyframe instead of --pose");
  app.add_option("--joints", joints, "hinge/slide joints kept as coordinates, comma-separated (default: all; the others are locked)")
      ->delimiter(',');
  app.add_option("--frame", frame, "site or body whose origin the task coordinates follow (default: joint space)");
  app.add_option("--direction", directions, "world directions of the task coordinates with --frame: x, y, z, comma-separated")
      ->delimiter(',');
  app.add_option("--pin", pins, "sites held still (feet on a rigid ground), comma-separated; needs --frame")->delimiter(',');
  app.add_option("--step", step, "central-difference step of the gravity stiffness (rad or m)")->capture_default_str();
}

bool MjcfPoseFlags::anyGiven(const CLI::App& app) const {
  for (const char* flag : kFlags)
    if (app.count(flag)) return true;
  return false;
}

MjcfLinearizationRequest MjcfPoseFlags::request(const mjModel* m) const {
  MjcfLinearizationRequest r;
  if (!keyframe.empty()) {
    if (!pose.empty()) throw ParameterError("--keyframe", "and --pose are exclusive: give one");
    const int key = mj_name2id(m, mjOBJ_KEY, keyframe.c_str());
    if (key < 0) throw ParameterError("--keyframe", "'" + keyframe + "' is not a keyframe of the model");
    r.qpos = Eigen::Map<const Eigen::VectorXd>(m->key_qpos + key * m->nq, m->nq);
  } else if (!pose.empty()) {
    r.qpos = requireCount("--pose", pose, m->nq, {-1e3, 1e3, false, false, false, "rad or m"});
  } else {
    r.qpos = Eigen::Map<const Eigen::VectorXd>(m->qpos0, m->nq);
  }
  r.joints = joints;
  r.frame = frame;
  r.pinned_sites = pins;
  r.step = step;
  for (const std::string& d : directions) r.directions.push_back(parseDirection(d));
  return r;
}

std::shared_ptr<const RobotModel> loadMjcfModel(const std::string& field, const std::string& path) {
  if (path.empty()) throw ParameterError(field, "needs an MJCF file");
  try {
    return RobotModel::load(path);
  } catch (const std::runtime_error& e) {
    throw ParameterError(field + " '" + path + "'", std::string("does not load: ") + e.what());
  }
}

}  // namespace vmc::cli
