// Issue 9, the input half: every malformed input is exit 2 with one line naming the field as the
// user wrote it, the value and the accepted range; nothing is computed or written first.
// One named test per case of the issue (8, 9, 10, 11, 12 and -j of 15), plus the corners of the
// accepted ranges, which must compute (exit 0) rather than fail inside the linear algebra.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

using namespace cli_test;

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

/// Writes text to a scratch file and returns its path.
std::string file(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p) << text;
  return p.string();
}

/// vmc ARGS must exit 2 with one line on stderr containing every fragment, and nothing on stdout.
void expectBadInput(const std::string& args, std::initializer_list<std::string> fragments) {
  const CommandResult r = vmc(args);
  EXPECT_EQ(r.exit_code, 2) << "vmc " << args << "\n" << r.err;
  EXPECT_EQ(lines(r.err), 1) << "vmc " << args << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << "vmc " << args << "\n" << r.out;
  for (const std::string& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << "vmc " << args << ": want '" << f << "' in\n" << r.err;
}

const std::string kListSweep = "outputs = [\"stable\"]\n[[parameter]]\nname = \"wv\"\ngrid = \"list\"\nvalues = [5.0, 10.0]\n";
const std::string kTune =
    "maximize = \"wv\"\n[[variable]]\nname = \"wv\"\nfrom = 1.0\nto = 60.0\n"
    "[[constraint]]\noutput = \"small_gain_margin\"\nmin = 1.0\n";

// ---------------------------------------------------------------- case 8: unbounded work

TEST(Issue9Case8, TuneStartsOutOfRangeAreRejected) {
  expectBadInput("tune " + file("starts1.toml", "starts = 100000000\n" + kTune), {"starts = 100000000", "[1, 10000]"});
  expectBadInput("tune " + file("starts2.toml", "starts = -2147483653\n" + kTune), {"starts = -2147483653", "[1, 10000]"});
  expectBadInput("tune " + file("evals.toml", "starts = 10000\n" + kTune + "max_evaluations = 100000\n"),
                 {"[[constraint]] 1: max_evaluations"});  // a key after [[constraint]] belongs to it
  expectBadInput("tune " + file("evals2.toml", "starts = 10000\nmax_evaluations = 100000\n" + kTune), {"starts", "10000000"});
}

TEST(Issue9Case8, SweepSizeIsLimitedUnlessAllowLarge) {
  const std::string big = "[[parameter]]\nname = \"wv\"\nfrom = 1.0\nto = 2.0\ncount = 400000\n"
                          "[[parameter]]\nname = \"ks\"\nfrom = 1.0\nto = 2.0\ncount = 400000\n";
  const fs::path csv = scratch("big.csv");
  expectBadInput("sweep " + file("big.toml", big) + " --out " + csv.string(), {"160000000000", "10000000", "--allow-large"});
  EXPECT_FALSE(fs::exists(csv));
  expectBadInput("sweep " + file("big.toml", big) + " --allow-large --out " + csv.string(), {"160000000000", "100000000"});
  expectBadInput("sweep " + file("samples.toml", "samples = 20000000\n[[parameter]]\nname = \"wv\"\ngrid = \"lhs\"\nfrom = 1.0\nto = 2.0\n") +
                     " --out " + csv.string(),
                 {"samples = 20000000", "[1, 10000000]"});
  expectBadInput("sweep " + file("count.toml", "[[parameter]]\nname = \"wv\"\nfrom = 1.0\nto = 2.0\ncount = 10000001\n") +
                     " --out " + csv.string(),
                 {"[[parameter]] 1: count = 10000001", "[2, 10000000]"});
  EXPECT_FALSE(fs::exists(csv));
}

TEST(Issue9Case8, LimitsAreStatedInHelp) {
  const CommandResult sweep = vmc("sweep --help");
  EXPECT_NE(sweep.out.find("--allow-large"), std::string::npos);
  EXPECT_NE(sweep.out.find("10000000"), std::string::npos);
  const CommandResult tune = vmc("tune --help");
  EXPECT_NE(tune.out.find("10000"), std::string::npos) << tune.out;
  const CommandResult analyze = vmc("analyze --help");
  EXPECT_NE(analyze.out.find("in [1e-06, 1e+12] N/m"), std::string::npos) << analyze.out;  // --ks
}

// ---------------------------------------------------------------- case 9: integer wrap

TEST(Issue9Case9, IntegersAreRangeCheckedBeforeNarrowing) {
  const std::string grid = "[[parameter]]\nname = \"wv\"\nfrom = 1.0\nto = 2.0\n";
  expectBadInput("sweep " + file("c1.toml", grid + "count = 4294967298\n"), {"[[parameter]] 1: count = 4294967298", "[2, 10000000]"});
  expectBadInput("sweep " + file("c2.toml", grid + "count = 2147483650\n"), {"[[parameter]] 1: count = 2147483650"});
  expectBadInput("sweep " + file("c3.toml", "[[parameter]]\nname = \"wv\"\ngrid = \"log\"\nfrom = 1.0\nto = 2.0\ncount = 4294967297\n"),
                 {"[[parameter]] 1: count"});
  expectBadInput("sweep " + file("s1.toml", "samples = 4294967297\n[[parameter]]\nname = \"wv\"\ngrid = \"lhs\"\nfrom = 1.0\nto = 2.0\n"),
                 {"samples = 4294967297"});
  expectBadInput("tune " + file("t1.toml", "starts = 4294967297\n" + kTune), {"starts = 4294967297"});
  expectBadInput("tune " + file("t2.toml", "seed = 4294967296\n" + kTune), {"seed = 4294967296", "[0, 4294967295]"});
  // A TOML integer beyond 64 bits is a syntax error with its line.
  expectBadInput("sweep " + file("c4.toml", grid + "count = 99999999999999999999\n"), {"line 5"});
}

// ---------------------------------------------------------------- case 10: unknown keys, types, duplicates

TEST(Issue9Case10, EveryTableRejectsUnknownKeysAndWrongTypes) {
  expectBadInput("sweep " + file("k1.toml", kListSweep + "bogus = 1\n"), {"[[parameter]] 1: bogus", "unknown key"});
  expectBadInput("sweep " + file("k2.toml", "[[parameter]]\nname = \"wv\"\nfrom = 1.0\nto = 2.0\ncount = \"x\"\n"),
                 {"[[parameter]] 1: count", "got a string"});
  expectBadInput("sweep " + file("k3.toml", "[[parameter]]\nname = \"wv\"\ngrid = 5\nfrom = 1.0\nto = 2.0\ncount = 2\n"),
                 {"[[parameter]] 1: grid", "got an integer"});
  expectBadInput("sweep " + file("k4.toml", "seed = \"abc\"\n" + kListSweep), {"seed", "got a string"});
  expectBadInput("sweep " + file("k5.toml", "[[parameter]]\nname = \"wv\"\ngrid = \"lhs\"\nfrom = 1.0\nto = 2.0\ncount = 3\n"),
                 {"[[parameter]] 1: count", "unknown key"});
  expectBadInput("sweep " + file("k6.toml", kListSweep + "[base]\nks = \"ten\"\n"), {"[base] ks", "got a string"});
  expectBadInput("sweep " + file("k7.toml", kListSweep + "[base]\nspring = 3.0\n"), {"[base] spring", "unknown key"});
  expectBadInput("sweep " + file("k8.toml", "job = \"sim\"\n" + kListSweep + "[sim]\nscenario = \"foot-vmc\"\nspeed = 3\n"),
                 {"[sim] speed", "unknown key"});
  expectBadInput("tune " + file("k9.toml", kTune + "limit = 3\n"), {"[[constraint]] 1: limit", "unknown key"});
  expectBadInput("tune " + file("k10.toml", "algorithm = 3\n" + kTune), {"algorithm", "got an integer"});
  expectBadInput("analyze --config " + file("k11.toml", "[mimo]\nrobot_mass = [[1.0]]\nextra = 1\n"), {"mimo.extra", "unknown key"});
  expectBadInput("analyze --config " + file("k12.toml", "ks = true\n"), {"ks", "got a boolean"});
}

TEST(Issue9Case10, DuplicatesAreRejected) {
  expectBadInput("sweep " + file("d1.toml", kListSweep + "[[parameter]]\nname = \"wv\"\nfrom = 1.0\nto = 2.0\ncount = 2\n"),
                 {"[[parameter]] 2: name", "'wv' is already swept by [[parameter]] 1"});
  expectBadInput("sweep " + file("d2.toml", "outputs = [\"stable\", \"d_vm\", \"stable\"]\n[[parameter]]\nname = \"wv\"\ngrid = \"list\"\nvalues = [5.0]\n"),
                 {"outputs", "'stable' twice"});
  expectBadInput("sweep " + file("d3.toml", "[[parameter]]\nname = \"wv\"\ngrid = \"list\"\nvalues = [5.0, 6.0, 5.0]\n"),
                 {"[[parameter]] 1: values", "5 twice"});
  expectBadInput("sweep " + file("d4.toml", "ks = 1.0\nks = 2.0\n" + kListSweep), {"line 2"});  // TOML's own rule
  expectBadInput("tune " + file("d5.toml", kTune + "[[variable]]\nname = \"wv\"\nfrom = 2.0\nto = 3.0\n"),
                 {"[[variable]] 2: name", "already [[variable]] 1"});
  expectBadInput("tune " + file("d6.toml", kTune + "[[constraint]]\noutput = \"small_gain_margin\"\nmin = 2.0\n"),
                 {"[[constraint]] 2: output", "already has a min"});
}

TEST(Issue9Case10, NanAndInfinityAreRejectedWhereMeaningless) {
  expectBadInput("tune " + file("n1.toml", "maximize = \"wv\"\n[[variable]]\nname = \"wv\"\nfrom = 1.0\nto = 60.0\n"
                                           "[[constraint]]\noutput = \"small_gain_margin\"\nmin = nan\n"),
                 {"[[constraint]] 1: min = nan"});
  expectBadInput("tune " + file("n2.toml", "maximize = \"wv\"\n[[variable]]\nname = \"wv\"\nfrom = 1.0\nto = inf\n"),
                 {"[[variable]] 1: to = inf"});
  expectBadInput("sweep " + file("n3.toml", "[[parameter]]\nname = \"wv\"\ngrid = \"list\"\nvalues = [5.0, nan]\n"),
                 {"[[parameter]] 1: values [2] = nan"});
  expectBadInput("analyze --config " + file("n4.toml", "wv = nan\n"), {"wv = nan"});
  expectBadInput("analyze --config " + file("n5.toml", "wenv = -inf\n"), {"wenv = -inf"});
  // wenv = inf is the documented "every frequency".
  EXPECT_EQ(vmc("analyze --json --config " + file("n6.toml", "wenv = inf\n")).exit_code, 0);
}

// ---------------------------------------------------------------- case 11: magnitudes are exit 2 up front

TEST(Issue9Case11, OutOfRangeMagnitudesAreExitTwoWithTheRange) {
  expectBadInput("analyze --ks 1e308", {"--ks = 1e308", "in [1e-06, 1e+12] N/m"});
  expectBadInput("analyze --wb 1e308", {"--wb = 1e308", "rad/s"});
  expectBadInput("analyze --wn 1.79e308", {"--wn = 1.79e308", "in [0.001, 1e+06] rad/s"});
  expectBadInput("analyze --wenv 4.9e-324", {"--wenv = 4.9e-324", "or inf"});
  expectBadInput("analyze --mr 1e-308", {"--mr = 1e-308", "kg"});
  expectBadInput("analyze --zn 4.9e-324", {"--zn = 4.9e-324"});
  expectBadInput("analyze --ks 1e999", {"--ks", "overflows"});
  // In range one by one, but the derived compensator 1 + K_p = mm wn^2 / ks = 9e-19 would round to 0.
  expectBadInput("analyze --actuator sea-physical --ks 1e12 --mm 1e-9", {"mm, wn, ks", "1 + K_p", "or give kp"});
  EXPECT_EQ(vmc("analyze --json --actuator sea-physical --ks 1e12 --mm 1e-9 --kp 1 --kd 1e-3").exit_code, 0);
  // With kp given, the derived kd = 2 zn wn mm / ks = 4e-20 puts the compensator's zero at 5e19 rad/s.
  expectBadInput("analyze --actuator sea-physical --ks 1e12 --mm 1e-9 --kp 1", {"kd (derived", "corner"});
  // A spring damping so small that the spring's corner ks / bs = 1e301 rad/s lies beyond any band.
  expectBadInput("analyze --actuator sea-physical --bs 1e-300", {"bs = 1e-300", "corner", "or bs = 0"});
  EXPECT_EQ(vmc("analyze --json --actuator sea-physical --bs 1e-11").exit_code, 0);
  // The same for the compensator's zero (1 + kp) / kd (found by the sanitizer harness's fuzzing).
  expectBadInput("analyze --actuator sea-physical --kp 4 --kd 1e-300", {"kd = 1e-300", "corner", "or kd = 0"});
  EXPECT_EQ(vmc("analyze --json --actuator sea-physical --kp 4 --kd 5e-12").exit_code, 0);
}

TEST(Issue9Case11, ConfigAndBaseValuesNameTheirKey) {
  expectBadInput("analyze --config " + file("m1.toml", "ks = 1e308\n"), {"ks = 1e+308", "N/m"});
  expectBadInput("sweep " + file("m2.toml", kListSweep + "[base]\nks = 1e308\n"), {"[base] ks = 1e+308"});
}

// ---------------------------------------------------------------- case 12: the user's own names

TEST(Issue9Case12, MessagesNameWhatTheUserTyped) {
  expectBadInput("analyze --wv 1e308", {"--wv = 1e308"});
  expectBadInput("analyze --mr 1e308", {"--mr = 1e308"});
  expectBadInput("analyze --actuator sea-physical --mm 1e308", {"--mm = 1e308"});
  expectBadInput("locus --to=nan", {"--to = nan"});
  expectBadInput("locus --from=-5", {"--from = -5"});
  expectBadInput("analyze --wv ''", {"--wv", "'' is not a number"});
  expectBadInput("analyze --wv 5x", {"--wv", "'5x' is not a number"});
  expectBadInput("forces trot-support --w=1e-308", {"w = 1e-308", "[0.001, 100] m"});
  expectBadInput("forces dual-leg --L1 1e308 --joints=0,0.5,0,0.1,0.5,0 --wrench=0,1,0", {"L1 = 1e+308"});
  expectBadInput("saturation single-leg --direction=1e308,0", {"direction = 1e+308"});
  // The mechanism commands name their fields without dashes, as their other messages do (joints, legs).
  expectBadInput("sim knee-bends --set knee_torque_limit=-1e6", {"knee_torque_limit = -1e+06"});
}

TEST(Issue9Case12, TinyButNonzeroDirectionIsADirection) {
  // Its squared norm underflows to zero; the direction is still (1, 0).
  const CommandResult r = vmc("saturation single-leg --direction=1e-320,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["direction"][0].get<double>(), 1.0);
  EXPECT_EQ(j["largest_force"], nlohmann::json::parse(vmc("saturation single-leg --direction=1,0 --json").out)["largest_force"]);
}

TEST(Issue9Case12, MimoMatrixErrorsNameTheTomlKey) {
  const std::string two = "[[1.0, 0.0], [0.0, 1.0]]";
  const std::string three = "[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]";
  const auto mimo = [&](const std::string& mass, const std::string& damping) {
    return "[mimo]\nrobot_mass = " + mass + "\nrobot_damping = " + damping + "\nrobot_stiffness = " + two +
           "\nvm_stiffness = " + two + "\nvm_damping = " + two + "\n";
  };
  expectBadInput("analyze --config " + file("mimo1.toml", mimo(three, two)), {"mimo.robot_mass", "is 3x3", "2x2"});
  expectBadInput("analyze --config " + file("mimo2.toml", mimo(two, three)), {"mimo.robot_damping", "is 3x3"});
  expectBadInput("analyze --config " + file("mimo3.toml", mimo("[[1.0, 2.0], [2.0, 1.0]]", two)), {"mimo.robot_mass", "eigenvalues"});
  expectBadInput("analyze --config " + file("mimo4.toml", mimo("[[1.0, 0.0], [0.0]]", two)), {"mimo.robot_mass", "row 2"});
  expectBadInput("analyze --config " + file("mimo5.toml", mimo("[[1.0, 0.0], [0.0, nan]]", two)), {"mimo.robot_mass (2,2) = nan"});
  expectBadInput("sweep " + file("mimo6.toml", kListSweep + "[base]\n" + mimo(three, two).replace(0, 6, "[base.mimo]")),
                 {"[base] mimo.robot_mass", "is 3x3"});
}

// ---------------------------------------------------------------- case 15: -j

TEST(Issue9Case15, ZeroAndNegativeThreadCountsAreRejected) {
  const std::string sweep = file("j.toml", kListSweep);
  const fs::path csv = scratch("j.csv");
  for (const char* j : {"0", "-1", "-8", "1025"}) {
    expectBadInput("sweep " + sweep + " -j " + j + " --out " + csv.string(), {"-j = " + std::string(j), "[1, 1024]"});
    expectBadInput("tune " + file("jt.toml", kTune) + " -j " + j, {"-j = " + std::string(j)});
  }
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_EQ(vmc("sweep " + sweep + " -j 1 --out " + csv.string()).exit_code, 0);
  fs::remove(csv);
}

// ---------------------------------------------------------------- the accepted ranges compute

/// Every parameter at either end of its range (the others at their defaults), and every frequency
/// at once at either end: vmc analyze computes (exit 0, finite JSON), never an internal failure.
TEST(InputRanges, CornersOfTheAcceptedRangesCompute) {
  const std::vector<std::string> corners = {
      "--ks 1e-6", "--ks 1e12", "--wn 1e-3", "--wn 1e6", "--zn 1e-6", "--zn 1e3", "--mr 1e-6", "--mr 1e9",
      "--zv 0", "--zv 1e-3", "--zv 1e3", "--wv 1e-3", "--wv 1e6", "--wb 1e-6", "--wb 1e9", "--wenv 1e-6", "--wenv 1e12",
      "--actuator bandlimited --bw 1e-3", "--actuator bandlimited --bw 1e6",
      "--actuator sea-physical --mm 1e-9", "--actuator sea-physical --mm 1e6", "--actuator sea-physical --bs 1e9",
      "--actuator sea-physical --kp 1e24 --kd 1e21", "--actuator sea-physical --kp -0.999 --kd 0",
      "--wn 1e6 --wv 1e6 --wb 1e9", "--wn 1e-3 --wv 1e-3 --wb 1e-6", "--ks 1e12 --mr 1e-6 --wv 1e6",
  };
  for (const std::string& c : corners) {
    const CommandResult r = vmc("analyze --json " + c);
    EXPECT_EQ(r.exit_code, 0) << "vmc analyze " << c << "\n" << r.err;
    if (r.exit_code == 0) {
      EXPECT_NO_THROW(nlohmann::json::parse(r.out)) << c;
    }
  }
}

}  // namespace
