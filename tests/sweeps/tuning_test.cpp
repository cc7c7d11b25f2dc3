// vmc tune on the chapter-8 example against bisection references computed here.

#include <complex>
#include <fstream>

#include <gtest/gtest.h>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/passivity.hpp"
#include "analysis/realisability/small_gain.hpp"
#include "analysis/realisability/spreads.hpp"
#include "models/linear/chapter8.hpp"
#include "models/parameter_error.hpp"
#include "config/problem_config.hpp"
#include "sweeps/analyze_job.hpp"
#include "sweeps/tuning.hpp"
#include "temp_spec.hpp"

namespace vmc {
namespace {

const std::string kSpecs = std::string(VMC_SOURCE_DIR) + "/configs/";

/// Largest w_v in [lo, hi] where pass(w_v) holds, by bisection on the pass/fail answer itself.
template <typename Pass>
double bisectLargestPassing(Pass pass, double lo, double hi) {
  EXPECT_TRUE(pass(lo));
  EXPECT_FALSE(pass(hi));
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (pass(mid) ? lo : hi) = mid;
  }
  return lo;
}

LinearVmcProblem atWv(double wv) {
  Chapter8Parameters c;
  c.wv = wv;
  return chapter8Problem(c);
}

TEST(Tune, LargestWvKeepingTheSmallGainCertificate) {
  const double reference = bisectLargestPassing([](double wv) { return smallGainTest(atWv(wv)).pass; }, 5.0, 60.0);
  const TuneResult r = tune(TuneSpec::load(kSpecs + "tune-wv-small-gain.toml"), 1);
  EXPECT_NEAR(r.best.params[0], reference, 1e-4 * reference);
  EXPECT_TRUE(r.best.feasible);
  EXPECT_LE(r.evaluations, 2 * 200);  // two starts, at most max_evaluations each
  EXPECT_DOUBLE_EQ(r.start.params[0], 5.0);
  EXPECT_GT(r.start.constraint_values[0], 1.0);
}

TEST(Tune, LargestWvKeepingClPrimePassive) {
  const double reference = bisectLargestPassing(
      [](double wv) { return passivityTest(atWv(wv), HUGE_VAL).pass; }, 5.0, 60.0);
  const TuneResult r = tune(TuneSpec::load(kSpecs + "tune-wv-passive.toml"), 2);
  EXPECT_NEAR(r.best.params[0], reference, 1e-4 * reference);
  EXPECT_GE(r.best.constraint_values[0], 0.0);
  EXPECT_LE(r.evaluations, 2 * 200);
  // The history is the best feasible objective so far: never decreasing when maximising.
  for (size_t k = 1; k < r.history.size(); ++k)
    if (!std::isnan(r.history[k - 1].second)) {
      EXPECT_GE(r.history[k].second, r.history[k - 1].second);
    }
}

TEST(Tune, OtherAlgorithmsAgree) {
  for (const char* algorithm : {"isres", "auglag"}) {
    std::ifstream in(kSpecs + "tune-wv-small-gain.toml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("\"cobyla\""), 8, std::string("\"") + algorithm + "\"");
    text.replace(text.find("max_evaluations = 200"), 21, "max_evaluations = 3000");
    const std::string path = ::testing::TempDir() + "/tune-" + algorithm + ".toml";
    std::ofstream(path) << text;
    const TuneResult r = tune(TuneSpec::load(path), 2);
    EXPECT_NEAR(r.best.params[0], 34.5065, 0.05) << algorithm;  // global/penalty methods: looser
    EXPECT_TRUE(r.best.feasible) << algorithm;
  }
}

TEST(Tune, SpecErrorsNameTheKey) {
  const auto error = [](const std::string& text) {
    const std::string path = ::testing::TempDir() + "/bad-tune.toml";
    std::ofstream(path) << text;
    try {
      TuneSpec::load(path);
    } catch (const ParameterError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string var = "[[variable]]\nname = \"wv\"\nfrom = 1.0\nto = 60.0\n";
  EXPECT_NE(error("algorithm = \"newton\"\nmaximize = \"wv\"\n" + var).find("newton"), std::string::npos);
  EXPECT_NE(error("maximize = \"ks\"\n" + var).find("maximize"), std::string::npos);
  EXPECT_NE(error("maximize = \"wv\"\n" + var + "[[constraint]]\noutput = \"speed\"\nmin = 1.0\n").find("speed"),
            std::string::npos);
  EXPECT_NE(error("maximize = \"wv\"\n[[variable]]\nname = \"wv\"\nfrom = 1.0\nto = 60.0\nstart = 90.0\n").find("start"),
            std::string::npos);
  // Issue 12's outputs name the table they need, and the tables name their keys.
  EXPECT_NE(error("maximize = \"wv\"\n" + var + "[[constraint]]\noutput = \"peak_actuator_torque\"\nmax = 1.0\n")
                .find("[reference]"),
            std::string::npos);
  EXPECT_NE(error("maximize = \"wv\"\n[reference]\nsignal = \"ramp\"\namplitude = 1.0\n" + var).find("[reference] signal"),
            std::string::npos);
  EXPECT_NE(error("maximize = \"wv\"\n[reference]\nsignal = \"sine\"\namplitude = 1.0\n" + var).find("[reference] frequency"),
            std::string::npos);
  EXPECT_NE(error("maximize = \"wv\"\npolish = 1\n" + var).find("polish"), std::string::npos);
}

}  // namespace
}  // namespace vmc

namespace vmc {
namespace {

// Issue 12's case: an SEA joint (sea-physical, ks = 300, mm = 0.05, mr = 0.2), maximise wv over
// [1, 200] with zv free in [0.1, 2] subject to passivity_margin >= 0.
const std::string kIssueCase = R"(algorithm = "cobyla"
maximize = "wv"
[base]
actuator = "sea-physical"
ks = 300.0
mm = 0.05
mr = 0.2
[[variable]]
name = "wv"
from = 1.0
to = 200.0
start = 53.0
[[variable]]
name = "zv"
from = 0.1
to = 2.0
start = 0.7
[[constraint]]
output = "passivity_margin"
min = 0.0
)";

/// The exact pass/fail test (passive by the frequency test and CL' stable), not the tuner's margin.
bool issueCasePasses(double wv, double zv) {
  ProblemConfig c = ProblemConfig::defaults();
  c.actuator = "sea-physical";
  c.values["ks"] = 300.0, c.values["mm"] = 0.05, c.values["mr"] = 0.2, c.values["wv"] = wv, c.values["zv"] = zv;
  return passivityTest(c.build(), HUGE_VAL).pass;
}

/// The grid reference: for each zv of a grid, the largest passing wv (a 100-point wv grid, then
/// bisection at the last pass/fail transition); the best over zv.
std::pair<double, double> gridOptimum() {
  std::pair<double, double> best{0.0, 0.0};
  for (int i = 0; i <= 10; ++i) {
    const double zv = 0.1 + (2.0 - 0.1) * i / 10.0;
    double lo = 0.0, hi = 0.0;
    for (int k = 0; k <= 100; ++k) {
      const double wv = 1.0 + (200.0 - 1.0) * k / 100.0;
      if (issueCasePasses(wv, zv)) lo = wv, hi = k < 100 ? 1.0 + (200.0 - 1.0) * (k + 1) / 100.0 : wv;
    }
    if (lo == 0.0) continue;
    while (hi - lo > 1e-10 * hi) {
      const double mid = 0.5 * (lo + hi);
      (issueCasePasses(mid, zv) ? lo : hi) = mid;
    }
    if (lo > best.first) best = {lo, zv};
  }
  return best;
}

TEST(Tune, IssueCaseFindsTheGridVerifiedOptimum) {
  const auto [reference_wv, reference_zv] = gridOptimum();
  EXPECT_GT(reference_wv, 90.0);  // the issue's grid: about 99.9 at zv = 2, twice COBYLA's 53
  const TuneResult r = tune(TuneSpec::load(writeSpec("issue12.toml", kIssueCase)), 2);
  EXPECT_NEAR(r.best.params[0], reference_wv, 1e-3 * reference_wv);
  EXPECT_NEAR(r.best.params[1], reference_zv, 1e-9);
  EXPECT_TRUE(r.best.feasible);
  ASSERT_EQ(r.starts.size(), 8u);  // the default
  for (const TuneStart& s : r.starts) EXPECT_FALSE(s.stop_reason.empty());
  EXPECT_TRUE(r.verification.verified) << r.verification.summary;
  std::vector<std::string> active;
  for (const TuneActive& a : r.active) active.push_back(a.name);
  EXPECT_NE(std::find(active.begin(), active.end(), "passivity_margin >= 0"), active.end());
  EXPECT_NE(std::find(active.begin(), active.end(), "zv <= 2 (upper bound)"), active.end());
  EXPECT_LE(r.spread_min, r.spread_max);
  EXPECT_GE(r.starts_at_best, 1);
}

TEST(Tune, PolishRescuesAnOptimiserThatStoppedWhereNothingBinds) {
  // One start, three COBYLA evaluations: it stops near its start, where nothing binds.
  std::string text = kIssueCase;
  text.replace(0, 0, "starts = 1\nmax_evaluations = 3\n");
  const TuneResult r = tune(TuneSpec::load(writeSpec("issue12-short.toml", text)), 1);
  EXPECT_LT(r.verification.objective_before, 60.0);
  EXPECT_EQ(r.stop_reasons.at(0), "max_evaluations reached");
  const auto [reference_wv, reference_zv] = gridOptimum();
  EXPECT_NEAR(r.best.params[0], reference_wv, 1e-3 * reference_wv);
  EXPECT_TRUE(r.verification.verified) << r.verification.summary;
  EXPECT_FALSE(r.active.empty());
  // Without the polish the same run reports its unfinished point, unverified.
  text.replace(0, 0, "polish = false\n");
  const TuneResult raw = tune(TuneSpec::load(writeSpec("issue12-raw.toml", text)), 1);
  EXPECT_FALSE(raw.verification.performed);
  EXPECT_LT(raw.best.params[0], 60.0);
}

TEST(Tune, HistoryHasEveryEvaluationWithItsStart) {
  const TuneResult r = tune(TuneSpec::load(writeSpec("issue12.toml", kIssueCase)), 2);
  EXPECT_EQ(r.evaluations_log.size(), static_cast<size_t>(r.evaluations + r.verification.evaluations));
  std::vector<int> per_start(r.starts.size() + 1, 0);
  for (const TuneEvaluation& e : r.evaluations_log) {
    ASSERT_GE(e.start, 0);
    ASSERT_LE(e.start, static_cast<int>(r.starts.size()));
    ++per_start[e.start];
    EXPECT_EQ(e.point.constraint_values.size(), 1u);
    EXPECT_EQ(e.point.feasible, e.point.constraint_values[0] >= 0.0);
  }
  EXPECT_EQ(per_start[0], r.verification.evaluations);
  for (size_t k = 0; k < r.starts.size(); ++k) {
    EXPECT_EQ(per_start[k + 1], r.starts[k].evaluations);
    EXPECT_EQ(r.starts[k].best_so_far.size(), static_cast<size_t>(r.starts[k].evaluations));
  }
}

TEST(Tune, KneeTorqueLimitBindsInTheShippedSpec) {
  const TuneResult r = tune(TuneSpec::load(kSpecs + "tune-knee-18nm.toml"), 2);
  ASSERT_TRUE(r.best.feasible);
  EXPECT_TRUE(r.verification.verified) << r.verification.summary;
  EXPECT_NEAR(r.best.constraint_values[2], 18.0, 1e-6);  // peak_actuator_torque <= 18 N m binds
  // Just above the result the torque limit fails: the answer is on its boundary, not short of it.
  const TuneSpec spec = TuneSpec::load(kSpecs + "tune-knee-18nm.toml");
  const std::vector<double> above =
      spec.job->evaluate({"wv", "zv"}, {r.best.params[0] * (1.0 + 1e-6), r.best.params[1]}, {"peak_actuator_torque"});
  EXPECT_GT(above[0], 18.0);
}

}  // namespace
}  // namespace vmc

namespace vmc {
namespace {

/// max over a dense log grid below w_b of ||CL_d| - |CL'_i|| for the chapter-8 joint, by direct
/// complex arithmetic on the formulas (independent of the analysis's search and polynomials).
double bruteForceSpread(double k_scale, double b_scale) {
  const Chapter8Parameters c;
  const double kv = c.mr * c.wv * c.wv, bv = 2.0 * c.zv * c.wv * c.mr, wb = 10.0;
  double worst = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double w = wb * std::pow(10.0, -4.0 * (1.0 - i / 20000.0));
    const std::complex<double> s(0.0, w), den = s * s + 2.0 * c.zn * c.wn * s + c.wn * c.wn;
    const std::complex<double> g = (2.0 * c.zn * c.wn * s + c.wn * c.wn) / den, z = -c.ks * s * s / den;
    const std::complex<double> cl = 1.0 / (c.mr * s * s + kv + bv * s);
    const std::complex<double> cl_impl = 1.0 / (c.mr * s * s + g * (k_scale * kv + b_scale * bv * s) - z);
    worst = std::max(worst, std::abs(std::abs(cl) - std::abs(cl_impl)));
  }
  return worst;
}

TEST(Tune, Section63ConjectureAgainstTheDirectImplementation) {
  const TuneResult r = tune(TuneSpec::load(kSpecs + "tune-conjecture-6-3.toml"), 2);
  ASSERT_TRUE(r.best.feasible);
  // The start (1, 1) is the direct implementation: its d_cl_desired is the analysis's d_cl.
  EXPECT_NEAR(r.start.objective, performanceSpreads(atWv(5.0), 10.0).d_cl, 1e-12);
  EXPECT_NEAR(r.start.objective, bruteForceSpread(1.0, 1.0), 1e-3 * r.start.objective);
  // Whatever the tuner claims, an independent grid must confirm it, and the tuned model must be
  // passive and stable by the exact test.
  const double k = r.best.params[0], b = r.best.params[1];
  EXPECT_NEAR(r.best.objective, bruteForceSpread(k, b), 1e-3 * r.best.objective);
  LinearVmcProblem tuned = atWv(5.0);
  tuned.virtual_model.stiffness *= k, tuned.virtual_model.damping *= b;
  EXPECT_TRUE(passivityTest(tuned, HUGE_VAL).pass);
  EXPECT_LE(r.best.objective, r.start.objective);
}

}  // namespace
}  // namespace vmc

namespace vmc {
namespace {

double issueCaseOutput(const std::string& output, double wv, double zv) {
  ProblemConfig c = ProblemConfig::defaults();
  c.actuator = "sea-physical";
  c.values["ks"] = 300.0, c.values["mm"] = 0.05, c.values["mr"] = 0.2, c.values["wv"] = wv, c.values["zv"] = zv;
  return evaluateAnalyzeOutputs(c, {output})[0];
}

TEST(Tune, PassivityMarginKeepsASlopeAmongUnstableGains) {
  // Where CL' is unstable the frequency margin saturates at -1; the margin must still say which
  // way stability lies (it used to be -1 all over, and starts there never left).
  double previous = -HUGE_VAL;
  for (double wv : {200.0, 180.0, 160.0, 140.0, 120.0}) {
    ASSERT_GT(issueCaseOutput("cl_max_re", wv, 0.7), 0.0);
    const double m = issueCaseOutput("passivity_margin", wv, 0.7);
    EXPECT_LT(m, 0.0);
    EXPECT_GT(m, previous) << "wv = " << wv;  // rising towards the stable gains
    previous = m;
  }
  // Continuous where a pole crosses the axis (zv = 2, between wv = 100 and 120).
  double lo = 100.0, hi = 120.0;
  while (hi - lo > 1e-10 * hi) {
    const double mid = 0.5 * (lo + hi);
    (issueCaseOutput("cl_max_re", mid, 2.0) < 0.0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(issueCaseOutput("passivity_margin", lo, 2.0), issueCaseOutput("passivity_margin", hi, 2.0), 1e-6);
}

}  // namespace
}  // namespace vmc
