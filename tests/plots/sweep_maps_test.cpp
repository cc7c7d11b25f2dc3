// Sweep maps draw one cell per grid point, centred on it and coloured by that point's own value,
// with the failed points marked and the boundary between cells on either side of the pass level.

#include "plots/sweep_maps.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "plot_test_support.hpp"

#include "plots/sweep_grid.hpp"

namespace vmc {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

/// Data lines (not comments, not blank) of a map file, split at commas.
std::vector<std::vector<double>> dataLines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

class SweepMapsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("vmc_sweep_maps_" + std::to_string(getpid()) + "_" + test);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // 3 × 2 points: ω_v on a log grid (1, 10, 100 rad/s), ζ_v a list; the sweep's CSV is written
    // by hand so the test knows every value. Point 4 failed with an error.
    std::ofstream(dir_ / "spec.toml") << "outputs = [\"small_gain_margin\", \"stable\"]\n"
                                         "[[parameter]]\nname = \"wv\"\ngrid = \"log\"\nfrom = 1.0\nto = 100.0\ncount = 3\n"
                                         "[[parameter]]\nname = \"zv\"\ngrid = \"list\"\nvalues = [0.5, 0.7]\n";
    std::ofstream(dir_ / "sweep.csv") << "index,wv,zv,small_gain_margin,stable,error\n"
                                         "0,1,0.5,3,1,\n1,1,0.7,2.5,1,\n2,10,0.5,1.5,1,\n3,10,0.7,0.8,1,\n"
                                         "4,100,0.5,,,\"zv = 0.5 is invalid, say\"\n5,100,0.7,0.2,0,\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SweepMapsTest, OneCellPerPointCentredOnItWithItsOwnValue) {
  const SweepSpec spec = SweepSpec::load((dir_ / "spec.toml").string());
  {
    OutputDirectory out(dir_ / "maps");
    writeSweepMaps(out, readSweepGrid(spec, (dir_ / "sweep.csv").string()));
    out.commit();
  }
  const auto cells = dataLines(dir_ / "maps" / "map_stable.csv");
  ASSERT_EQ(cells.size(), 5u);  // 6 points, one failed
  for (const auto& c : cells) {
    ASSERT_EQ(c.size(), 7u);
    EXPECT_TRUE(c[6] == 0.0 || c[6] == 1.0) << "a flag cell holds its own value, never an average";
    EXPECT_LT(c[2], c[0]);
    EXPECT_GT(c[3], c[0]);
  }
  // On the log axis the cell around 10 rad/s spans the geometric midpoints √10 and √1000.
  EXPECT_NEAR(cells[2][2], std::sqrt(10.0), 1e-9);
  EXPECT_NEAR(cells[2][3], std::sqrt(1000.0), 1e-9);
  // The outer cells are as wide as their neighbours: 1/√10 to √10 around 1 rad/s.
  EXPECT_NEAR(cells[0][2], 1.0 / std::sqrt(10.0), 1e-9);
  EXPECT_EQ(dataLines(dir_ / "maps" / "map_stable_failed.csv").size(), 1u);
  const std::string gp = slurp(dir_ / "maps" / "map_stable.gp");
  EXPECT_NE(gp.find("with boxxyerror lc palette"), std::string::npos);
  EXPECT_EQ(gp.find("pm3d"), std::string::npos);
  EXPECT_NE(gp.find("set palette maxcolors 2"), std::string::npos);  // a discrete scale for a flag
  EXPECT_NE(gp.find("set cblabel \"CL′ stable\""), std::string::npos);
  EXPECT_NE(gp.find("set xlabel \"ω_v (rad/s)\""), std::string::npos);
  EXPECT_NE(gp.find("set ylabel \"ζ_v\""), std::string::npos);
  EXPECT_NE(gp.find("point failed with an error (1)"), std::string::npos);
}

TEST_F(SweepMapsTest, BoundaryRunsBetweenNeighboursOnEitherSideOfThePassLevel) {
  const SweepSpec spec = SweepSpec::load((dir_ / "spec.toml").string());
  {
    OutputDirectory out(dir_ / "maps");
    writeSweepMaps(out, readSweepGrid(spec, (dir_ / "sweep.csv").string()));
    out.commit();
  }
  // Margins (ζ_v = 0.5 row: 3, 1.5, failed; 0.7 row: 2.5, 0.8, 0.2) against the level 1: the
  // boundary separates (10, 0.7) from (1, 0.7) and from (10, 0.5): two segments of two points.
  const auto segments = dataLines(dir_ / "maps" / "map_small_gain_margin_boundary.csv");
  ASSERT_EQ(segments.size(), 4u);
  const std::string gp = slurp(dir_ / "maps" / "map_small_gain_margin.gp");
  EXPECT_NE(gp.find("boundary: small-gain margin"), std::string::npos);
  EXPECT_NE(gp.find("set logscale x"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "maps" / "map_small_gain_margin.svg"));
}

TEST(CellEdges, MidpointsLinearAndGeometric) {
  const std::vector<double> lin = cellEdges({0.3, 0.4, 0.5}, false);
  ASSERT_EQ(lin.size(), 4u);
  EXPECT_NEAR(lin[0], 0.25, 1e-12);
  EXPECT_NEAR(lin[1], 0.35, 1e-12);
  EXPECT_NEAR(lin[3], 0.55, 1e-12);
  const std::vector<double> one = cellEdges({2.0}, false);
  EXPECT_NEAR(one[0], 1.8, 1e-12);
  EXPECT_NEAR(one[1], 2.2, 1e-12);
}

}  // namespace
}  // namespace vmc
