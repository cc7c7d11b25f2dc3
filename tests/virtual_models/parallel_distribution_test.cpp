// The generic distribution of section 2.6 (eqs 2.11-2.23) on problems small enough to solve by
// hand, the planar dual-leg problem of eqs 3.9-3.16, random problems where the three methods must
// agree, and the error cases.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

#include "tests/mechanisms/printed_dual_leg.hpp"
#include "virtual_models/parallel_distribution.hpp"

namespace vmc {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> v) {
  VectorXd out(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

/// p one-dimensional paths, no natural constraints.
ParallelProblem scalarPaths(int p) {
  ParallelProblem pr;
  pr.n = 1;
  for (int i = 0; i < p; ++i) pr.paths.push_back({MatrixXd(0, 1), {}});
  pr.design.B = MatrixXd(0, p);
  pr.design.c = VectorXd(0);
  return pr;
}

TEST(ParallelDistribution, TwoScalarPathsShareEqually) {
  // f_2 = f_1 (B = [-1], c = 0) and f_1 + f_2 = F  =>  f_1 = f_2 = F / 2.
  ParallelProblem pr = scalarPaths(2);
  pr.design.dependent = {1};
  pr.design.B = MatrixXd::Constant(1, 1, -1.0);
  pr.design.c = VectorXd::Zero(1);
  EXPECT_EQ(pr.redundancy(), 1);
  const VectorXd F = vec({6.0});
  for (const VectorXd& f : {distributeSquare(pr, F), distributePartitioned(pr, F), distributePseudoInverse(pr, F)}) {
    ASSERT_EQ(f.size(), 2);
    EXPECT_NEAR(f(0), 3.0, 1e-14);
    EXPECT_NEAR(f(1), 3.0, 1e-14);
  }
}

TEST(ParallelDistribution, AffineDesignConstraintWithControlVariable) {
  // f_2 = 1 + 0.5 f_1 (c = 1, B = [-0.5]); f_1 + f_2 = 7  =>  1.5 f_1 = 6, f_1 = 4, f_2 = 3.
  ParallelProblem pr = scalarPaths(2);
  pr.design.dependent = {1};
  pr.design.B = MatrixXd::Constant(1, 1, -0.5);
  pr.design.c = vec({1.0});
  const VectorXd F = vec({7.0});
  for (const VectorXd& f : {distributeSquare(pr, F), distributePartitioned(pr, F), distributePseudoInverse(pr, F)}) {
    EXPECT_NEAR(f(0), 4.0, 1e-14);
    EXPECT_NEAR(f(1), 3.0, 1e-14);
  }
  // The dependent one may be the first path: f_1 = 1 + 0.5 f_2  =>  f_2 = 4, f_1 = 3.
  pr.design.dependent = {0};
  for (const VectorXd& f : {distributeSquare(pr, F), distributePartitioned(pr, F)}) {
    EXPECT_NEAR(f(0), 3.0, 1e-14);
    EXPECT_NEAR(f(1), 4.0, 1e-14);
  }
}

TEST(ParallelDistribution, PseudoInverseWithoutDesignConstraintsIsMinimumNorm) {
  // No design constraints: the minimum-norm split of F among p equal scalar paths is F / p each.
  ParallelProblem pr = scalarPaths(3);
  const VectorXd f = distributePseudoInverse(pr, vec({9.0}));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f(i), 3.0, 1e-14);
  // Two 2-D paths, the second unable to push along y (natural constraint f_y2 = 0), no design
  // constraints: f_y1 = F_y, and x is split evenly (minimum norm of f_x1^2 + f_x2^2 + f_y1^2).
  ParallelProblem q;
  q.n = 2;
  q.paths.push_back({MatrixXd(0, 2), {}});
  MatrixXd nat(1, 2);
  nat << 0.0, 1.0;
  q.paths.push_back({nat, {1}});
  q.design.B = MatrixXd(0, 3);
  q.design.c = VectorXd(0);
  EXPECT_EQ(q.redundancy(), 1);
  const VectorXd g = distributePseudoInverse(q, vec({4.0, -2.0}));
  EXPECT_NEAR(g(0), 2.0, 1e-14);
  EXPECT_NEAR(g(1), -2.0, 1e-14);
  EXPECT_NEAR(g(2), 2.0, 1e-14);
  EXPECT_NEAR(g(3), 0.0, 1e-14);
}

TEST(ParallelDistribution, NaturalConstraintEliminatesTheConstrainedForceSet) {
  // Two planar paths (f_x, f_z); path 2 can only push along its leg direction (1, 2): natural
  // constraint 2 f_x2 - f_z2 = 0 with f_z2 in the CFS.  Path 1 is unconstrained; design f_x1 = 0.
  // Then f_x2 = F_x, f_z2 = 2 F_x, f_z1 = F_z - 2 F_x.
  ParallelProblem pr;
  pr.n = 2;
  pr.paths.push_back({MatrixXd(0, 2), {}});
  MatrixXd nat(1, 2);
  nat << 2.0, -1.0;
  pr.paths.push_back({nat, {1}});
  // f^a = [f_x1, f_z1, f_x2]; r = 3 - 2 = 1; dependent f_x1 = 0 - 0 * (f_z1, f_x2).
  pr.design.dependent = {0};
  pr.design.B = MatrixXd::Zero(1, 2);
  pr.design.c = VectorXd::Zero(1);
  const VectorXd F = vec({3.0, 10.0});
  for (const VectorXd& f : {distributeSquare(pr, F), distributePartitioned(pr, F), distributePseudoInverse(pr, F)}) {
    EXPECT_NEAR(f(0), 0.0, 1e-14);
    EXPECT_NEAR(f(1), 4.0, 1e-14);
    EXPECT_NEAR(f(2), 3.0, 1e-14);
    EXPECT_NEAR(f(3), 6.0, 1e-14);
  }
  const MatrixXd K = constraintMatrix(pr);
  MatrixXd expected(4, 4);  // rows: the two sums, the natural constraint, the design constraint
  expected << 1, 0, 1, 0,  //
      0, 1, 0, 1,          //
      0, 0, 2, -1,         //
      1, 0, 0, 0;
  EXPECT_EQ(K, expected);
}

// ---------------------------------------------------------------- dual leg, eqs 3.9-3.16 --------

struct DualLeg {
  double A, B, C, D;  // eq 3.9
};

DualLeg dualLeg(double L1, double L2, double la, double lk, double ra, double rk) {
  return {-L1 * std::cos(la) - L2 * std::cos(la + lk), -L1 * std::sin(la) - L2 * std::sin(la + lk),
          -L1 * std::cos(ra) - L2 * std::cos(ra + rk), -L1 * std::sin(ra) - L2 * std::sin(ra + rk)};
}

/// n = 3 (f_x, f_z, f_theta) per leg; natural tau_a = A f_x + B f_z - f_theta = 0 (3.11-3.12), the
/// CFS being f_theta; design f_theta_l = f_theta_r (3.13) rewritten over f^a = [f_xl f_zl f_xr f_zr]
/// as A f_xl + B f_zl = C f_xr + D f_zr, with f_zr the RFS:
///   f_zr = (A f_xl + B f_zl - C f_xr) / D.
ParallelProblem dualLegProblem(const DualLeg& g) {
  ParallelProblem pr;
  pr.n = 3;
  MatrixXd nl(1, 3), nr(1, 3);
  nl << g.A, g.B, -1.0;
  nr << g.C, g.D, -1.0;
  pr.paths.push_back({nl, {2}});
  pr.paths.push_back({nr, {2}});
  pr.design.dependent = {3};
  pr.design.B.resize(1, 3);
  pr.design.B << -g.A / g.D, -g.B / g.D, g.C / g.D;
  pr.design.c = VectorXd::Zero(1);
  return pr;
}

TEST(ParallelDistribution, DualLegMatchesPrintedEq315AndItsConstraints) {
  // 3.15 turned out to be correct: the solver's forces equal it and both satisfy 3.10-3.13.
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> ang(-0.8, 0.8), knee(0.4, 1.6), u(-1.0, 1.0);
  for (int t = 0; t < 20; ++t) {
    const double L1 = 0.4, L2 = 0.45;
    const double la = 1.2 + 0.3 * ang(rng), ra = 1.9 + 0.3 * ang(rng);
    const double lk = -knee(rng), rk = -knee(rng);
    const DualLeg g = dualLeg(L1, L2, la, lk, ra, rk);
    if (std::abs(g.D) < 0.05 || std::abs(g.C * g.B - g.A * g.D) < 0.05) continue;
    const ParallelProblem pr = dualLegProblem(g);
    const VectorXd F = vec({10.0 * u(rng), 100.0 + 10.0 * u(rng), 5.0 * u(rng)});
    const VectorXd expected = testing::printedEq315(g.A, g.B, g.C, g.D) * F;
    // The printed solution satisfies the constraints 3.10-3.13 ...
    EXPECT_NEAR(expected(0) + expected(3), F(0), 1e-10);
    EXPECT_NEAR(expected(1) + expected(4), F(1), 1e-10);
    EXPECT_NEAR(expected(2) + expected(5), F(2), 1e-10);
    EXPECT_NEAR(g.A * expected(0) + g.B * expected(1) - expected(2), 0.0, 1e-10);
    EXPECT_NEAR(g.C * expected(3) + g.D * expected(4) - expected(5), 0.0, 1e-10);
    EXPECT_NEAR(expected(2), expected(5), 1e-12);
    // ... and the three solvers reproduce it.
    for (const VectorXd& f : {distributeSquare(pr, F), distributePartitioned(pr, F), distributePseudoInverse(pr, F)})
      EXPECT_LT((f - expected).norm(), 1e-10 * expected.norm()) << "t = " << t << "\n" << f.transpose() << "\n" << expected.transpose();
    // 3.17, first row: tau_lk = Q f_xl + R f_zl - f_theta_l with V = QB - RA = -L1 L2 sin(theta_lk).
    const double Q = -L2 * std::cos(la + lk), R = -L2 * std::sin(la + lk), V = Q * g.B - R * g.A;
    EXPECT_NEAR(V, -L1 * L2 * std::sin(lk), 1e-12);
    const double E = g.C * g.B - g.A * g.D;
    const double tau_lk = (g.C * V / E) * F(0) + (g.D * V / E) * F(1) + ((-V - Q * g.D + R * g.C) / (2 * E) - 0.5) * F(2);
    const VectorXd f = distributePartitioned(pr, F);
    EXPECT_NEAR(Q * f(0) + R * f(1) - f(2), tau_lk, 1e-9 * F.norm());
  }
}

// ---------------------------------------------------------------- random problems --------------

/// n = 4, three paths with 0, 1 and 2 natural constraints, random N, design constraints with
/// random B and c over the f^a; s = r (or fewer when s < r).
ParallelProblem randomProblem(std::mt19937& rng, int s) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto rnd = [&](int r, int c) {
    MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = u(rng);
    return m;
  };
  ParallelProblem pr;
  pr.n = 4;
  pr.paths.push_back({MatrixXd(0, 4), {}});
  pr.paths.push_back({rnd(1, 4), {2}});
  pr.paths.push_back({rnd(2, 4), {3, 0}});
  // |f^a| = 4 + 3 + 2 = 9, r = 5.
  std::vector<int> all = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  std::shuffle(all.begin(), all.end(), rng);
  pr.design.dependent.assign(all.begin(), all.begin() + s);
  pr.design.B = rnd(s, 9 - s);
  pr.design.c = rnd(s, 1);
  return pr;
}

void expectSatisfies(const ParallelProblem& pr, const VectorXd& f, const VectorXd& F, double tol) {
  VectorXd sum = VectorXd::Zero(pr.n);
  for (int i = 0; i < pr.p(); ++i) sum += f.segment(i * pr.n, pr.n);
  EXPECT_LT((sum - F).norm(), tol);
  std::vector<int> to_full;  // f^a index -> full index, built independently of the solver
  for (int i = 0; i < pr.p(); ++i) {
    EXPECT_LT((pr.paths[i].natural * f.segment(i * pr.n, pr.n)).norm(), tol) << "natural, path " << i;
    for (int k = 0; k < pr.n; ++k) {
      const auto& cfs = pr.paths[i].constrained_components;
      if (std::find(cfs.begin(), cfs.end(), k) == cfs.end()) to_full.push_back(i * pr.n + k);
    }
  }
  std::vector<int> indep;
  for (int j = 0; j < static_cast<int>(to_full.size()); ++j)
    if (std::find(pr.design.dependent.begin(), pr.design.dependent.end(), j) == pr.design.dependent.end())
      indep.push_back(j);
  for (size_t d = 0; d < pr.design.dependent.size(); ++d) {
    double rhs = pr.design.c(d);
    for (size_t j = 0; j < indep.size(); ++j) rhs -= pr.design.B(d, j) * f(to_full[indep[j]]);
    EXPECT_NEAR(f(to_full[pr.design.dependent[d]]), rhs, tol) << "design constraint " << d;
  }
}

TEST(ParallelDistribution, RandomProblemsAllMethodsAgree) {
  std::mt19937 rng(99);
  int checked = 0;
  for (int t = 0; t < 30; ++t) {
    const ParallelProblem pr = randomProblem(rng, 5);
    ASSERT_EQ(pr.redundancy(), 5);
    const VectorXd F = VectorXd::Random(4);
    VectorXd sq, pa, pi;
    try {
      sq = distributeSquare(pr, F);
      pa = distributePartitioned(pr, F);
      pi = distributePseudoInverse(pr, F);
    } catch (const std::domain_error&) {
      continue;  // an unlucky draw (nearly singular N^b or reduced matrix)
    }
    const double scale = 1.0 + sq.norm();
    // 1e-9 agreement is asked of well-conditioned draws only (cond(K) <= 1e3): the three methods
    // factor different matrices, so their round-off scales with different condition numbers.
    const Eigen::JacobiSVD<MatrixXd> svd(constraintMatrix(pr));
    const double cond = svd.singularValues()(0) / svd.singularValues()(svd.singularValues().size() - 1);
    if (cond > 1e3) continue;
    ++checked;
    EXPECT_LT((sq - pa).norm(), 1e-9 * scale) << "t = " << t;
    EXPECT_LT((sq - pi).norm(), 1e-9 * scale) << "t = " << t;
    expectSatisfies(pr, sq, F, 1e-9 * scale);
    expectSatisfies(pr, pa, F, 1e-9 * scale);
    // The square K of 2.12 maps the solution to [F; 0...; c].
    VectorXd rhs = VectorXd::Zero(12);
    rhs.head(4) = F;
    rhs.tail(5) = pr.design.c;
    EXPECT_LT((constraintMatrix(pr) * sq - rhs).norm(), 1e-9 * scale);
  }
  EXPECT_GT(checked, 20);
}

TEST(ParallelDistribution, RandomProblemsFewerDesignConstraints) {
  std::mt19937 rng(7);
  int checked = 0;
  for (int t = 0; t < 30; ++t) {
    const ParallelProblem pr = randomProblem(rng, 2);
    const VectorXd F = VectorXd::Random(4);
    VectorXd f;
    try {
      f = distributePseudoInverse(pr, F);
    } catch (const std::domain_error&) {
      continue;
    }
    ++checked;
    expectSatisfies(pr, f, F, 1e-9 * (1.0 + f.norm()));
  }
  EXPECT_GT(checked, 20);
}

TEST(ParallelDistribution, PartitionedIsInvariantToScalingOfNaturalConstraints) {
  // Regression: natural constraints are homogeneous (N_i f_i = 0), so scaling their rows changes
  // nothing. The singularity test on N^b was once an absolute determinant threshold, which
  // rejected N^b = 1e-5 I_3 (perfectly conditioned, det = 1e-15); it is now scale-free (rcond).
  ParallelProblem pr;
  pr.n = 6;
  const double scale = 1e-5;
  const std::array<Eigen::Vector3d, 3> feet = {Eigen::Vector3d(0.0, -0.3, -0.2), Eigen::Vector3d(0.25, 0.3, -0.2),
                                               Eigen::Vector3d(-0.25, 0.3, -0.2)};
  for (const Eigen::Vector3d& r : feet) {
    MatrixXd nat(3, 6);
    Eigen::Matrix3d rx;
    rx << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
    nat << -rx, Eigen::Matrix3d::Identity();  // n = r x f
    pr.paths.push_back({scale * nat, {3, 4, 5}});
  }
  // 3.31-3.33 over f^a = [f_x1 f_y1 f_z1 f_x2 ...]: f_x3 = f_x2, f_y3 = f_y2, f_y1 = 2 f_y2.
  pr.design.dependent = {6, 7, 1};
  pr.design.B = MatrixXd::Zero(3, 6);
  pr.design.B(0, 2) = -1.0;
  pr.design.B(1, 3) = -1.0;
  pr.design.B(2, 3) = -2.0;
  pr.design.c = VectorXd::Zero(3);
  const VectorXd F = vec({1.0, 2.0, 50.0, 0.5, -0.3, 0.2});
  const VectorXd sq = distributeSquare(pr, F);
  VectorXd pa;
  ASSERT_NO_THROW(pa = distributePartitioned(pr, F));
  EXPECT_LT((pa - sq).norm(), 1e-9 * sq.norm());
}

// ---------------------------------------------------------------- errors -----------------------

TEST(ParallelDistribution, WrongSizesThrowInvalidArgument) {
  ParallelProblem good = scalarPaths(2);
  good.design.dependent = {1};
  good.design.B = MatrixXd::Constant(1, 1, -1.0);
  good.design.c = VectorXd::Zero(1);
  const VectorXd F = vec({1.0});
  EXPECT_NO_THROW(distributeSquare(good, F));

  EXPECT_THROW(distributeSquare(good, vec({1.0, 2.0})), std::invalid_argument);        // F size
  EXPECT_THROW(distributePartitioned(good, vec({1.0, 2.0})), std::invalid_argument);
  EXPECT_THROW(distributePseudoInverse(good, vec({1.0, 2.0})), std::invalid_argument);

  ParallelProblem bad = good;
  bad.paths[0].natural = MatrixXd::Zero(1, 2);  // wrong column count
  bad.paths[0].constrained_components = {0};
  EXPECT_THROW(distributeSquare(bad, F), std::invalid_argument);

  bad = good;
  bad.paths[0].natural = MatrixXd::Ones(1, 1);  // a natural row without its CFS component
  EXPECT_THROW(distributePartitioned(bad, F), std::invalid_argument);

  bad = good;
  bad.paths[0].natural = MatrixXd::Ones(1, 1);
  bad.paths[0].constrained_components = {3};  // CFS index out of range
  EXPECT_THROW(distributeSquare(bad, F), std::invalid_argument);

  bad = good;
  bad.design.B = MatrixXd::Zero(1, 2);  // B must be s x (|f^a| - s) = 1 x 1
  EXPECT_THROW(distributeSquare(bad, F), std::invalid_argument);
  bad = good;
  bad.design.c = VectorXd::Zero(2);
  EXPECT_THROW(distributePartitioned(bad, F), std::invalid_argument);
  bad = good;
  bad.design.dependent = {5};  // index out of range of f^a
  EXPECT_THROW(distributePseudoInverse(bad, F), std::invalid_argument);

  bad = scalarPaths(2);  // more design constraints than r = 1
  bad.design.dependent = {0, 1};
  bad.design.B = MatrixXd(2, 0);
  bad.design.c = VectorXd::Zero(2);
  EXPECT_THROW(distributeSquare(bad, F), std::invalid_argument);

  bad = scalarPaths(2);  // s = 0 < r: only the pseudo-inverse applies
  EXPECT_THROW(distributeSquare(bad, F), std::invalid_argument);
  EXPECT_THROW(distributePartitioned(bad, F), std::invalid_argument);
  EXPECT_THROW(constraintMatrix(bad), std::invalid_argument);
  EXPECT_NO_THROW(distributePseudoInverse(bad, F));

  ParallelProblem empty;
  empty.n = 1;
  EXPECT_THROW(distributeSquare(empty, F), std::invalid_argument);
}

TEST(ParallelDistribution, SingularConstraintMatrixThrowsDomainError) {
  // f_2 = -f_1 contradicts f_1 + f_2 = F: K = [[1, 1], [1, 1]] is singular.
  ParallelProblem pr = scalarPaths(2);
  pr.design.dependent = {1};
  pr.design.B = MatrixXd::Constant(1, 1, 1.0);
  pr.design.c = VectorXd::Zero(1);
  const VectorXd F = vec({1.0});
  EXPECT_THROW(distributeSquare(pr, F), std::domain_error);
  EXPECT_THROW(distributePartitioned(pr, F), std::domain_error);
  EXPECT_THROW(distributePseudoInverse(pr, F), std::domain_error);
  // A CFS whose N^b block is zero (the constraint does not involve the chosen component).
  ParallelProblem q;
  q.n = 2;
  MatrixXd nat(1, 2);
  nat << 1.0, 0.0;
  q.paths.push_back({nat, {1}});
  q.paths.push_back({MatrixXd(0, 2), {}});
  q.design.dependent = {0};
  q.design.B = MatrixXd::Zero(1, 2);
  q.design.c = VectorXd::Zero(1);
  EXPECT_THROW(distributePartitioned(q, vec({1.0, 1.0})), std::domain_error);
  // Over-constrained: two scalar paths both naturally zero leave r = p d - n = -1; no force can be
  // distributed and the problem is rejected before any solve.
  ParallelProblem z;
  z.n = 1;
  z.paths.push_back({MatrixXd::Ones(1, 1), {0}});
  z.paths.push_back({MatrixXd::Ones(1, 1), {0}});
  z.design.B = MatrixXd(0, 0);
  z.design.c = VectorXd(0);
  EXPECT_EQ(z.redundancy(), -1);
  EXPECT_THROW(distributeSquare(z, F), std::invalid_argument);
  EXPECT_THROW(distributePseudoInverse(z, F), std::invalid_argument);
}

}  // namespace
}  // namespace vmc
