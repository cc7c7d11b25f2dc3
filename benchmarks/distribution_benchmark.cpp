// Section 2.6.1's claim: the partitioned force sets (eqs 2.14-2.19, O(p l^3 + n^3)) beat inverting
// the square constraint matrix K (eq 2.13, (p n) x (p n), O(p^3 n^3)) as the number of paths grows.
// The thesis's millipede: n = 6, p legs with 2 joints each and point feet, so l = 4 natural
// constraints per leg (3: no moment at the foot, n = r_i x f; 1: a 2-joint leg moving in a vertical
// plane with normal g_i cannot resist a foot force out of that plane, g_i . f = 0), d = 2
// (f_x, f_z free; CFS = {f_y, n_x, n_y, n_z}, N^b invertible as long as g_i has a y component), and
// r = 2 p - 6 design constraints.
//
// Design constraints (simple and well posed): the MFS is legs 1-3's (f_x, f_z); every further leg
// j copies the (f_x, f_z) of leg ((j - 1) mod 3) + 1, i.e. f_x,j = f_x,k and f_z,j = f_z,k (c = 0).
// The legs then act as three groups whose summed 6 x 2 contributions form A^m - A^r B (6 x 6),
// invertible for generic geometry.
//
// Geometry: feet along two rows under the body, x_j = 0.1 (j / 2) + U(-0.03, 0.03) m,
// y_j = +-0.15 + U(-0.03, 0.03) m, z_j = -0.2 + U(-0.03, 0.03) m; leg-plane yaw psi_j = U(-1, 1) rad
// (so |g_y| = cos psi >= 0.54); seed 42.  Each run checks that both methods agree before timing.
//
// Run: build/benchmarks/vmc_benchmarks --benchmark_filter=Distribution

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "virtual_models/parallel_distribution.hpp"

namespace {

using namespace vmc;
using Eigen::MatrixXd;
using Eigen::VectorXd;

ParallelProblem millipede(int p) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03), yaw(-1.0, 1.0);
  ParallelProblem pr;
  pr.n = 6;
  for (int j = 0; j < p; ++j) {
    const Eigen::Vector3d r(0.1 * (j / 2) + jitter(rng), (j % 2 == 0 ? 0.15 : -0.15) + jitter(rng), -0.2 + jitter(rng));
    const double psi = yaw(rng);
    MatrixXd nat = MatrixXd::Zero(4, 6);
    Eigen::Matrix3d rx;
    rx << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
    nat.block(0, 0, 3, 3) = -rx;  // n - r x f = 0
    nat.block(0, 3, 3, 3).setIdentity();
    nat(3, 0) = -std::sin(psi);  // g . f = 0, g = (-sin psi, cos psi, 0)
    nat(3, 1) = std::cos(psi);
    pr.paths.push_back({nat, {1, 3, 4, 5}});
  }
  // f^a = [f_x1 f_z1 f_x2 f_z2 ...]; dependent: every component of legs 4..p.
  const int s = 2 * p - 6;
  pr.design.B = MatrixXd::Zero(s, 6);
  pr.design.c = VectorXd::Zero(s);
  for (int d = 0; d < s; ++d) {
    const int index = 6 + d, leg = index / 2, component = index % 2;
    pr.design.dependent.push_back(index);
    pr.design.B(d, 2 * (leg % 3) + component) = -1.0;  // f_dep = f_copied
  }
  return pr;
}

VectorXd wrench() {
  VectorXd F(6);
  F << 5.0, -3.0, 400.0, 2.0, -8.0, 1.0;
  return F;
}

bool agree(const ParallelProblem& pr) {
  const VectorXd a = distributeSquare(pr, wrench()), b = distributePartitioned(pr, wrench());
  return (a - b).norm() <= 1e-8 * a.norm();
}

using Distributor = VectorXd (*)(const ParallelProblem&, const VectorXd&);

/// One benchmark body for both methods, so that they are timed on the very same problems.
void timeDistribution(benchmark::State& state, Distributor distribute) {
  const int p = static_cast<int>(state.range(0));
  const ParallelProblem pr = millipede(p);
  if (!agree(pr)) {
    state.SkipWithError("square and partitioned disagree");
    return;
  }
  const VectorXd F = wrench();
  for (auto _ : state) benchmark::DoNotOptimize(distribute(pr, F));
  state.SetComplexityN(p);
  state.counters["K_size"] = 6.0 * p;
}

void DistributionSquare(benchmark::State& state) { timeDistribution(state, distributeSquare); }
void DistributionPartitioned(benchmark::State& state) { timeDistribution(state, distributePartitioned); }

BENCHMARK(DistributionSquare)->Arg(3)->Arg(6)->Arg(12)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond)->Complexity();
BENCHMARK(DistributionPartitioned)->Arg(3)->Arg(6)->Arg(12)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond)->Complexity();

}  // namespace
