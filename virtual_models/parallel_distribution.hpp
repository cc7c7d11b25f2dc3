#pragma once
// Splitting one generalized force among the serial paths of a parallel virtual component
// (thesis section 2.6): p paths act on one action frame {B}; path i applies f_i (n components,
// in {O}), and
//   sum_i f_i = F                                   (2.11)
//   N_i f_i = 0     natural constraints, l_i rows   (unactuated joints, point feet)
//   design constraints, explicit form (2.17 / 2.20): f_dep = c - B f_indep
// where the design constraints are written over the stacked *unconstrained* components f^a
// (path-major; see constrained_components), as the partitioned method needs.
//
// Three solvers, equal wherever they all apply (tested):
//  (a) distributeSquare:        the square constraint matrix K of 2.12-2.13, one (p n)x(p n) LU.
//  (b) distributePartitioned:   MFS / RFS / CFS of 2.14-2.19: p l x l solves and one n x n solve,
//                               O(p l^3 + n^3) (plus O(n^2 r) to form A^m - A^r B).
//  (c) distributePseudoInverse: fewer design constraints (s < r), 2.20-2.23: the minimum-norm
//                               solution A^+ b (computed by complete orthogonal decomposition,
//                               not by forming A A^T, which would square the condition number).

#include <vector>

#include <Eigen/Dense>

namespace vmc {

struct ParallelPath {
  Eigen::MatrixXd natural;                 ///< N_i, l_i x n (may have 0 rows)
  std::vector<int> constrained_components; ///< l_i indices into f_i forming f^{ib} (the CFS); N_i^b must be invertible
};

struct DesignConstraints {
  /// Indices into the stacked unconstrained components f^a = [f^{1a}; ...; f^{pa}] (each f^{ia}
  /// lists f_i's components not in constrained_components, in increasing order) that the
  /// constraints determine: the RFS of 2.17 (s = r) or f^{r2} of 2.20 (s < r).
  std::vector<int> dependent;
  /// s x (size(f^a) - s): f_dep = c - B f_indep, f_indep being the remaining f^a components in order
  /// (for s = r these are the MFS of 2.17).
  Eigen::MatrixXd B;
  Eigen::VectorXd c;
};

struct ParallelProblem {
  int n = 0;                       ///< dimension of the generalized force
  std::vector<ParallelPath> paths; ///< p paths
  DesignConstraints design;

  int p() const { return static_cast<int>(paths.size()); }
  int unconstrainedCount() const;  ///< size of f^a: sum_i (n - l_i)
  int redundancy() const { return unconstrainedCount() - n; }  ///< r = p d - n
  /// Throws std::invalid_argument naming what does not fit.
  void validate() const;
};

/// Every path's force, stacked [f_1; ...; f_p] (p n values, in {O}).
Eigen::VectorXd distributeSquare(const ParallelProblem& problem, const Eigen::VectorXd& F);
Eigen::VectorXd distributePartitioned(const ParallelProblem& problem, const Eigen::VectorXd& F);
Eigen::VectorXd distributePseudoInverse(const ParallelProblem& problem, const Eigen::VectorXd& F);

/// Design constraints given implicitly, D f = 0 over the stacked forces f = [f_1; ...; f_p] (e.g.
/// equal joint torques, tau_a - tau_b = 0), in the explicit form of 2.17 / 2.20 that the solvers
/// take: f is replaced by f^a through the natural constraints (f^{ib} = -(N^b)^-1 N^a f^{ia}, 2.15)
/// and the dependent components are chosen by full pivoting. `problem`'s own design is ignored.
/// Throws std::domain_error when D's rows are dependent on the constraint manifold.
DesignConstraints explicitDesignConstraints(const ParallelProblem& problem, const Eigen::MatrixXd& D);

/// The stacked forces f from the unconstrained components f^a (2.15 path by path): for one path
/// with natural constraints, the force whose free components the caller sets.
Eigen::VectorXd forcesFromUnconstrained(const ParallelProblem& problem, const Eigen::VectorXd& fa);

/// The square matrix K of eq 2.12 (rows: the n sums, the natural constraints path by path, the
/// design constraints); exposed for reports and tests.
Eigen::MatrixXd constraintMatrix(const ParallelProblem& problem);

}  // namespace vmc
