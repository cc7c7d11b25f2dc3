#pragma once
// Eigenvalues to (nearly) full relative accuracy: balance, QR, then polish.
//
// Eigen's EigenSolver does not balance. A closed-loop matrix whose rows span many decades (an
// SEA at 80 rad/s on a 12 kg mass: entries from 1 to 1e4) then loses digits: the chapter-8 CL'
// pole 0.2440802651 came out as 0.2440799339. Balancing (Parlett & Reinsch 1969, LAPACK gebal
// without permutations: a diagonal similarity by powers of 2, so it is exact) makes the QR
// iteration's normwise backward error small where it matters. Each eigenvalue is then polished by
// Newton's method on det(sI - A) of the original matrix, in long double:
//   s <- s - 1 / tr((sI - A)^-1)     (d/ds log det(sI - A) = tr((sI - A)^-1)),
// which converges quadratically to a simple eigenvalue; a step that would move an eigenvalue
// more than a quarter of the way to its nearest neighbour is refused (a multiple or tightly
// clustered eigenvalue is left as QR gave it).

#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "lti/polynomial.hpp"

namespace vmc {

/// D such that D^-1 A D has rows and columns of comparable 1-norms; entries are powers of 2.
Eigen::VectorXd balancingScales(const Eigen::MatrixXd& a);

/// Eigenvalues of the balanced matrix by Eigen's QR (unpolished): the seeds for the polishers.
Eigen::VectorXcd balancedEigenvalues(const Eigen::MatrixXd& a);
std::vector<Complex> balancedEigenvaluesList(const Eigen::MatrixXd& a);

/// Polishes each estimate (given it and the distance to its nearest neighbour), keeping real ones
/// real and conjugate pairs exactly conjugate (the partner is the conjugate of the polished one).
std::vector<Complex> polishEach(const Eigen::VectorXcd& estimates,
                                const std::function<Complex(Complex estimate, double guard)>& polish);

/// All eigenvalues of a real square matrix, balanced and polished as above. Complex pairs come out
/// exactly conjugate, real eigenvalues exactly real.
std::vector<Complex> accurateEigenvalues(const Eigen::MatrixXd& a);

/// Generalised eigenvalues of the pencil (a, b) as (alpha, beta) pairs, lambda = alpha / beta
/// (beta = 0: infinite). LAPACK's dggevx with balancing where the build has LAPACKE; else Eigen's
/// real QZ. Throws std::runtime_error when the QZ iteration does not converge (Eigen's does not on
/// some Hamiltonian pencils, where it used to return garbage silently).
struct GeneralizedEigenvalues {
  Eigen::VectorXcd alphas;
  Eigen::VectorXd betas;
};
GeneralizedEigenvalues generalizedEigenvalues(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

/// Newton on a real polynomial from a starting root estimate, in long double; returns the
/// estimate unchanged when Newton does not converge within a quarter of guard_distance.
Complex polishRoot(const Polynomial& p, Complex estimate, double guard_distance);

}  // namespace vmc
