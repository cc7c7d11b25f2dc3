// The analysis targets of issue 10 (part 2), each against its peer in the same run where the peer is
// installed (Octave with octave-control: benchmarks/octave/peer_timings.m, run once per process).
// Run: build/benchmarks/vmc_benchmarks --benchmark_filter='Analysis|FrequencyResponse|SingularValues|Sigma'
//
// Counters: `target` (the bound, in the counter named beside it), `meets_target` (1/0),
// `peer_*` the Octave figure and `ratio_vs_peer` = peer time / vmc time (> 1: vmc is faster).
// OpenBLAS (behind LAPACK's dlasq1, zgesdd and zgemm) is held to one thread, so every row is one core.

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#ifdef VMC_HAVE_LAPACKE
#include <lapacke.h>
#endif

#include "lti/frequency_response.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "analysis/realisability/prepared_problem.hpp"
#include "analysis/realisability/realisability_report.hpp"
#include "models/linear/chapter8.hpp"

#ifdef VMC_HAVE_LAPACKE
extern "C" void openblas_set_num_threads(int);
#endif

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

const StateSpace& mimo24() {
  static const StateSpace sys = randomStableMimo(24, 12, 3);
  return sys;
}

/// The chapter-8 points of the per-point rows: w_v from 1 to 60 rad/s (the peer uses the same 200).
const std::vector<LinearVmcProblem>& chapterEightPoints() {
  static const std::vector<LinearVmcProblem> points = [] {
    std::vector<LinearVmcProblem> p;
    for (int i = 0; i < 200; ++i) {
      Chapter8Parameters c;
      c.wv = 1.0 + 59.0 * i / 199.0;
      p.push_back(chapter8Problem(c));
    }
    return p;
  }();
  return points;
}

void singleThreadedBlas() {
#ifdef VMC_HAVE_LAPACKE
  static const bool once = (openblas_set_num_threads(1), true);
  (void)once;
#endif
}

/// Octave's timings (microseconds), run once: empty when octave is not installed.
const std::map<std::string, double>& octavePeer() {
  static const std::map<std::string, double> peer = [] {
    std::map<std::string, double> out;
    if (std::system("command -v octave > /dev/null 2>&1") != 0) return out;
    const std::filesystem::path file = std::filesystem::temp_directory_path() / "vmc_benchmark_mimo24.txt";
    {
      std::ofstream f(file);
      f.precision(17);
      for (const Eigen::MatrixXd* m : {&mimo24().A, &mimo24().B, &mimo24().C, &mimo24().D})
        f << m->rows() << " " << m->cols() << "\n" << *m << "\n";
    }
    const std::string command = "OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 octave --no-gui --quiet " VMC_SOURCE_DIR "/benchmarks/octave/peer_timings.m " +
                                file.string() + " 2>/dev/null";
    if (FILE* pipe = popen(command.c_str(), "r")) {
      char name[64];
      double us = 0.0;
      while (std::fscanf(pipe, "%63s %lf", name, &us) == 2) out[name] = us;
      pclose(pipe);
    }
    std::filesystem::remove(file);
    return out;
  }();
  return peer;
}

/// target: the bound on `per_item_us` (microseconds per item).
void report(benchmark::State& state, double per_item_us, double target_us, const char* peer_key, double peer_target) {
  state.counters["us_per_item"] = per_item_us;
  if (target_us > 0.0) {
    state.counters["target"] = target_us;
    state.counters["meets_target"] = per_item_us <= target_us ? 1.0 : 0.0;
  }
  const auto& peer = octavePeer();
  if (peer_key != nullptr && peer.count(peer_key)) {
    state.counters["peer_us"] = peer.at(peer_key);
    state.counters["ratio_vs_peer"] = peer.at(peer_key) / per_item_us;
    if (peer_target > 0.0) {
      state.counters["ratio_target"] = peer_target;
      state.counters["meets_ratio_target"] = peer.at(peer_key) / per_item_us >= peer_target ? 1.0 : 0.0;
    }
  } else if (peer_key != nullptr) {
    state.SetLabel("peer skipped: octave not installed");
  }
}

template <class F>
double timedLoop(benchmark::State& state, F&& body) {
  // Thread CPU time per iteration, microseconds: the same clock as Google Benchmark's CPU column.
  timespec start{}, stop{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &start);
  int64_t n = 0;
  for (auto _ : state) body(), ++n;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &stop);
  const double seconds = (stop.tv_sec - start.tv_sec) + 1e-9 * (stop.tv_nsec - start.tv_nsec);
  return n > 0 ? 1e6 * seconds / static_cast<double>(n) : 0.0;
}

// --- Full chapter-8 analysis, one point: small gain, passivity, spreads, poles and zeros.
void AnalysisChapterEightPoint(benchmark::State& state) {
  octavePeer();
  const auto& points = chapterEightPoints();
  size_t i = 0;
  const double us = timedLoop(state, [&] {
    benchmark::DoNotOptimize(analyzeRealisability(points[i], 10.0, HUGE_VAL));
    i = (i + 1) % points.size();
  });
  report(state, us, 50.0, "chapter8_point", 15.0);
}
BENCHMARK(AnalysisChapterEightPoint)->Unit(benchmark::kMicrosecond);

// --- SISO CL' of chapter 8 at 10^4 frequencies: its transfer function a / (r a + g v - z).
void FrequencyResponseSisoClosedLoopActual(benchmark::State& state) {
  octavePeer();
  const SisoPolynomials poly(chapter8Problem({}));
  const TransferFunction cl(poly.actuator_den, poly.actual);
  const double us = timedLoop(state, [&] { benchmark::DoNotOptimize(frequencyResponse(cl, grid())); });
  report(state, us, 100.0, "siso_freqresp", 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseSisoClosedLoopActual)->Unit(benchmark::kMicrosecond);

/// The grid one frequency at a time by the Hessenberg solve (FrequencyResponseEvaluator).
void hessenbergPerPoint(benchmark::State& state, const StateSpace& sys) {
  const FrequencyResponseEvaluator eval(sys);
  Eigen::MatrixXcd out;
  const double us = timedLoop(state, [&] {
    for (double w : grid()) eval.atPoint(Complex(0.0, w), out), benchmark::DoNotOptimize(out.data());
  });
  report(state, us, 0.0, nullptr, 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}

// The same CL' through its 4-state realisation (Hessenberg), for comparison.
void FrequencyResponseSisoStateSpaceHessenberg(benchmark::State& state) {
  hessenbergPerPoint(state, actualClosedLoopSystem(chapter8Problem({})));
}
BENCHMARK(FrequencyResponseSisoStateSpaceHessenberg)->Unit(benchmark::kMicrosecond);

// Only the actuator's G (this row used to be called FrequencyResponseSisoTransferFunction).
void FrequencyResponseActuatorGainOnly(benchmark::State& state) {
  const ActuatorModel sea = seaNormalized(10.0, 30.0, 0.7071);
  const double us = timedLoop(state, [&] { benchmark::DoNotOptimize(frequencyResponse(sea.G, grid())); });
  report(state, us, 0.0, nullptr, 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseActuatorGainOnly)->Unit(benchmark::kMicrosecond);

// Every chapter-7 response at each frequency by the scalar path, and by the dynamic-matrix path.
void FrequencyResponseSisoChapterSevenScalar(benchmark::State& state) {
  const SisoPolynomials poly(chapter8Problem({}));
  const double us = timedLoop(state, [&] {
    for (double w : grid()) benchmark::DoNotOptimize(evaluateSiso(poly, Complex(0.0, w)));
  });
  report(state, us, 0.0, nullptr, 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseSisoChapterSevenScalar)->Unit(benchmark::kMicrosecond);

void FrequencyResponseSisoChapterSevenMatrices(benchmark::State& state) {
  const LinearVmcProblem p = chapter8Problem({});
  const double us = timedLoop(state, [&] {
    for (double w : grid()) benchmark::DoNotOptimize(evaluateAll(p, Complex(0.0, w)));
  });
  report(state, us, 0.0, nullptr, 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseSisoChapterSevenMatrices)->Unit(benchmark::kMillisecond);

// --- 12x12 MIMO, 24 (and 48) states, 10^4 frequencies: freqresp into one array, as Octave's
// (modal form, or Hessenberg where it is not accurate; the decomposition included).
void FrequencyResponseMimo12x12(benchmark::State& state) {
  singleThreadedBlas();  // the modal path's products are OpenBLAS's zgemm
  octavePeer();
  const StateSpace sys = state.range(0) == 24 ? mimo24() : randomStableMimo(static_cast<int>(state.range(0)), 12, 3);
  const double us = timedLoop(state, [&] { benchmark::DoNotOptimize(frequencyResponseStacked(sys, grid())); });
  if (state.range(0) == 24) report(state, us, 60000.0, "mimo_freqresp", 0.0);
  else report(state, us, 0.0, nullptr, 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseMimo12x12)->Arg(24)->Arg(48)->Unit(benchmark::kMillisecond);

// The same responses by the per-point Hessenberg solve alone (the fallback of frequencyResponse).
void FrequencyResponseMimo12x12HessenbergPerPoint(benchmark::State& state) { hessenbergPerPoint(state, mimo24()); }
BENCHMARK(FrequencyResponseMimo12x12HessenbergPerPoint)->Unit(benchmark::kMillisecond);

void FrequencyResponseMimo12x12DenseLu(benchmark::State& state) {
  const StateSpace sys = randomStableMimo(static_cast<int>(state.range(0)), 12, 3);
  const double us = timedLoop(state, [&] {
    for (double w : grid()) benchmark::DoNotOptimize(sys.evaluate(Complex(0.0, w)));
  });
  report(state, us, 0.0, nullptr, 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(FrequencyResponseMimo12x12DenseLu)->Arg(24)->Unit(benchmark::kMillisecond);

// --- All singular values of the 10^4 responses: precomputed responses only, and the whole of
// Octave's sigma (frequency response + singular values).
std::vector<Eigen::MatrixXcd> mimoResponses() { return frequencyResponse(mimo24(), grid()); }

void SingularValuesOnly12x12(benchmark::State& state) {
  singleThreadedBlas();
  const std::vector<Eigen::MatrixXcd> responses = mimoResponses();
  const double us = timedLoop(state, [&] {
    for (const auto& r : responses) benchmark::DoNotOptimize(singularValues(r));
  });
  report(state, us, 0.0, nullptr, 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(SingularValuesOnly12x12)->Unit(benchmark::kMillisecond);

#ifdef VMC_HAVE_LAPACKE
// What singularValues used until 2026-12-22: LAPACK's zgesdd without vectors (zgebrd, then dqds),
// through LAPACKE's _work entry with a workspace sized once. The same two algorithms as ours.
void SingularValuesOnly12x12LapackZgesdd(benchmark::State& state) {
  singleThreadedBlas();
  const std::vector<Eigen::MatrixXcd> responses = mimoResponses();
  Eigen::MatrixXcd work;
  Eigen::VectorXd values(12);
  std::vector<Complex> cwork(1);
  std::vector<double> rwork(7 * 12 + 16);
  std::vector<lapack_int> iwork(8 * 12);
  const auto call = [&](const Eigen::MatrixXcd& r, lapack_int lwork) {
    work = r;
    return LAPACKE_zgesdd_work(LAPACK_COL_MAJOR, 'N', 12, 12, reinterpret_cast<lapack_complex_double*>(work.data()), 12,
                               values.data(), nullptr, 1, nullptr, 1, reinterpret_cast<lapack_complex_double*>(cwork.data()),
                               lwork, rwork.data(), iwork.data());
  };
  call(responses.front(), -1);  // workspace query
  cwork.assign(static_cast<size_t>(cwork[0].real()), Complex(0.0));
  const double us = timedLoop(state, [&] {
    for (const auto& r : responses) benchmark::DoNotOptimize(call(r, static_cast<lapack_int>(cwork.size())));
  });
  // Outside the timing: the largest relative difference from ours over every response and value.
  double largest = 0.0;
  for (const auto& r : responses) {
    call(r, static_cast<lapack_int>(cwork.size()));
    largest = std::max(largest, ((singularValues(r) - values).array() / values.array()).abs().maxCoeff());
  }
  report(state, us, 0.0, nullptr, 0.0);
  state.counters["max_relative_difference_from_ours"] = largest;
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(SingularValuesOnly12x12LapackZgesdd)->Unit(benchmark::kMillisecond);
#endif

void SingularValuesOnly12x12EigenJacobi(benchmark::State& state) {
  const std::vector<Eigen::MatrixXcd> responses = mimoResponses();
  const double us = timedLoop(state, [&] {
    for (const auto& r : responses) benchmark::DoNotOptimize(Eigen::JacobiSVD<Eigen::MatrixXcd>(r).singularValues());
  });
  report(state, us, 0.0, nullptr, 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(SingularValuesOnly12x12EigenJacobi)->Unit(benchmark::kMillisecond);

void Sigma12x12FullPipeline(benchmark::State& state) {
  singleThreadedBlas();
  octavePeer();
  // The decomposition of A is part of the cost, as in Octave's sigma.
  const double us = timedLoop(state, [&] { benchmark::DoNotOptimize(sigma(mimo24(), grid())); });
  report(state, us, 150000.0, "mimo_sigma", 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(Sigma12x12FullPipeline)->Unit(benchmark::kMillisecond);

void MaxSingularValueOnly12x12(benchmark::State& state) {
  const std::vector<Eigen::MatrixXcd> responses = mimoResponses();
  const double us = timedLoop(state, [&] {
    for (const auto& r : responses) benchmark::DoNotOptimize(maxSingularValue(r));
  });
  report(state, us, 0.0, nullptr, 0.0);
  state.SetItemsProcessed(state.iterations() * grid().size());
}
BENCHMARK(MaxSingularValueOnly12x12)->Unit(benchmark::kMillisecond);

}  // namespace
