#include "virtual_models/parallel_distribution.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace vmc {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

/// The components of path i not in its CFS, in increasing order.
std::vector<int> freeComponents(const ParallelPath& path, int n) {
  std::vector<bool> constrained(n, false);
  for (int k : path.constrained_components) constrained[k] = true;
  std::vector<int> free;
  for (int k = 0; k < n; ++k)
    if (!constrained[k]) free.push_back(k);
  return free;
}

/// Where each stacked f^a index sits in the full stacked f.
std::vector<int> unconstrainedToFull(const ParallelProblem& problem) {
  std::vector<int> map;
  for (int i = 0; i < problem.p(); ++i)
    for (int k : freeComponents(problem.paths[i], problem.n)) map.push_back(i * problem.n + k);
  return map;
}

std::vector<int> independentIndices(const ParallelProblem& problem) {
  std::vector<bool> is_dependent(problem.unconstrainedCount(), false);
  for (int j : problem.design.dependent) is_dependent[j] = true;
  std::vector<int> indep;
  for (int j = 0; j < problem.unconstrainedCount(); ++j)
    if (!is_dependent[j]) indep.push_back(j);
  return indep;
}

/// For path i: f^{ib} = -(N^b)^-1 N^a f^{ia} (2.15); returns -(N^b)^-1 N^a (l x d).
MatrixXd constrainedFromFree(const ParallelPath& path, int n) {
  const std::vector<int> free = freeComponents(path, n);
  const int l = static_cast<int>(path.constrained_components.size());
  if (l == 0) return MatrixXd(0, static_cast<int>(free.size()));
  MatrixXd nb(l, l), na(l, static_cast<int>(free.size()));
  for (int j = 0; j < l; ++j) nb.col(j) = path.natural.col(path.constrained_components[j]);
  for (size_t j = 0; j < free.size(); ++j) na.col(j) = path.natural.col(free[j]);
  // Natural constraints N f = 0 are unchanged by scaling a row, so the test must be scale-free:
  // the reciprocal condition number, not the determinant.
  const auto lu = nb.partialPivLu();
  if (!(lu.rcond() > 1e-12))
    throw std::domain_error("partitioned distribution: the natural-constraint block N^b of the chosen CFS is singular");
  return -lu.solve(na);
}

/// M_i = P_a + P_b (-(N^b)^-1 N^a): the contribution of f^{ia} to the sum of 2.11 (n x d).
MatrixXd sumContribution(const ParallelPath& path, int n) {
  const std::vector<int> free = freeComponents(path, n);
  const MatrixXd cfs = constrainedFromFree(path, n);
  MatrixXd m = MatrixXd::Zero(n, static_cast<int>(free.size()));
  for (size_t j = 0; j < free.size(); ++j) m(free[j], j) = 1.0;
  for (size_t j = 0; j < path.constrained_components.size(); ++j) m.row(path.constrained_components[j]) += cfs.row(j);
  return m;
}

VectorXd assemble(const ParallelProblem& problem, const VectorXd& fa) {
  VectorXd f = VectorXd::Zero(problem.p() * problem.n);
  int offset = 0;
  for (int i = 0; i < problem.p(); ++i) {
    const ParallelPath& path = problem.paths[i];
    const std::vector<int> free = freeComponents(path, problem.n);
    const VectorXd fia = fa.segment(offset, static_cast<int>(free.size()));
    const VectorXd fib = constrainedFromFree(path, problem.n) * fia;
    for (size_t j = 0; j < free.size(); ++j) f(i * problem.n + free[j]) = fia(j);
    for (size_t j = 0; j < path.constrained_components.size(); ++j) f(i * problem.n + path.constrained_components[j]) = fib(j);
    offset += static_cast<int>(free.size());
  }
  return f;
}

/// A^m (n x |indep|) and A^r (n x s) of 2.18 / 2.21: the sum map split by independent/dependent.
void splitSumMap(const ParallelProblem& problem, MatrixXd& a_indep, MatrixXd& a_dep) {
  MatrixXd a(problem.n, problem.unconstrainedCount());
  int offset = 0;
  for (const ParallelPath& path : problem.paths) {
    const MatrixXd m = sumContribution(path, problem.n);
    a.middleCols(offset, m.cols()) = m;
    offset += static_cast<int>(m.cols());
  }
  const std::vector<int> indep = independentIndices(problem);
  a_indep.resize(problem.n, static_cast<int>(indep.size()));
  a_dep.resize(problem.n, static_cast<int>(problem.design.dependent.size()));
  for (size_t j = 0; j < indep.size(); ++j) a_indep.col(j) = a.col(indep[j]);
  for (size_t j = 0; j < problem.design.dependent.size(); ++j) a_dep.col(j) = a.col(problem.design.dependent[j]);
}

VectorXd unconstrainedFromIndependent(const ParallelProblem& problem, const VectorXd& f_indep) {
  VectorXd fa(problem.unconstrainedCount());
  const std::vector<int> indep = independentIndices(problem);
  for (size_t j = 0; j < indep.size(); ++j) fa(indep[j]) = f_indep(j);
  const VectorXd dep = problem.design.c - problem.design.B * f_indep;  // 2.17 / 2.20
  for (size_t j = 0; j < problem.design.dependent.size(); ++j) fa(problem.design.dependent[j]) = dep(j);
  return fa;
}

void checkForce(const ParallelProblem& problem, const VectorXd& F) {
  problem.validate();
  if (F.size() != problem.n)
    throw std::invalid_argument("distribution: F has " + std::to_string(F.size()) + " components, expected " +
                                std::to_string(problem.n));
}

}  // namespace

int ParallelProblem::unconstrainedCount() const {
  int count = 0;
  for (const ParallelPath& path : paths) count += n - static_cast<int>(path.constrained_components.size());
  return count;
}

void ParallelProblem::validate() const {
  if (n < 1 || paths.empty()) throw std::invalid_argument("distribution: need n >= 1 and at least one path");
  for (int i = 0; i < p(); ++i) {
    const ParallelPath& path = paths[i];
    const std::string name = "path " + std::to_string(i + 1);
    if (path.natural.cols() != n) throw std::invalid_argument(name + ": natural constraints need " + std::to_string(n) + " columns");
    if (static_cast<int>(path.constrained_components.size()) != path.natural.rows())
      throw std::invalid_argument(name + ": one constrained component per natural constraint is needed");
    for (int k : path.constrained_components)
      if (k < 0 || k >= n) throw std::invalid_argument(name + ": constrained component index out of range");
  }
  const int s = static_cast<int>(design.dependent.size());
  if (s > redundancy()) throw std::invalid_argument("distribution: more design constraints than redundancies r = " + std::to_string(redundancy()));
  if (design.B.rows() != s || design.B.cols() != unconstrainedCount() - s || design.c.size() != s)
    throw std::invalid_argument("distribution: design constraint B must be s x (|f^a| - s) and c of size s");
  for (int j : design.dependent)
    if (j < 0 || j >= unconstrainedCount()) throw std::invalid_argument("distribution: dependent index out of range");
}

MatrixXd constraintMatrix(const ParallelProblem& problem) {
  problem.validate();
  const int n = problem.n, size = problem.p() * n;
  if (static_cast<int>(problem.design.dependent.size()) != problem.redundancy())
    throw std::invalid_argument("square distribution: needs exactly r = " + std::to_string(problem.redundancy()) +
                                " design constraints, got " + std::to_string(problem.design.dependent.size()));
  MatrixXd k = MatrixXd::Zero(size, size);
  int row = 0;
  for (int i = 0; i < problem.p(); ++i) k.block(0, i * n, n, n).setIdentity();  // 2.11
  row = n;
  for (int i = 0; i < problem.p(); ++i) {  // natural constraints
    const MatrixXd& nat = problem.paths[i].natural;
    k.block(row, i * n, nat.rows(), n) = nat;
    row += static_cast<int>(nat.rows());
  }
  // design constraints f_dep + B f_indep = c, mapped from f^a indices to full indices
  const std::vector<int> to_full = unconstrainedToFull(problem);
  const std::vector<int> indep = independentIndices(problem);
  for (size_t d = 0; d < problem.design.dependent.size(); ++d, ++row) {
    k(row, to_full[problem.design.dependent[d]]) = 1.0;
    for (size_t j = 0; j < indep.size(); ++j) k(row, to_full[indep[j]]) += problem.design.B(d, j);
  }
  return k;
}

DesignConstraints explicitDesignConstraints(const ParallelProblem& problem, const MatrixXd& D) {
  const int n = problem.n, na = problem.unconstrainedCount(), s = static_cast<int>(D.rows());
  if (D.cols() != problem.p() * n)
    throw std::invalid_argument("design constraints: D needs " + std::to_string(problem.p() * n) + " columns");
  // f = S f^a: the identity on each path's free components, 2.15 on its constrained ones.
  MatrixXd S = MatrixXd::Zero(problem.p() * n, na);
  int offset = 0;
  for (int i = 0; i < problem.p(); ++i) {
    const ParallelPath& path = problem.paths[i];
    const std::vector<int> free = freeComponents(path, n);
    const MatrixXd cfs = constrainedFromFree(path, n);
    for (size_t j = 0; j < free.size(); ++j) S(i * n + free[j], offset + static_cast<int>(j)) = 1.0;
    for (size_t k = 0; k < path.constrained_components.size(); ++k)
      S.row(i * n + path.constrained_components[k]).segment(offset, free.size()) = cfs.row(static_cast<int>(k));
    offset += static_cast<int>(free.size());
  }
  DesignConstraints design;
  design.c = VectorXd::Zero(s);
  if (s == 0) {
    design.B = MatrixXd(0, na);
    return design;
  }
  const MatrixXd da = D * S;  // D_a f^a = 0
  const Eigen::FullPivLU<MatrixXd> lu(da);
  if (lu.rank() < s) throw std::domain_error("design constraints: the equations are dependent once the natural constraints hold");
  std::vector<bool> is_dependent(na, false);
  for (int k = 0; k < s; ++k) {
    design.dependent.push_back(lu.permutationQ().indices()(k));
    is_dependent[design.dependent.back()] = true;
  }
  MatrixXd d_dep(s, s), d_indep(s, na - s);
  for (int k = 0; k < s; ++k) d_dep.col(k) = da.col(design.dependent[k]);
  for (int j = 0, col = 0; j < na; ++j)
    if (!is_dependent[j]) d_indep.col(col++) = da.col(j);
  // D_dep f_dep + D_indep f_indep = 0  =>  f_dep = -B f_indep with B = D_dep^-1 D_indep.
  design.B = d_dep.partialPivLu().solve(d_indep);
  return design;
}

VectorXd forcesFromUnconstrained(const ParallelProblem& problem, const VectorXd& fa) {
  if (fa.size() != problem.unconstrainedCount())
    throw std::invalid_argument("distribution: f^a has " + std::to_string(fa.size()) + " components, expected " +
                                std::to_string(problem.unconstrainedCount()));
  return assemble(problem, fa);
}

VectorXd distributeSquare(const ParallelProblem& problem, const VectorXd& F) {
  checkForce(problem, F);
  const MatrixXd k = constraintMatrix(problem);
  VectorXd rhs = VectorXd::Zero(k.rows());
  rhs.head(problem.n) = F;
  rhs.tail(problem.design.c.size()) = problem.design.c;
  const auto lu = k.fullPivLu();
  if (!lu.isInvertible()) throw std::domain_error("square distribution: the constraint matrix K is singular");
  return lu.solve(rhs);
}

VectorXd distributePartitioned(const ParallelProblem& problem, const VectorXd& F) {
  checkForce(problem, F);
  if (static_cast<int>(problem.design.dependent.size()) != problem.redundancy())
    throw std::invalid_argument("partitioned distribution: needs exactly r = " + std::to_string(problem.redundancy()) +
                                " design constraints (use the pseudo-inverse for fewer)");
  MatrixXd a_m, a_r;
  splitSumMap(problem, a_m, a_r);
  // (A^m - A^r B) f^m = F - A^r c   (2.19)
  const MatrixXd reduced = a_m - a_r * problem.design.B;
  const auto lu = reduced.partialPivLu();
  if (!(std::abs(lu.determinant()) > 0.0) || lu.rcond() < 1e-13)
    throw std::domain_error("partitioned distribution: A^m - A^r B is singular for this choice of force sets");
  const VectorXd f_m = lu.solve(F - a_r * problem.design.c);
  return assemble(problem, unconstrainedFromIndependent(problem, f_m));
}

VectorXd distributePseudoInverse(const ParallelProblem& problem, const VectorXd& F) {
  checkForce(problem, F);
  MatrixXd a_free, a_dep;
  splitSumMap(problem, a_free, a_dep);
  // [A^m - A^{r2} B^1, A^{r1} - A^{r2} B^2] [f^m; f^{r1}] = F - A^{r2} c   (2.22)
  const MatrixXd a = a_free - a_dep * problem.design.B;
  // The minimum-norm solution A^+ b with A^+ = A^T (A A^T)^-1 (2.23), computed by a complete
  // orthogonal decomposition of A instead: the same solution, without squaring cond(A) as forming
  // A A^T would.
  const Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(a);
  if (cod.rank() < problem.n) throw std::domain_error("pseudo-inverse distribution: A has rank < n (F not reachable)");
  const VectorXd f_free = cod.solve(F - a_dep * problem.design.c);
  return assemble(problem, unconstrainedFromIndependent(problem, f_free));
}

}  // namespace vmc
