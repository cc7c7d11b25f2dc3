#pragma once
// A parameter sweep described in a TOML file (see configs/sweep-*.toml):
//
//   outputs = ["small_gain_margin", "passivity_pass"]   # what to keep, see analyzeOutputNames()
//   samples = 200        # only with Latin-hypercube parameters
//   seed = 1
//   [base]               # any `vmc analyze` key: the problem every point starts from
//   zv = 0.7071
//   [[parameter]]
//   name = "wv"          # any `vmc analyze` scalar
//   grid = "log"         # linear | log | list | lhs
//   from = 1.0
//   to = 60.0
//   count = 40           # linear and log;  `values = [...]` for list
//
// Grid and list parameters form a Cartesian product, the first parameter outermost; Latin-
// hypercube parameters (all or none of them) draw `samples` stratified points with the seed.

#include <string>
#include <vector>

#include "models/linear/problem_config.hpp"

namespace vmc {

enum class GridKind { Linear, Log, List, LatinHypercube };

struct SweepParameter {
  std::string name;
  GridKind kind = GridKind::Linear;
  double from = 0.0, to = 0.0;
  int count = 0;
  std::vector<double> values;  ///< for List
};

struct SweepSpec {
  std::vector<SweepParameter> parameters;
  std::vector<std::string> outputs;
  int samples = 0;
  unsigned seed = 1;
  ProblemConfig base = ProblemConfig::defaults();

  /// Throws ParameterError naming the key and value at fault.
  static SweepSpec load(const std::string& path);
  /// Every point's parameter values, in point-index order.
  std::vector<std::vector<double>> points() const;
  /// The problem at one point: base with the point's values.
  ProblemConfig configAt(const std::vector<double>& point) const;
};

}  // namespace vmc
