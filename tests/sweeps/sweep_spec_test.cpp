// Sweep specs: grids, Latin hypercubes, and the errors a user sees.

#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "models/parameter_error.hpp"
#include "sweeps/analyze_job.hpp"
#include "sweeps/sweep_spec.hpp"
#include "temp_spec.hpp"

namespace vmc {
namespace {

TEST(SweepSpec, CartesianProductFirstParameterOutermost) {
  const SweepSpec s = SweepSpec::load(writeSpec("grid.toml",
      "outputs = [\"stable\"]\n[[parameter]]\nname = \"wv\"\ngrid = \"list\"\nvalues = [5.0, 10.0]\n"
      "[[parameter]]\nname = \"ks\"\ngrid = \"log\"\nfrom = 1.0\nto = 100.0\ncount = 3\n"));
  const auto pts = s.points();
  ASSERT_EQ(pts.size(), 6u);
  EXPECT_EQ(pts[0], (std::vector<double>{5.0, 1.0}));
  EXPECT_NEAR(pts[1][1], 10.0, 1e-12);
  EXPECT_EQ(pts[3][0], 10.0);
  EXPECT_EQ(s.parameterNames()[1], "ks");
}

TEST(SweepSpec, LatinHypercubeHasOneSampleInEveryStratum) {
  const SweepSpec s = SweepSpec::load(writeSpec("lhs.toml",
      "samples = 25\nseed = 3\n[[parameter]]\nname = \"wn\"\ngrid = \"lhs\"\nfrom = 10.0\nto = 60.0\n"
      "[[parameter]]\nname = \"zn\"\ngrid = \"lhs\"\nfrom = 0.2\nto = 1.2\n"));
  const auto pts = s.points();
  ASSERT_EQ(pts.size(), 25u);
  for (int d = 0; d < 2; ++d) {
    std::set<int> strata;
    const double lo = d == 0 ? 10.0 : 0.2, hi = d == 0 ? 60.0 : 1.2;
    for (const auto& p : pts) strata.insert(static_cast<int>((p[d] - lo) / (hi - lo) * 25));
    EXPECT_EQ(strata.size(), 25u) << "dimension " << d;
  }
  // The same seed repeats the sample; another seed does not.
  EXPECT_EQ(SweepSpec::load(writeSpec("lhs2.toml",
      "samples = 25\nseed = 3\n[[parameter]]\nname = \"wn\"\ngrid = \"lhs\"\nfrom = 10.0\nto = 60.0\n"
      "[[parameter]]\nname = \"zn\"\ngrid = \"lhs\"\nfrom = 0.2\nto = 1.2\n")).points(), pts);
}

TEST(SweepSpec, ErrorsNameTheKey) {
  const auto message = [](const std::string& text) {
    try {
      SweepSpec::load(writeSpec("bad.toml", text));
    } catch (const ParameterError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("[[parameter]]\nname = \"nope\"\nfrom = 1.0\nto = 2.0\ncount = 3\n").find("[[parameter]] 1: name"), std::string::npos);
  EXPECT_NE(message("[[parameter]]\nname = \"wv\"\ngrid = \"cubic\"\n").find("cubic"), std::string::npos);
  EXPECT_NE(message("[[parameter]]\nname = \"wv\"\nfrom = 5.0\nto = 1.0\ncount = 3\n").find("[[parameter]] 1: to"), std::string::npos);
  EXPECT_NE(message("outputs = [\"speed\"]\n[[parameter]]\nname = \"wv\"\nfrom = 1.0\nto = 2.0\ncount = 2\n").find("speed"), std::string::npos);
  EXPECT_NE(message("wv = = 3\n").find("line 1"), std::string::npos);
  EXPECT_NE(message("outputs = [\"stable\"]\n").find("at least one"), std::string::npos);
}

TEST(AnalyzeJob, OutputsMatchTheAnalysis) {
  ProblemConfig c = ProblemConfig::defaults();
  c.values["wv"] = 45.0;  // beyond the RHP crossing at 39.76
  const std::vector<double> v = evaluateAnalyzeOutputs(c, {"stable", "cl_max_re", "small_gain_pass"});
  EXPECT_EQ(v[0], 0.0);
  EXPECT_GT(v[1], 0.0);
  EXPECT_EQ(v[2], 0.0);
  c.values["zn"] = -1.0;
  EXPECT_THROW(evaluateAnalyzeOutputs(c, {"stable"}), ParameterError);
}

}  // namespace
}  // namespace vmc

namespace vmc {
namespace {

TEST(AnalyzeJob, PassivityMarginAgreesWithPassFail) {
  for (double wv : {5.0, 25.0, 31.0}) {
    ProblemConfig c = ProblemConfig::defaults();
    c.values["wv"] = wv;
    const std::vector<double> v = evaluateAnalyzeOutputs(c, {"passivity_margin", "passivity_pass"});
    EXPECT_EQ(v[0] >= 0.0, v[1] == 1.0) << "wv = " << wv;
  }
}

}  // namespace
}  // namespace vmc
