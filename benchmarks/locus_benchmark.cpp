// The pole locus of Figure 8-4 (w_v from 1 to 60), and a 12-joint MIMO locus.
// Run: build/benchmarks/vmc_benchmarks --benchmark_filter=Locus

#include <benchmark/benchmark.h>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/small_gain.hpp"
#include "models/linear/chapter8.hpp"

namespace {

using namespace vmc;

StateSpace chapterEightAt(double wv) {
  Chapter8Parameters c;
  c.wv = wv;
  return actualClosedLoopSystem(chapter8Problem(c));
}

/// solve_crossings: each crossing solved for (w_v, w) by Newton, as `vmc locus` does.
void LocusChapterEight(benchmark::State& state) {
  LocusOptions o;
  if (state.range(0) == 1) o.system_matrix = [](double wv) { return chapterEightAt(wv).A; };
  size_t points = 0;
  for (auto _ : state) {
    const Locus locus = computeLocus([](double wv) { return chapterEightAt(wv).poles(); }, o);
    points = locus.parameters.size();
    benchmark::DoNotOptimize(locus.rhp_crossings);
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(LocusChapterEight)->ArgName("solve_crossings")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void LocusMimoTwelveJoints(benchmark::State& state) {
  // 12 decoupled chapter-8 axes with spread bandwidths: 48 poles, the greedy matcher's regime.
  const auto problem = [](double scale) {
    LinearVmcProblem p;
    const int n = 12;
    p.robot = {10.0 * Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
    p.virtual_model.stiffness = Eigen::MatrixXd::Zero(n, n);
    p.virtual_model.damping = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      const double wv = scale * (1.0 + 0.1 * i);
      p.virtual_model.stiffness(i, i) = 10.0 * wv * wv;
      p.virtual_model.damping(i, i) = 2.0 * 0.7071 * wv * 10.0;
      p.actuators.push_back(seaNormalized(10.0, 30.0, 0.7071));
    }
    return p;
  };
  LocusOptions o;
  size_t points = 0;
  for (auto _ : state) {
    const Locus locus = computeLocus([&](double s) { return actualClosedLoopSystem(problem(s)).poles(); }, o);
    points = locus.parameters.size();
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(LocusMimoTwelveJoints)->Unit(benchmark::kMillisecond);

void SmallGainChapterEight(benchmark::State& state) {
  const LinearVmcProblem p = chapter8Problem({});
  for (auto _ : state) benchmark::DoNotOptimize(smallGainTest(p));
}
BENCHMARK(SmallGainChapterEight)->Unit(benchmark::kMillisecond);

}  // namespace
