#pragma once
// A Rosenbrock-W method: linearly implicit, one linear solve per stage and no Newton iteration.
//
// Why one of our own: the ESDIRKs of ARKODE spend their time in Newton iterations (about 2.3 per
// implicit stage on Stupid Walking's friction) and SUNDIALS has no Rosenbrock method. A W-method
// keeps its order with any approximation W of the Jacobian (Rang and Angermann 2005), so the
// cached, lagged Jacobian of a sampled controller's ticks (JacobianCache) costs it no accuracy,
// only, where W is far from the true Jacobian, stability, which the error test guards.

#include <memory>

#include "simulation/engine/integrator.hpp"

namespace vmc {

/// The method's coefficients in the form of Hairer and Wanner (Solving ODEs II, IV.7 (7.4)):
///   (I - h gamma W) k_i = h f(t + alpha_i h, y + sum_{j<i} alpha_ij k_j) + h W sum_{j<i} gamma_ij k_j,
///   y_next = y + sum_i b_i k_i, the embedded solution with b_hat.
/// W's t-column is taken as zero (the method is a W-method: any W keeps its order), so a
/// non-autonomous right-hand side needs no d f / d t.
struct RosenbrockTable {
  static constexpr int kStages = 4;
  double gamma = 0.0;                             ///< the diagonal gamma_ii
  double alpha[kStages][kStages] = {};            ///< strictly lower
  double gamma_below[kStages][kStages] = {};      ///< gamma_ij, strictly lower
  double b[kStages] = {}, b_hat[kStages] = {};
  int embedded_order = 0;  ///< of b_hat: the error estimate's exponent is 1 / (embedded_order + 1)
};

/// ROS34PW2 of J. Rang and L. Angermann, "New Rosenbrock W-methods of order 3 for partial
/// differential algebraic equations of index 1", BIT 45 (2005) 761-787: 4 stages, order 3 with an
/// embedded 2, a W-method, L-stable, stiffly accurate (b_i = alpha_4i + gamma_4i, alpha_4 = 1).
/// The W-method order conditions are checked in tests/simulation/rosenbrock_test.cpp.
const RosenbrockTable& ros34pw2();

std::unique_ptr<Integrator> makeRosenbrock(const RosenbrockTable& table, const std::string& name, int n, int n_roots,
                                           Integrator::Rhs rhs, Integrator::Roots roots, const IntegratorOptions& options,
                                           Integrator::Jacobian jacobian);

}  // namespace vmc
