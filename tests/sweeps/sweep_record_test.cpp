// What a sweep journal records of its spec: the same for the same parsed spec however it is
// spelled, and different, naming the key, for any change to what the rows are computed from.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sweeps/sweep_record.hpp"
#include "vmc_version.hpp"

namespace vmc {
namespace {

namespace fs = std::filesystem;

SweepRecord recordOf(const std::string& toml) {
  const fs::path path = fs::temp_directory_path() / ("vmc_record_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(path) << toml;
  const SweepRecord r = sweepRecord(SweepSpec::load(path.string()));
  fs::remove(path);
  return r;
}

const std::string kSpec =
    "outputs = [\"small_gain_margin\", \"stable\"]\n[base]\nmr = 10.0\nwv = 3.0\n"
    "[[parameter]]\nname = \"wv\"\ngrid = \"log\"\nfrom = 1.0\nto = 60.0\ncount = 5\n"
    "[[parameter]]\nname = \"zn\"\ngrid = \"list\"\nvalues = [0.5, 0.7]\n";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

TEST(SweepRecord, TheSameSpecSpelledDifferentlyHasTheSameRecord) {
  const SweepRecord a = recordOf(kSpec);
  // Comments, integer spelling, a swept parameter's base value: nothing a row depends on.
  const SweepRecord b = recordOf("# a comment\n" + replaced(replaced(kSpec, "to = 60.0", "to = 60"), "wv = 3.0", "wv = 7.0"));
  EXPECT_EQ(recordText(a), recordText(b));
  EXPECT_EQ(recordHash(a), recordHash(b));
  EXPECT_EQ(recordChanges(a, b), "");
  EXPECT_EQ(a.front(), (std::pair<std::string, std::string>("vmc version", kVersion)));
  EXPECT_EQ(parseRecord(recordText(a)), a);
}

TEST(SweepRecord, EveryChangeToWhatIsComputedIsNamed) {
  const SweepRecord a = recordOf(kSpec);
  struct Change {
    std::string from, to, named;
  };
  for (const Change& c : {Change{"\"stable\"]", "\"d_vm\"]", "outputs (was small_gain_margin, stable, now small_gain_margin, d_vm)"},
                          Change{"to = 60.0", "to = 50.0", "parameter wv range (was 1 .. 60, now 1 .. 50)"},
                          Change{"count = 5", "count = 4", "parameter wv count (was 5, now 4)"},
                          Change{"grid = \"log\"", "grid = \"linear\"", "parameter wv grid (was log, now linear)"},
                          Change{"0.5, 0.7", "0.5, 0.75", "parameter zn values"}, Change{"mr = 10.0", "mr = 11.0", "base.mr (was 10, now 11)"}}) {
    const SweepRecord b = recordOf(replaced(kSpec, c.from, c.to));
    EXPECT_NE(recordHash(a), recordHash(b)) << c.named;
    EXPECT_NE(recordChanges(a, b).find(c.named), std::string::npos) << recordChanges(a, b);
  }
  SweepRecord other_version = a;
  other_version.front().second = "0.0.0-other";
  EXPECT_NE(recordChanges(other_version, a).find("vmc version"), std::string::npos);
  EXPECT_NE(recordHash(other_version), recordHash(a));
}

}  // namespace
}  // namespace vmc
