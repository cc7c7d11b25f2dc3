#pragma once
// Offline gain tuning (NLopt): maximise a parameter (or minimise an output) of `vmc analyze`
// subject to requirements stated as an engineer states them, e.g. small_gain_margin >= 1,
// passivity_margin >= 0, d_vm <= 50 (a TOML spec, see configs/tune-*.toml):
//
//   algorithm = "cobyla"        # cobyla (default, local), isres (global), auglag (+ sbplx)
//   maximize = "wv"             # a variable; or  minimize = "d_vm"  (an output)
//   starts = 3                  # multi-start: the given start, then seeded random points
//   seed = 1
//   max_evaluations = 300       # per start
//   xtol_rel = 1e-9
//   [base]                      # the problem, any vmc analyze keys
//   (job = "sim" with a [sim] table tunes scenario parameters against scenario metrics:
//    see sweeps/evaluation_job.hpp and configs/tune-walking-*.toml)
//   [[variable]]
//   name = "wv"
//   from = 1.0
//   to = 60.0
//   start = 5.0
//   [[constraint]]
//   output = "small_gain_margin"
//   min = 1.0                   # or max = ...
//
// Constraints are passed to NLopt as the continuous margins g = min - output <= 0 (or
// output - max); the best feasible point over all evaluations is tracked here (COBYLA returns its
// last point, not always its best). Starts run on worker threads, each seeding NLopt's
// thread-local generator.

#include <cstdint>
#include <string>
#include <vector>

#include <memory>

#include "sweeps/evaluation_job.hpp"

namespace vmc {

struct TuneVariable {
  std::string name;
  double from = 0.0, to = 0.0, start = 0.0;
};

struct TuneConstraint {
  std::string output;
  bool is_minimum = true;  ///< output >= bound, else output <= bound
  double bound = 0.0;
};

/// Limits on a tune spec's work: starts, and starts x max_evaluations in all.
constexpr int64_t kMaxTuneStarts = 10'000;
constexpr int64_t kMaxTuneEvaluations = 10'000'000;

struct TuneSpec {
  std::string algorithm = "cobyla";
  std::string maximize_variable;  ///< either this ...
  std::string minimize_output;    ///< ... or this
  int starts = 1;
  unsigned seed = 1;
  int max_evaluations = 300;
  double xtol_rel = 1e-9;
  std::vector<TuneVariable> variables;
  std::vector<TuneConstraint> constraints;
  std::shared_ptr<const EvaluationJob> job;  ///< vmc analyze (default) or a vmc sim scenario, with its [base]

  /// Throws ParameterError naming the key as the user wrote it ("[[variable]] 1: from", "starts").
  static TuneSpec load(const std::string& path);
};

struct TunePoint {
  std::vector<double> params;
  double objective = 0.0;               ///< in the user's sense (the maximised value, or the minimised one)
  std::vector<double> constraint_values;  ///< the outputs named by the constraints
  bool feasible = false;
};

struct TuneResult {
  int evaluations = 0;
  TunePoint start, best;
  std::vector<std::pair<int, double>> history;  ///< (evaluation, best feasible objective so far), in order
  std::vector<std::string> stop_reasons;  ///< why NLopt stopped, one per start in start order ("xtol_rel reached")
};

TuneResult tune(const TuneSpec& spec, int threads);

}  // namespace vmc
