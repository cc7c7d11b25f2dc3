#pragma once
// Loci of all poles as one scalar parameter moves (generalised root locus).
//
// The parameter is stepped adaptively (in log(p) when the range is positive and spans more than
// a decade, linearly otherwise): a step is accepted only when no pole moves by more than
// max_move_fraction of max(|pole|, pole_scale), halved otherwise and enlarged after easy steps,
// so branches stay continuous through fast motion such as break-away points, where the poles'
// speed is unbounded. Poles are matched between steps by minimum total squared distance
// (optimal assignment for up to 9 poles, greedy beyond). Break points, where a pair of real
// poles meets and leaves the real axis, are located by bisection and included as points.
// Right-half-plane crossings are brackets of a sign change of max Re(pole), refined by bisection
// to a relative width of 1e-12.

#include <functional>
#include <string>
#include <vector>

#include "analysis/lti/polynomial.hpp"

namespace vmc {

using PoleFunction = std::function<std::vector<Complex>(double parameter)>;

struct LocusOptions {
  double from = 1.0, to = 60.0;
  double max_move_fraction = 0.02;
  double pole_scale = 1e-3;   ///< absolute floor for the movement scale (rad/s)
  double min_step_fraction = 1e-9;
  int max_points = 20000;
};

struct LocusPoint {
  double parameter;
  Complex pole;
};

struct Locus {
  std::vector<double> parameters;              ///< accepted parameter values, in order
  std::vector<std::vector<LocusPoint>> branches;  ///< one per pole, continuous
  std::vector<double> rhp_crossings;           ///< parameters where max Re(pole) changes sign
  std::vector<double> break_points;            ///< parameters where real poles meet
};

Locus computeLocus(const PoleFunction& poles_at, const LocusOptions& options);

/// Reorders `next` so that next[i] continues current[i].
std::vector<Complex> matchPoles(const std::vector<Complex>& current, std::vector<Complex> next);

/// The parameter in [a, b] where g changes sign (g(a), g(b) of opposite signs), to rel 1e-12.
double bisectSignChange(const std::function<double(double)>& g, double a, double b);

}  // namespace vmc
