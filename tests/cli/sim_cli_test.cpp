// End-to-end tests of `vmc sim`: the JSON contract, the output folder, the integrator-failure
// path (trace kept, marked INCOMPLETE, exit 3), and one-line errors for bad input.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

using namespace cli_test;

TEST(SimCommand, StupidWalkingJsonFollowsTheContract) {
  const CommandResult r = vmc("sim stupid-walking --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scenario"], "stupid-walking");
  EXPECT_TRUE(j["pass"].get<bool>());
  ASSERT_TRUE(j["criteria"].is_array());
  ASSERT_FALSE(j["criteria"].empty());
  for (const auto& c : j["criteria"]) {
    EXPECT_TRUE(c["name"].is_string());
    EXPECT_TRUE(c["value"].is_number());
    EXPECT_TRUE(c["limit"].is_string());
    EXPECT_TRUE(c["pass"].is_boolean());
  }
  EXPECT_TRUE(j["metrics"]["steps"].is_number_integer());
  EXPECT_GE(j["metrics"]["steps"].get<int>(), 8);
  EXPECT_NEAR(j["metrics"]["mean_speed"].get<double>(), 0.6, 0.1);
  EXPECT_LE(j["metrics"]["height_dev_max"].get<double>(), 0.04);
  EXPECT_LE(j["metrics"]["pitch_max"].get<double>(), 0.15);
  EXPECT_DOUBLE_EQ(j["sim_s"].get<double>(), 8.0);
  EXPECT_GT(j["wall_s"].get<double>(), 0.0);
  EXPECT_GT(j["rhs_evals"].get<long>(), 1000);
  EXPECT_TRUE(j["complete"].get<bool>());
}

TEST(SimCommand, BothEnginesWriteBothTracesAndAnOverlay) {
  const fs::path out = scratch("both");
  const CommandResult r = vmc("sim stupid-walking --engine both --control continuous --t-end 2 --out " + out.string());
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  for (const char* f : {"trace.csv", "trace_mujoco.csv", "engines.png", "engines.svg", "engines.gp"})
    EXPECT_TRUE(fs::exists(out / f) && fs::file_size(out / f) > 0) << f;
  std::ifstream gp(out / "engines.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  for (const char* curve : {"\"q_root_z\"", "\"q_root_pitch\"", "\"speed_m_s\"", "\"q_left_knee\"", "title \"mujoco\""})
    EXPECT_NE(script.find(curve), std::string::npos) << curve;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_TRUE(j.contains("comparison"));
  EXPECT_NE(j["run"]["command"].get<std::string>().find("--engine both"), std::string::npos);
  fs::remove_all(out);
}

TEST(SimCommand, MujocoEngineGivesASecondOpinionOnTheSameController) {
  // On the default 20 Hz SEAs MuJoCo's own stepping (semi-implicit Euler, the SEA by RK4 inside
  // each step) walks the same steps without falling, a little slower (0.46 against 0.57 m/s): below
  // the criterion's 0.5 m/s, so it exits 1 (FAIL), which is the honest second opinion.
  const CommandResult r = vmc("sim stupid-walking --engine mujoco --json");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["engine"], "mujoco");
  EXPECT_GE(j["metrics"]["steps"].get<int>(), 8);
  EXPECT_EQ(j["stop_reason"], "") << "fell";
  EXPECT_NEAR(j["metrics"]["mean_speed"].get<double>(), 0.5, 0.1);
}

TEST(SimCommand, OutFolderHoldsTraceFiguresAndSummary) {
  const fs::path out = scratch("knee");
  const CommandResult r = vmc("sim knee-bends --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  for (const char* f : {"trace.csv", "knee_bends.png", "knee_bends.svg", "knee_bends.gp", "energy.png", "stick_figure.png",
                        "stick_figure.svg", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f) && fs::file_size(out / f) > 0) << f;
  EXPECT_FALSE(fs::exists(out / "INCOMPLETE"));
  std::ifstream trace(out / "trace.csv");
  std::string header;
  std::getline(trace, header);
  for (const char* c : {"t_s", "state", "q_left_knee", "qd_left_knee", "tau_d_left_knee", "tau_left_knee", "F_z_n",
                        "left_foot_fz_n", "V_j", "dVdt_w", "dissipation_w"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  fs::remove_all(out);
}

TEST(SimCommand, IntegratorFailureKeepsTheTraceMarkedIncomplete) {
  const fs::path out = scratch("fail");
  const CommandResult r = vmc("sim stupid-walking --max-steps 3 --out " + out.string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("integrator failed at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("too much work"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "INCOMPLETE"));
  EXPECT_TRUE(fs::exists(out / "trace.csv"));
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_FALSE(j["pass"].get<bool>());
  fs::remove_all(out);
}

TEST(SimCommand, BadInputIsOneLineNamingTheFieldAndLeavesNoFolder) {
  const fs::path out = scratch("bad");
  struct Case {
    std::string args, names;
  };
  for (const Case& c : std::vector<Case>{{"sim no-such-scenario", "no-such-scenario"},
                                         {"sim stupid-walking --set nosuch=1", "nosuch"},
                                         {"sim stupid-walking --set stride=-1", "stride"},
                                         {"sim stupid-walking --set stride=abc", "stride"},
                                         {"sim knee-bends --set mean_height=0.7", "mean_height"},
                                         {"sim stupid-walking --actuator magic", "--actuator"},
                                         {"sim stupid-walking --integrator rk4", "--integrator 'rk4'"},
                                         {"sim stupid-walking --engine mujoco --integrator cvode-bdf", "--integrator"},
                                         {"sim stupid-walking --timestep 0.0005", "--timestep"},
                                         {"sim stupid-walking --engine mujoco --timestep 0.0003", "timestep"},
                                         {"sim stupid-walking --atol=-1", "--atol"},
                                         {"sim stupid-walking --rtol 0", "--rtol"},
                                         {"sim stupid-walking --max-wall=-3", "--max-wall"},
                                         {"sim stupid-walking --max-total-steps 0", "--max-total-steps"},
                                         // Issue 9 case 7: each ran for minutes before.
                                         {"sim foot-vmc --t-end 0.2 --ground-step 0.05:5", "--ground-step '0.05:5'"},
                                         {"sim foot-ik --set kd_ankle_n_m_s_per_rad=1e12 --t-end 0.2", "kd_ankle_n_m_s_per_rad"},
                                         {"sim", "scenario"}}) {
    const CommandResult r = vmc(c.args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

TEST(SimCommand, WholeRunStepBudgetEndsTheRunWithExit3AndTheTraceKept) {
  const fs::path out = scratch("budget");
  const CommandResult r = vmc("sim foot-vmc --max-total-steps 400 --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("integrator failed at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("budget of 400 integrator steps"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "INCOMPLETE"));
  EXPECT_TRUE(fs::exists(out / "trace.csv"));
  fs::remove_all(out);
}

TEST(SimCommand, IntegratorAndTimestepAreChosenByNameAndReported) {
  const CommandResult help = vmc("sim --help");
  for (const char* name : {"cvode-bdf", "erk-bs32", "erk-dp54", "erk-verner65", "dirk-sdirk21", "dirk-ark32", "dirk-esdirk43"})
    EXPECT_NE(help.out.find(name), std::string::npos) << name;
  const CommandResult bdf = vmc("sim knee-bends --t-end 0.1 --json --integrator cvode-bdf --atol 1e-9");
  ASSERT_EQ(bdf.exit_code, 1) << bdf.err;  // 0.1 s is too short for its criteria
  EXPECT_EQ(nlohmann::json::parse(bdf.out)["integrator"]["name"], "cvode-bdf");
  const CommandResult fine = vmc("sim knee-bends --t-end 0.1 --json --engine mujoco --timestep 0.0005");
  const nlohmann::json j = nlohmann::json::parse(fine.out);
  EXPECT_EQ(j["integrator"]["name"], "mujoco-euler");
  EXPECT_EQ(j["integrator"]["steps"], 200);  // two MuJoCo steps per 1 ms control tick
}

TEST(SimCommand, TrotOmniJsonHasBooleanFlagsAndSegments) {
  // 3 s of a trot-omni with 1.5 s segments: the first two judged, the rest not reached (null means,
  // failing criteria, exit 1) - the contract's shape either way.
  const CommandResult r = vmc("sim trot-omni --t-end 3 --set segment_duration=1.5 --set settle=0.5 --json");
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scenario"], "trot-omni");
  const nlohmann::json& m = j["metrics"];
  ASSERT_TRUE(m["fell"].is_boolean());
  EXPECT_FALSE(m["fell"].get<bool>());
  for (const char* k : {"roll_max", "pitch_max", "height_dev_max"}) EXPECT_TRUE(m[k].is_number()) << k;
  ASSERT_TRUE(m["segments"].is_array());
  ASSERT_EQ(m["segments"].size(), 8u);
  EXPECT_EQ(m["segments"][1]["name"], "forward");
  EXPECT_DOUBLE_EQ(m["segments"][1]["t0"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(m["segments"][1]["t1"].get<double>(), 3.0);
  EXPECT_EQ(m["segments"][1]["command"], nlohmann::json::array({0.5, 0.0, 0.0}));
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(m["segments"][0]["mean"][k].is_number());
    EXPECT_TRUE(m["segments"][0]["rms_error"][k].is_number());
    EXPECT_TRUE(m["segments"][7]["mean"][k].is_null());  // never reached
  }
  EXPECT_LT(std::abs(m["segments"][0]["mean"][0].get<double>()), 0.05);  // in place
}

TEST(SimCommand, TrotImpactReportsItsImpulseAndWritesSideAndTopViews) {
  const fs::path out = scratch("impact");
  const CommandResult r =
      vmc("sim trot-impact --set impact_time=1 --set duration=4.5 --set recovery_limit=3 --json --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["metrics"]["impulse"].get<double>(), 88.0);
  EXPECT_TRUE(j["metrics"]["recovery_s"].is_number());
  EXPECT_GT(j["metrics"]["roll_peak"].get<double>(), 0.0);
  EXPECT_FALSE(j["metrics"]["fell"].get<bool>());
  for (const char* f : {"trot_impact.png", "stick_side.png", "stick_top.png", "stick_top.gp", "energy.png", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f) && fs::file_size(out / f) > 0) << f;
  std::ifstream trace(out / "trace.csv");
  std::string header;
  std::getline(trace, header);
  for (const char* c : {"q_root_0", "qd_root_5", "tau_d_FL_knee", "tau_FL_knee", "F_z_n", "T_x_n_m", "FL_foot_fz_n",
                        "FL_foot_y_m", "push_y_n", "v_y_true_m_s", "power_external_w", "V_j", "dVdt_w", "state"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  std::ifstream gp(out / "stick_top.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("y (m)"), std::string::npos);  // seen from above
}

TEST(SimCommand, SearchNeedsAScenarioWithOne) {
  const CommandResult r = vmc("sim stupid-walking --search");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--search"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(SimCommand, ListShowsEveryScenarioWithItsParameters) {
  const CommandResult r = vmc("sim --list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"foot-vmc", "foot-ik", "knee-bends", "stupid-walking", "walking", "trot-omni", "trot-terrain",
                        "trot-impact", "trot-speed", "--search: max_impulse_survived", "stride = ", "m/s"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

}  // namespace

namespace {

using namespace cli_test;

std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) fields.emplace_back();
      else fields.back() += c;
    }
    rows.push_back(fields);
  }
  return rows;
}

TEST(SimSweep, MapsWhereStupidWalkingWalks) {
  // Section 9.3's manual search over stride and single-support fraction, by machine.
  const fs::path csv = scratch("walk-sweep.csv"), maps = scratch("walk-maps");
  const CommandResult r =
      vmc("sweep " + std::string(VMC_SOURCE_DIR) + "/configs/sweep-stupid-walking.toml -j 2 --out " + csv.string() + " --plots " + maps.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 26u);
  const auto& head = rows.front();
  const auto col = [&](const std::string& n) { return std::find(head.begin(), head.end(), n) - head.begin(); };
  int passes = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_TRUE(rows[i][col("error")].empty()) << rows[i][col("error")];
    passes += rows[i][col("pass")] == "1";
    if (std::abs(std::stod(rows[i][col("stride")]) - 0.315) < 1e-9 &&
        std::abs(std::stod(rows[i][col("single_support_fraction")]) - 0.67) < 1e-9) {
      EXPECT_EQ(rows[i][col("pass")], "1") << "the scenario's own defaults walk";
    }
  }
  EXPECT_GE(passes, 1);
  EXPECT_LE(passes, 24);  // and it is not everywhere: the thesis's "extremely dependent" on parameters
  EXPECT_TRUE(fs::exists(maps / "map_pass.png"));
  EXPECT_TRUE(fs::exists(maps / "map_steps.png"));
  // The map shows one cell per point, each with that point's own 0/1 (no averaged corners).
  int cells = 0, passing_cells = 0;
  {
    std::ifstream map(maps / "map_pass.csv");
    for (std::string line; std::getline(map, line);) {
      if (line.empty() || line[0] == '#') continue;
      ++cells;
      passing_cells += line.substr(line.rfind(',') + 1) == "1";
    }
  }
  EXPECT_EQ(cells, 25);
  EXPECT_EQ(passing_cells, passes);
  // The README quotes this command's count: the sentence must match what it prints.
  const std::string summary = "every criterion met (passes where ≥ 0.5): " + std::to_string(passes) + " of 25 points pass";
  EXPECT_NE(r.err.find(summary), std::string::npos) << r.err;
  std::ifstream readme(std::string(VMC_SOURCE_DIR) + "/README.md");
  const std::string text((std::istreambuf_iterator<char>(readme)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(std::to_string(passes) + " of the 25\npoints pass"), std::string::npos)
      << "README.md's count of walking points has drifted from the sweep's " << passes;
  fs::remove(csv);
  fs::remove_all(maps);
}

TEST(SimSweep, AnInvalidPointIsARowWithItsErrorAndTheSweepGoesOn) {
  const fs::path spec = scratch("bad-walk.toml"), csv = scratch("bad-walk.csv");
  std::ofstream(spec) << "job = \"sim\"\noutputs = [\"steps\", \"fell\"]\n[sim]\nscenario = \"stupid-walking\"\n"
                         "control = \"continuous\"\nt_end = 0.5\n[[parameter]]\nname = \"stride\"\ngrid = \"list\"\n"
                         "values = [0.36, -0.1]\n";
  const CommandResult r = vmc("sweep " + spec.string() + " -j 1 --out " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[1].back().empty());
  EXPECT_NE(rows[2].back().find("stride"), std::string::npos) << rows[2].back();
  fs::remove(spec);
  fs::remove(csv);
}

double jsonMetric(const std::string& args, const std::string& name) {
  const CommandResult r = vmc(args + " --json");
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  return nlohmann::json::parse(r.out)["metrics"][name].get<double>();
}

TEST(SimSweep, PerturbationsGiveTheWorstCaseOverTheirRuns) {
  // Issue 12's robust objective: min_ and max_ of an output over the nominal run and each
  // [[sim.perturbation]] (whose parameters win over the point's), the same as separate runs.
  const fs::path spec = scratch("perturbed.toml"), csv = scratch("perturbed.csv");
  std::ofstream(spec) << "job = \"sim\"\noutputs = [\"mean_speed\", \"min_mean_speed\", \"max_mean_speed\", \"max_fell\"]\n"
                         "[sim]\nscenario = \"stupid-walking\"\ncontrol = \"continuous\"\nt_end = 1.0\n"
                         "[[sim.perturbation]]\ninitial_speed = 0.3\n[[sim.perturbation]]\ninitial_speed = 0.5\n"
                         "[[parameter]]\nname = \"initial_speed\"\ngrid = \"list\"\nvalues = [0.4]\n";
  const CommandResult r = vmc("sweep " + spec.string() + " -j 1 --out " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 2u);
  const auto& head = rows.front();
  const auto value = [&](const std::string& n) { return std::stod(rows[1][std::find(head.begin(), head.end(), n) - head.begin()]); };
  const std::string run = "sim stupid-walking --control continuous --t-end 1 --set initial_speed=";
  const double slow = jsonMetric(run + "0.3", "mean_speed"), nominal = jsonMetric(run + "0.4", "mean_speed"),
               fast = jsonMetric(run + "0.5", "mean_speed");
  EXPECT_NEAR(value("mean_speed"), nominal, 1e-6);
  EXPECT_NEAR(value("min_mean_speed"), std::min({slow, nominal, fast}), 1e-6);
  EXPECT_NEAR(value("max_mean_speed"), std::max({slow, nominal, fast}), 1e-6);
  EXPECT_LT(value("min_mean_speed"), value("max_mean_speed"));
  // A perturbation naming no parameter of the scenario is refused by name before any run.
  std::ofstream(spec) << "job = \"sim\"\n[sim]\nscenario = \"stupid-walking\"\n[[sim.perturbation]]\nfricton = 0.6\n"
                         "[[parameter]]\nname = \"stride\"\ngrid = \"list\"\nvalues = [0.3]\n";
  const CommandResult bad = vmc("sweep " + spec.string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("fricton"), std::string::npos) << bad.err;
  fs::remove(spec);
  fs::remove(csv);
}

TEST(SimSweep, SpecErrorsNameTheKey) {
  const fs::path spec = scratch("typo.toml");
  std::ofstream(spec) << "job = \"sim\"\n[sim]\nscenario = \"stupid-walking\"\n[[parameter]]\nname = \"strid\"\n"
                         "grid = \"list\"\nvalues = [0.3]\n";
  const CommandResult r = vmc("sweep " + spec.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("strid"), std::string::npos) << r.err;
  fs::remove(spec);
}

TEST(SimTune, HeightTrackingImprovesWhileStillWalking) {
  const CommandResult r = vmc("tune " + std::string(VMC_SOURCE_DIR) + "/configs/tune-stupid-walking-height.toml -j 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_LE(j["evaluations"].get<int>(), 20);
  EXPECT_TRUE(j["best"]["feasible"].get<bool>());
  EXPECT_LT(j["best"]["objective"].get<double>(), j["start"]["objective"].get<double>());
  EXPECT_GE(j["best"]["constraints"]["steps"].get<double>(), 8.0);
  EXPECT_LE(j["best"]["constraints"]["saturated_fraction"].get<double>(), 0.2);
  EXPECT_FALSE(j["history"].empty());
}

TEST(SimTune, RobustWalkingGainsHoldOverEveryPerturbation) {
  // configs/tune-walking-robust.toml: the worst case over nine walks per evaluation (README).
  const CommandResult r = vmc("tune " + std::string(VMC_SOURCE_DIR) + "/configs/tune-walking-robust.toml -j 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["best"]["feasible"].get<bool>());
  EXPECT_LT(j["best"]["objective"].get<double>(), 0.8 * j["start"]["objective"].get<double>());
  EXPECT_GE(j["best"]["constraints"]["min_steps"].get<double>(), 8.0);
  EXPECT_EQ(j["best"]["constraints"]["max_fell"].get<double>(), 0.0);
  EXPECT_LE(j["best"]["constraints"]["max_saturated_fraction"].get<double>(), 0.05);
  // The README quotes the start's and the best's worst height deviation in cm.
  std::ifstream readme(std::string(VMC_SOURCE_DIR) + "/README.md");
  const std::string text((std::istreambuf_iterator<char>(readme)), std::istreambuf_iterator<char>());
  char quote[96];
  std::snprintf(quote, sizeof quote, "(worst %.2f cm) to", 100.0 * j["start"]["objective"].get<double>());
  EXPECT_NE(text.find(quote), std::string::npos) << quote;
  std::snprintf(quote, sizeof quote, "(worst %.2f cm", 100.0 * j["best"]["objective"].get<double>());
  EXPECT_NE(text.find(quote), std::string::npos) << quote;
}

}  // namespace

namespace {

// Issue 13 part 3: your own robot and controller (examples/), without C++.
const std::string kArmArgs = "sim --model " + std::string(VMC_SOURCE_DIR) + "/examples/arm-press/robot.xml --controller ";

TEST(SimOwnRobot, ArmExampleWritesItsFolderAndPasses) {
  const fs::path out = scratch("own-robot");
  const CommandResult r = vmc(kArmArgs + VMC_SOURCE_DIR + "/examples/arm-press/controller.toml --json --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["pass"].get<bool>());
  EXPECT_EQ(j["criteria"].size(), 3u);
  EXPECT_NEAR(j["metrics"]["mean_fingertip_fz_n"].get<double>(), 15.0, 0.5);  // the 15 N virtual push
  for (const char* f : {"trace.csv", "summary.json", "components.png", "joints.svg", "stick_figure.gp"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  fs::remove_all(out);
  // MuJoCo's own stepping and contacts give the same press (README: 14.9 N on both).
  const CommandResult m = vmc(kArmArgs + VMC_SOURCE_DIR + "/examples/arm-press/controller.toml --json --engine mujoco");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NEAR(nlohmann::json::parse(m.out)["metrics"]["mean_fingertip_fz_n"].get<double>(), 15.0, 0.5);
}

TEST(SimOwnRobot, ABadControllerFileIsExit2NamingKeyAndLineAndWritesNothing) {
  const fs::path out = scratch("own-robot-bad"), dir = scratch("own-robot-files");
  fs::create_directories(dir);
  struct Case {
    std::string toml, names;
  };
  for (const Case& c : std::vector<Case>{
           {"[[actuator]]\njoint = \"elbow\"\ntype = \"magic\"\n", "[[actuator]] 1 (line 1): type = 'magic'"},
           {"[[actuator]]\njoint = \"elbow\"\n[[component]]\nname = \"c\"\ntype = \"spring_damper\"\nfrom = \"world\"\nto = \"hand\"\n"
            "axes = [\"x\"]\nset_point = { type = \"sinusoid\", mean = 0.1, amplitude = 0.1 }\n",
            "[[component]] 'c' (line 3): set_point.period: is missing"},
           {"[[actuator]]\njoint = \"elbow\"\n[[criterion]]\ncolumn = \"t_s\"\nstatistic = \"median\"\nmax = 1\n",
            "[[criterion]] 1 (line 3): statistic = 'median' is invalid"},
           {"[[actuator]]\njoint = \"elbow\"\n[sensors]\nimu_body = \"hand\"\n", "[sensors] imu_body: 'hand' has no free joint"},
           {"[[actuator]]\njoint = \"elbow\"\n[sensors]\nencoders = [\"shoulder\", \"wrist\"]\n[simulation]\nduration = 0.1\n#sea", "--actuator"}}) {
    std::ofstream(dir / "c.toml") << c.toml;
    const bool sea = c.toml.find("#sea") != std::string::npos;
    const CommandResult r = vmc(kArmArgs + (dir / "c.toml").string() + (sea ? " --actuator sea" : "") + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.toml << ": " << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  std::ofstream(dir / "robot.xml") << "<mujoco><worldbody><body><geom size='1'/></body></mujoco>";  // unclosed
  const std::string arm = std::string(VMC_SOURCE_DIR) + "/examples/arm-press/controller.toml";
  for (const std::string& args : {std::string("sim --controller x.toml"), kArmArgs + "missing.toml", "sim knee-bends " + kArmArgs.substr(4) + "x.toml",
                                  kArmArgs + arm + " --set k=1", "sim --model " + (dir / "robot.xml").string() + " --controller " + arm}) {
    const CommandResult r = vmc(args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  fs::remove_all(dir);
}

}  // namespace
