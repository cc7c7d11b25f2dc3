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
// Right-half-plane crossings are brackets of a sign change of max Re(pole), bisected; when the
// closed-loop matrix A(p) is given (LocusOptions::system_matrix) each crossing is then solved for
// directly: the pair (p, w) with det(jw I - A(p)) = 0, by Newton's method on
//   log det(sI - A(p)):  d/ds = tr((sI - A)^-1),  d/dp = -tr((sI - A)^-1 dA/dp)
// (dA/dp by a central difference, exact for the affine dependence most parameters have), in
// long double on the balanced matrix. The root does not depend on the bracket it started from, so
// the crossing is the same whatever the locus range (a bisection on max Re(pole) inherits the
// eigenvalue solver's error, up to 1e-7 relative before the poles were polished).

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "lti/polynomial.hpp"

namespace vmc {

using PoleFunction = std::function<std::vector<Complex>(double parameter)>;
/// The state matrix whose eigenvalues are the poles, as a function of the parameter.
using SystemMatrixFunction = std::function<Eigen::MatrixXd(double parameter)>;

struct LocusOptions {
  double from = 1.0, to = 60.0;
  double max_move_fraction = 0.02;
  double pole_scale = 1e-3;   ///< absolute floor for the movement scale (rad/s)
  double min_step_fraction = 1e-9;
  int max_points = 20000;
  SystemMatrixFunction system_matrix;  ///< optional: solve each crossing for (p, w) directly (above)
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

/// Newton on (p, w) from (p0, w0) for det(jw I - A(p)) = 0 (w0 = 0: a real pole crossing at s = 0,
/// solved in p alone). Returns p0 when Newton does not converge inside [p_lo, p_hi].
double solveCrossing(const SystemMatrixFunction& a_of, double p0, double w0, double p_lo, double p_hi);

}  // namespace vmc
