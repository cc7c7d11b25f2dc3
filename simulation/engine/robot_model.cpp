#include "simulation/engine/robot_model.hpp"

#include <array>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

namespace vmc {

std::string modelsDirectory() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("VMC_MODELS_DIR"); env && *env) return env;
  // An installed program (<prefix>/bin/vmc) reads the robots installed beside it, whatever prefix
  // `cmake --install --prefix` chose; a program in the build tree has none there and reads the
  // source tree's; the configured prefix is the last resort (a program installed elsewhere).
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path beside = (executable.parent_path() / VMC_MODELS_DIR_FROM_BINDIR).lexically_normal();
    if (fs::is_directory(beside, error)) return beside.string();
  }
  if (fs::is_directory(VMC_DEFAULT_MODELS_DIR, error)) return VMC_DEFAULT_MODELS_DIR;
  return VMC_INSTALLED_MODELS_DIR;
}

namespace {
std::string resolveModelPath(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  if (fs::exists(name_or_path)) return name_or_path;
  const fs::path candidate = fs::path(modelsDirectory()) / (name_or_path + ".xml");
  if (fs::exists(candidate)) return candidate.string();
  throw std::runtime_error("model '" + name_or_path + "': no such file, and no " + candidate.string());
}

std::vector<std::string> names(const mjModel* m, int type, int count, int first) {
  std::vector<std::string> out;
  for (int i = first; i < count; ++i) {
    const char* n = mj_id2name(m, type, i);
    out.push_back(n ? n : "");
  }
  return out;
}
}  // namespace

std::shared_ptr<const RobotModel> RobotModel::load(const std::string& name_or_path, bool mujoco_contacts) {
  const std::string path = resolveModelPath(name_or_path);
  std::array<char, 1000> error{};
  // MuJoCo's XML compiler keeps global state: sweeps load models from several threads at once.
  static std::mutex compiler;
  const std::lock_guard<std::mutex> lock(compiler);
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  if (!m) throw std::runtime_error("model " + path + ": " + error.data());
  // Our own ground contact replaces MuJoCo's solver; with contacts off and no other constraints,
  // qacc = M^-1 (qfrc_applied - qfrc_bias) to round-off.
  if (!mujoco_contacts) m->opt.disableflags |= mjDSBL_CONTACT;
  // mjENBL_ENERGY stays off: the energy audit computes its own terms, and MuJoCo's would cost
  // time in every right-hand-side evaluation.
  return std::shared_ptr<const RobotModel>(new RobotModel(m, path));
}

std::shared_ptr<const RobotModel> RobotModel::shared(const std::string& name_or_path, bool mujoco_contacts) {
  namespace fs = std::filesystem;
  const fs::path path = fs::weakly_canonical(resolveModelPath(name_or_path));
  std::error_code ec;
  const auto modified = fs::last_write_time(path, ec);
  const std::string key = path.string() + (mujoco_contacts ? "|contacts" : "|") +
                          std::to_string(modified.time_since_epoch().count());
  static std::mutex cache_mutex;
  static std::map<std::string, std::shared_ptr<const RobotModel>> cache;
  const std::lock_guard<std::mutex> lock(cache_mutex);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, load(path.string(), mujoco_contacts)).first;
  return it->second;
}

std::shared_ptr<const RobotModel> RobotModel::withNativeStepping(double timestep_s) const {
  mjModel* m = mj_copyModel(nullptr, m_);
  if (!m) throw std::runtime_error("MuJoCo could not copy the model " + path_);
  m->opt.timestep = timestep_s;
  m->opt.integrator = mjINT_EULER;
  return std::shared_ptr<const RobotModel>(new RobotModel(m, path_));
}

RobotModel::RobotModel(mjModel* m, std::string path) : m_(m), path_(std::move(path)) {
  bool limits = false;
  for (int j = 0; j < m->njnt; ++j) limits = limits || m->jnt_limited[j];
  for (int v = 0; v < m->nv; ++v) limits = limits || m->dof_frictionloss[v] > 0.0;
  unconstrained_ = (m->opt.disableflags & (mjDSBL_CONTACT | mjDSBL_CONSTRAINT)) && m->neq == 0 && m->ntendon == 0 &&
                   m->nu == 0 && !limits;
}

RobotModel::~RobotModel() { mj_deleteModel(m_); }

double RobotModel::totalMass() const {
  double mass = 0.0;
  for (int b = 1; b < m_->nbody; ++b) mass += m_->body_mass[b];
  return mass;
}

int RobotModel::jointId(const std::string& joint) const {
  const int id = mj_name2id(m_, mjOBJ_JOINT, joint.c_str());
  if (id < 0) throw std::runtime_error("model " + path_ + " has no joint '" + joint + "'");
  return id;
}
int RobotModel::siteId(const std::string& site) const {
  const int id = mj_name2id(m_, mjOBJ_SITE, site.c_str());
  if (id < 0) throw std::runtime_error("model " + path_ + " has no site '" + site + "'");
  return id;
}
int RobotModel::bodyId(const std::string& body) const {
  const int id = mj_name2id(m_, mjOBJ_BODY, body.c_str());
  if (id < 0) throw std::runtime_error("model " + path_ + " has no body '" + body + "'");
  return id;
}
std::vector<std::string> RobotModel::jointNames() const { return names(m_, mjOBJ_JOINT, m_->njnt, 0); }
std::vector<std::string> RobotModel::bodyNames() const { return names(m_, mjOBJ_BODY, m_->nbody, 1); }
std::vector<std::string> RobotModel::siteNames() const { return names(m_, mjOBJ_SITE, m_->nsite, 0); }

std::vector<ContactPointSpec> RobotModel::contactPoints(const std::vector<std::string>& sites) const {
  std::vector<ContactPointSpec> out;
  for (const auto& s : sites) {
    const int id = siteId(s);
    out.push_back({s, id, m_->site_size[3 * id]});
  }
  return out;
}

RobotData::RobotData(std::shared_ptr<const RobotModel> model)
    : model_(std::move(model)), d_(mj_makeData(model_->mj())), smooth_force_(model_->nv()) {
  if (!d_) throw std::runtime_error("MuJoCo could not allocate data for " + model_->path());
}
RobotData::~RobotData() { mj_deleteData(d_); }

void RobotData::setState(Eigen::Ref<const Eigen::VectorXd> qpos, Eigen::Ref<const Eigen::VectorXd> qvel, bool dynamics) {
  const mjModel* m = model_->mj();
  Eigen::Map<Eigen::VectorXd>(d_->qpos, m->nq) = qpos;
  Eigen::Map<Eigen::VectorXd>(d_->qvel, m->nv) = qvel;
  if (model_->unconstrained()) {
    // The stages mj_fwdPosition / mj_fwdVelocity run that matter without constraints; the rest
    // (lights, tendons, transmission, collision, constraint rows) would only cost time.
    mj_kinematics(m, d_);
    mj_comPos(m, d_);
    if (!dynamics) return;
    mj_crb(m, d_);
    mj_factorM(m, d_);
    mj_comVel(m, d_);
    mj_passive(m, d_);
    mj_rne(m, d_, 0, d_->qfrc_bias);
    return;
  }
  mj_fwdPosition(m, d_);  // kinematics, com, crb + factorM
  mj_fwdVelocity(m, d_);  // bias forces (rne with zero acceleration)
}

Eigen::VectorXd RobotData::accelerations(const Eigen::VectorXd& generalized_force) {
  computeAccelerations(generalized_force);
  return Eigen::Map<const Eigen::VectorXd>(d_->qacc, model_->nv());
}

void RobotData::computeAccelerations(Eigen::Ref<const Eigen::VectorXd> generalized_force) {
  const mjModel* m = model_->mj();
  if (model_->unconstrained()) {
    // mj_fwdAcceleration + mj_fwdConstraint with nothing to constrain: qacc = M^-1 qfrc_smooth.
    const int nv = m->nv;
    smooth_force_ = generalized_force + Eigen::Map<const Eigen::VectorXd>(d_->qfrc_passive, nv) -
                    Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, nv);
    mj_solveM(m, d_, d_->qacc, smooth_force_.data(), 1);
    return;
  }
  Eigen::Map<Eigen::VectorXd>(d_->qfrc_applied, m->nv) = generalized_force;
  mju_zero(d_->xfrc_applied, 6 * m->nbody);  // never cleared by MuJoCo
  mju_zero(d_->ctrl, m->nu);
  mj_fwdActuation(m, d_);
  mj_fwdAcceleration(m, d_);
  mj_fwdConstraint(m, d_);  // no active constraints: qacc = qacc_smooth
}

Eigen::MatrixXd RobotData::massMatrix() const {
  const mjModel* m = model_->mj();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> h(m->nv, m->nv);
  mj_fullM(m, h.data(), d_->qM);  // MuJoCo 2.2 signature
  return h;
}

Eigen::VectorXd RobotData::biasForces() const {
  return Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, model_->nv());
}

Eigen::Vector3d RobotData::sitePosition(int site) const { return Eigen::Map<const Eigen::Vector3d>(d_->site_xpos + 3 * site); }
Eigen::Vector3d RobotData::bodyPosition(int body) const { return Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * body); }

Eigen::MatrixXd RobotData::siteJacobian(int site) const {
  const mjModel* m = model_->mj();
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jac(3, m->nv);
  mj_jacSite(m, d_, jac.data(), nullptr, site);
  return jac;
}

double RobotData::kineticEnergy() const {
  const mjModel* m = model_->mj();
  Eigen::VectorXd hv(m->nv);
  mj_mulM(m, d_, hv.data(), d_->qvel);
  return 0.5 * Eigen::Map<const Eigen::VectorXd>(d_->qvel, m->nv).dot(hv);
}

double RobotData::gravityPotential() const {
  const mjModel* m = model_->mj();
  double u = 0.0;
  for (int b = 1; b < m->nbody; ++b)
    u -= m->body_mass[b] * mju_dot3(m->opt.gravity, d_->xipos + 3 * b);
  return u;
}

}  // namespace vmc
