// Issue 13 part 1 end to end: the verdict and --require, --kv/--bv, the frequency range flags,
// the SEA-equivalent quantities, the bode/sigma/rlocus aliases, per-joint actuators and joint kinds.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "../config/two_joint_fixture.hpp"

namespace {

using namespace cli_test;

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

nlohmann::json analyzeJson(const std::string& args) {
  const CommandResult r = vmc("analyze --json " + args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

std::vector<std::string> csvLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

fs::path writeConfig(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p) << text;
  return p;
}

TEST(Verdict, InTextAndJson) {
  EXPECT_EQ(analyzeJson("")["verdict"], "realisable");
  EXPECT_EQ(analyzeJson("--wv 32")["verdict"], "not passive");
  EXPECT_EQ(analyzeJson("--wv 60")["verdict"], "unstable");
  const nlohmann::json j = analyzeJson("--wv 80 --zv 3");
  EXPECT_EQ(j["verdict"], "stable but not certified");
  EXPECT_FALSE(j["small_gain"]["pass"].get<bool>());
  EXPECT_TRUE(j["checks"]["stable"].get<bool>());
  const CommandResult text = vmc("analyze --wv 80 --zv 3");
  EXPECT_NE(text.out.find("verdict: stable but not certified"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("sufficient only"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("FAIL "), std::string::npos) << text.out;  // no "small-gain FAIL"
}

TEST(Require, ExitOneWhenANamedCheckFailsZeroOtherwise) {
  EXPECT_EQ(vmc("analyze --wv 80 --zv 3 --require stable,passivity").exit_code, 0);
  const CommandResult r = vmc("analyze --wv 80 --zv 3 --require stable,small-gain,passivity");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("small-gain"), std::string::npos) << r.err;
  EXPECT_FALSE(r.out.empty());  // the report is still printed
  EXPECT_EQ(vmc("analyze --wv 60 --require stable --json").exit_code, 1);
  EXPECT_EQ(vmc("analyze --require small-gain").exit_code, 0);
}

TEST(Passivity, MinEigOnlyWhereItFailsElseTheBoundedMargin) {
  const CommandResult pass = vmc("analyze");
  EXPECT_NE(pass.out.find("approached as w -> inf"), std::string::npos) << pass.out;
  EXPECT_EQ(pass.out.find("min eig"), std::string::npos) << pass.out;
  const CommandResult fail = vmc("analyze --wv 32");
  EXPECT_NE(fail.out.find("min eig of jwCL' + (jwCL')^H = -"), std::string::npos) << fail.out;
  const nlohmann::json j = analyzeJson("");
  EXPECT_TRUE(j["passivity"]["infimum_at_infinity"].get<bool>());
  EXPECT_EQ(j["passivity"]["bounded_range"].size(), 2u);
}

TEST(VirtualModelGains, KvBvEqualTheirWvZv) {
  const nlohmann::json by_w = analyzeJson("--wv 4 --zv 0.5");
  const nlohmann::json by_k = analyzeJson("--kv 160 --bv 40");  // 10 * 4^2, 2 * 0.5 * 4 * 10
  EXPECT_NEAR(by_k["small_gain"]["margin"].get<double>(), by_w["small_gain"]["margin"].get<double>(), 1e-9);
  EXPECT_EQ(by_k["poles"]["cl"], by_w["poles"]["cl"]);
  EXPECT_FALSE(by_k["parameters"].contains("wv"));
}

TEST(FrequencyRange, PointsAndEndsReachTheCsv) {
  const CommandResult r = vmc("bode --w-min 0.5 --w-max 200 --points 37");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> rows = csvLines(r.out);
  ASSERT_EQ(rows.size(), 38u);
  EXPECT_EQ(rows[0].substr(0, 13), "w_rad_s,G_db,");
  EXPECT_NEAR(std::stod(rows[1]), 0.5, 1e-12);
  EXPECT_NEAR(std::stod(rows.back()), 200.0, 1e-9);
  const fs::path out = scratch("range_out");
  ASSERT_EQ(vmc("analyze --w-min 0.5 --w-max 200 --points 37 --out " + out.string()).exit_code, 0);
  std::ifstream csv(out / "frequency.csv");
  std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_EQ(lines(text), 38);
  fs::remove_all(out);
}

TEST(Aliases, SigmaAndRlocusAreTheirCommands) {
  const CommandResult s = vmc("sigma --points 5");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(csvLines(s.out)[0], "w_rad_s,VM_smax_db,VM_smin_db,VMa_smax_db,VMa_smin_db,CL_smax_db,CL_smin_db,CLa_smax_db,"
                                "CLa_smin_db,T_smax_db,inv_E_smax_db");
  const CommandResult a = vmc("locus --json --to 20"), b = vmc("rlocus --json --to 20");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(Aliases, LocusMovesKvAndTheReportCarriesTheVerdict) {
  const CommandResult r = vmc("rlocus --param kv --from 10 --to 1000 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["param"], "kv");
  EXPECT_EQ(vmc("locus --param kv --from 10 --to 1000 --wv 3").exit_code, 2);  // wv given: kv cannot move
  const fs::path html = scratch("verdict.html");
  ASSERT_EQ(vmc("analyze --wv 80 --zv 3 --report " + html.string()).exit_code, 0);
  std::ifstream in(html);
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("Verdict: <b>stable but not certified</b>"), std::string::npos);
  EXPECT_NE(page.find("not certified</span>"), std::string::npos);
  fs::remove(html);
}

TEST(SeaEquivalent, PhysicalSeaReportsBandwidthAndNormalizedParameters) {
  // kp, kd given: w_n^2 = ks (1 + kp) / mm, 2 zn wn = ks kd / mm (eq 6.2 from Figure 6-1)
  const nlohmann::json j = analyzeJson("--actuator sea-physical --ks 200 --mm 0.5 --kp 3 --kd 0.05");
  const nlohmann::json& a = j["actuators"][0];
  const double wn = std::sqrt(200.0 * 4.0 / 0.5);
  EXPECT_NEAR(a["equivalent_wn_rad_s"].get<double>(), wn, 1e-9 * wn);
  EXPECT_NEAR(a["equivalent_zn"].get<double>(), 200.0 * 0.05 / 0.5 / (2.0 * wn), 1e-12);
  EXPECT_NEAR(a["equivalent_ks"].get<double>(), 200.0, 1e-9);
  EXPECT_NEAR(a["force_bandwidth_hz"].get<double>() * 2.0 * M_PI, a["force_bandwidth_rad_s"].get<double>(), 1e-9);
  EXPECT_GT(a["force_bandwidth_rad_s"].get<double>(), wn);  // above w_n for this damping
  EXPECT_NE(vmc("analyze --actuator sea-physical --ks 200 --mm 0.5 --kp 3 --kd 0.05").out.find("force bandwidth"),
            std::string::npos);
}

const std::string kTwoJoints = vmc_test::kTwoJointMimo;

TEST(PerJoint, ActuatorsAndKindsReachTheReportAndCsv) {
  const fs::path cfg = writeConfig("perjoint.toml", "joint_kind = [\"rotary\", \"linear\"]\nks = [300.0, 50.0]\n" + kTwoJoints);
  const nlohmann::json j = analyzeJson("--config " + cfg.string());
  ASSERT_EQ(j["actuators"].size(), 2u);
  EXPECT_NEAR(j["actuators"][0]["equivalent_ks"].get<double>(), 300.0, 1e-9);
  EXPECT_EQ(j["actuators"][0]["ks_unit"], "N m/rad");
  EXPECT_EQ(j["actuators"][1]["ks_unit"], "N/m");
  EXPECT_EQ(j["actuators"][1]["parameters"]["ks"], 50.0);
  EXPECT_FALSE(j["actuators"][1]["parameters"].contains("mm"));  // sea reads ks, wn, zn only
  const fs::path out = scratch("perjoint_out");
  ASSERT_EQ(vmc("analyze --config " + cfg.string() + " --points 20 --out " + out.string()).exit_code, 0);
  std::ifstream impulse(out / "impulse.csv");
  std::string header;
  std::getline(impulse, header);
  EXPECT_EQ(header, "t_s,CL11_rad_per_Nms,CLa11_rad_per_Nms");
  std::ifstream gp(out / "impulse.gp");
  std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("rad/(N m s)"), std::string::npos);
  std::ifstream vm_gp(out / "virtual_model_bode.gp");
  const std::string vm_script((std::istreambuf_iterator<char>(vm_gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(vm_script.find("dB re 1 N/m | N m/rad"), std::string::npos);  // mixed kinds say both
  EXPECT_EQ(j["joint_units"]["stiffness"], "N/m | N m/rad");
  fs::remove_all(out);
  fs::remove(cfg);
}

TEST(PerJoint, AFlagSetsEveryJoint) {
  const fs::path cfg = writeConfig("perjoint_flag.toml", "ks = [300.0, 50.0]\n" + kTwoJoints);
  const nlohmann::json j = analyzeJson("--config " + cfg.string() + " --ks 7");
  for (const auto& a : j["actuators"]) EXPECT_NEAR(a["equivalent_ks"].get<double>(), 7.0, 1e-12);
  const nlohmann::json k = analyzeJson("--config " + cfg.string() + " --actuator ideal");
  for (const auto& a : k["actuators"]) EXPECT_EQ(a["type"], "ideal");
  fs::remove(cfg);
}

TEST(Aliases, SigmaOutWritesTheAnalyzeFolder) {
  const fs::path out = scratch("sigma_out");
  ASSERT_EQ(vmc("sigma --points 10 --out " + out.string()).exit_code, 0);
  for (const char* name : {"analysis.json", "frequency.csv", "impulse.csv", "virtual_model_bode.png", "composite.svg"})
    EXPECT_TRUE(fs::exists(out / name)) << name;
  fs::remove_all(out);
}

struct BadCase {
  std::string args, config, field;
};

class ProblemBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(ProblemBadInput, OneLineNamingTheKeyExitTwoNothingWritten) {
  const fs::path out = scratch("problem_bad");
  std::string args = GetParam().args;
  fs::path cfg;
  if (!GetParam().config.empty()) cfg = writeConfig("problem_bad.toml", GetParam().config), args += " --config " + cfg.string();
  const CommandResult r = vmc(args + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().field), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(fs::exists(out));
  if (!cfg.empty()) fs::remove(cfg);
}

INSTANTIATE_TEST_SUITE_P(
    Issue13, ProblemBadInput,
    ::testing::Values(BadCase{"analyze --kv 50 --wv 3", "", "--kv"}, BadCase{"analyze --bv 5 --zv 0.3", "", "--zv"},
                      BadCase{"analyze --kv -1", "", "--kv"}, BadCase{"analyze --require fast", "", "--require"},
                      BadCase{"analyze --require stable,", "", "--require"},
                      BadCase{"analyze --points 1", "", "--points"}, BadCase{"bode --points 2.5", "", "--points"},
                      BadCase{"analyze --w-min 0", "", "--w-min"}, BadCase{"analyze --w-min 10 --w-max 1", "", "--w-"},
                      BadCase{"analyze", "kv = 50.0\nwv = 3.0\n", "kv"},
                      BadCase{"analyze", "ks = [1.0, 2.0, 3.0]\n" + kTwoJoints, "ks"},
                      BadCase{"analyze", "joint_kind = \"angular\"\n", "joint_kind"},
                      BadCase{"analyze", "[[actuator]]\ntype = \"tf\"\nG = { num = [1.0, 2.0], den = [3.0] }\nZ = { num = [0.0], den = [1.0] }\n",
                              "[[actuator]] 1: G"},
                      BadCase{"analyze", "[[actuator]]\ntype = \"tf\"\nG = { num = [1.0], den = [0.0, 1.0] }\nZ = { num = [0.0], den = [1.0] }\n",
                              "G.den"},
                      BadCase{"analyze", "[robot]\nnum = [1.0, 1.0]\nden = [1.0, 0.0, 0.0]\n", "robot"},
                      BadCase{"sigma", "[[actuator]]\nbw = -3.0\n", "[[actuator]] 1: bw"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return "case_" + std::to_string(info.index); });

}  // namespace
