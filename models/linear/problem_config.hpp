#pragma once
// The user-facing description of a linear VMC problem: named scalar parameters (the flags of
// `vmc analyze`, the keys of a TOML config file, the parameters of a sweep) plus optional matrices
// for MIMO problems, and how it becomes a LinearVmcProblem.
// Precedence: built-in defaults (thesis chapter 8) < config file < command-line flags (cli/problem_flags).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

struct ScalarParameter {
  std::string key;          ///< flag --key and config key
  double default_value;
  std::string description;  ///< with units
  bool positive;            ///< must be > 0 (else >= 0 or free, see validation)
};

/// Every scalar parameter, in the order --help lists them.
const std::vector<ScalarParameter>& scalarParameters();
/// Throws ParameterError unless the value is allowed for the parameter.
void checkScalarValue(const ScalarParameter& parameter, double value);
/// Throws ParameterError (naming field) unless the actuator name is known.
void checkActuatorName(const std::string& field, const std::string& name);

struct MimoMatrices {
  Eigen::MatrixXd robot_mass, robot_damping, robot_stiffness, vm_stiffness, vm_damping;
};

struct ProblemConfig {
  std::map<std::string, double> values;  ///< every key of scalarParameters()
  std::string actuator = "sea";          ///< sea | sea-physical | ideal | bandlimited
  std::optional<MimoMatrices> mimo;      ///< replaces the point mass and chapter-8 virtual model

  double operator[](const std::string& key) const { return values.at(key); }
  /// Defaults of thesis chapter 8.
  static ProblemConfig defaults();
  /// Reads a TOML file (see configs/ for examples); throws ConfigError naming the key and value.
  void mergeFile(const std::string& path);
  /// The same for TOML text already in memory (e.g. a table of a sweep spec); source names it in errors.
  void mergeText(const std::string& toml_text, const std::string& source);
  /// Builds and validates the problem; throws ParameterError.
  LinearVmcProblem build() const;
  /// True where the key changes the problem as built from this config (false: wv with MIMO matrices).
  bool affectsProblem(const std::string& key) const;
  /// The values that matter for this problem (what a report should list): those that affect it,
  /// plus the analysis settings wb and wenv.
  std::map<std::string, double> relevantValues() const;
};

}  // namespace vmc
