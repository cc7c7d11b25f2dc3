// vmc tune on the chapter-8 example against bisection references computed here.

#include <fstream>

#include <gtest/gtest.h>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/passivity.hpp"
#include "analysis/realisability/small_gain.hpp"
#include "models/linear/chapter8.hpp"
#include "models/parameter_error.hpp"
#include "sweeps/tuning.hpp"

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
}

}  // namespace
}  // namespace vmc
