#pragma once
// The user-facing description of a linear VMC problem: named scalar parameters (the flags of
// `vmc analyze`, the keys of a TOML config file, the parameters of a sweep) plus optional matrices
// for MIMO problems, and how it becomes a LinearVmcProblem (the plain model of models/linear).
// Precedence: built-in defaults (thesis chapter 8) < config file < command-line flags (cli/problem_flags).
//
// Every scalar has an accepted range, checked where the value enters (flag, TOML key, sweep point)
// and named as the user wrote it; see scalarParameters() for why the ranges keep the numerics finite.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "config/actuator_config.hpp"
#include "config/toml_reader.hpp"
#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

struct ScalarParameter {
  std::string key;          ///< flag --key and config key
  double default_value;
  std::string description;  ///< with units
  NumberRange range;        ///< accepted values (NaN is "derived" only where the default is NaN)
};

/// Every scalar parameter, in the order --help lists them.
const std::vector<ScalarParameter>& scalarParameters();
/// The parameter named key; throws ParameterError(field, ...) if there is none.
const ScalarParameter& scalarParameter(const std::string& key, const std::string& field);
/// Throws ParameterError naming field (default: the key) unless the value is in the parameter's range.
void checkScalarValue(const ScalarParameter& parameter, double value, const std::string& field = "");
/// Throws ParameterError (naming field) unless the actuator name is known.
void checkActuatorName(const std::string& field, const std::string& name);

struct MimoMatrices {
  Eigen::MatrixXd robot_mass, robot_damping, robot_stiffness, vm_stiffness, vm_damping;
};

struct ProblemConfig {
  std::map<std::string, double> values;  ///< every key of scalarParameters()
  std::string actuator = "sea";          ///< sea | sea-physical | ideal | bandlimited (tf only per joint)
  std::optional<MimoMatrices> mimo;      ///< replaces the point mass and chapter-8 virtual model
  /// Per-joint actuators ([[actuator]] tables or per-key arrays): empty = `actuator` and `values` for
  /// every joint; one entry applies to every joint; else one per joint.
  std::vector<ActuatorSpec> joint_actuators;
  std::string joint_actuators_field;  ///< the key that gave them, as written ("ks", "[[actuator]]")
  /// Per-joint kinds (joint_kind): empty = every joint linear; one entry applies to every joint.
  std::vector<JointKind> joint_kinds;
  /// The user's own robot ([robot] as num/den or A, B, C, D): replaces the point mass M_r (one
  /// joint) or the mimo.robot_* matrices.
  std::optional<LinearRobot> robot;
  /// The keys the user set, each with its name as written ("--wv", "wv", "[base] wv"), so that a
  /// conflict (kv with wv) names both.
  std::map<std::string, std::string> given;

  double operator[](const std::string& key) const { return values.at(key); }
  /// Defaults of thesis chapter 8.
  static ProblemConfig defaults();
  /// Reads a TOML file (see configs/ for examples); throws ParameterError naming the key and value.
  void mergeFile(const std::string& path);
  /// The same for a table already parsed (the [base] of a sweep or tune spec); prefix names its
  /// keys in messages ("[base] ").
  void mergeTable(const toml::table& table, const std::string& prefix);
  /// Builds and validates the problem; throws ParameterError.
  LinearVmcProblem build() const;
  /// Per joint of a problem with n joints, the actuator values that joint uses (its own over the
  /// top-level ones, only the keys its type reads; empty for tf and ideal), for reports.
  std::vector<std::map<std::string, double>> jointActuatorValues(int n) const;
  /// True when the virtual model is given by stiffness and damping (kv, bv) rather than wv, zv.
  bool virtualModelByGains() const;
  /// Throws ParameterError naming both keys when kv/bv and wv/zv are both given.
  void checkVirtualModelKeys() const;
  /// True where the key changes the problem as built from this config (false: wv with MIMO matrices).
  bool affectsProblem(const std::string& key) const;
  /// The values that matter for this problem (what a report should list): those that affect it,
  /// plus the analysis settings wb and wenv.
  std::map<std::string, double> relevantValues() const;
};

}  // namespace vmc
