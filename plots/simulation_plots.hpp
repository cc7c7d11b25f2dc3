#pragma once
// Plots of a simulation trace (`vmc sim`), drawn like the figures of Pratt 1995 chapter 9:
//  - time-history grids (Figures 9-2, 9-6, 4-2): rows of panels sharing the time axis t_s, set
//    points dashed over the actual values;
//  - elapsed-time stick figures (Figure 9-5): the robot drawn every snapshot period where it is in
//    the world, with the paths of the feet and the body and the ground line;
//  - the chapter 5 Lyapunov energy audit.
// The plots read only the trace contract of simulation/trace.hpp (column names and units).

#include <cstddef>
#include <string>
#include <vector>

#include "io/output_directory.hpp"
#include "simulation/trace.hpp"

namespace vmc {

struct TraceSeries {
  std::string column, label;
  bool dashed = false;  ///< set points and desired values, as the thesis dots them
};

/// One cell of the grid; a panel without series is left blank (to place a lone panel in a row).
struct TracePanel {
  std::string title, ylabel;
  std::vector<TraceSeries> series;
};

/// Panels fill the grid row by row, `columns` to a row, all against column "t_s".
struct TraceFigureSpec {
  std::string name;   ///< file stem: NAME.gp, NAME.png, NAME.svg, data in NAME.dat
  std::string title;
  int columns = 3;
  std::vector<TracePanel> panels;
};

/// A polyline through named points; point P is read from columns "P_x_m" and "P_z_m".
struct StickChain {
  std::vector<std::string> points;
  bool dashed = false;  ///< the thesis dots the left leg and draws the right one solid
  std::string label;
};

struct StickFigureSpec {
  std::string name;  ///< file stem; data in NAME_snapshots.dat and NAME_paths.dat
  std::vector<StickChain> chains;
  double snapshot_period_s = 0.5;
  std::vector<std::string> traced_paths;  ///< points whose whole path is drawn (feet tips, body centre)
  /// Empty: flat ground at z = 0. Otherwise a column with the ground height (m) beneath the first
  /// traced point, drawn against that point's x.
  std::string ground_column_or_empty;
};

/// At most this many points of one series go to a plot; trace.csv keeps every row.
constexpr std::size_t kMaxPlotPoints = 5000;

/// Rows of `values` to plot: all of them when they fit, else the first, the last and, per bucket,
/// the smallest and largest value in time order (so spikes survive), at most max_points in all.
std::vector<std::size_t> plotRowIndices(const std::vector<double>& values, std::size_t max_points = kMaxPlotPoints);

/// Number of snapshots a stick figure draws over a trace lasting duration_s: one at the start and one
/// every period after it.
std::size_t snapshotCount(double duration_s, double period_s);

/// The chapter 5 audit from whichever of V_j, dVdt_w, dissipation_w and power_* the trace has; no
/// panels when it has none of them.
TraceFigureSpec energyFigureSpec(const TraceTable& trace, const std::string& name = "energy");

/// The bottom rows of Figure 9-6, one row per actuated joint (a column q_<joint> with tau_d_<joint>
/// or tau_<joint>; unactuated root coordinates are left out): the desired
/// (tau_d_<joint>, dashed) and applied (tau_<joint>) torque in the first cell, the position with its
/// swing set point (<setpoint_prefix><joint>, dashed, when present) in the last cell, blanks between.
std::vector<TracePanel> jointPanels(const TraceTable& trace, int columns, const std::string& setpoint_prefix = "q_set_");

/// Writes trace.csv (every row and column), the decimated data each figure needs, and renders every
/// figure as NAME.png, NAME.svg and NAME.gp. Throws std::invalid_argument naming the column and the
/// figure when a spec names a column the trace lacks; all specs are checked before anything is written.
void writeSimulationPlots(const OutputDirectory& out, const TraceTable& trace, const std::vector<TraceFigureSpec>& figures,
                          const std::vector<StickFigureSpec>& sticks);

}  // namespace vmc
