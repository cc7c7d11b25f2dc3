#pragma once
// Offline gain tuning (NLopt): maximise a parameter (or minimise an output) of `vmc analyze`
// subject to requirements stated as an engineer states them, e.g. small_gain_margin >= 1,
// passivity_margin >= 0, d_vm <= 50 (a TOML spec, see configs/tune-*.toml):
//
//   algorithm = "cobyla"        # cobyla (default, local), isres (global), auglag (+ sbplx)
//   maximize = "wv"             # a variable; or  minimize = "d_vm"  (an output)
//   starts = 8                  # multi-start (default 8): the given start, then a seeded Latin hypercube
//   seed = 1
//   max_evaluations = 300       # per start
//   xtol_rel = 1e-9
//   polish = true               # verify and polish the best point (tune_polish.hpp); default true
//                               # for job = "analyze", false for job = "sim" (each probe is a run)
//   polish_evaluations = 5000   # the polish's budget
//   [base]                      # the problem, any vmc analyze keys
//   [reference]                 # optional: enables peak_actuator_torque, peak_spring_deflection,
//   signal = "step"             #   peak_motor_speed (actuator_demand.hpp); "step" or "sine"
//   amplitude = 0.05            #   of the virtual set point (m or rad)
//   frequency = 20.0            #   rad/s, sine only
//   [large_force]               # optional: enables large_force_bandwidth (sea-physical)
//   force_amplitude = 18.0      #   N or N m
//   motor_force_limit = 30.0    #   N or N m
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
// output - max); the best feasible point of each start is tracked here (COBYLA returns its
// last point, not always its best). Starts run on worker threads, each seeding NLopt's
// thread-local generator. The result says why each start stopped, how far apart the starts'
// local optima are, which constraints and bounds are active, and what the polish verified.

#include <cmath>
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
  int starts = 8;
  unsigned seed = 1;
  int max_evaluations = 300;
  double xtol_rel = 1e-9;
  bool polish = true;
  int polish_evaluations = 5000;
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
  std::vector<double> constraint_violations;  ///< per constraint, <= 0 where it holds (continuous margins)
  bool feasible = false;
};

/// One row of history.csv: every evaluation, in the order they finished.
struct TuneEvaluation {
  int start = 0;  ///< 1-based start index; 0 for the polish
  TunePoint point;
};

struct TuneStart {
  std::vector<double> x0;
  bool found = false;      ///< a feasible point was seen
  TunePoint best;          ///< the start's local optimum (best feasible point it evaluated)
  std::string stop_reason;  ///< NLopt's ("xtol_rel reached")
  int evaluations = 0;
  std::vector<double> best_so_far;  ///< best feasible objective after each of its evaluations (NaN before one)
};

/// An active constraint or bound at the result.
struct TuneActive {
  std::string name;   ///< "passivity_margin >= 0", "zv <= 2 (upper bound)"
  std::string kind;   ///< "constraint" or "bound"
};

struct TuneVerification {
  bool performed = false;
  bool verified = false;          ///< no feasible improving direction at steps of 1e-6 of each range
  bool budget_exhausted = false;
  int evaluations = 0;
  double objective_before = 0.0;  ///< the best start's optimum, before the polish
  std::string summary;            ///< one sentence saying what was checked
};

struct TuneResult {
  int evaluations = 0;  ///< the optimiser's, over every start (the polish's are in verification)
  TunePoint start, best;
  int best_start = 0;   ///< 1-based: the start whose local optimum was best
  std::vector<std::pair<int, double>> history;  ///< (evaluation, best feasible objective so far), in order
  std::vector<std::string> stop_reasons;  ///< why NLopt stopped, one per start in start order ("xtol_rel reached")
  std::string stop_reason;                ///< overall: the best start's, and the polish's verdict
  std::vector<TuneStart> starts;
  std::vector<TuneEvaluation> evaluations_log;  ///< every evaluation (optimiser and polish)
  double spread_min = NAN, spread_max = NAN;    ///< least and greatest local optimum over the starts that found one
  int starts_at_best = 0;                        ///< starts whose optimum is within 1e-6 relative of the best (before polish)
  std::vector<TuneActive> active;
  TuneVerification verification;
};

TuneResult tune(const TuneSpec& spec, int threads);

}  // namespace vmc
