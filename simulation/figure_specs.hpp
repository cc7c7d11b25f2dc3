#pragma once
// The figures a scenario asks for, as plain data: which trace columns go in which panel, which
// points a stick figure joins. The simulation side only describes them (a scenario names its
// figures); plots/simulation_plots.hpp draws them and the report embeds them. Column names follow
// the trace contract of simulation/trace.hpp.

#include <string>
#include <utility>
#include <vector>

namespace vmc {

struct TraceSeries {
  std::string column, label;
  bool dashed = false;  ///< set points and desired values, as the thesis dots them
  /// > 0: draw the centred moving mean over this window (s) instead of the raw samples, e.g. a
  /// speed averaged over about a step rather than the spikes a differentiated position has at impacts.
  double mean_window_s = 0.0;
};

/// One cell of the grid; a panel without series is left blank (to place a lone panel in a row).
struct TracePanel {
  std::string title, ylabel;
  std::vector<TraceSeries> series;
  /// A state-machine panel: the name of each integer state, drawn as the y tic labels.
  std::vector<std::pair<int, std::string>> state_names = {};
};

/// Panels fill the grid row by row, `columns` to a row, all against one column: time "t_s" unless
/// x_column names another (a distance travelled, as Zhang 2016 Figure 9 plots against).
struct TraceFigureSpec {
  std::string name;   ///< file stem: NAME.gp, NAME.png, NAME.svg, data in NAME.dat
  std::string title;
  int columns = 3;
  std::vector<TracePanel> panels;
  std::string x_column = "t_s";
  std::string x_label = "t (s)";
};

/// A polyline through named points; point P is read from columns "P_x_m" and "P_z_m" (a top view:
/// "P_x_m" and "P_y_m").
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
  /// traced point, drawn against that point's x. Side views only.
  std::string ground_column_or_empty;
  bool top_view = false;  ///< false: side view, x against z with the ground; true: seen from above, x against y
  double window_s = 8.0;  ///< drawn over the trace's first window_s (a long walk stays readable)
};

}  // namespace vmc
