#include "plots/simulation_plots.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "plot_test_support.hpp"

namespace vmc {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kLink_m = 0.45;

/// Sagittal points of a leg hanging from the hip at swing angle `hip` with knee bend `knee`.
void addLeg(std::map<std::string, double>& row, const std::string& side, double hip_x, double hip_z, double hip,
            double knee) {
  const double knee_x = hip_x + kLink_m * std::sin(hip), knee_z = hip_z - kLink_m * std::cos(hip);
  row["knee_" + side + "_x_m"] = knee_x, row["knee_" + side + "_z_m"] = knee_z;
  row["foot_" + side + "_x_m"] = knee_x + kLink_m * std::sin(hip - knee);
  row["foot_" + side + "_z_m"] = knee_z - kLink_m * std::cos(hip - knee);
  row["q_hip_" + side] = hip, row["q_knee_" + side] = knee;
  row["q_set_hip_" + side] = 0.3 * (hip > 0 ? 1 : -1), row["q_set_knee_" + side] = 0.2;
  row["tau_d_hip_" + side] = -40.0 * hip, row["tau_hip_" + side] = -38.0 * hip + 0.5 * std::sin(60.0 * hip);
  row["tau_d_knee_" + side] = -20.0 * knee, row["tau_knee_" + side] = -19.0 * knee;
}

/// A two-leg walker at 0.6 m/s whose legs swing at 1 Hz in antiphase, with the columns of the
/// trace contract (body set points, virtual forces, state, joints, energy audit).
std::map<std::string, double> walkerRow(double t) {
  std::map<std::string, double> row;
  // 0.8 Hz strides so that the 0.5 s snapshots catch the legs at different phases.
  const double w = 2 * kPi * 0.8, x = 0.6 * t, z = 0.9 + 0.01 * std::sin(2 * w * t), swing = 0.35 * std::sin(w * t);
  row["t_s"] = t, row["state"] = std::fmod(std::floor(1.6 * t), 2.0);
  row["body_x_m"] = x, row["body_z_m"] = z, row["body_x_set_m"] = x + 0.02, row["body_z_set_m"] = 0.9;
  row["pitch_rad"] = 0.02 * std::sin(2 * kPi * t), row["pitch_set_rad"] = 0.0;
  row["f_x_n"] = 5.0 * std::cos(2 * kPi * t), row["f_z_n"] = 300.0 - 3.0 * std::sin(4 * kPi * t);
  row["m_pitch_n_m"] = -2.0 * std::sin(2 * kPi * t);
  row["hip_x_m"] = x, row["hip_z_m"] = z;
  row["body_back_x_m"] = x - 0.2, row["body_back_z_m"] = z, row["body_front_x_m"] = x + 0.2, row["body_front_z_m"] = z;
  addLeg(row, "left", x, z, swing, 0.5 * std::max(0.0, std::cos(w * t)));
  addLeg(row, "right", x, z, -swing, 0.5 * std::max(0.0, -std::cos(w * t)));
  row["V_j"] = 10.0 * std::exp(-t), row["dVdt_w"] = -10.0 * std::exp(-t), row["dissipation_w"] = 10.0 * std::exp(-t);
  row["power_hip_left_w"] = row["tau_hip_left"] * w * 0.35 * std::cos(w * t);
  return row;
}

TraceTable walkerTrace(double duration_s, double dt_s) {
  TraceTable trace;
  const long n = std::lround(duration_s / dt_s);
  for (long k = 0; k <= n; ++k) {
    const std::map<std::string, double> row = walkerRow(k * dt_s);
    if (trace.columns.empty())
      for (const auto& [name, value] : row) trace.columns.push_back(name);
    trace.rows.emplace_back();
    for (const auto& [name, value] : row) trace.rows.back().push_back(value);
  }
  return trace;
}

/// Figure 9-6: body positions and set points, virtual forces, the state machine, then the joints.
TraceFigureSpec walkingDataSpec(const TraceTable& trace) {
  TraceFigureSpec spec{"walking_data", "Synthetic walker: body, virtual forces, state machine and joints", 3, {}};
  spec.panels = {
      {"Body x", "x (m)", {{"body_x_m", "x", false}, {"body_x_set_m", "set point", true}}},
      {"Body z", "z (m)", {{"body_z_m", "z", false}, {"body_z_set_m", "set point", true}}},
      {"Body pitch", "pitch (rad)", {{"pitch_rad", "pitch", false}, {"pitch_set_rad", "set point", true}}},
      {"Virtual force in x", "f_x (N)", {{"f_x_n", "f_x", false}}},
      {"Virtual force in z", "f_z (N)", {{"f_z_n", "f_z", false}}},
      {"Virtual moment in pitch", "moment (N m)", {{"m_pitch_n_m", "m", false}}},
      {},
      {"State machine", "state", {{"state", "state", false}}},
      {}};
  for (const TracePanel& p : jointPanels(trace, 3)) spec.panels.push_back(p);
  return spec;
}

StickFigureSpec walkingStickSpec() {
  return {"walking_stick",
          {{{"body_back", "body_front"}, false, "body"},
           {{"hip", "knee_left", "foot_left"}, true, "left leg"},
           {{"hip", "knee_right", "foot_right"}, false, "right leg"}},
          0.5,
          {"foot_left", "foot_right", "hip"},
          ""};
}

size_t linesStartingWith(const fs::path& file, const std::string& prefix) {
  std::ifstream f(file);
  size_t n = 0;
  for (std::string line; std::getline(f, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

/// Data lines of each blank-line separated block of a gnuplot data file.
std::vector<size_t> blockLengths(const fs::path& file) {
  std::ifstream f(file);
  std::vector<size_t> lengths(1, 0);
  for (std::string line; std::getline(f, line);) {
    if (line.empty()) {
      if (lengths.back() > 0) lengths.push_back(0);
    } else if (line[0] != '#') {
      ++lengths.back();
    }
  }
  if (lengths.back() == 0) lengths.pop_back();
  return lengths;
}

class SimulationPlotsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    target_ = fs::temp_directory_path() / ("vmc_simulation_plots_" + std::to_string(getpid()) + "_" + test);
    fs::remove_all(target_);
  }
  void TearDown() override { fs::remove_all(target_); }
  fs::path target_;
};

TEST_F(SimulationPlotsTest, WritesTraceGridEnergyAndStickFigures) {
  const TraceTable trace = walkerTrace(3.0, 0.001);
  {
    OutputDirectory out(target_);
    writeSimulationPlots(out, trace, {walkingDataSpec(trace), energyFigureSpec(trace)}, {walkingStickSpec()});
    out.commit();
  }
  for (const std::string stem : {"walking_data", "energy", "walking_stick"})
    for (const std::string ext : {".png", ".svg", ".gp"}) {
      const fs::path file = target_ / (stem + ext);
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_GT(fs::file_size(file), 0u) << file;
    }
  ASSERT_TRUE(fs::exists(target_ / "trace.csv"));
  EXPECT_EQ(linesStartingWith(target_ / "trace.csv", ""), trace.rows.size() + 1);  // header and every row
  // 3 s at one snapshot per 0.5 s: t = 0, 0.5, ..., 3.0 for each of the three chains.
  EXPECT_EQ(snapshotCount(3.0, 0.5), 7u);
  EXPECT_EQ(linesStartingWith(target_ / "walking_stick_snapshots.dat", "# snapshot "), 3u * 7u);
  EXPECT_EQ(linesStartingWith(target_ / "walking_stick_snapshots.dat", "# snapshot 6 t_s=3"), 3u);
}

TEST_F(SimulationPlotsTest, MissingColumnThrowsNamingColumnAndFigureBeforeWriting) {
  const TraceTable trace = walkerTrace(1.0, 0.01);
  OutputDirectory out(target_);
  TraceFigureSpec bad{"bad_figure", "", 3, {{"x", "x (m)", {{"body_x_m", "x", false}, {"no_such_column", "?", true}}}}};
  try {
    writeSimulationPlots(out, trace, {walkingDataSpec(trace), bad}, {walkingStickSpec()});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_column"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad_figure"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out.file("trace.csv")));
  EXPECT_FALSE(fs::exists(out.file("walking_data.png")));
}

TEST_F(SimulationPlotsTest, TopViewsReadYAndFiguresPlotAgainstAnyColumn) {
  // A top view reads P_x_m against P_y_m (and has no ground); a figure may plot against the distance.
  TraceTable trace = walkerTrace(1.0, 0.01);
  trace.columns.push_back("hip_y_m");
  for (auto& row : trace.rows) row.push_back(0.1 * row[0]);
  StickFigureSpec top{"top_view", {{{"hip", "hip"}, false, "hip"}}, 0.5, {"hip"}, ""};
  top.top_view = true;
  TraceFigureSpec against_x{"against_x", "", 1, {{"height", "z (m)", {{"body_z_m", "z", false}}}}, "body_x_m", "x (m)"};
  {
    OutputDirectory out(target_);
    writeSimulationPlots(out, trace, {against_x}, {top});
    out.commit();
  }
  EXPECT_EQ(linesStartingWith(target_ / "top_view_paths.dat", "# path of hip: x_m,y_m"), 1u);
  EXPECT_EQ(linesStartingWith(target_ / "against_x.dat", "# body_x_m,body_z_m"), 1u);
  std::ifstream gp(target_ / "top_view.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("set ylabel \"y (m)\""), std::string::npos);
  EXPECT_EQ(script.find("ground"), std::string::npos);
  // A top view cannot stand on a ground column; an x column must exist.
  top.ground_column_or_empty = "body_z_m";
  OutputDirectory again(target_ / "again");
  EXPECT_THROW(writeSimulationPlots(again, trace, {}, {top}), std::invalid_argument);
  against_x.x_column = "no_such_x";
  EXPECT_THROW(writeSimulationPlots(again, trace, {against_x}, {}), std::invalid_argument);
}

TEST_F(SimulationPlotsTest, MissingStickPointThrowsNamingItsColumn) {
  const TraceTable trace = walkerTrace(1.0, 0.01);
  OutputDirectory out(target_);
  StickFigureSpec stick = walkingStickSpec();
  stick.chains[1].points.push_back("toe_left");
  try {
    writeSimulationPlots(out, trace, {}, {stick});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("toe_left_x_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("walking_stick"), std::string::npos) << e.what();
  }
}

TEST(PlotRowIndices, KeepsFirstLastAndSpikesWithinTheBudget) {
  std::vector<double> v(100000);
  for (size_t i = 0; i < v.size(); ++i) v[i] = std::sin(0.001 * i);
  v[54321] = 100.0;
  const std::vector<size_t> kept = plotRowIndices(v);
  EXPECT_LE(kept.size(), kMaxPlotPoints);
  EXPECT_GT(kept.size(), kMaxPlotPoints / 2);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), v.size() - 1);
  for (size_t i = 1; i < kept.size(); ++i) EXPECT_LT(kept[i - 1], kept[i]);
  EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), size_t{54321}));
}

TEST(PlotRowIndices, KeepsEveryRowOfASmallSeries) {
  const std::vector<size_t> kept = plotRowIndices(std::vector<double>(1234, 1.0));
  ASSERT_EQ(kept.size(), 1234u);
  EXPECT_EQ(kept.back(), 1233u);
}

TEST(EnergyFigureSpec, UsesOnlyTheAuditColumnsPresent) {
  TraceTable trace{{"t_s", "V_j", "power_knee_w", "power_hip_w"}, {{0, 1, 2, 3}}};
  const TraceFigureSpec spec = energyFigureSpec(trace);
  ASSERT_EQ(spec.panels.size(), 2u);
  EXPECT_EQ(spec.panels[0].series.at(0).column, "V_j");
  ASSERT_EQ(spec.panels[1].series.size(), 2u);
  EXPECT_EQ(spec.panels[1].series[0].column, "power_knee_w");
  EXPECT_EQ(spec.panels[1].series[0].label, "knee");
  EXPECT_TRUE(energyFigureSpec(TraceTable{{"t_s"}, {{0}}}).panels.empty());
}

TEST(JointPanels, OneRowPerActuatedJointWithSwingSetPoints) {
  TraceTable trace = walkerTrace(0.1, 0.01);
  trace.columns.push_back("q_rootx");  // an unactuated planar root coordinate: no torque columns
  for (auto& row : trace.rows) row.push_back(0.0);
  const std::vector<TracePanel> panels = jointPanels(trace, 3);
  ASSERT_EQ(panels.size(), 4u * 3u);  // hip and knee of two legs, not the root
  EXPECT_EQ(panels[0].series.size(), 2u);  // desired and actual torque
  EXPECT_TRUE(panels[1].series.empty());
  EXPECT_EQ(panels[2].series.at(0).column.rfind("q_set_", 0), 0u);
  EXPECT_TRUE(panels[2].series.at(0).dashed);
}

TEST_F(SimulationPlotsTest, LargeTracePlotsDecimatedButKeepsEveryRowInCsv) {
  TraceTable trace{{"t_s", "x_m", "tau_n_m"}, {}};
  for (int k = 0; k <= 100000; ++k) {
    const double t = 0.001 * k;
    trace.rows.push_back({t, std::sin(t), (k % 997 == 0 ? 50.0 : std::cos(3 * t))});
  }
  TraceFigureSpec spec{"large", "100 s at 1 kHz", 2,
                       {{"x", "x (m)", {{"x_m", "x", false}}}, {"torque", "tau (N m)", {{"tau_n_m", "tau", false}}}}};
  const auto start = std::chrono::steady_clock::now();
  {
    OutputDirectory out(target_);
    writeSimulationPlots(out, trace, {spec}, {});
    out.commit();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 30.0);
  RecordProperty("seconds", std::to_string(seconds));
  EXPECT_EQ(linesStartingWith(target_ / "trace.csv", ""), trace.rows.size() + 1);
  const std::vector<size_t> blocks = blockLengths(target_ / "large.dat");
  ASSERT_EQ(blocks.size(), 2u);
  for (size_t n : blocks) EXPECT_LE(n, kMaxPlotPoints);
  EXPECT_TRUE(fs::exists(target_ / "large.png"));
}

}  // namespace
}  // namespace vmc

namespace vmc {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

fs::path scratchFolder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("vmc_sim_plots2_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

TEST(TraceFigures, LongRunShowsItsLastTenSecondsAndADecimatedOverview) {
  TraceTable trace{{"t_s", "x_m", "state"}, {}};
  for (int k = 0; k <= 70000; ++k) trace.rows.push_back({0.001 * k, std::sin(0.001 * k), static_cast<double>(1 + k / 700 % 2)});
  TraceFigureSpec spec{"walk", "70 s", 2, {{"x", "x (m)", {{"x_m", "x", false}}}, {"state", "", {{"state", "state", false}}}}};
  spec.panels[1].state_names = {{1, "double support"}, {2, "left support"}};
  const fs::path dir = scratchFolder("long");
  {
    OutputDirectory out(dir);
    writeSimulationPlots(out, trace, {spec}, {});
    out.commit();
  }
  const std::string main = slurp(dir / "walk.gp"), overview = slurp(dir / "walk_overview.gp");
  EXPECT_NE(main.find("set xrange [60:70]"), std::string::npos);
  EXPECT_NE(overview.find("set xrange [0:70]"), std::string::npos);
  EXPECT_NE(main.find("set ytics (\"double support\" 1, \"left support\" 2)"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "walk_overview.svg"));
  fs::remove_all(dir);
}

TEST(TraceFigures, DesiredAndActualHaveDifferentColoursAndAStartSpikeIsClipped) {
  TraceTable trace{{"t_s", "tau_d_knee", "tau_knee"}, {}};
  for (int k = 0; k <= 6000; ++k) {
    const double t = 0.001 * k;
    trace.rows.push_back({t, (k < 20 ? -1200.0 : 0.0) + std::sin(t), std::sin(t - 0.01)});
  }
  TraceFigureSpec spec{"knee", "knee", 1, {{"knee torque", "τ (N m)", {{"tau_d_knee", "desired", true}, {"tau_knee", "actual", false}}}}};
  const fs::path dir = scratchFolder("colours");
  {
    OutputDirectory out(dir);
    writeSimulationPlots(out, trace, {spec}, {});
    out.commit();
  }
  const std::string gp = slurp(dir / "knee.gp");
  const size_t desired = gp.find("title \"desired\""), actual = gp.find("title \"actual\"");
  ASSERT_NE(desired, std::string::npos);
  ASSERT_NE(actual, std::string::npos);
  const auto colourBefore = [&](size_t at) { const size_t c = gp.rfind("lc rgb '", at); return gp.substr(c + 8, 7); };
  EXPECT_NE(colourBefore(desired), colourBefore(actual));
  EXPECT_NE(gp.find("(clipped: -1.2e+03 at t = 0 s)"), std::string::npos) << gp;
  fs::remove_all(dir);
}

TEST(EnergyFigure, ComparesDVdtWithMinusDissipationAndDrawsTheResidual) {
  // V falls exactly as the dampers dissipate: the residual is zero to round-off.
  TraceTable trace{{"t_s", "V_j", "dVdt_w", "dissipation_w", "E_dissipated_j"}, {}};
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.001 * k;
    trace.rows.push_back({t, 10.0 * std::exp(-t), -10.0 * std::exp(-t), 10.0 * std::exp(-t), 10.0 - 10.0 * std::exp(-t)});
  }
  const TraceFigureSpec spec = energyFigureSpec(trace);
  ASSERT_EQ(spec.panels.size(), 3u);
  EXPECT_EQ(spec.panels[1].series.at(1).column, kNegativeDissipation);
  EXPECT_EQ(spec.panels[2].series.at(0).column, kAuditResidual);
  const TraceTable t = withAuditColumns(trace);
  for (const auto& row : t.rows) {
    EXPECT_NEAR(row[t.column(kNegativeDissipation)], row[t.column("dVdt_w")], 1e-12);
    EXPECT_NEAR(row[t.column(kAuditResidual)], 0.0, 1e-12);
  }
  EXPECT_EQ(trace.columns.size(), 5u);  // the recorded trace is not changed
}

TEST(OverlayFigure, DrawsEveryRunOfEachCommonColumn) {
  TraceTable a{{"t_s", "q_root_z", "only_a"}, {{0, 0.5, 1}, {1, 0.51, 1}}};
  TraceTable b{{"t_s", "q_root_z"}, {{0, 0.5}, {0.5, 0.49}, {1, 0.52}}};
  const fs::path dir = scratchFolder("overlay");
  {
    OutputDirectory out(dir);
    writeOverlayFigure(out, "engines", "two engines", {{"cvode", &a}, {"mujoco", &b}}, {{"q_root_z", "z (m)"}, {"only_a", "?"}});
    out.commit();
  }
  const std::string gp = slurp(dir / "engines.gp");
  EXPECT_NE(gp.find("title \"cvode\""), std::string::npos);
  EXPECT_NE(gp.find("title \"mujoco\""), std::string::npos);
  EXPECT_EQ(gp.find("only_a"), std::string::npos);  // not in every run
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vmc
