// End-to-end tests of the vmc binary: the JSON contract, exit codes, one-line errors, and that
// failed runs leave no output folder behind.

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

using namespace cli_test;

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(AnalyzeCommand, JsonFollowsTheContract) {
  const CommandResult r = vmc("analyze --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["small_gain"]["pass"].get<bool>());
  EXPECT_GT(j["small_gain"]["margin"].get<double>(), 1.0);
  EXPECT_GT(j["small_gain"]["worst_w"].get<double>(), 0.0);
  EXPECT_TRUE(j["passivity"]["pass"].get<bool>());
  EXPECT_TRUE(j["passivity"]["fail_bands"].is_array());
  EXPECT_TRUE(j["passivity"]["min_eig"].is_number());
  EXPECT_DOUBLE_EQ(j["spreads"]["wb"].get<double>(), 10.0);
  EXPECT_TRUE(j["spreads"]["d_vm"].is_number());
  EXPECT_TRUE(j["spreads"]["d_cl"].is_number());
  EXPECT_EQ(j["poles"]["cl"].size(), 2u);
  EXPECT_EQ(j["poles"]["cl_actual"].size(), 4u);
  EXPECT_EQ(j["poles"]["cl_actual"][0].size(), 2u);
}

TEST(AnalyzeCommand, FlagsOverrideTheDefaults) {
  const nlohmann::json j = nlohmann::json::parse(vmc("analyze --json --wv 31 --wb 5").out);
  EXPECT_FALSE(j["passivity"]["pass"].get<bool>());
  EXPECT_EQ(j["passivity"]["fail_bands"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["spreads"]["wb"].get<double>(), 5.0);
}

TEST(AnalyzeCommand, ConfigFileIsReadAndFlagsWinOverIt) {
  const fs::path cfg = scratch("cfg.toml");
  std::ofstream(cfg) << "wv = 31.0\nwb = 4.0\n";
  nlohmann::json j = nlohmann::json::parse(vmc("analyze --json --config " + cfg.string()).out);
  EXPECT_FALSE(j["passivity"]["pass"].get<bool>());
  EXPECT_DOUBLE_EQ(j["spreads"]["wb"].get<double>(), 4.0);
  j = nlohmann::json::parse(vmc("analyze --json --config " + cfg.string() + " --wv 5").out);
  EXPECT_TRUE(j["passivity"]["pass"].get<bool>());
  fs::remove(cfg);
}

TEST(AnalyzeCommand, ShippedMimoConfigRuns) {
  const CommandResult r = vmc(std::string("analyze --json --config ") + VMC_SOURCE_DIR + "/configs/two-joint-leg.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["poles"]["cl"].size(), 4u);  // two joints, two robot states each
}

TEST(AnalyzeCommand, UndampedVirtualModelIsMarginalNotAnError) {
  // Issue 9 case 14: zeta_v = 0 is accepted and documented; the desired loop then has poles on the
  // imaginary axis, so the small-gain certificate does not apply, and passivity is still reported.
  const CommandResult r = vmc("analyze --zv 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["small_gain"]["t_stable"].get<bool>());
  EXPECT_FALSE(j["small_gain"]["applicable"].get<bool>());
  EXPECT_FALSE(j["small_gain"]["pass"].get<bool>());
  EXPECT_DOUBLE_EQ(j["small_gain"]["margin"].get<double>(), 0.0);
  EXPECT_NEAR(j["small_gain"]["worst_w"].get<double>(), 5.0, 1e-12);  // w_v
  EXPECT_TRUE(j["passivity"]["fail_bands"].is_array());
  EXPECT_TRUE(j["passivity"]["index"].is_number());
  EXPECT_TRUE(j["spreads"]["d_cl"].is_null());  // |CL(j w_v)| is infinite
}

TEST(AnalyzeCommand, MimoReportsTheExactMethods) {
  const CommandResult r = vmc(std::string("analyze --json --config ") + VMC_SOURCE_DIR + "/configs/two-joint-leg.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["small_gain"]["method"].get<std::string>(), "hamiltonian");
  EXPECT_TRUE(j["passivity"]["index"].is_number());
  EXPECT_EQ(j["passivity"]["index"].get<double>() >= 0.0, j["passivity"]["fail_bands"].empty());
}

TEST(AnalyzeCommand, OutWritesDataAndPlots) {
  const fs::path out = scratch("out");
  const CommandResult r = vmc("analyze --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"analysis.json", "frequency.csv", "impulse.csv", "actuator_bode.png", "actuator_bode.svg",
                        "virtual_model_bode.png", "closed_loop_bode.png", "small_gain.png", "passivity_phase.png",
                        "impulse.png", "pole_zero.png", "pole_zero.svg"})
    EXPECT_GT(fs::file_size(out / f), 0u) << f;
  EXPECT_EQ(vmc("analyze --out " + out.string()).exit_code, 0) << "re-running into its own output must work";
  fs::remove_all(out);
}

struct BadInput {
  std::string args, field;
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << "vmc " << b.args; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, OneLineErrorExitTwoAndNoOutput) {
  const fs::path out = scratch("bad");
  const CommandResult r = vmc(GetParam().args + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().field), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find("." + out.filename().string() + ".partial"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Cli, BadInputTest,
    ::testing::Values(BadInput{"analyze --mr -1", "mr = -1"}, BadInput{"analyze --wn 0", "wn = 0"},
                      BadInput{"analyze --wb -10", "wb = -10"}, BadInput{"analyze --ks nan", "ks"},
                      BadInput{"analyze --bogus 3", "--bogus"}, BadInput{"analyze --wv abc", "--wv"},
                      BadInput{"analyze --actuator magic", "magic"},
                      BadInput{"analyze --actuator sea-physical --mm -0.5", "mm = -0.5"},
                      BadInput{"locus --param nope", "nope"}, BadInput{"locus --from 10 --to 1", "from"},
                      BadInput{"locus --param mm", "mm"}),
    [](const ::testing::TestParamInfo<BadInput>& info) {  // readable names: analyze_mr_1, ...
      std::string name;
      for (char c : info.param.args) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name + "_" + std::to_string(info.index);
    });

TEST(Config, MalformedFileNamesTheLine) {
  const fs::path cfg = scratch("broken.toml");
  std::ofstream(cfg) << "wv = 5.0\nks = = 3\n";
  const CommandResult r = vmc("analyze --config " + cfg.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
  std::ofstream(cfg) << "wv = 5.0\nspring = 3\n";
  const CommandResult unknown = vmc("analyze --config " + cfg.string());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("spring"), std::string::npos) << unknown.err;
  std::ofstream(cfg) << "mr = -4.0\n";
  const CommandResult negative = vmc("analyze --config " + cfg.string());
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("mr = -4"), std::string::npos) << negative.err;
  fs::remove(cfg);
}

TEST(LocusCommand, JsonFollowsTheContract) {
  const CommandResult r = vmc("locus --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["param"], "wv");
  EXPECT_DOUBLE_EQ(j["from"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["to"].get<double>(), 60.0);
  ASSERT_EQ(j["rhp_crossings"].size(), 1u);
  EXPECT_NEAR(j["rhp_crossings"][0].get<double>(), 39.76, 0.01);
  ASSERT_EQ(j["branches"].size(), 4u);
  EXPECT_EQ(j["branches"][0][0].size(), 3u);  // [param, re, im]
}

TEST(LocusCommand, HelpExitsZero) {
  EXPECT_EQ(vmc("locus --help").exit_code, 0);
  EXPECT_EQ(vmc("analyze --help").exit_code, 0);
  EXPECT_EQ(vmc("--help").exit_code, 0);
}

}  // namespace

namespace {

TEST(ForcesDualLeg, JsonContractAndNegativeValuesInEqualsForm) {
  const CommandResult r = vmc("forces dual-leg --L1 0.3 --L2 0.3 --joints=-0.3,0.9,0.2,0.25,0.7,-0.4 --wrench=3,98.1,-1.5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["leg_forces"].size(), 6u);
  ASSERT_EQ(j["torques"].size(), 4u);
  // Sum of the leg forces is the wrench (3.10); equal hip torques (3.13).
  EXPECT_NEAR(j["leg_forces"][0].get<double>() + j["leg_forces"][3].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(j["leg_forces"][1].get<double>() + j["leg_forces"][4].get<double>(), 98.1, 1e-9);
  EXPECT_NEAR(j["torques"][1].get<double>(), j["torques"][3].get<double>(), 1e-12);
  EXPECT_FALSE(j["singular"].get<bool>());
}

TEST(ForcesDualLeg, SingularAndMalformedInputExitTwo) {
  CommandResult r = vmc("forces dual-leg --joints=0,0,0,0,0,0 --wrench=0,1,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("collinear"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1);
  r = vmc("forces dual-leg --joints=0,0.5,0 --wrench=0,1,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("joints"), std::string::npos) << r.err;
  r = vmc("forces dual-leg --L1 -0.3 --joints=0,0.5,0,0.1,0.5,0 --wrench=0,1,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("L1 = -0.3"), std::string::npos) << r.err;
  // A straight knee is computable: flagged in the JSON, never NaN.
  r = vmc("forces dual-leg --joints=-0.3,0,0.3,0.25,0.7,-0.4 --wrench=0,100,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["singular"].get<bool>());
  for (const auto& t : j["torques"]) EXPECT_TRUE(t.is_number());
}

TEST(SaturationSingleLeg, LargestVerticalForceMatchesClosedForm) {
  // Hip above the foot with L1 = L2 = L: the vertical force loads only the knee,
  // tau_k = L sin(k/2) f_z, so f_z max = 18 / (L sin(k/2)).
  const double knee = 0.8, l = 0.3, ankle = -knee / 2.0;
  const CommandResult r = vmc("saturation single-leg --json --joints=" + std::to_string(ankle) + "," +
                              std::to_string(knee) + ",0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["largest_force"].get<double>(), 18.0 / (l * std::sin(knee / 2.0)), 1e-6);
  EXPECT_EQ(j["vertices"].size(), 4u);
  const fs::path out = scratch("sat");
  ASSERT_EQ(vmc("saturation single-leg --out " + out.string()).exit_code, 0);
  EXPECT_GT(fs::file_size(out / "vertical_force_limit.png"), 0u);
  EXPECT_GT(fs::file_size(out / "vertical_force_limit.csv"), 0u);
  fs::remove_all(out);
  EXPECT_EQ(vmc("saturation single-leg --tau-max=-1,12").exit_code, 2);
}

}  // namespace

namespace {

TEST(ForcesTrotSupport, JsonContractEqualsFormAndDeterminantIdentity) {
  const CommandResult r = vmc(
      "forces trot-support --legs FL,HR --joints=0.05,-0.6,1.1,-0.04,-0.4,0.9 --wrench=10,-20,1,-2,0.5 "
      "--pitch=-0.05 --mass 100 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["feet"].size(), 6u);
  ASSERT_EQ(j["ground_forces"].size(), 6u);
  ASSERT_EQ(j["torques"].size(), 6u);
  const auto f = [&j](int i) { return j["feet"][i].get<double>(); };
  // det Q = 2 (y_F - y_H)(x_H z_F - x_F z_H) (Zhang 2016, below eq 17)
  EXPECT_NEAR(j["det_Q"].get<double>(), 2.0 * (f(1) - f(4)) * (f(3) * f(2) - f(0) * f(5)), 1e-9);
  // Constraint 16: equal lateral ground forces.
  EXPECT_NEAR(j["ground_forces"][1].get<double>(), j["ground_forces"][4].get<double>(), 1e-9);
}

TEST(ForcesTrotSupport, BadInputExitsTwo) {
  EXPECT_EQ(vmc("forces trot-support --legs FL,FR").exit_code, 2);
  EXPECT_EQ(vmc("forces trot-support --mass=-5").exit_code, 2);
  EXPECT_EQ(vmc("forces trot-support --joints=0,0,0").exit_code, 2);
}

}  // namespace

namespace {

TEST(TuneCommand, JsonContract) {
  const CommandResult r = vmc(std::string("tune ") + VMC_SOURCE_DIR + "/configs/tune-wv-small-gain.toml --json -j 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["algorithm"], "cobyla");
  EXPECT_GT(j["evaluations"].get<int>(), 0);
  EXPECT_NEAR(j["best"]["params"]["wv"].get<double>(), 34.5065, 1e-3);
  EXPECT_NEAR(j["best"]["objective"].get<double>(), j["best"]["params"]["wv"].get<double>(), 1e-12);
  EXPECT_GE(j["best"]["constraints"]["small_gain_margin"].get<double>(), 1.0 - 1e-9);
  EXPECT_DOUBLE_EQ(j["start"]["params"]["wv"].get<double>(), 5.0);
  ASSERT_FALSE(j["history"].empty());
  EXPECT_EQ(j["history"][0].size(), 2u);
  // Issue 12: why each start stopped and overall, what binds, the spread, what was verified.
  EXPECT_EQ(j["stop_reasons"].size(), static_cast<size_t>(j["starts"].get<int>()));
  EXPECT_NE(j["stop_reason"].get<std::string>().find("verified"), std::string::npos) << j["stop_reason"];
  ASSERT_EQ(j["active"].size(), 1u);
  EXPECT_EQ(j["active"][0]["name"], "small_gain_margin >= 1");
  EXPECT_EQ(j["active"][0]["kind"], "constraint");
  EXPECT_TRUE(j["verification"]["verified"].get<bool>());
  EXPECT_LE(j["spread"]["min"].get<double>(), j["spread"]["max"].get<double>());
  EXPECT_EQ(j["per_start"].size(), j["stop_reasons"].size());
  const fs::path out = scratch("tune");
  ASSERT_EQ(vmc(std::string("tune ") + VMC_SOURCE_DIR + "/configs/tune-wv-passive.toml --out " + out.string()).exit_code, 0);
  EXPECT_GT(fs::file_size(out / "convergence.png"), 0u);
  // Every evaluation, with its start (0: the polish), its constraint values and feasibility.
  std::ifstream history(out / "history.csv");
  std::string header;
  std::getline(history, header);
  EXPECT_EQ(header, "evaluation,start,wv,objective,passivity_margin,cl_max_re,feasible,best_feasible_objective");
  int rows = 0;
  for (std::string line; std::getline(history, line);) ++rows;
  const nlohmann::json recorded = nlohmann::json::parse(std::ifstream(out / "tune.json"));
  EXPECT_EQ(rows, recorded["evaluations"].get<int>() + recorded["verification"]["evaluations"].get<int>());
  fs::remove_all(out);
}

}  // namespace

namespace {

using namespace cli_test;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ReportCommand, OnePageFromAnalyzeLocusAndTuneFolders) {
  const fs::path a = scratch("rep-analyze"), l = scratch("rep-locus"), t = scratch("rep-tune"), html = scratch("rep.html");
  ASSERT_EQ(vmc("analyze --wv 25 --out " + a.string()).exit_code, 0);
  ASSERT_EQ(vmc("locus --out " + l.string()).exit_code, 0);
  ASSERT_EQ(vmc("tune " + std::string(VMC_SOURCE_DIR) + "/configs/tune-wv-small-gain.toml -j 1 --out " + t.string()).exit_code, 0);
  const CommandResult r = vmc("report " + a.string() + " " + l.string() + " " + t.string() + " --out " + html.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = readText(html);
  EXPECT_EQ(occurrences(page, "<svg"), 8u + 1u + 1u);  // 7 analysis figures + composite, root locus, convergence
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  // Network addresses appear only as the SVG namespaces.
  EXPECT_EQ(occurrences(page, "http"), occurrences(page, "xmlns=\"http") + occurrences(page, "xmlns:xlink=\"http"));
  EXPECT_NE(page.find("Reproduce with <code>vmc analyze --wv 25 --out"), std::string::npos);
  EXPECT_NE(page.find("margin min 1/(σ_max[T] σ_max[E])"), std::string::npos);
  EXPECT_NE(page.find("A pole crosses the imaginary axis at ω_v = 39.75887"), std::string::npos);
  EXPECT_NE(page.find("Stop reason"), std::string::npos);
  EXPECT_NE(page.find("active (at its bound)"), std::string::npos);  // small_gain_margin >= 1 at the optimum
  EXPECT_NE(page.find("rad/s"), std::string::npos);
  // Figure ids are prefixed per figure: gnuplot's gpPt0 is defined once per figure, never clashing.
  EXPECT_EQ(page.find("id='gpPt0'"), std::string::npos);
  for (const fs::path& p : {a, l, t, html}) fs::remove_all(p);
}

TEST(ReportCommand, ReportOptionNeedsNoOutFolderAndLeavesNoneBehind) {
  const fs::path html = scratch("rep-only.html");
  const CommandResult r = vmc("analyze --report " + html.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(readText(html).find("vmc analyze: "), std::string::npos);
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(e.path().filename().string().rfind("vmc-analyze-report-", 0), std::string::npos) << e.path();
  fs::remove(html);
}

TEST(ReportCommand, BadInputIsOneLineExitTwoAndWritesNothing) {
  const fs::path html = scratch("rep-bad.html"), mine = scratch("mine.html"), plain = scratch("plain");
  fs::create_directories(plain);
  std::ofstream(mine) << "my notes\n";
  struct Case {
    std::string args, names;
  };
  for (const Case& c : std::vector<Case>{{"report /no/such/folder --out " + html.string(), "/no/such/folder"},
                                         {"report " + plain.string() + " --out " + html.string(), "not a vmc output folder"},
                                         {"report " + plain.string() + " --out /no/such/dir/r.html", "--out"},
                                         {"analyze --report " + mine.string(), "--report"}}) {
    const CommandResult r = vmc(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(html)) << c.args;
  }
  EXPECT_EQ(readText(mine), "my notes\n");  // a file vmc did not write is left alone
  fs::remove(mine);
  fs::remove_all(plain);
}

}  // namespace
