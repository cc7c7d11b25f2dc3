// Issue 9, file safety, end to end through the vmc binary: --out never deletes what vmc did not
// write (cases 1, 2, 15), replacing is safe against kills and stale staging is cleared (3),
// --resume refuses journals of another spec (4), every write is checked: stdout, files on a full
// disk, sweep journals and CSVs (5), a second run on the same output is refused while the lock is
// held (6), plots with nothing to draw are skipped or drawn empty, never an error (13, 14).
//
// Full disks are small tmpfs mounts and read-only folders read-only bind mounts; both need root
// (CI runs as root). Where mounting is not permitted the test is skipped with the reason.

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_support.hpp"

namespace {

using namespace cli_test;

const std::string kConfigs = std::string(VMC_SOURCE_DIR) + "/configs/";

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

/// A fresh empty folder for one test.
fs::path folder(const std::string& name) {
  const fs::path p = scratch(name);
  fs::create_directories(p);
  return p;
}

/// Entries of `dir` whose name starts with `prefix`.
std::vector<std::string> entriesStartingWith(const fs::path& dir, const std::string& prefix) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path().filename().string());
  return found;
}

/// A started vmc process (fork + exec), stderr to /dev/null, stdout to /dev/null.
pid_t start(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    std::vector<char*> argv = {const_cast<char*>(VMC_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(VMC_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

/// Waits for a started process; its exit code, or -signal.
int finish(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

bool waitFor(const std::function<bool()>& condition, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

/// The names a complete vmc output folder lists in its marker, and whether the folder holds
/// exactly them: what a kill at any moment must leave in place.
bool completeOutputFolder(const fs::path& dir) {
  std::ifstream marker(dir / ".vmc-output");
  std::string line;
  std::set<std::string> listed;
  bool in_list = false;
  while (std::getline(marker, line)) {
    if (in_list) listed.insert(line);
    else in_list = line == "files:";
  }
  if (!in_list || listed.empty()) return false;
  std::set<std::string> present;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != ".vmc-output") present.insert(e.path().filename().string());
  return present == listed;
}

/// True once the output's lock file names `pid` (a killed run's lock file stays, unlocked).
bool lockHeldBy(const fs::path& lock_file, pid_t pid) { return slurp(lock_file) == std::to_string(pid) + "\n"; }

/// A tmpfs of `bytes` mounted on `dir` for the test's life: a disk that fills up.
class SmallDisk {
 public:
  SmallDisk(const fs::path& dir, size_t bytes) : dir_(dir) {
    fs::create_directories(dir);
    const std::string options = "size=" + std::to_string(bytes);
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
    if (!mounted_) why_ = std::strerror(errno);
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string why_;
};

/// `dir` made read-only: a read-only bind mount as root (chmod does not stop root), chmod otherwise.
class ReadOnlyFolder {
 public:
  explicit ReadOnlyFolder(const fs::path& dir) : dir_(dir) {
    fs::create_directories(dir);
    if (::geteuid() != 0) {
      fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
      ok_ = true;
      return;
    }
    mounted_ = ::mount(dir.c_str(), dir.c_str(), nullptr, MS_BIND, nullptr) == 0;
    ok_ = mounted_ && ::mount(nullptr, dir.c_str(), nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY, nullptr) == 0;
    if (!ok_) why_ = std::strerror(errno);
  }
  ~ReadOnlyFolder() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
    if (::geteuid() != 0) fs::permissions(dir_, fs::perms::owner_all);
  }
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }

 private:
  fs::path dir_;
  bool mounted_ = false, ok_ = false;
  std::string why_;
};

void expectOneLine(const CommandResult& r, const std::string& contains) {
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(contains), std::string::npos) << r.err;
}

// ---- case 1: --out never deletes what vmc did not write ----

TEST(OutFolderSafety, OutDotAndItsAncestorsAreRefusedAndNothingIsDeleted) {
  const fs::path dir = folder("dot");
  ASSERT_EQ(vmc("analyze --out " + (dir / "prev").string()).exit_code, 0);
  std::ofstream(dir / "prev" / "notes.txt") << "my notes\n";
  const size_t before = std::distance(fs::directory_iterator(dir / "prev"), fs::directory_iterator());
  for (const std::string& out : std::vector<std::string>{".", "./", "..", "../..", "/", (dir / "prev").string()}) {
    const CommandResult r = vmc("analyze --out " + out, dir / "prev");
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << "refused before any work: " << r.out;
  }
  EXPECT_EQ(slurp(dir / "prev" / "notes.txt"), "my notes\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "prev"), fs::directory_iterator()), static_cast<long>(before));
  // In an empty folder too (it failed with "cannot remove: Invalid argument").
  fs::create_directories(dir / "empty");
  const CommandResult r = vmc("analyze --out .", dir / "empty");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expectOneLine(r, "working directory");
}

TEST(OutFolderSafety, AFileTheUserAddedToAnOutputFolderIsNeverDeleted) {
  const fs::path out = folder("added") / "res";
  ASSERT_EQ(vmc("analyze --out " + out.string()).exit_code, 0);
  std::ofstream(out / "notes.txt") << "keep me\n";
  const CommandResult r = vmc("analyze --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expectOneLine(r, "notes.txt");
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(slurp(out / "notes.txt"), "keep me\n");
  EXPECT_TRUE(fs::exists(out / "analysis.json"));
}

TEST(OutFolderSafety, AFolderVmcDidNotWriteIsRefusedBeforeAnySimulation) {
  const fs::path out = folder("foreign") / "mine";
  fs::create_directories(out);
  std::ofstream(out / "data.txt") << "precious\n";
  // Before the fix, sim ran the whole 8 s walk (and printed its summary) before refusing with exit 1.
  const CommandResult sim = vmc("sim stupid-walking --out " + out.string());
  EXPECT_EQ(sim.exit_code, 2) << sim.err;
  expectOneLine(sim, "not written by vmc");
  EXPECT_TRUE(sim.out.empty()) << "simulated before refusing: " << sim.out;
  for (const std::string& command : std::vector<std::string>{"analyze", "locus", "saturation single-leg", "tune " + kConfigs + "tune-wv-small-gain.toml"}) {
    const CommandResult r = vmc(command + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << command << ": " << r.out;
  }
  EXPECT_EQ(slurp(out / "data.txt"), "precious\n");
  // A file where the folder would go, and a symbolic link, are refused alike.
  std::ofstream(out.parent_path() / "a-file") << "x";
  EXPECT_EQ(vmc("analyze --out " + (out.parent_path() / "a-file").string()).exit_code, 2);
  fs::create_directory_symlink(out, out.parent_path() / "link");
  EXPECT_EQ(vmc("analyze --out " + (out.parent_path() / "link").string()).exit_code, 2);
  EXPECT_EQ(slurp(out.parent_path() / "a-file"), "x");
}

// ---- case 2: trailing slashes ----

TEST(OutFolderSafety, ATrailingSlashIsNormalised) {
  const fs::path dir = folder("slash");
  for (int run = 0; run < 2; ++run) {  // the second run replaces the first
    const CommandResult r = vmc("analyze --out res/", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(completeOutputFolder(dir / "res"));
  }
  const CommandResult sim = vmc("sim foot-vmc --t-end 0.1 --out simres/", dir);
  EXPECT_TRUE(sim.exit_code == 0 || sim.exit_code == 1) << sim.err;  // 1: a criterion of the cut-short run failed
  EXPECT_NE(sim.err.find("wrote"), std::string::npos) << sim.err;
  EXPECT_TRUE(fs::exists(dir / "simres" / "trace.csv"));
  EXPECT_TRUE(entriesStartingWith(dir, ".res.").empty());
}

TEST(SweepOutputSafety, AFolderOrATrailingSlashIsRefusedBeforeAnyPoint) {
  const fs::path dir = folder("sweepdir");
  const std::string spec = kConfigs + "sweep-failures.toml";
  CommandResult r = vmc("sweep " + spec + " --out sd/", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expectOneLine(r, "is a folder");
  EXPECT_FALSE(fs::exists(dir / "sd"));
  fs::create_directories(dir / "sd2");
  r = vmc("sweep " + spec + " --out sd2", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(fs::is_empty(dir / "sd2")) << "no journals, no .tmp";
  std::ofstream(dir / "data.csv") << "my,own,data\n";
  r = vmc("sweep " + spec + " --out data.csv", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expectOneLine(r, "not a vmc sweep CSV");
  EXPECT_EQ(slurp(dir / "data.csv"), "my,own,data\n");
  ASSERT_EQ(vmc("sweep " + spec + " --out ok.csv", dir).exit_code, 0);
  EXPECT_EQ(vmc("sweep " + spec + " --out ok.csv", dir).exit_code, 0) << "its own CSV is replaced";
  EXPECT_EQ(entriesStartingWith(dir, "ok.csv.").size() + entriesStartingWith(dir, ".ok.csv").size(), 0u);
}

// ---- case 15 (the --out part) ----

TEST(OutFolderSafety, AnEmptyOutIsRefused) {
  const fs::path dir = folder("emptyout");
  for (const std::string& command : std::vector<std::string>{"analyze --out ''", "locus --out ''", "saturation single-leg --out ''",
                                     "sim foot-vmc --t-end 0.05 --out ''", "tune " + kConfigs + "tune-wv-small-gain.toml --out ''",
                                     "sweep " + kConfigs + "sweep-failures.toml --out ''",
                                     "sweep " + kConfigs + "sweep-wv-wn.toml --out w.csv --plots ''"}) {
    const CommandResult r = vmc(command, dir);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << command << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << command;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

// ---- unwritable parents ----

TEST(OutFolderSafety, AReadOnlyParentIsRefusedUpFront) {
  const fs::path dir = folder("readonly") / "ro";
  const ReadOnlyFolder ro(dir);
  if (!ro.ok()) GTEST_SKIP() << "cannot make a read-only folder here: " << ro.why();
  for (const std::string& command : {"analyze --out " + (dir / "res").string(), "sim stupid-walking --out " + (dir / "res").string(),
                                     "sweep " + kConfigs + "sweep-failures.toml --out " + (dir / "w.csv").string(),
                                     "analyze --out " + (dir / "deeper" / "res").string()}) {
    const CommandResult r = vmc(command);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    expectOneLine(r, "cannot write in");
    EXPECT_TRUE(r.out.empty()) << command << ": " << r.out;
  }
}

// ---- case 3: safe replace, stale staging ----

TEST(OutFolderSafety, StaleStagingOfDeadRunsIsRemovedOnlyWhenItIsVmcs) {
  const fs::path dir = folder("stale");
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  finish(dead);  // a PID that is no longer alive
  const auto staging = [&](const std::string& pid, bool marker) {
    const fs::path p = dir / (".res.partial-" + pid);
    fs::create_directories(p);
    std::ofstream(p / "half.csv") << "1,2\n";
    if (marker) std::ofstream(p / ".vmc-output") << "written by vmc\n";
    return p;
  };
  const fs::path stale = staging(std::to_string(dead), true);
  const fs::path not_ours = staging(std::to_string(dead + 1000000), false);  // no marker: never touched
  const fs::path alive = staging(std::to_string(::getpid()), true);          // a live process's: never touched
  const pid_t dead_too = fork();
  if (dead_too == 0) _exit(0);
  finish(dead_too);
  const fs::path empty = dir / (".res.partial-" + std::to_string(dead_too));  // killed before its marker was written
  fs::create_directories(empty);
  ASSERT_EQ(vmc("analyze --out res", dir).exit_code, 0);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(empty));
  EXPECT_TRUE(fs::exists(not_ours / "half.csv"));
  EXPECT_TRUE(fs::exists(alive / "half.csv"));
  EXPECT_TRUE(completeOutputFolder(dir / "res"));
}

TEST(OutFolderSafety, AKilledReplacementAlwaysLeavesACompleteFolder) {
  const fs::path dir = folder("killed");
  const fs::path out = dir / "res";
  ASSERT_EQ(vmc("analyze --out " + out.string()).exit_code, 0);
  // Kills spread over a run's life (its total wall time measured first), the commit included.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(vmc("analyze --out " + out.string()).exit_code, 0);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int killed = 0;
  for (int k = 1; k <= 12; ++k) {
    const pid_t pid = start({"analyze", "--out", out.string()});
    std::this_thread::sleep_for(std::chrono::duration<double>(run_s * k / 12.0));
    kill(pid, SIGKILL);
    killed += finish(pid) == -SIGKILL;
    ASSERT_TRUE(fs::is_directory(out)) << "kill " << k << " left no folder";
    EXPECT_TRUE(completeOutputFolder(out)) << "kill " << k << " left an incomplete folder";
  }
  EXPECT_GT(killed, 3) << "too few runs were still going when killed";
  // The next runs clear the killed runs' staging folders. A gnuplot orphaned by a SIGKILL may
  // still be drawing into one for a moment: that folder keeps its marker and the next run takes it.
  bool cleared = false;
  for (int run = 0; run < 4 && !cleared; ++run) {
    ASSERT_EQ(vmc("analyze --out " + out.string()).exit_code, 0);
    for (const std::string& left : entriesStartingWith(dir, ".res.partial-"))
      EXPECT_TRUE(fs::exists(dir / left / ".vmc-output")) << left << " lost its marker: no run would ever remove it";
    cleared = entriesStartingWith(dir, ".res.partial-").empty() && entriesStartingWith(dir, ".res.old-").empty();
    if (!cleared) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  EXPECT_TRUE(cleared) << "the killed runs' staging folders are never cleared";
}

// ---- case 4: --resume checks what the journals were computed from ----

/// Starts `sweep spec --out csv -j 1` and SIGKILLs it once `rows` rows are in its journal.
void killSweepPartWay(const std::string& spec, const fs::path& csv, long rows) {
  const auto journal_rows = [&] {
    long n = 0;
    for (const std::string& name : entriesStartingWith(csv.parent_path(), csv.filename().string() + ".journal."))
      if (name.find(".record") == std::string::npos) {
        const std::string text = slurp(csv.parent_path() / name);
        n += std::max(0l, static_cast<long>(std::count(text.begin(), text.end(), '\n')) - 1);
      }
    return n;
  };
  const pid_t pid = start({"sweep", spec, "-j", "1", "--out", csv.string()});
  waitFor([&] { return journal_rows() >= rows; }, 60.0);
  kill(pid, SIGKILL);
  ASSERT_EQ(finish(pid), -SIGKILL) << "the sweep finished before it could be killed";
}

std::string edited(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.substr(0, at) + to + text.substr(at + from.size());
}

TEST(SweepResume, AChangedSpecIsRefusedNamingWhatChanged) {
  const fs::path dir = folder("resume");
  const std::string original = slowSweepSpec();
  std::ofstream(dir / "spec.toml") << original;
  ASSERT_EQ(vmc("sweep spec.toml -j 2 --out reference.csv", dir).exit_code, 0);
  killSweepPartWay((dir / "spec.toml").string(), dir / "k.csv", 100);
  struct Change {
    std::string from, to, named;
  };
  // The three: a renamed output, a changed range, a lower count; and the base problem.
  for (const Change& c : {Change{"\"stable\"]", "\"d_vm\"]", "outputs"},
                          Change{"to = 60.0", "to = 50.0", "parameter wv range (was 1 .. 60, now 1 .. 50)"},
                          Change{"count = 150", "count = 30", "parameter ks count (was 150, now 30)"},
                          Change{"", "", "base.mr (was 10, now 11)"}}) {
    const std::string spec = c.from.empty() ? original + "\n[base]\nmr = 11.0\n" : edited(original, c.from, c.to);
    std::ofstream(dir / "changed.toml") << spec;
    const CommandResult r = vmc("sweep changed.toml -j 2 --resume --out k.csv", dir);
    EXPECT_EQ(r.exit_code, 2) << c.named << ": " << r.err;
    expectOneLine(r, c.named);
    EXPECT_FALSE(fs::exists(dir / "k.csv")) << c.named << ": no rows mixed into a CSV";
  }
  // The same spec spelled differently (a comment, 60 for 60.0) resumes; the file is the reference.
  std::ofstream(dir / "respelled.toml") << "# the same sweep\n" << edited(original, "to = 60.0", "to = 60");
  const CommandResult r = vmc("sweep respelled.toml -j 2 --resume --out k.csv", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "k.csv"), slurp(dir / "reference.csv"));
  EXPECT_TRUE(entriesStartingWith(dir, "k.csv.journal").empty());
}

TEST(SweepResume, AJournalOfAnotherSweepIsRefused) {
  const fs::path dir = folder("foreign-journal");
  std::ofstream(dir / "a.toml") << slowSweepSpec();
  killSweepPartWay((dir / "a.toml").string(), dir / "k.csv", 50);
  // A journal of another sweep (another spec's hash) copied in beside the right ones.
  std::ofstream(dir / "k.csv.journal.7.123") << "# vmc sweep journal, record 0123456789abcdef\n0,1,1,,,,,,,,\n";
  const CommandResult r = vmc("sweep a.toml --resume --out k.csv", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expectOneLine(r, "k.csv.journal.7.123");
  EXPECT_FALSE(fs::exists(dir / "k.csv"));
}

// ---- case 5: every write is checked ----

struct StdoutCase {
  std::string args;
};
void PrintTo(const StdoutCase& c, std::ostream* os) { *os << "vmc " << c.args << " > /dev/full"; }
class FullStdout : public ::testing::TestWithParam<StdoutCase> {};

TEST_P(FullStdout, IsAOneLineErrorAndNonZeroExit) {
  const CommandResult r = vmc(GetParam().args + " > /dev/full");
  EXPECT_NE(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("stdout: No space left on device"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, FullStdout,
    ::testing::Values(StdoutCase{"analyze --json"}, StdoutCase{"analyze"}, StdoutCase{"locus --json"}, StdoutCase{"locus"},
                      StdoutCase{"saturation single-leg --json"}, StdoutCase{"saturation single-leg"},
                      StdoutCase{"forces dual-leg --joints=-0.3,0.9,0.2,0.25,0.7,-0.4 --wrench=3,98.1,-1.5 --json"},
                      StdoutCase{"forces trot-support --legs FL,HR --joints=0,-0.5,1,0,-0.5,1 --wrench=0,0,0,0,0 --pitch=0 --json"},
                      StdoutCase{"tune " + kConfigs + "tune-wv-small-gain.toml --json"}, StdoutCase{"sim --list"},
                      StdoutCase{"sim foot-vmc --t-end 0.05 --json"}, StdoutCase{"--version"}, StdoutCase{"--help"},
                      StdoutCase{"analyze --help"}),
    [](const ::testing::TestParamInfo<StdoutCase>& info) {
      std::string name;
      for (char c : info.param.args.substr(0, 30)) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name + "_" + std::to_string(info.index);
    });

/// On the 64 KiB disk with `free_kib` free: exit 1, one line naming a file and "No space left on
/// device", no "wrote", and nothing left behind (no output, no staging folder, no lock file).
void expectCleanFailureOnAFullDisk(const std::string& command, const fs::path& disk, const std::string& out_name,
                                   size_t free_kib = 16) {
  {
    std::ofstream filler(disk / "filler");
    filler << std::string((64 - free_kib) * 1024, 'x');
  }
  const CommandResult r = vmc(command);
  fs::remove(disk / "filler");
  EXPECT_EQ(r.exit_code, 1) << command << ": " << r.err;
  EXPECT_EQ(lines(r.err), 1) << command << ": " << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << command << ": " << r.err;
  EXPECT_EQ(r.err.find("wrote"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("gnuplot installed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(disk / out_name)) << command;
  EXPECT_TRUE(entriesStartingWith(disk, "." + out_name).empty()) << command << ": staging or lock left behind";
}

TEST(FullDisk, OutputFoldersFailCleanlyNamingTheCause) {
  const fs::path disk = folder("fulldisk") / "disk";
  const SmallDisk small(disk, 64 * 1024);
  if (!small.mounted()) GTEST_SKIP() << "cannot mount a small tmpfs here: " << small.why();
  expectCleanFailureOnAFullDisk("analyze --out " + (disk / "res").string(), disk, "res");
  expectCleanFailureOnAFullDisk("saturation single-leg --out " + (disk / "sat").string(), disk, "sat");
  expectCleanFailureOnAFullDisk("tune " + kConfigs + "tune-wv-small-gain.toml --out " + (disk / "tune").string(), disk, "tune");
  // Room for tune.json, history.csv and the script, not for the images gnuplot writes: it said
  // "wrote" with convergence.svg cut at 4096 bytes; now the image and the cause are named.
  expectCleanFailureOnAFullDisk("tune " + kConfigs + "tune-wv-small-gain.toml --out " + (disk / "tune").string(), disk, "tune", 32);
  expectCleanFailureOnAFullDisk("sim foot-vmc --t-end 0.5 --out " + (disk / "sim").string(), disk, "sim");
  expectCleanFailureOnAFullDisk("locus --out " + (disk / "locus").string(), disk, "locus");
  EXPECT_TRUE(fs::is_empty(disk)) << "everything written was removed again";
}

TEST(FullDisk, ASweepWhoseJournalCannotBeWrittenStopsNamingIt) {
  const fs::path disk = folder("fulljournal") / "disk";
  const SmallDisk small(disk, 64 * 1024);
  if (!small.mounted()) GTEST_SKIP() << "cannot mount a small tmpfs here: " << small.why();
  // 1600 rows of about 150 bytes do not fit in 64 KiB: the journal write fails part-way.
  const CommandResult r = vmc("sweep " + kConfigs + "sweep-ks-wv.toml -j 2 --out " + (disk / "k.csv").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  expectOneLine(r, "No space left on device");
  EXPECT_NE(r.err.find("k.csv.journal."), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(disk / "k.csv"));
}

TEST(FullDisk, ASweepCsvThatDoesNotFitLeavesNoHalfFileAndKeepsTheJournals) {
  const fs::path dir = folder("fullcsv");
  const std::string spec = kConfigs + "sweep-wv-wn.toml";
  ASSERT_EQ(vmc("sweep " + spec + " --out " + (dir / "reference.csv").string()).exit_code, 0);
  const size_t csv_bytes = fs::file_size(dir / "reference.csv");
  // Room for the journals (the same rows) but not for the CSV as well.
  const size_t room = (csv_bytes * 3 / 2 + 4095) / 4096 * 4096;
  const fs::path disk = dir / "disk";
  const SmallDisk small(disk, room);
  if (!small.mounted()) GTEST_SKIP() << "cannot mount a small tmpfs here: " << small.why();
  const CommandResult r = vmc("sweep " + spec + " --out " + (disk / "w.csv").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  expectOneLine(r, "No space left on device");
  EXPECT_NE(r.err.find("w.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(disk / "w.csv")) << "no half CSV in place";
  EXPECT_TRUE(entriesStartingWith(disk, ".w.csv.tmp").empty()) << "no temporary file left";
  EXPECT_FALSE(entriesStartingWith(disk, "w.csv.journal.").empty()) << "the journals are kept for --resume";
}

// ---- case 6: locks ----

TEST(OutputLocks, ASecondRunOnTheSameOutputIsRefusedWithThePid) {
  const fs::path dir = folder("locks");
  const fs::path out = dir / "walk";
  const pid_t first = start({"sim", "stupid-walking", "--out", out.string()});
  ASSERT_TRUE(waitFor([&] { return lockHeldBy(dir / ".walk.lock", first); }, 30.0));
  kill(first, SIGSTOP);  // still holding the lock when the second run tries, however fast it walks
  const CommandResult second = vmc("analyze --out " + out.string());
  EXPECT_EQ(second.exit_code, 2) << second.err;
  expectOneLine(second, "in use by PID " + std::to_string(first));
  EXPECT_TRUE(second.out.empty());
  kill(first, SIGKILL);
  finish(first);
  // The lock died with the process: the next run goes ahead and clears the dead run's staging.
  const CommandResult third = vmc("analyze --out " + out.string());
  EXPECT_EQ(third.exit_code, 0) << third.err;
  EXPECT_TRUE(entriesStartingWith(dir, ".walk.partial-").empty());
}

TEST(OutputLocks, TwoResumesOfOneSweepNeverTouchEachOthersJournals) {
  const fs::path dir = folder("resume-lock");
  const std::string spec = (dir / "spec.toml").string();
  std::ofstream(spec) << slowSweepSpec();
  ASSERT_EQ(vmc("sweep " + spec + " -j 2 --out " + (dir / "reference.csv").string()).exit_code, 0);
  killSweepPartWay(spec, dir / "k.csv", 50);
  const pid_t first = start({"sweep", spec, "-j", "1", "--resume", "--out", (dir / "k.csv").string()});
  ASSERT_TRUE(waitFor([&] { return lockHeldBy(dir / ".k.csv.lock", first); }, 30.0));
  kill(first, SIGSTOP);  // holding its lock, whatever the machine's speed, while the second one tries
  const CommandResult second = vmc("sweep " + spec + " -j 1 --resume --out " + (dir / "k.csv").string());
  kill(first, SIGCONT);
  EXPECT_EQ(second.exit_code, 2) << second.err;
  expectOneLine(second, "in use by PID " + std::to_string(first));
  ASSERT_EQ(finish(first), 0);
  EXPECT_EQ(slurp(dir / "k.csv"), slurp(dir / "reference.csv"));
}

// ---- cases 13, 14: nothing to draw is never an error ----

TEST(NothingToDraw, IdealAndBandLimitedActuatorsPlotWithoutError) {
  const fs::path dir = folder("nothing");
  for (const std::string actuator : {"ideal", "bandlimited"}) {
    const CommandResult r = vmc("analyze --actuator " + actuator + " --out " + (dir / actuator).string());
    EXPECT_EQ(r.exit_code, 0) << actuator << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;  // only "wrote ..."
    for (const char* image : {"actuator_bode.png", "actuator_bode.svg", "small_gain.png", "pole_zero.png"})
      EXPECT_GT(fs::file_size(dir / actuator / image), 0u) << actuator << " " << image;
  }
  // Issue 9 case 13: `--wv=4.9e-324 --out tiny` used to end in 6 lines of gnuplot (|T| ~ 1e-324 on a
  // log axis). Such a magnitude is now outside --wv's documented range: one line, exit 2, no folder.
  const CommandResult tiny = vmc("analyze --wv=4.9e-324 --out " + (dir / "tiny").string());
  EXPECT_EQ(tiny.exit_code, 2) << tiny.err;
  EXPECT_EQ(lines(tiny.err), 1) << tiny.err;
  EXPECT_FALSE(fs::exists(dir / "tiny"));
}

TEST(NothingToDraw, ASweepMapColumnWithNoValueIsSkippedWithOneNote) {
  const fs::path dir = folder("maps");
  // Every point passive: passivity_fail_lo is empty everywhere.
  std::ofstream(dir / "passive.toml") << "outputs = [\"small_gain_margin\", \"passivity_fail_lo\", \"passivity_pass\"]\n"
                                         "[[parameter]]\nname = \"wv\"\ngrid = \"linear\"\nfrom = 1.0\nto = 10.0\ncount = 5\n"
                                         "[[parameter]]\nname = \"zv\"\ngrid = \"linear\"\nfrom = 0.5\nto = 1.0\ncount = 4\n";
  const CommandResult r = vmc("sweep passive.toml --out p.csv --plots maps", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // the summary, one pass count per output with a pass level (two), the note, "maps in"
  EXPECT_EQ(lines(r.err), 5) << r.err;
  EXPECT_NE(r.err.find("map of passivity_fail_lo skipped"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "maps" / "map_passivity_fail_lo.png"));
  EXPECT_GT(fs::file_size(dir / "maps" / "map_small_gain_margin.png"), 0u);
  EXPECT_GT(fs::file_size(dir / "maps" / "map_passivity_pass.png"), 0u);
}

// ---- --version, the one source of the version ----

TEST(Version, ComesFromTheCmakeProjectVersion) {
  const CommandResult r = vmc("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("vmc ") + VMC_PROJECT_VERSION + "\n");
}

}  // namespace
