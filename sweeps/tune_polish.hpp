#pragma once
// Verify and polish the optimiser's answer (issue 12: an optimiser that stops where nothing binds
// must not be reported as an optimum).
//
// maximize = a variable x_o: first move along the objective, x_o upwards from the best feasible
// point, until a constraint or x_o's upper bound becomes active: 16 geometrically spaced probes
// between x_o and its bound (so a feasible region past an infeasible gap is found too), then
// bisection between the last feasible and the first infeasible probe to 1e-9 relative. Then the
// KKT-like check that no feasible improving direction exists: a compass search on every other
// variable (steps of 1 % of its range, doubled on success, quartered on failure) where each
// probe x_j +- step is followed by the same climb of x_o; a probe that reaches a higher x_o is an
// improving direction and is taken. The point is verified when every step has shrunk below 1e-6
// of its range with no improvement (a variable at a bound is probed only inwards).
// minimize = an output: the same compass search on every variable, a probe accepted when it is
// feasible and lowers the objective.
// Verification is local and finite-step: it rules out improving directions at the final step
// size, which is what an engineer can check by hand, not global optimality (the starts do that).

#include <functional>
#include <string>
#include <vector>

#include "sweeps/tuning.hpp"

namespace vmc {

struct PolishProblem {
  std::vector<double> lo, hi;      ///< the variables' bounds
  int objective_variable = -1;     ///< maximize this variable; -1: minimise the evaluated objective
  std::function<TunePoint(const std::vector<double>&)> evaluate;  ///< logs and counts its calls
  int max_evaluations = 5000;
};

struct VariableProbe {
  int variable = 0;
  std::string position;   ///< "lower bound", "upper bound" or "interior"
  double final_step = 0.0;  ///< the last probe step (in the variable's unit)
};

struct PolishResult {
  TunePoint best;
  double objective_before = 0.0;
  bool verified = false;            ///< every step shrank below 1e-6 of its range without improvement
  bool budget_exhausted = false;
  int evaluations = 0;
  /// maximize: what stops x_o at the result: constraint indices violated just past it, or -1 for x_o's bound.
  std::vector<int> blocking;
  std::vector<VariableProbe> probes;  ///< the variables the compass search probed
};

/// start must be feasible.
PolishResult polish(const PolishProblem& problem, const TunePoint& start);

}  // namespace vmc
