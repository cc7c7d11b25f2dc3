#pragma once
// The Jacobian the implicit integrators (CVODE, ARKODE's DIRKs, the Rosenbrock-W method) share:
// the right-hand side's own or difference quotients, cached across the restarts of a sampled
// controller.

#include <limits>

#include <Eigen/Dense>

#include "simulation/engine/integrator.hpp"

namespace vmc {

/// A Jacobian of the right-hand side, by difference quotients as CVODE's and ARKODE's own dense DQ
/// (column j perturbed by sqrt(u) max(|y_j|, 1/w_j), w the error weights) unless the right-hand
/// side gives its own, cached so that the first request after a restart can be answered without
/// n evaluations.
///
/// Why: a sampled controller restarts the integrator every tick; the dynamics barely change over a
/// tick, so the first request after a restart is answered from a cache younger than max_age_s
/// computed in the same discrete mode (contact set, controller state). Any other request (a
/// convergence failure, the integrator's own refresh schedule) gets a freshly computed one.
class JacobianCache {
 public:
  using ConstState = Integrator::ConstState;
  /// jacobian: the right-hand side's own (Integrator::Jacobian); empty: difference quotients.
  JacobianCache(int n, double max_age_s, Integrator::Jacobian jacobian)
      : n_(n), max_age_s_(max_age_s), jacobian_(std::move(jacobian)), yp_(n), fp_(n) {}
  /// The integrator restarted in `mode`: the next request may reuse the cache.
  void restarted(long mode) {
    mode_ = mode;
    fresh_restart_ = true;
  }
  /// The Jacobian at (t, y), f(t, y) = fy, into matrix() (no copy): the cached one for the first
  /// request after a restart when it may be reused, else a fresh one. Returns 0, or -1 when it is
  /// not finite or the right-hand side failed on a perturbed state.
  int update(double t, ConstState y, ConstState fy, ConstState error_weights, const Integrator::Rhs& rhs);
  /// The Jacobian of the last update().
  const Eigen::MatrixXd& matrix() const { return cached_; }
  /// Changes whenever matrix() does (each evaluation; a reuse keeps it).
  long version() const { return evals_; }
  long evaluations() const { return evals_; }
  /// Evaluations by difference quotients (n right-hand sides each).
  long differenceQuotientEvaluations() const { return jacobian_ ? 0 : evals_; }
  long reuses() const { return reuses_; }

 private:
  /// A fresh Jacobian into cached_ (sized n x n): 0, or the failure of a right-hand side.
  int evaluate(double t, ConstState y, ConstState fy, ConstState error_weights, const Integrator::Rhs& rhs);

  int n_;
  double max_age_s_;
  Integrator::Jacobian jacobian_;
  Eigen::VectorXd yp_, fp_;
  Eigen::MatrixXd cached_;
  double cached_time_ = -std::numeric_limits<double>::infinity();
  long cached_mode_ = -1, mode_ = 0, evals_ = 0, reuses_ = 0;
  bool fresh_restart_ = false;
};

}  // namespace vmc
