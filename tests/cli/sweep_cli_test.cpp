// `vmc sweep` end to end: the same file from threads and from MPI ranks, ranks taking chunks of
// work dynamically, a SIGKILLed sweep resumed to the same file, failing points recorded, the
// shipped example specs run.

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kSpecs = std::string(VMC_SOURCE_DIR) + "/configs/";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("vmc_sweep_" + std::to_string(::getpid())) / name;
  fs::create_directories(p.parent_path());
  fs::remove_all(p);
  return p;
}

int shell(const std::string& cmd) {
  const int status = std::system((cmd + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using cli_test::slurp;

long journalLines(const fs::path& csv) {
  long lines = 0;
  for (const auto& e : fs::directory_iterator(csv.parent_path()))
    if (e.path().filename().string().rfind(csv.filename().string() + ".journal.", 0) == 0) {
      const std::string text = slurp(e.path());
      lines += std::count(text.begin(), text.end(), '\n');
    }
  return lines;
}

TEST(SweepCommand, TwoThreadsAndTwoMpiRanksWriteIdenticalFiles) {
  const fs::path threads = scratch("threads.csv"), ranks = scratch("ranks.csv");
  ASSERT_EQ(shell(std::string(VMC_BINARY) + " sweep " + kSpecs + "sweep-wv-wn.toml -j 2 --out " + threads.string()), 0);
  const std::string mpirun = VMC_MPIRUN;
  ASSERT_FALSE(mpirun.empty()) << "mpirun not found at configure time (install openmpi-bin): the 2-rank case cannot run";
  // As root (CI), OpenMPI needs explicit consent; shared memory only: no network needed.
  const std::string env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ";
  ASSERT_EQ(shell(env + mpirun + " --oversubscribe --mca btl self,vader -np 2 " + VMC_BINARY + " sweep " + kSpecs +
                  "sweep-wv-wn.toml -j 1 --out " + ranks.string()), 0);
  const std::string a = slurp(threads), b = slurp(ranks);
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 480);
  EXPECT_EQ(a, b);
}

TEST(SweepCommand, KilledSweepResumesToTheSameFile) {
  const fs::path reference = scratch("reference.csv"), killed = scratch("killed.csv");
  const std::string spec = scratch("spec.toml").string();
  std::ofstream(spec) << cli_test::slowSweepSpec();
  ASSERT_EQ(shell(std::string(VMC_BINARY) + " sweep " + spec + " -j 2 --out " + reference.string()), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stderr);
    execl(VMC_BINARY, VMC_BINARY, "sweep", spec.c_str(), "-j", "1", "--out", killed.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it part-way: once some points are in its journal, well before all 22 500 are.
  for (int i = 0; i < 2000 && journalLines(killed) < 100; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  const long partial = journalLines(killed);
  EXPECT_GE(partial, 100);
  EXPECT_LT(partial, 22500);
  EXPECT_FALSE(fs::exists(killed));
  EXPECT_EQ(shell(std::string(VMC_BINARY) + " sweep " + spec + " -j 2 --out " + killed.string()), 2)
      << "a restart without --resume must refuse to overwrite the journals";
  ASSERT_EQ(shell(std::string(VMC_BINARY) + " sweep " + spec + " -j 2 --resume --out " + killed.string()), 0);
  EXPECT_EQ(slurp(killed), slurp(reference));
  EXPECT_EQ(journalLines(killed), 0);
}

TEST(SweepCommand, MpiRanksTakeChunksDynamicallyAndTheFileIsTheSame) {
  const std::string mpirun = VMC_MPIRUN;
  ASSERT_FALSE(mpirun.empty()) << "mpirun not found at configure time (install openmpi-bin)";
  // Simulation points (tens of ms each), so the run is still going when it is interrupted: an
  // analyze sweep of the same size finishes within the polling interval. mpirun takes about a
  // second to deliver the SIGTERM; in that second 0.25-s knee bends on 120 points finished the
  // whole sweep on 2026-12-24 (merged, the journals gone), so the points are 1 s and 240 now
  // (about 60 of them done when the signal lands).
  const fs::path spec_file = scratch("dynamic_spec.toml");
  std::ofstream(spec_file) << "job = \"sim\"\noutputs = [\"x_dev_max\", \"pass\"]\n[sim]\nscenario = \"knee-bends\"\n"
                              "t_end = 1.0\n[[parameter]]\nname = \"k_z\"\ngrid = \"linear\"\nfrom = 1000.0\nto = 2000.0\n"
                              "count = 24\n[[parameter]]\nname = \"k_x\"\ngrid = \"linear\"\nfrom = 300.0\nto = 500.0\ncount = 10\n";
  const std::string spec = spec_file.string();
  const fs::path reference = scratch("dynamic_reference.csv"), ranks = scratch("dynamic_ranks.csv");
  ASSERT_EQ(shell(std::string(VMC_BINARY) + " sweep " + spec + " -j 2 --out " + reference.string()), 0);
  // Interrupt a 2-rank run part-way; its journals say which rank computed which point.
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    std::freopen("/dev/null", "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    execl(mpirun.c_str(), mpirun.c_str(), "--oversubscribe", "--mca", "btl", "self,vader", "-np", "2", VMC_BINARY, "sweep",
          spec.c_str(), "-j", "1", "--out", ranks.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 4000 && journalLines(ranks) < 40; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGTERM);  // mpirun forwards it to both ranks
  int status = 0;
  waitpid(pid, &status, 0);
  std::map<int, std::set<long>> computed_by;
  for (const auto& e : fs::directory_iterator(ranks.parent_path())) {
    const std::string name = e.path().filename().string(), prefix = ranks.filename().string() + ".journal.";
    if (name.rfind(prefix, 0) != 0 || name == prefix + "record") continue;
    const int rank = std::stoi(name.substr(prefix.size()));
    std::istringstream text(slurp(e.path()));
    for (std::string line; std::getline(text, line) && !text.eof();)
      if (!line.empty() && line[0] != '#') computed_by[rank].insert(std::stol(line.substr(0, line.find(','))));
  }
  ASSERT_FALSE(computed_by[0].empty());
  ASSERT_FALSE(computed_by[1].empty()) << "rank 1 computed nothing before the interruption";
  bool round_robin = true, consecutive_on_rank0 = false;
  for (const auto& [rank, indices] : computed_by)
    for (long i : indices) {
      round_robin = round_robin && i % 2 == rank;
      EXPECT_FALSE(rank == 0 && computed_by[1].count(i)) << "point " << i << " computed twice";
      consecutive_on_rank0 = consecutive_on_rank0 || (rank == 0 && indices.count(i + 1));
    }
  EXPECT_FALSE(round_robin) << "rank r computed exactly the points i with i % 2 == r";
  EXPECT_TRUE(consecutive_on_rank0) << "ranks take chunks of consecutive points";
  const std::string env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ";
  ASSERT_EQ(shell(env + mpirun + " --oversubscribe --mca btl self,vader -np 2 " + VMC_BINARY + " sweep " + spec +
                  " -j 1 --resume --out " + ranks.string()), 0);
  EXPECT_EQ(slurp(ranks), slurp(reference));
}

TEST(SweepCommand, FailingPointsAreRecordedAndTheSweepGoesOn) {
  const fs::path out = scratch("failures.csv");
  ASSERT_EQ(shell(std::string(VMC_BINARY) + " sweep " + kSpecs + "sweep-failures.toml --out " + out.string()), 0);
  std::istringstream rows(slurp(out));
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "index,zn,small_gain_margin,stable,error");
  int failed = 0, passed = 0;
  while (std::getline(rows, line)) (line.back() == ',' ? passed : failed)++;
  EXPECT_EQ(passed, 2);
  EXPECT_EQ(failed, 2);  // zn = -0.3 and zn = 0 are not valid damping ratios
  EXPECT_NE(slurp(out).find("zn = -0.3 is invalid"), std::string::npos);
}

TEST(SweepCommand, ShippedSpecsRunAndMapsAreDrawn) {
  const fs::path out = scratch("lhs.csv"), maps = scratch("maps");
  EXPECT_EQ(shell(std::string(VMC_BINARY) + " sweep " + kSpecs + "sweep-lhs-with-failures.toml --out " + out.string()), 0);
  EXPECT_EQ(shell(std::string(VMC_BINARY) + " sweep " + kSpecs + "sweep-wv-wn.toml --out " + scratch("m.csv").string() +
                  " --plots " + maps.string()),
            0);
  EXPECT_GT(fs::file_size(maps / "map_small_gain_margin.png"), 0u);
  EXPECT_GT(fs::file_size(maps / "map_cl_max_re.svg"), 0u);
  EXPECT_EQ(shell(std::string(VMC_BINARY) + " sweep " + kSpecs + "sweep-lhs-with-failures.toml --plots " +
                  scratch("nomaps").string()),
            2) << "maps of a Latin hypercube are refused";
}

}  // namespace
