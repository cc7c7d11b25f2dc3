#include "config/problem_config.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <functional>
#include <set>

#include <toml++/toml.h>

#include "config/linear_model_config.hpp"
#include "models/linear/chapter8.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

// Accepted ranges. They are generous physically (a 1 ug to 1000 t mass, a spring of 1e-6 to
// 1e12 N/m, frequencies from 1 mrad/s to 1e6 rad/s = 160 kHz) and they keep every quantity the
// analysis forms finite and far from underflow, which the raw double range does not:
//   - the derived gains: K_p + 1 = M_m w_n^2 / k_s <= 1e6 * 1e12 / 1e-6 = 1e24 and
//     K_d = 2 zeta_n w_n M_m / k_s <= 2e3 * 1e6 * 1e6 / 1e-6 = 2e21 (with M_m = 1e308 it was inf);
//     K_v = M_r w_v^2 <= 1e9 * 1e12 = 1e21 (with M_r = 1e308 it was inf);
//   - every coefficient of the closed-loop polynomials is a product of at most four such factors
//     (<= 1e100), and the frequency search, which ends three decades above the fastest root
//     (|p| <= ~1e12 rad/s), evaluates at most sixth powers of s: <= 1e100 * 1e90, finite;
//   - the smallest factors stay >= 1e-6 * 1e-6 (w_n^2 >= 1e-6), nowhere near the 1e-308 where a
//     product underflows to zero and a denominator vanishes (w_n = 4.9e-324 gave w_n^2 = 0).
// tests/cli/input_ranges_test.cpp runs the corners of the box through vmc analyze.
const std::vector<ScalarParameter>& scalarParameters() {
  static const std::vector<ScalarParameter> table = {
      {"ks", 10.0, "SEA spring stiffness k_s (N/m)", {1e-6, 1e12, false, false, false, "N/m"}},
      {"wn", 30.0, "SEA force bandwidth w_n (rad/s)", {1e-3, 1e6, false, false, false, "rad/s"}},
      {"zn", 0.7071, "SEA damping ratio zeta_n", {1e-6, 1e3, false, false, false, ""}},
      {"mm", 0.1, "SEA motor mass M_m (kg), for --actuator sea-physical", {1e-9, 1e6, false, false, false, "kg"}},
      {"bs", 0.0, "SEA spring damping B_s (N s/m), for --actuator sea-physical", {0.0, 1e9, false, false, false, "N s/m"}},
      {"kp", NAN, "SEA compensator K_p, for sea-physical (default: from wn, zn, mm)", {-1.0, 1e24, true, false, false, ""}},
      {"kd", NAN, "SEA compensator K_d (s), for sea-physical (default: from wn, zn, mm)", {0.0, 1e21, false, false, false, "s"}},
      {"bw", 30.0, "torque bandwidth (rad/s), for --actuator bandlimited", {1e-3, 1e6, false, false, false, "rad/s"}},
      {"mr", 10.0, "robot point mass M_r (kg)", {1e-6, 1e9, false, false, false, "kg"}},
      {"zv", 0.7071, "desired damping ratio zeta_v", {0.0, 1e3, false, false, false, ""}},
      {"wv", 5.0, "desired natural frequency w_v (rad/s)", {1e-3, 1e6, false, false, false, "rad/s"}},
      {"kv", NAN, "virtual stiffness K_v (N/m or N m/rad), instead of wv and zv (default 0 with bv)",
       {0.0, 1e21, false, false, false, "N/m"}},
      {"bv", NAN, "virtual damping B_v (N s/m or N m s/rad), instead of wv and zv (default 0 with kv)",
       {0.0, 1e21, false, false, false, "N s/m"}},
      {"wb", 10.0, "break frequency w_b for the spreads (rad/s)", {1e-6, 1e9, false, false, false, "rad/s"}},
      {"wenv", INFINITY, "environment roll-off w_env: passivity checked for w <= w_env (rad/s; inf = all)",
       {1e-6, 1e12, false, false, true, "rad/s"}},
  };
  return table;
}

namespace {

const std::vector<std::string> kActuatorTypes = {"sea", "sea-physical", "ideal", "bandlimited"};
const std::set<std::string> kSisoOnlyKeys = {"mr", "zv", "wv", "kv", "bv"};
const std::vector<std::string> kJointKinds = {"linear", "rotary"};

// MIMO matrices: entries bounded like the scalars they generalise (N/m, N s/m up to 1e12), the
// mass's eigenvalues like M_r.
constexpr double kMatrixEntryLimit = 1e12;
const NumberRange kMassEigenvalueRange{1e-6, 1e9, false, false, false, "kg"};

}  // namespace

bool actuatorKeyMatters(const std::string& key, const std::string& type);

void checkActuatorName(const std::string& where, const std::string& type) {
  if (std::find(kActuatorTypes.begin(), kActuatorTypes.end(), type) == kActuatorTypes.end())
    throw ParameterError(where, "unknown actuator '" + type + "' (expected sea, sea-physical, ideal or bandlimited)");
}

const ScalarParameter& scalarParameter(const std::string& key, const std::string& field) {
  for (const ScalarParameter& p : scalarParameters())
    if (p.key == key) return p;
  std::string known;
  for (const ScalarParameter& p : scalarParameters()) known += (known.empty() ? "" : ", ") + p.key;
  throw ParameterError(field, "unknown parameter '" + key + "' (known: " + known + ")");
}

void checkScalarValue(const ScalarParameter& param, double value, const std::string& field) {
  if (std::isnan(value) && std::isnan(param.default_value)) return;  // "not set": derived later
  requireInRange(field.empty() ? param.key : field, value, param.range);
}

namespace {

/// A square matrix of finite entries bounded by kMatrixEntryLimit, named field in messages.
Eigen::MatrixXd readMatrix(const toml::node& node, const std::string& field) {
  const toml::array* rows = node.as_array();
  if (!rows || rows->empty())
    throw ParameterError(field, "must be a non-empty square array of rows, e.g. [[1.0, 0.0], [0.0, 1.0]]");
  const size_t n = rows->size();
  Eigen::MatrixXd m(n, n);
  const NumberRange entry{-kMatrixEntryLimit, kMatrixEntryLimit, false, false, false, ""};
  for (size_t i = 0; i < n; ++i) {
    const toml::array* row = (*rows)[i].as_array();
    if (!row || row->size() != n)
      throw ParameterError(field, "has " + std::to_string(n) + " rows, so row " + std::to_string(i + 1) + " must have " +
                                      std::to_string(n) + " numbers (a square matrix)");
    for (size_t j = 0; j < n; ++j)
      m(i, j) = tomlNodeNumber((*row)[j], field + " (" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")", entry);
  }
  return m;
}

struct NamedMatrix {
  const char* key;
  Eigen::MatrixXd MimoMatrices::*member;
};
const NamedMatrix kMimoMatrices[] = {{"robot_mass", &MimoMatrices::robot_mass},
                                     {"robot_damping", &MimoMatrices::robot_damping},
                                     {"robot_stiffness", &MimoMatrices::robot_stiffness},
                                     {"vm_stiffness", &MimoMatrices::vm_stiffness},
                                     {"vm_damping", &MimoMatrices::vm_damping}};

/// Every matrix must be n x n for one n: the joint count is the size most of them have, and the
/// message names a matrix that differs (a 3x3 robot_mass among 2x2 matrices names mimo.robot_mass).
void checkMimoShapes(const MimoMatrices& m, const std::string& prefix) {
  std::map<Eigen::Index, int> votes;
  for (const NamedMatrix& f : kMimoMatrices) ++votes[(m.*f.member).rows()];
  const Eigen::Index n =
      std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
  for (const NamedMatrix& f : kMimoMatrices) {
    const Eigen::Index k = (m.*f.member).rows();
    if (k != n)
      throw ParameterError(prefix + f.key, "is " + std::to_string(k) + "x" + std::to_string(k) + " but the other matrices are " +
                                               std::to_string(n) + "x" + std::to_string(n) + " (" + std::to_string(n) +
                                               " joints): every matrix must be n x n for the same n");
  }
  const Eigen::MatrixXd& mass = m.robot_mass;
  if ((mass - mass.transpose()).norm() > 1e-12 * mass.norm()) throw ParameterError(prefix + "robot_mass", "must be symmetric");
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(mass).eigenvalues();
  if (!kMassEigenvalueRange.contains(eig.minCoeff()) || !kMassEigenvalueRange.contains(eig.maxCoeff()))
    throw ParameterError(prefix + "robot_mass", "eigenvalues " + formatNumber(eig.minCoeff()) + " to " + formatNumber(eig.maxCoeff()) +
                                                    " are invalid: each must be " + kMassEigenvalueRange.describe() +
                                                    " (symmetric positive definite)");
}

/// The [mimo] matrices; with a [robot] table (robot given) only vm_stiffness and vm_damping, the
/// robot_* matrices taken from it.
MimoMatrices readMimo(const toml::table& table, const std::string& prefix, const std::optional<LinearRobot>& robot) {
  TomlTableReader t(table, prefix);
  std::vector<std::string> keys;
  for (const NamedMatrix& f : kMimoMatrices) keys.push_back(f.key);
  t.allowOnly(keys);
  MimoMatrices m;
  if (robot) m.robot_mass = robot->mass, m.robot_damping = robot->damping, m.robot_stiffness = robot->stiffness;
  for (const NamedMatrix& f : kMimoMatrices) {
    const toml::node* node = table.get(f.key);
    const bool from_robot = robot && std::string(f.key).rfind("robot_", 0) == 0;
    if (from_robot && node)
      throw ParameterError(prefix + f.key, "is given twice: the [robot] table already describes the robot");
    if (from_robot) continue;
    if (!node) throw ParameterError(prefix + f.key, std::string("is missing (the [mimo] table needs ") +
                                                        (robot ? "vm_stiffness and vm_damping)" : "all five matrices)"));
    m.*f.member = readMatrix(*node, prefix + f.key);
  }
  checkMimoShapes(m, prefix);
  return m;
}

/// A top-level actuator key given as an array (ks = [300.0, 200.0]): element j is joint j's value.
void mergeKeyArray(std::vector<ActuatorSpec>& specs, const toml::array& array, const std::string& key,
                   const std::string& field, const std::function<void(ActuatorSpec&, const toml::node&, const std::string&)>& set) {
  if (array.empty()) throw ParameterError(field, "must not be an empty array (one entry per joint)");
  if (!specs.empty() && specs.size() != array.size())
    throw ParameterError(field, "has " + std::to_string(array.size()) + " entries but another per-joint key has " +
                                    std::to_string(specs.size()) + " (one per joint)");
  if (specs.empty()) {
    specs.resize(array.size());
    for (size_t j = 0; j < specs.size(); ++j) specs[j].prefix = "joint " + std::to_string(j + 1) + ": ";
  }
  for (size_t j = 0; j < array.size(); ++j) set(specs[j], array[j], field + "[" + std::to_string(j + 1) + "]");
  (void)key;
}

}  // namespace

ProblemConfig ProblemConfig::defaults() {
  ProblemConfig c;
  for (const ScalarParameter& p : scalarParameters()) c.values[p.key] = p.default_value;
  return c;
}

void ProblemConfig::mergeFile(const std::string& path) { mergeTable(parseTomlFile(path, "config"), ""); }

void ProblemConfig::mergeTable(const toml::table& root, const std::string& prefix) {
  TomlTableReader t(root, prefix);
  std::vector<std::string> keys = {"actuator", "mimo", "joint_kind", "robot"};
  for (const ScalarParameter& p : scalarParameters()) keys.push_back(p.key);
  t.allowOnly(keys);
  const std::vector<std::string>& keys_per_joint = actuatorParameterKeys();
  const auto per_joint = [&keys_per_joint](const std::string& k) {
    return std::find(keys_per_joint.begin(), keys_per_joint.end(), k) != keys_per_joint.end();
  };
  const auto check = [](const std::string& key, double v, const std::string& field) {
    checkScalarValue(scalarParameter(key, field), v, field);
  };
  std::vector<ActuatorSpec> specs;
  std::string specs_field;
  if (const toml::node* a = root.get("actuator")) {
    const toml::array* array = a->as_array();
    if (array && !array->empty() && (*array)[0].as_table()) {  // [[actuator]] tables
      for (const toml::table* table : t.tableArray("actuator"))
        specs.push_back(readActuatorTable(*table, prefix + "[[actuator]] " + std::to_string(specs.size() + 1) + ": ", check));
      specs_field = prefix + "[[actuator]]";
    } else if (array) {  // actuator = ["sea", "ideal"]
      mergeKeyArray(specs, *array, "actuator", t.field("actuator"), [](ActuatorSpec& s, const toml::node& n, const std::string& f) {
        s.type = tomlNodeString(n, f, kActuatorTypes);
      });
      specs_field = t.field("actuator");
    } else {
      actuator = tomlNodeString(*a, t.field("actuator"), kActuatorTypes);
    }
    given["actuator"] = t.field("actuator");
  }
  for (const ScalarParameter& p : scalarParameters()) {
    const toml::node* node = root.get(p.key);
    if (!node) continue;
    given[p.key] = t.field(p.key);
    if (node->as_array() && per_joint(p.key)) {
      if (!specs.empty() && specs[0].prefix.rfind(prefix + "[[actuator]]", 0) == 0)
        throw ParameterError(t.field(p.key), "per-joint values go inside the [[actuator]] tables when those are given");
      mergeKeyArray(specs, *node->as_array(), p.key, t.field(p.key),
                    [&p, &check](ActuatorSpec& s, const toml::node& n, const std::string& f) {
                      const double v = tomlNodeNumber(n, f, NumberRange{-1e300, 1e300, false, false, true, ""});
                      check(p.key, v, f);
                      s.values[p.key] = v;
                    });
      if (specs_field.empty()) specs_field = t.field(p.key);
      continue;
    }
    values[p.key] = tomlNodeNumber(*node, t.field(p.key), p.range);
  }
  if (!specs.empty()) joint_actuators = specs, joint_actuators_field = specs_field;
  if (const toml::node* kinds = root.get("joint_kind")) {
    given["joint_kind"] = t.field("joint_kind");
    joint_kinds.clear();
    if (const toml::array* array = kinds->as_array()) {
      if (array->empty()) throw ParameterError(t.field("joint_kind"), "must not be an empty array (one entry per joint)");
      for (size_t j = 0; j < array->size(); ++j)
        joint_kinds.push_back(tomlNodeString((*array)[j], t.field("joint_kind") + "[" + std::to_string(j + 1) + "]", kJointKinds) ==
                                      "rotary" ? JointKind::rotary : JointKind::linear);
    } else {
      joint_kinds.push_back(tomlNodeString(*kinds, t.field("joint_kind"), kJointKinds) == "rotary" ? JointKind::rotary
                                                                                                  : JointKind::linear);
    }
  }
  if (const toml::table* r = t.optionalTable("robot")) robot = readRobotModel(*r, prefix + "robot.");
  // The [mimo] table's keys are named mimo.KEY (or [base] mimo.KEY in a spec).
  if (const toml::table* m = t.optionalTable("mimo")) mimo = readMimo(*m, prefix + "mimo.", robot);
  if (robot && robot->joints() > 1 && !mimo)
    throw ParameterError(prefix + "robot", "has " + std::to_string(robot->joints()) +
                                               " joints: give the virtual model as mimo.vm_stiffness and mimo.vm_damping");
}

bool ProblemConfig::affectsProblem(const std::string& key) const {
  if (!values.count(key)) return false;
  if (mimo && kSisoOnlyKeys.count(key)) return false;
  if (key == "wb" || key == "wenv") return false;
  if (key == "mr" && robot) return false;
  if ((key == "wv" || key == "zv") && virtualModelByGains()) return false;
  if ((key == "kv" || key == "bv") && !virtualModelByGains()) return false;
  // A per-joint value (ks = [..] or [[actuator]] ks) beats the top-level one on every joint.
  if (!joint_actuators.empty()) {
    bool used = false;
    for (const ActuatorSpec& spec : joint_actuators) {
      const std::string type = spec.type.empty() ? actuator : spec.type;
      const bool own = spec.values.count(key) > 0;
      if (!own && type != "tf" && actuatorKeyMatters(key, type)) used = true;
    }
    if (std::find(actuatorParameterKeys().begin(), actuatorParameterKeys().end(), key) != actuatorParameterKeys().end())
      return used;
  }
  return actuatorKeyMatters(key, actuator);
}

bool actuatorKeyMatters(const std::string& key, const std::string& type) {
  if (key == "mm" || key == "bs" || key == "kp" || key == "kd") return type == "sea-physical";
  if (key == "bw") return type == "bandlimited";
  if (key == "ks" || key == "wn" || key == "zn") return type == "sea" || type == "sea-physical";
  return true;
}

std::vector<std::map<std::string, double>> ProblemConfig::jointActuatorValues(int n) const {
  std::vector<std::map<std::string, double>> out(n);
  for (int j = 0; j < n; ++j) {
    const ActuatorSpec spec = joint_actuators.empty() ? ActuatorSpec{}
                                                      : joint_actuators[joint_actuators.size() == 1 ? 0 : std::min<size_t>(j, joint_actuators.size() - 1)];
    const std::string type = spec.type.empty() ? actuator : spec.type;
    if (type == "tf") continue;
    for (const std::string& key : actuatorParameterKeys()) {
      if (!actuatorKeyMatters(key, type)) continue;
      const auto own = spec.values.find(key);
      const double v = own != spec.values.end() ? own->second : values.at(key);
      if (!std::isnan(v)) out[j][key] = v;
    }
  }
  return out;
}

bool ProblemConfig::virtualModelByGains() const { return !std::isnan(values.at("kv")) || !std::isnan(values.at("bv")); }

void ProblemConfig::checkVirtualModelKeys() const {
  if (!virtualModelByGains()) return;
  for (const char* gain : {"kv", "bv"})
    for (const char* shape : {"wv", "zv"})
      if (given.count(gain) && given.count(shape))
        throw ParameterError(given.at(gain), "cannot be combined with " + given.at(shape) +
                                                 ": give the virtual model either as kv, bv (stiffness, damping) or as wv, zv");
}

std::map<std::string, double> ProblemConfig::relevantValues() const {
  std::map<std::string, double> relevant;
  for (const auto& [key, value] : values)
    if (affectsProblem(key) || key == "wb" || key == "wenv") relevant[key] = value;
  return relevant;
}

LinearVmcProblem ProblemConfig::build() const {
  for (const ScalarParameter& p : scalarParameters()) checkScalarValue(p, values.at(p.key));
  checkActuatorName("actuator", actuator);
  checkVirtualModelKeys();
  LinearVmcProblem problem;
  if (mimo) {
    problem.robot = {mimo->robot_mass, mimo->robot_damping, mimo->robot_stiffness};
    problem.virtual_model = {mimo->vm_stiffness, mimo->vm_damping};
  } else {
    problem.robot = robot ? *robot : pointMassRobot(values.at("mr"));
    if (virtualModelByGains()) {
      const auto gain = [this](const char* key) { return std::isnan(values.at(key)) ? 0.0 : values.at(key); };
      problem.virtual_model = {Eigen::MatrixXd::Constant(1, 1, gain("kv")), Eigen::MatrixXd::Constant(1, 1, gain("bv"))};
    } else {
      // eq 8.3 on the robot's mass: the point mass M_r, or the mass of the user's one-joint robot
      Chapter8Parameters c8;
      c8.mr = problem.robot.mass(0, 0), c8.zv = values.at("zv"), c8.wv = values.at("wv");
      problem.virtual_model = chapter8VirtualModel(c8);
    }
  }
  const int n = problem.robot.joints() > 0 ? problem.robot.joints() : 1;
  const auto count_error = [n](const std::string& field, size_t count, const std::string& what) {
    return ParameterError(field, "gives " + std::to_string(count) + " " + what + " but the robot has " + std::to_string(n) +
                                     " joints (give one for all, or one per joint)");
  };
  if (joint_actuators.empty()) {
    problem.actuators.assign(n, buildActuator(ActuatorSpec{}, actuator, values));
  } else {
    if (joint_actuators.size() != 1 && static_cast<int>(joint_actuators.size()) != n)
      throw count_error(joint_actuators_field.empty() ? "actuator" : joint_actuators_field, joint_actuators.size(), "actuators");
    for (int j = 0; j < n; ++j)
      problem.actuators.push_back(buildActuator(joint_actuators[joint_actuators.size() == 1 ? 0 : j], actuator, values));
  }
  if (joint_kinds.size() > 1 && static_cast<int>(joint_kinds.size()) != n)
    throw count_error(given.count("joint_kind") ? given.at("joint_kind") : "joint_kind", joint_kinds.size(), "joint kinds");
  problem.joint_kinds.assign(n, joint_kinds.empty() ? JointKind::linear : joint_kinds[0]);
  if (joint_kinds.size() > 1) problem.joint_kinds = joint_kinds;
  problem.validate();
  return problem;
}

}  // namespace vmc
