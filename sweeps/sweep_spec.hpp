#pragma once
// A parameter sweep described in a TOML file (see configs/sweep-*.toml):
//
//   outputs = ["small_gain_margin", "passivity_pass"]   # what to keep (default: every output of the job)
//   samples = 200        # only with Latin-hypercube parameters
//   seed = 1
//   [base]               # any `vmc analyze` key: the problem every point starts from
//   zv = 0.7071          # (job = "sim": scenario parameters; see evaluation_job.hpp)
//   [[parameter]]
//   name = "wv"          # any `vmc analyze` scalar (or scenario parameter)
//   grid = "log"         # linear | log | list | lhs
//   from = 1.0
//   to = 60.0
//   count = 40           # linear and log;  `values = [...]` for list
//
// Grid and list parameters form a Cartesian product, the first parameter outermost; Latin-
// hypercube parameters (all or none of them) draw `samples` stratified points with the seed.

#include <cstdint>
#include <string>
#include <vector>

#include <memory>

#include "sweeps/evaluation_job.hpp"

namespace vmc {

enum class GridKind { Linear, Log, List, LatinHypercube };

struct SweepParameter {
  std::string name;
  GridKind kind = GridKind::Linear;
  double from = 0.0, to = 0.0;
  int count = 0;
  std::vector<double> values;  ///< for List

  /// How many values a grid or list parameter takes (count, or the list's length).
  size_t valueCount() const { return kind == GridKind::List ? values.size() : static_cast<size_t>(count); }
};

/// At most this many points in one sweep (each parameter's count, samples, and their product),
/// unless --allow-large: the point list is held in memory (about 50 bytes a point for two
/// parameters) and each point is one analysis or simulation.
constexpr int64_t kMaxSweepPoints = 10'000'000;
constexpr int64_t kMaxSweepPointsAllowLarge = 100'000'000;

struct SweepSpec {
  std::vector<SweepParameter> parameters;
  std::vector<std::string> outputs;
  int samples = 0;
  unsigned seed = 1;
  std::shared_ptr<const EvaluationJob> job;  ///< what each point evaluates (with its base)

  /// Throws ParameterError naming the key and value at fault, as the user wrote it
  /// ("[[parameter]] 2: count"); allow_large raises the point limit to kMaxSweepPointsAllowLarge.
  static SweepSpec load(const std::string& path, bool allow_large = false);
  /// The number of points (a double: the product of the counts may exceed every integer type).
  double pointCount() const;
  /// Every point's parameter values, in point-index order.
  std::vector<std::vector<double>> points() const;
  std::vector<std::string> parameterNames() const;
  /// The requested outputs at one point; throws for an invalid point or a failed run.
  std::vector<double> evaluate(const std::vector<double>& point) const;
};

}  // namespace vmc
