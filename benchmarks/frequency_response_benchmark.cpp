// Frequency responses on 10^4 frequencies: SISO (chapter 8 CL'), and a 12x12 MIMO system.
// Run: build/benchmarks/vmc_benchmarks --benchmark_filter=Frequency

#include <random>

#include <benchmark/benchmark.h>

#include "analysis/lti/frequency_response.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "models/linear/chapter8.hpp"

namespace {

using namespace vmc;

const std::vector<double>& grid() {
  static const std::vector<double> w = logspace(1e-2, 1e4, 10000);
  return w;
}

StateSpace randomStableMimo(int states, int io, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  StateSpace s{Eigen::MatrixXd(states, states), Eigen::MatrixXd(states, io), Eigen::MatrixXd(io, states),
               Eigen::MatrixXd(io, io)};
  for (auto* m : {&s.A, &s.B, &s.C, &s.D})
    for (int i = 0; i < m->rows(); ++i)
      for (int j = 0; j < m->cols(); ++j) (*m)(i, j) = n(rng);
  // Shift the spectrum into the left half plane.
  const double shift = Eigen::EigenSolver<Eigen::MatrixXd>(s.A, false).eigenvalues().real().maxCoeff() + 1.0;
  s.A -= shift * Eigen::MatrixXd::Identity(states, states);
  return s;
}

void FrequencyResponseSisoStateSpace(benchmark::State& state) {
  const StateSpace cl = actualClosedLoopSystem(chapter8Problem({}));
  const FrequencyResponseEvaluator eval(cl);
  for (auto _ : state)
    for (double w : grid()) benchmark::DoNotOptimize(eval.at(w));
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseSisoStateSpace)->Unit(benchmark::kMillisecond);

void FrequencyResponseSisoTransferFunction(benchmark::State& state) {
  const ActuatorModel sea = seaNormalized(10.0, 30.0, 0.7071);
  for (auto _ : state)
    for (double w : grid()) benchmark::DoNotOptimize(sea.G.atFrequency(w));
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseSisoTransferFunction)->Unit(benchmark::kMillisecond);

void FrequencyResponseSisoChapterSevenPointwise(benchmark::State& state) {
  // Everything the plots need at one frequency: G, Z, VM, R, VM', CL, CL'.
  const LinearVmcProblem p = chapter8Problem({});
  for (auto _ : state)
    for (double w : grid()) benchmark::DoNotOptimize(evaluateAll(p, Complex(0.0, w)));
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseSisoChapterSevenPointwise)->Unit(benchmark::kMillisecond);

void FrequencyResponseMimo12x12Hessenberg(benchmark::State& state) {
  const StateSpace sys = randomStableMimo(static_cast<int>(state.range(0)), 12, 3);
  for (auto _ : state) {
    const FrequencyResponseEvaluator eval(sys);  // the Hessenberg reduction is part of the cost
    for (double w : grid()) benchmark::DoNotOptimize(eval.at(w));
  }
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseMimo12x12Hessenberg)->Arg(24)->Arg(48)->Unit(benchmark::kMillisecond);

void FrequencyResponseMimo12x12DenseLu(benchmark::State& state) {
  const StateSpace sys = randomStableMimo(static_cast<int>(state.range(0)), 12, 3);
  for (auto _ : state)
    for (double w : grid()) benchmark::DoNotOptimize(sys.evaluate(Complex(0.0, w)));
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseMimo12x12DenseLu)->Arg(24)->Arg(48)->Unit(benchmark::kMillisecond);

void SingularValues12x12(benchmark::State& state) {
  const StateSpace sys = randomStableMimo(24, 12, 3);
  const FrequencyResponseEvaluator eval(sys);
  std::vector<Eigen::MatrixXcd> responses;
  for (double w : grid()) responses.push_back(eval.at(w));
  for (auto _ : state)
    for (const auto& r : responses) benchmark::DoNotOptimize(singularValues(r));
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(SingularValues12x12)->Unit(benchmark::kMillisecond);

void MaxSingularValue12x12(benchmark::State& state) {
  const StateSpace sys = randomStableMimo(24, 12, 3);
  const FrequencyResponseEvaluator eval(sys);
  std::vector<Eigen::MatrixXcd> responses;
  for (double w : grid()) responses.push_back(eval.at(w));
  for (auto _ : state)
    for (const auto& r : responses) benchmark::DoNotOptimize(maxSingularValue(r));
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(MaxSingularValue12x12)->Unit(benchmark::kMillisecond);

}  // namespace
