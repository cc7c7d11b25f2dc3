#include "config/problem_config.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <toml++/toml.h>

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
      {"wb", 10.0, "break frequency w_b for the spreads (rad/s)", {1e-6, 1e9, false, false, false, "rad/s"}},
      {"wenv", INFINITY, "environment roll-off w_env: passivity checked for w <= w_env (rad/s; inf = all)",
       {1e-6, 1e12, false, false, true, "rad/s"}},
  };
  return table;
}

namespace {

const std::vector<std::string> kActuatorTypes = {"sea", "sea-physical", "ideal", "bandlimited"};
const std::set<std::string> kSisoOnlyKeys = {"mr", "zv", "wv"};

// MIMO matrices: entries bounded like the scalars they generalise (N/m, N s/m up to 1e12), the
// mass's eigenvalues like M_r.
constexpr double kMatrixEntryLimit = 1e12;
// 1 + K_p derived for sea-physical keeps at least 8 significant digits (see buildActuator).
constexpr double kMinOnePlusKp = 1e-8;
// The highest corner frequency a parameter combination may put in the problem (see buildActuator).
constexpr double kMaxCornerRadS = 1e12;
const NumberRange kMassEigenvalueRange{1e-6, 1e9, false, false, false, "kg"};

}  // namespace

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

MimoMatrices readMimo(const toml::table& table, const std::string& prefix) {
  TomlTableReader t(table, prefix);
  std::vector<std::string> keys;
  for (const NamedMatrix& f : kMimoMatrices) keys.push_back(f.key);
  t.allowOnly(keys);
  MimoMatrices m;
  for (const NamedMatrix& f : kMimoMatrices) {
    const toml::node* node = table.get(f.key);
    if (!node) throw ParameterError(prefix + f.key, "is missing (the [mimo] table needs all five matrices)");
    m.*f.member = readMatrix(*node, prefix + f.key);
  }
  checkMimoShapes(m, prefix);
  return m;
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
  std::vector<std::string> keys = {"actuator", "mimo"};
  for (const ScalarParameter& p : scalarParameters()) keys.push_back(p.key);
  t.allowOnly(keys);
  if (const std::optional<std::string> type = t.optionalString("actuator", kActuatorTypes)) actuator = *type;
  for (const ScalarParameter& p : scalarParameters())
    if (const std::optional<double> v = t.optionalNumber(p.key, p.range)) values[p.key] = *v;
  // The [mimo] table's keys are named mimo.KEY (or [base] mimo.KEY in a spec).
  if (const toml::table* m = t.optionalTable("mimo")) mimo = readMimo(*m, prefix + "mimo.");
}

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
  // Derived K_p (eq 6.2: w_n^2 = k_s (1 + K_p) / M_m) is stored as K_p and used as 1 + K_p, so
  // 1 + K_p = M_m w_n^2 / k_s must stay well above round-off of 1: at 9e-19 (M_m = 1e-9 kg on
  // k_s = 1e12 N/m) it came back as K_p = -1 exactly, an invalid compensator the user never gave.
  if (std::isnan(c["kp"])) {
    const double one_plus_kp = c["mm"] * c["wn"] * c["wn"] / c["ks"];
    if (!(one_plus_kp >= kMinOnePlusKp))
      throw ParameterError("mm, wn, ks", formatNumber(c["mm"]) + ", " + formatNumber(c["wn"]) + ", " + formatNumber(c["ks"]),
                           "the derived 1 + K_p = mm wn^2 / ks = " + formatNumber(one_plus_kp) + " must be >= " +
                               formatNumber(kMinOnePlusKp) + " (or give kp)");
  }
  // B_s > 0 makes K(s) = k_s + B_s s, and Z improper, with its corner at w = k_s / B_s: a B_s of
  // 1e-300 put a root near 1e301 rad/s, where the frequency search overflows. Keep the corner
  // inside the analysed band (<= 1e12 rad/s, the wenv limit), or B_s = 0 exactly.
  if (c["bs"] > 0.0 && !(c["ks"] / c["bs"] <= kMaxCornerRadS))
    throw ParameterError("bs", formatNumber(c["bs"]),
                         "with ks = " + formatNumber(c["ks"]) + " the spring's corner ks / bs = " +
                             formatNumber(c["ks"] / c["bs"]) + " rad/s must be <= " + formatNumber(kMaxCornerRadS) +
                             " (bs >= ks * 1e-12, or bs = 0)");
  SeaPhysicalParameters p = seaPhysicalFromNormalized(c["ks"], c["wn"], c["zn"], c["mm"]);
  p.spring_damping_n_s_per_m = c["bs"];
  if (!std::isnan(c["kp"])) p.compensator_kp = c["kp"];
  if (!std::isnan(c["kd"])) p.compensator_kd_s = c["kd"];
  // Likewise the compensator 1 + K_c(s) = (1 + K_p) + K_d s has its zero at (1 + K_p) / K_d: a
  // K_d of 1e-300 put it at 5e300 rad/s. Derived K_p and K_d keep it at w_n / (2 zeta_n) <= 5e11;
  // a given K_p with a derived K_d may not.
  const double one_plus_kp = 1.0 + p.compensator_kp;
  if (p.compensator_kd_s > 0.0 && !(one_plus_kp / p.compensator_kd_s <= kMaxCornerRadS))
    throw ParameterError(std::isnan(c["kd"]) ? "kd (derived: 2 zn wn mm / ks)" : "kd", formatNumber(p.compensator_kd_s),
                         "the compensator's corner (1 + kp) / kd = " + formatNumber(one_plus_kp / p.compensator_kd_s) +
                             " rad/s must be <= " + formatNumber(kMaxCornerRadS) + " (or kd = 0)");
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
