// The io/ building blocks on their own: locks, output folders, checked writes, CSV text.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/checked_write.hpp"
#include "io/csv.hpp"
#include "io/file_lock.hpp"
#include "io/output_directory.hpp"
#include "models/parameter_error.hpp"

namespace vmc {
namespace {

namespace fs = std::filesystem;

class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vmc_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string read(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  fs::path dir_;
};

TEST_F(IoTest, ASecondLockOnTheSameOutputNamesTheHolderAndTheLockDiesWithItsOwner) {
  const fs::path target = dir_ / "res";
  {
    const FileLock first(target, "--out 'res'");
    EXPECT_EQ(read(FileLock::lockPath(target)), std::to_string(::getpid()) + "\n");
    try {
      const FileLock second(target, "--out 'res'");
      FAIL() << "a second lock on the same output was granted";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("in use by PID " + std::to_string(::getpid())), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(FileLock::lockPath(target))) << "the holder removes its lock file";
  EXPECT_NO_THROW(FileLock(target, "--out 'res'"));
}

TEST_F(IoTest, AnOutputFolderAppearsOnlyOnCommitAndListsItsFiles) {
  const fs::path target = dir_ / "res";
  {
    OutputDirectory out(target.string());
    out.writeFile("a.csv", "x\n1\n");
    EXPECT_FALSE(fs::exists(target));
    EXPECT_TRUE(fs::exists(out.file("a.csv")));
    EXPECT_EQ(out.shown("a.csv"), target.string() + "/a.csv");
    out.commit();
  }
  EXPECT_EQ(read(target / "a.csv"), "x\n1\n");
  EXPECT_NE(read(target / OutputDirectory::kMarker).find("files:\na.csv\n"), std::string::npos);
  {
    OutputDirectory out(target.string());  // replaced as a whole: b.csv in, a.csv gone
    out.writeFile("b.csv", "y\n");
    out.commit();
  }
  EXPECT_FALSE(fs::exists(target / "a.csv"));
  EXPECT_TRUE(fs::exists(target / "b.csv"));
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path(), target) << "left behind: " << e.path();
}

TEST_F(IoTest, AnUncommittedOutputFolderLeavesNothingAndTheOldOneIntact) {
  const fs::path target = dir_ / "res";
  {
    OutputDirectory out(target.string());
    out.writeFile("old.csv", "old\n");
    out.commit();
  }
  {
    OutputDirectory out(target.string());
    out.writeFile("new.csv", "new\n");
  }  // destroyed without commit: a failed run
  EXPECT_EQ(read(target / "old.csv"), "old\n");
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path(), target) << "left behind: " << e.path();
}

TEST_F(IoTest, FoldersVmcDidNotWriteAreRefused) {
  fs::create_directories(dir_ / "theirs");
  std::ofstream(dir_ / "theirs" / "data.txt") << "1";
  EXPECT_THROW(OutputDirectory((dir_ / "theirs").string()), ParameterError);
  std::ofstream(dir_ / "file") << "1";
  EXPECT_THROW(OutputDirectory((dir_ / "file").string()), ParameterError);
  EXPECT_THROW(OutputDirectory(""), ParameterError);
  EXPECT_THROW(OutputDirectory("."), ParameterError);
  EXPECT_EQ(read(dir_ / "theirs" / "data.txt"), "1");
  fs::create_directories(dir_ / "empty");
  EXPECT_NO_THROW(OutputDirectory((dir_ / "empty").string())) << "an empty folder holds nothing to lose";
}

TEST_F(IoTest, WritesToAFullDeviceThrowNamingTheCause) {
  try {
    writeFile("/dev/full", "some text", "the-file.csv");
    FAIL() << "a write to /dev/full succeeded";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "the-file.csv: No space left on device");
  }
  ASSERT_TRUE(fs::is_character_file("/dev/full")) << "a failed write must never remove what it wrote to";
  AppendFile journal("/dev/full");
  EXPECT_THROW(journal.write("0,1,2\n"), IoError);
}

TEST_F(IoTest, AnAtomicFileReplacesItsTargetOnlyOnCommit) {
  const fs::path target = dir_ / "w.csv";
  std::ofstream(target) << "old";
  {
    AtomicFile f(target);
    f.write("new");
    EXPECT_EQ(read(target), "old");
  }  // not committed
  EXPECT_EQ(read(target), "old");
  EXPECT_FALSE(fs::exists(dir_ / (".w.csv.tmp-" + std::to_string(::getpid()))));
  {
    AtomicFile f(target);
    f.write("new");
    f.commit();
  }
  EXPECT_EQ(read(target), "new");
}

TEST(Csv, FieldsSurviveQuotingAndNonFiniteValuesAreEmpty) {
  const std::string field = "zn = -0.3 is invalid, \"really\"";
  const std::vector<std::string> parts = splitCsvLine("1," + csvQuoted(field) + ",,x");
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_EQ(parts[1], field);
  EXPECT_EQ(parts[2], "");
  EXPECT_EQ(csvText({"a", "b"}, {{1.5, std::nan("")}, {HUGE_VAL, 2.0}}), "a,b\n1.5,\n,2\n");
}

TEST(Csv, FieldViewsKeepQuotesAndSplitOnlyOutsideThem) {
  const std::string field = "a, \"b\",, c";
  const std::string line = "7,," + csvQuoted(field) + ",1e-3";
  std::vector<std::string_view> views{"left over"};
  splitCsvFields(line, views);
  ASSERT_EQ(views.size(), 4u);
  EXPECT_EQ(views[0], "7");
  EXPECT_EQ(views[1], "");
  EXPECT_EQ(views[2], csvQuoted(field));
  EXPECT_EQ(csvUnquoted(views[2]), field);
  EXPECT_EQ(views[3], "1e-3");
  splitCsvFields("", views);
  EXPECT_EQ(views, std::vector<std::string_view>{""});
}

}  // namespace
}  // namespace vmc
