#include "models/linear/problem_config.hpp"

#include <cmath>
#include <set>

#include <toml++/toml.h>

#include "models/linear/toml_file.hpp"

#include "models/linear/chapter8.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

const std::vector<ScalarParameter>& scalarParameters() {
  static const std::vector<ScalarParameter> table = {
      {"ks", 10.0, "SEA spring stiffness k_s (N/m)", true},
      {"wn", 30.0, "SEA force bandwidth w_n (rad/s)", true},
      {"zn", 0.7071, "SEA damping ratio zeta_n", true},
      {"mm", 0.1, "SEA motor mass M_m (kg), for --actuator sea-physical", true},
      {"bs", 0.0, "SEA spring damping B_s (N s/m), for --actuator sea-physical", false},
      {"kp", NAN, "SEA compensator K_p, for sea-physical (default: from wn, zn, mm)", false},
      {"kd", NAN, "SEA compensator K_d (s), for sea-physical (default: from wn, zn, mm)", false},
      {"bw", 30.0, "torque bandwidth (rad/s), for --actuator bandlimited", true},
      {"mr", 10.0, "robot point mass M_r (kg)", true},
      {"zv", 0.7071, "desired damping ratio zeta_v", false},
      {"wv", 5.0, "desired natural frequency w_v (rad/s)", true},
      {"wb", 10.0, "break frequency w_b for the spreads (rad/s)", true},
      {"wenv", INFINITY, "environment roll-off w_env: passivity checked for w <= w_env (rad/s; inf = all)", true},
  };
  return table;
}

namespace {

const std::set<std::string> kActuatorTypes = {"sea", "sea-physical", "ideal", "bandlimited"};
const std::set<std::string> kSisoOnlyKeys = {"mr", "zv", "wv"};

}  // namespace

void checkActuatorName(const std::string& where, const std::string& type) {
  if (!kActuatorTypes.count(type))
    throw ParameterError(where, "unknown actuator '" + type + "' (expected sea, sea-physical, ideal or bandlimited)");
}

void checkScalarValue(const ScalarParameter& param, double value) {
  if (std::isnan(value) && std::isnan(param.default_value)) return;  // "not set": derived later
  if (param.key == "wenv" && value == INFINITY) return;
  if (param.positive) requirePositive(param.key, value, param.description);
  else if (param.key == "kp") {
    if (!(value > -1.0)) throw ParameterError("kp", value, "must be > -1");
  } else requireNonNegative(param.key, value, param.description);
}

namespace {

Eigen::MatrixXd readMatrix(const toml::node& node, const std::string& key) {
  const toml::array* rows = node.as_array();
  if (!rows || rows->empty()) throw ParameterError(key, "must be a non-empty array of rows, e.g. [[1.0, 0.0], [0.0, 1.0]]");
  const size_t n = rows->size();
  Eigen::MatrixXd m(n, n);
  for (size_t i = 0; i < n; ++i) {
    const toml::array* row = (*rows)[i].as_array();
    if (!row || row->size() != n)
      throw ParameterError(key, "row " + std::to_string(i + 1) + " must have " + std::to_string(n) + " numbers");
    for (size_t j = 0; j < n; ++j) {
      const std::optional<double> v = (*row)[j].value<double>();
      if (!v) throw ParameterError(key, "entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") is not a number");
      m(i, j) = *v;
    }
  }
  return m;
}

}  // namespace

ProblemConfig ProblemConfig::defaults() {
  ProblemConfig c;
  for (const ScalarParameter& p : scalarParameters()) c.values[p.key] = p.default_value;
  return c;
}

namespace {
void mergeTable(ProblemConfig& config, const toml::table& root, const std::string& path);
}

void ProblemConfig::mergeFile(const std::string& path) {
  const toml::table root = parseTomlFile(path, "config");
  mergeTable(*this, root, path);
}

void ProblemConfig::mergeText(const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ParameterError(source, "malformed TOML: " + std::string(e.description()));
  }
  mergeTable(*this, root, source);
}

namespace {
void mergeTable(ProblemConfig& config, const toml::table& root, const std::string& path) {
  std::map<std::string, double>& values = config.values;
  std::string& actuator = config.actuator;
  std::optional<MimoMatrices>& mimo = config.mimo;
  std::map<std::string, const ScalarParameter*> known;
  for (const ScalarParameter& p : scalarParameters()) known[p.key] = &p;
  std::optional<MimoMatrices> matrices;
  for (const auto& [raw_key, node] : root) {
    const std::string key(raw_key.str());
    if (key == "actuator") {
      const std::optional<std::string> type = node.value<std::string>();
      if (!type) throw ParameterError("actuator", "must be a string");
      checkActuatorName("actuator", *type);
      actuator = *type;
    } else if (key == "mimo") {
      const toml::table* t = node.as_table();
      if (!t) throw ParameterError("mimo", "must be a table with robot_mass, robot_damping, robot_stiffness, vm_stiffness, vm_damping");
      MimoMatrices m;
      const std::pair<const char*, Eigen::MatrixXd*> fields[] = {
          {"robot_mass", &m.robot_mass}, {"robot_damping", &m.robot_damping}, {"robot_stiffness", &m.robot_stiffness},
          {"vm_stiffness", &m.vm_stiffness}, {"vm_damping", &m.vm_damping}};
      for (const auto& [name, target] : fields) {
        const toml::node* field = t->get(name);
        if (!field) throw ParameterError(std::string("mimo.") + name, "is missing");
        *target = readMatrix(*field, std::string("mimo.") + name);
      }
      for (const auto& [sub_key, sub_node] : *t) {
        bool listed = false;
        for (const auto& f : fields) listed = listed || sub_key.str() == f.first;
        if (!listed) throw ParameterError("mimo." + std::string(sub_key.str()), "unknown key");
      }
      matrices = m;
    } else if (known.count(key)) {
      std::optional<double> v = node.value<double>();
      if (!v) throw ParameterError(key, "must be a number (config " + path + ")");
      checkScalarValue(*known[key], *v);
      values[key] = *v;
    } else {
      throw ParameterError(key, "unknown key in config " + path);
    }
  }
  if (matrices) mimo = matrices;
}
}  // namespace

bool ProblemConfig::affectsProblem(const std::string& key) const {
  if (!values.count(key)) return false;
  if (mimo && kSisoOnlyKeys.count(key)) return false;
  if (key == "wb" || key == "wenv") return false;
  if ((key == "mm" || key == "bs" || key == "kp" || key == "kd") && actuator != "sea-physical") return false;
  if (key == "bw" && actuator != "bandlimited") return false;
  if ((key == "ks" || key == "wn" || key == "zn") && (actuator == "ideal" || actuator == "bandlimited")) return false;
  return true;
}

std::map<std::string, double> ProblemConfig::relevantValues() const {
  std::map<std::string, double> relevant;
  for (const auto& [key, value] : values)
    if (affectsProblem(key) || key == "wb" || key == "wenv") relevant[key] = value;
  return relevant;
}

namespace {
ActuatorModel buildActuator(const ProblemConfig& c) {
  if (c.actuator == "ideal") return idealTorqueSource();
  if (c.actuator == "bandlimited") return bandlimitedTorqueSource(c["bw"]);
  if (c.actuator == "sea") return seaNormalized(c["ks"], c["wn"], c["zn"]);
  SeaPhysicalParameters p = seaPhysicalFromNormalized(c["ks"], c["wn"], c["zn"], c["mm"]);
  p.spring_damping_n_s_per_m = c["bs"];
  if (!std::isnan(c["kp"])) p.compensator_kp = c["kp"];
  if (!std::isnan(c["kd"])) p.compensator_kd_s = c["kd"];
  return seaPhysical(p);
}
}  // namespace

LinearVmcProblem ProblemConfig::build() const {
  for (const ScalarParameter& p : scalarParameters()) checkScalarValue(p, values.at(p.key));
  checkActuatorName("actuator", actuator);
  LinearVmcProblem problem;
  if (mimo) {
    problem.robot = {mimo->robot_mass, mimo->robot_damping, mimo->robot_stiffness};
    problem.virtual_model = {mimo->vm_stiffness, mimo->vm_damping};
  } else {
    Chapter8Parameters c8;
    c8.mr = values.at("mr"), c8.zv = values.at("zv"), c8.wv = values.at("wv");
    problem.robot = pointMassRobot(c8.mr);
    problem.virtual_model = chapter8VirtualModel(c8);
  }
  problem.actuators.assign(problem.robot.joints() > 0 ? problem.robot.joints() : 1, buildActuator(*this));
  problem.validate();
  return problem;
}

}  // namespace vmc
