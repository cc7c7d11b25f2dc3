// `vmc linearize` end to end: the TOML it writes is a problem `vmc analyze --config` accepts, its
// JSON carries the matrices, and bad input is one line, exit 2, nothing written. `vmc validate
// knee-bends`: the JSON contract, the folder it writes, and the README's figures (these runs are
// the README's commands; the [ README ] lines print what it quotes).

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

using cli_test::vmc;
namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(LinearizeCli, WritesAProblemThatAnalyzeReads) {
  const fs::path dir = cli_test::scratch("linearize");
  fs::create_directories(dir);
  const fs::path toml = dir / "arm.toml";
  const auto lin = vmc("linearize double_pendulum --pose=0.3,0.9 --kv 50,20 --bv 5,2 --out " + toml.string());
  ASSERT_EQ(lin.exit_code, 0) << lin.err;
  ASSERT_TRUE(fs::exists(toml));
  const auto analyze = vmc("analyze --config " + toml.string() + " --actuator sea --ks 300 --wn 60 --json");
  ASSERT_EQ(analyze.exit_code, 0) << analyze.err;
  const nlohmann::json j = nlohmann::json::parse(analyze.out);
  EXPECT_TRUE(j.contains("small_gain")) << analyze.out;
  // Same matrices in the JSON as in the TOML (17 digits: analyze reads back the same doubles).
  const auto json = vmc("linearize double_pendulum --pose=0.3,0.9 --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json m = nlohmann::json::parse(json.out);
  EXPECT_NEAR(m["robot_mass"][1][1].get<double>(), 1.0 / 12.0 + 0.25, 1e-12);
  EXPECT_NEAR(m["robot_stiffness"][0][1].get<double>(), 0.5 * 9.81 * std::cos(1.2), 1e-6);
  EXPECT_EQ(m["units"], "kg m^2, N m s/rad, N m/rad");
  EXPECT_LT(m["stiffness_asymmetry_relative"].get<double>(), 1e-6);
  // A second run replaces its own file; a file it did not write is left alone.
  EXPECT_EQ(vmc("linearize double_pendulum --out " + toml.string()).exit_code, 0);
  const fs::path mine = dir / "mine.toml";
  std::ofstream(mine) << "ks = 1.0\n";
  const auto refused = vmc("linearize double_pendulum --out " + mine.string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("was not written by vmc linearize"), std::string::npos) << refused.err;
  EXPECT_EQ(readAll(mine), "ks = 1.0\n");
  fs::remove_all(dir);
}

// `vmc analyze --model` is `vmc linearize` then `analyze --config` in one step: the same verdict,
// margins and poles; the hinge joints' units are rotary (the TOML carries no joint_kind).
TEST(LinearizeCli, AnalyzeModelIsLinearizeThenAnalyzeInOneStep) {
  const fs::path dir = cli_test::scratch("analyze-model");
  fs::create_directories(dir);
  const fs::path toml = dir / "arm.toml";
  ASSERT_EQ(vmc("linearize double_pendulum --pose=0.3,0.9 --kv 50 --bv 5 --out " + toml.string()).exit_code, 0);
  const auto two_steps = vmc("analyze --config " + toml.string() + " --ks 300 --wn 60 --json");
  const auto one_step = vmc("analyze --model double_pendulum --pose=0.3,0.9 --kv 50 --bv 5 --ks 300 --wn 60 --json");
  ASSERT_EQ(two_steps.exit_code, 0) << two_steps.err;
  ASSERT_EQ(one_step.exit_code, 0) << one_step.err;
  nlohmann::json a = nlohmann::json::parse(two_steps.out), b = nlohmann::json::parse(one_step.out);
  EXPECT_EQ(b["joint_units"]["stiffness"], "N m/rad") << b["joint_units"];
  for (const char* key : {"small_gain", "passivity", "poles", "zeros", "verdict", "spreads", "checks"}) {
    ASSERT_TRUE(a.contains(key)) << key;
    EXPECT_EQ(a[key], b[key]) << key;
  }
  // Without the virtual model, with a robot given twice, or pose flags without --model: exit 2.
  for (const std::string& bad : std::vector<std::string>{"analyze --model double_pendulum", "analyze --model double_pendulum --kv 5 --config " + toml.string(),
                                "analyze --pose=0.3,0.9 --kv 5", "analyze --model no_such_robot --kv 5"}) {
    const auto r = vmc(bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
  }
  fs::remove_all(dir);
}

TEST(LinearizeCli, SpringTurkeyDoubleSupportAlongZ) {
  const auto r = vmc("linearize spring_turkey --keyframe crouch_52cm --frame torso --direction z --pin left_foot,right_foot "
                     "--joints root_x,root_z,root_pitch,left_hip,left_knee,right_hip,right_knee --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["coordinates"][0], "torso.z");
  EXPECT_EQ(j["units"], "kg, N s/m, N/m");
  // Feet pinned, the body carried by both legs: the vertical inertia is near the 10 kg robot's
  // (the shins barely move, the thighs partly).
  const double lambda = j["robot_mass"][0][0];
  EXPECT_GT(lambda, 8.0);
  EXPECT_LT(lambda, 10.0);
  EXPECT_EQ(j["task_to_joint"].size(), 7u);
}

TEST(LinearizeCli, BadInputIsOneLineExitTwo) {
  const fs::path dir = cli_test::scratch("linearize_bad");
  fs::create_directories(dir);
  const fs::path out = dir / "p.toml";
  for (const std::string args :
       {"double_pendulum --pose=0.3", "double_pendulum --joints elbo", "double_pendulum --frame tip --direction w",
        "double_pendulum --frame tip", "no_such_robot.xml", "double_pendulum --keyframe nope",
        "double_pendulum --kv 1,2,3", "double_pendulum --kv=-1", "double_pendulum --pin tip"}) {
    const auto r = vmc("linearize " + args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  fs::remove_all(dir);
}

nlohmann::json validateJson(const std::string& args) {
  const auto r = vmc("validate knee-bends " + args + " --json");
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(ValidateCli, DefaultRunAgreesWhenIsolatedAndWritesItsFolder) {
  // README: "vmc validate knee-bends --out DIR" (1 kHz sampled control, the robot's; both cases).
  const fs::path dir = cli_test::scratch("validate");
  const nlohmann::json j = validateJson("--out " + dir.string());
  EXPECT_EQ(j["scenario"], "knee-bends");
  EXPECT_EQ(j["param"], "k_z");
  for (const char* key : {"rhp_crossing", "small_gain_limit", "passivity_limit"}) EXPECT_TRUE(j["predicted"][key].is_number()) << key;
  const double rhp = j["predicted"]["rhp_crossing"], sg = j["predicted"]["small_gain_limit"], pass = j["predicted"]["passivity_limit"];
  EXPECT_LE(sg, rhp);
  EXPECT_LE(pass, rhp);
  const double ratio = j["ratio"];
  EXPECT_NEAR(ratio, j["simulated_limit"].get<double>() / rhp, 1e-12);
  EXPECT_GE(ratio, 0.85);
  EXPECT_LE(ratio, 1.15);
  EXPECT_LT(ratio, 1.0);  // the zero-order hold's delay makes the sampled robot go unstable first
  // The compliant ground (20 kN/m, in series with the legs) raises the limit far above the pinned prediction.
  const double compliant = j["compliant_ground"]["ratio"];
  EXPECT_GT(compliant, 2.0) << j["compliant_ground"].dump();
  for (const char* f : {"validation.json", "growth.csv", "certificate.png", "certificate.svg", "certificate.gp"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const nlohmann::json& lm = j["linear_model"];
  std::cout << "[ README ] Lambda_z " << lm["mass_kg"] << " kg, K_z " << lm["stiffness_n_per_m"] << " N/m, S "
            << lm["reflection_rad2_per_m2"] << ", S k_s " << lm["task_sea_stiffness_n_per_m"] << " N/m\n"
            << "[ README ] rhp_crossing " << rhp << " N/m at " << j["predicted"]["crossing_w_rad_s"] << " rad/s, small_gain " << sg
            << ", passivity " << pass << "\n[ README ] sampled, rigid: simulated " << j["simulated_limit"] << ", ratio " << ratio
            << "\n[ README ] sampled, compliant: simulated " << j["compliant_ground"]["simulated_limit"] << ", ratio " << compliant << "\n"
            << "[ README ] whole model: rigid " << j["isolated"]["whole_model_crossing"] << ", compliant "
            << j["compliant_ground"]["whole_model_crossing"] << "\n";
  fs::remove_all(dir);
}

TEST(ValidateCli, ContinuousControlRemovesTheSamplingGap) {
  // README: "vmc validate knee-bends --control continuous".
  const nlohmann::json j = validateJson("--control continuous");
  const double ratio = j["ratio"];
  EXPECT_GE(ratio, 0.97);
  EXPECT_LE(ratio, 1.03);
  // The whole simulation model linearised has the ground the chapter-7 problem leaves out: it
  // predicts both cases' continuous-control limits.
  for (const char* c : {"isolated", "compliant_ground"}) {
    const double sim = j[c]["simulated_limit"], whole = j[c]["whole_model_crossing"];
    EXPECT_NEAR(sim / whole, 1.0, 0.02) << c;
    std::cout << "[ README ] continuous, " << c << ": simulated " << sim << " (ratio " << j[c]["ratio"] << "), whole model " << whole << "\n";
  }
  for (const auto& run : j["isolated"]["runs"])
    std::cout << "[ README ]   k_z " << run["value"] << ": simulated growth " << run["growth_rate_1_s"] << ", linear "
              << run["linear_growth_rate_1_s"] << " 1/s\n";
}

TEST(ValidateCli, DampingHasALowerLimit) {
  // README: "vmc validate knee-bends --param b_z --set k_z=45000 --isolated-only [--control continuous]".
  const nlohmann::json sampled = validateJson("--param b_z --set k_z=45000 --isolated-only");
  const nlohmann::json continuous = validateJson("--param b_z --set k_z=45000 --isolated-only --control continuous");
  EXPECT_EQ(sampled["limit"], "lower: unstable below it");
  const double rhp = sampled["predicted"]["rhp_crossing"];
  EXPECT_GE(sampled["predicted"]["small_gain_limit"].get<double>(), rhp);
  EXPECT_GE(sampled["predicted"]["passivity_limit"].get<double>(), rhp);
  const double r_sampled = sampled["ratio"], r_continuous = continuous["ratio"];
  EXPECT_GE(r_continuous, 0.95);
  EXPECT_LE(r_continuous, 1.05);
  EXPECT_GT(r_sampled, r_continuous);  // the hold's delay needs more damping
  std::cout << "[ README ] b_z: rhp_crossing " << rhp << " N s/m, small_gain " << sampled["predicted"]["small_gain_limit"]
            << ", passivity " << sampled["predicted"]["passivity_limit"] << "; sampled " << sampled["simulated_limit"] << " (ratio "
            << r_sampled << "), continuous " << continuous["simulated_limit"] << " (ratio " << r_continuous << ")\n";
}

TEST(ValidateCli, BadInputIsOneLineExitTwo) {
  for (const std::string args : {"knee-bends --set k_z=100", "knee-bends --set amplitude=0.1", "knee-bends --set nope=1",
                                  "knee-bends --param zz", "walking", "knee-bends --t-end 0",
                                  "knee-bends --param b_z"}) {  // stable for every b_z at k_z = 1500: nothing to validate
    const auto r = vmc("validate " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
