// The figures of `vmc analyze` and `vmc locus` show what the issue-14 review found missing: the
// passivity boundaries inside a padded frame, the small-gain curves in dB with the margin marked,
// an impulse horizon long enough for CL′'s slowest pole, the imaginary axis inside the pole-zero
// frame, and root-locus start/end marks, arrows and the right-half-plane crossing.

#include "plots/analysis_plots.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "plot_test_support.hpp"

#include "analysis/realisability/closed_loop.hpp"
#include "config/problem_config.hpp"

namespace vmc {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

/// The numbers of the first "set yrange [lo:hi]" in a script.
std::pair<double, double> firstYrange(const std::string& script) {
  std::smatch m;
  if (!std::regex_search(script, m, std::regex(R"(set yrange \[([-0-9.e+]+):([-0-9.e+]+)\])"))) return {NAN, NAN};
  return {std::stod(m[1]), std::stod(m[2])};
}

size_t dataRows(const fs::path& csv) {
  std::ifstream f(csv);
  size_t n = 0;
  std::string line;
  std::getline(f, line);  // header
  while (std::getline(f, line)) n += !line.empty();
  return n;
}

class AnalysisPlotsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    target_ = fs::temp_directory_path() / ("vmc_analysis_plots_" + std::to_string(getpid()) + "_" + test);
    fs::remove_all(target_);
  }
  void TearDown() override { fs::remove_all(target_); }

  /// Figures 8-3's problem (ω_v = 25 rad/s), analysed and drawn into target_.
  RealisabilityReport drawChapter8(double wv) {
    ProblemConfig c = ProblemConfig::defaults();
    c.values["wv"] = wv;
    const LinearVmcProblem p = c.build();
    const RealisabilityReport r = analyzeRealisability(p, c["wb"], c["wenv"]);
    OutputDirectory out(target_);
    writeAnalysisPlots(out, p, r, c.relevantValues());
    out.commit();
    return r;
  }
  fs::path target_;
};

TEST_F(AnalysisPlotsTest, PhaseFiguresPadTheFrameAndDrawBothBoundariesInFront) {
  drawChapter8(25.0);
  for (const char* name : {"passivity_phase.gp", "closed_loop_bode.gp"}) {
    const std::string gp = slurp(target_ / name);
    EXPECT_NE(gp.find("first -180 to graph 1, first -180 nohead front"), std::string::npos) << name;
    EXPECT_NE(gp.find("first 0 to graph 1, first 0 nohead front"), std::string::npos) << name;
    // The phase of CL′ at ω_v = 25 reaches −180° and starts at 0°: the frame must go beyond both.
    const auto [lo, hi] = firstYrange(gp);
    EXPECT_LT(lo, -185.0) << name;
    EXPECT_GT(hi, 5.0) << name;
  }
}

TEST_F(AnalysisPlotsTest, SmallGainIsInDecibelsWithTheMarginMarkedAtItsFrequency) {
  const RealisabilityReport r = drawChapter8(25.0);
  const std::string gp = slurp(target_ / "small_gain.gp");
  EXPECT_NE(gp.find("using 1:22"), std::string::npos);  // T_smax_db
  EXPECT_NE(gp.find("using 1:23"), std::string::npos);  // inv_E_smax_db
  EXPECT_EQ(gp.find("\nset logscale y"), std::string::npos);
  std::ostringstream w;
  w.precision(4);
  w << r.small_gain.worst_w_rad_s;
  EXPECT_NE(gp.find("at ω = " + w.str() + " rad/s"), std::string::npos) << gp;
  EXPECT_NE(gp.find("gain (dB)"), std::string::npos);
}

TEST_F(AnalysisPlotsTest, ImpulseLastsFiveTimeConstantsOfTheSlowestPoleOfEitherLoop) {
  const RealisabilityReport r = drawChapter8(25.0);
  double slowest = HUGE_VAL;
  for (const Complex& p : r.cl_actual_poles) slowest = std::min(slowest, std::abs(p.real()));
  std::ifstream f(target_ / "impulse.csv");
  std::string line, last;
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), 5.0 / slowest, 1e-6 * 5.0 / slowest);
}

TEST_F(AnalysisPlotsTest, PoleZeroFrameExtendsRightOfTheImaginaryAxisAndColoursTheLoopsApart) {
  drawChapter8(25.0);
  const std::string gp = slurp(target_ / "pole_zero.gp");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(gp, m, std::regex(R"(set xrange \[([-0-9.e+]+):([-0-9.e+]+)\])")));
  EXPECT_GT(std::stod(m[2]), 0.0);
  EXPECT_NE(gp.find("title \"poles CL\""), std::string::npos);
  const std::regex cl(R"("poles_cl.csv"[^\n]*lc rgb '(#[0-9a-f]+)')"), cla(R"("poles_cl_actual.csv"[^\n]*lc rgb '(#[0-9a-f]+)')");
  std::smatch a, b;
  ASSERT_TRUE(std::regex_search(gp, a, cl));
  ASSERT_TRUE(std::regex_search(gp, b, cla));
  EXPECT_NE(a[1].str(), b[1].str());
}

TEST_F(AnalysisPlotsTest, CompositeOfFigures8Per_wv) {
  drawChapter8(10.0);
  const std::string gp = slurp(target_ / "composite.gp");
  EXPECT_NE(gp.find("ω_v = 10 rad/s"), std::string::npos);
  EXPECT_NE(gp.find("set multiplot layout 4,2"), std::string::npos);
  EXPECT_TRUE(fs::exists(target_ / "composite.svg"));
}

TEST_F(AnalysisPlotsTest, RootLocusMarksStartsEndsDirectionAndTheRightHalfPlaneCrossing) {
  const ProblemConfig base = ProblemConfig::defaults();
  const auto poles_at = [&base](double wv) {
    ProblemConfig c = base;
    c.values["wv"] = wv;
    return actualClosedLoopSystem(c.build()).poles();
  };
  LocusOptions o;
  o.from = 1.0, o.to = 60.0;
  const Locus locus = computeLocus(poles_at, o);
  ASSERT_EQ(locus.rhp_crossings.size(), 1u);
  {
    OutputDirectory out(target_);
    writeLocusPlots(out, locus, "wv");
    out.commit();
  }
  const std::string gp = slurp(target_ / "root_locus.gp");
  EXPECT_EQ(dataRows(target_ / "locus_starts.csv"), locus.branches.size());
  EXPECT_EQ(dataRows(target_ / "locus_ends.csv"), locus.branches.size());
  EXPECT_EQ(dataRows(target_ / "locus_crossings.csv"), 2u);  // the complex pair crosses together
  EXPECT_NE(gp.find("\"locus_starts.csv\""), std::string::npos);
  EXPECT_NE(gp.find("\"locus_ends.csv\""), std::string::npos);
  EXPECT_NE(gp.find("\"locus_crossings.csv\""), std::string::npos);
  EXPECT_NE(gp.find("head filled"), std::string::npos);
  EXPECT_NE(gp.find("crosses at ω_v = 39.7589 rad/s"), std::string::npos) << gp;
  EXPECT_NE(gp.find("ω_v (rad/s)"), std::string::npos);
  // 1 to 60 is stepped in log(ω_v): the real-part panel's parameter axis is logarithmic too.
  EXPECT_NE(gp.find("Real parts of the poles against ω_v\"\nset xlabel \"ω_v (rad/s)\"\nset ylabel \"Re (rad/s)\"\nset logscale x"),
            std::string::npos);
}

}  // namespace
}  // namespace vmc
