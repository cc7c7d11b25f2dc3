#include "plots/simulation_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "plots/plot_writer.hpp"

namespace vmc {

namespace {

const std::string kTime = "t_s";

/// Line colours of measured values; set points and desired values (dashed) take their own
/// colours, so that a desired and an actual torque are told apart by more than the dash.
const char* const kColours[] = {"#0060ad", "#00a040", "#303030", "#9400d3", "#8b4513", "#56b4e9", "#e69f00", "#000000"};
const char* const kDashedColours[] = {"#dd181f", "#e69f00", "#9400d3"};

std::string colour(size_t i) { return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))]; }
std::string dashedColour(size_t i) { return kDashedColours[i % (sizeof(kDashedColours) / sizeof(kDashedColours[0]))]; }

/// Longer runs than this show their last kWindow_s in the main figure, and the whole run decimated
/// in NAME_overview (70 s of walking at full resolution is a solid band).
constexpr double kWindowAfter_s = 20.0, kWindow_s = 10.0;
constexpr std::size_t kOverviewPoints = 1500;

/// A gnuplot double-quoted string (backslashes and quotes escaped).
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";  // gnuplot breaks the line there
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

// ---- checks, all done before any file is written ----

void requireColumn(const TraceTable& trace, const std::string& column, const std::string& figure) {
  if (!trace.has(column))
    throw std::invalid_argument("figure '" + figure + "': trace has no column '" + column + "'");
}

void checkTraceShape(const TraceTable& trace) {
  if (trace.rows.empty()) throw std::invalid_argument("simulation plots: the trace has no rows");
  for (size_t r = 0; r < trace.rows.size(); ++r)
    if (trace.rows[r].size() != trace.columns.size())
      throw std::invalid_argument("simulation plots: trace row " + std::to_string(r) + " has " +
                                  std::to_string(trace.rows[r].size()) + " values for " +
                                  std::to_string(trace.columns.size()) + " columns");
  if (!trace.has(kTime)) throw std::invalid_argument("simulation plots: trace has no column '" + kTime + "'");
  const int t = trace.column(kTime);
  for (size_t r = 1; r < trace.rows.size(); ++r)
    if (!(trace.rows[r][t] >= trace.rows[r - 1][t]))  // snapshots are found by bisection on time
      throw std::invalid_argument("simulation plots: t_s decreases at row " + std::to_string(r));
}

void checkFigure(const TraceTable& trace, const TraceFigureSpec& spec) {
  if (spec.name.empty()) throw std::invalid_argument("simulation plots: a figure has no name");
  requireColumn(trace, spec.x_column, spec.name);
  if (spec.columns < 1) throw std::invalid_argument("figure '" + spec.name + "': columns must be at least 1");
  bool any = false;
  for (const TracePanel& p : spec.panels)
    for (const TraceSeries& s : p.series) requireColumn(trace, s.column, spec.name), any = true;
  if (!any) throw std::invalid_argument("figure '" + spec.name + "': no series to plot");
}

/// The column suffix of a stick figure's vertical axis: z seen from the side, y from above.
std::string verticalSuffix(const StickFigureSpec& spec) { return spec.top_view ? "_y_m" : "_z_m"; }

void checkStick(const TraceTable& trace, const StickFigureSpec& spec) {
  if (spec.name.empty()) throw std::invalid_argument("simulation plots: a stick figure has no name");
  if (!(spec.snapshot_period_s > 0.0))
    throw std::invalid_argument("stick figure '" + spec.name + "': snapshot_period_s must be positive");
  if (spec.chains.empty()) throw std::invalid_argument("stick figure '" + spec.name + "': no chains to draw");
  auto requirePoint = [&](const std::string& p) {
    requireColumn(trace, p + "_x_m", spec.name);
    requireColumn(trace, p + verticalSuffix(spec), spec.name);
  };
  for (const StickChain& c : spec.chains)
    for (const std::string& p : c.points) requirePoint(p);
  for (const std::string& p : spec.traced_paths) requirePoint(p);
  if (!spec.ground_column_or_empty.empty()) {
    if (spec.top_view) throw std::invalid_argument("stick figure '" + spec.name + "': a top view has no ground column");
    requireColumn(trace, spec.ground_column_or_empty, spec.name);
    if (spec.traced_paths.empty())
      throw std::invalid_argument("stick figure '" + spec.name + "': a ground column needs a traced point to stand under");
  }
}

// ---- time-history grids ----

/// Centred moving mean over window_s (the window shrinks at the ends of the run).
std::vector<double> movingMean(const std::vector<double>& t, const std::vector<double>& y, double window_s) {
  std::vector<double> mean(y.size(), NAN);
  size_t lo = 0, hi = 0;
  double sum = 0.0;
  size_t count = 0;
  for (size_t i = 0; i < y.size(); ++i) {
    while (hi < y.size() && t[hi] <= t[i] + 0.5 * window_s) {
      if (std::isfinite(y[hi])) sum += y[hi], ++count;
      ++hi;
    }
    while (t[lo] < t[i] - 0.5 * window_s) {
      if (std::isfinite(y[lo])) sum -= y[lo], --count;
      ++lo;
    }
    if (count) mean[i] = sum / count;
  }
  return mean;
}

/// The rows from t_from_s on.
size_t firstRowAt(const std::vector<double>& t, double t_from_s) {
  return std::lower_bound(t.begin(), t.end(), t_from_s) - t.begin();
}

/// One data block per series (gnuplot `index k`) over the rows from t_from_s on, each decimated
/// on its own values to at most max_points.
void writeSeriesBlocks(const OutputDirectory& out, const std::string& file, const TraceTable& trace,
                       const TraceFigureSpec& spec, double t_from_s, size_t max_points) {
  std::ostringstream f;
  const std::vector<double> t_all = trace.values(kTime), x_all = trace.values(spec.x_column);
  const size_t first = firstRowAt(t_all, t_from_s);  // the window is in time whatever the x axis is
  const std::vector<double> x(x_all.begin() + first, x_all.end());
  for (const TracePanel& p : spec.panels)
    for (const TraceSeries& s : p.series) {
      std::vector<double> y = trace.values(s.column);
      if (s.mean_window_s > 0.0) y = movingMean(t_all, y, s.mean_window_s);
      y.erase(y.begin(), y.begin() + first);
      f << "# " << spec.x_column << "," << s.column << (s.mean_window_s > 0.0 ? " (moving mean over " + number(s.mean_window_s) + " s)" : "") << "\n";
      for (size_t i : plotRowIndices(y, max_points)) f << number(x[i]) << "," << number(y[i]) << "\n";
      f << "\n\n";
    }
  out.writeFile(file, f.str());
}

/// The y range a panel's data has after the first moments of the run, when the start alone would
/// stretch it more than threefold (a −1200 W spike at t = 0 flattens 6 s of power to a line).
struct ClippedRange {
  double lo = 0.0, hi = 0.0, peak = 0.0, peak_t_s = 0.0;
  bool clipped = false;
};

ClippedRange transientClip(const TraceTable& trace, const TracePanel& p, double t_from_s) {
  const std::vector<double> t = trace.values(kTime);
  const double duration = t.back() - t.front(), settle = t_from_s + std::min(0.2, 0.05 * duration);
  double lo = HUGE_VAL, hi = -HUGE_VAL, all_lo = HUGE_VAL, all_hi = -HUGE_VAL, peak = 0.0, peak_t = 0.0;
  for (const TraceSeries& s : p.series) {
    const std::vector<double> y = trace.values(s.column);
    for (size_t i = firstRowAt(t, t_from_s); i < y.size(); ++i) {
      if (!std::isfinite(y[i])) continue;
      all_lo = std::min(all_lo, y[i]), all_hi = std::max(all_hi, y[i]);
      if (t[i] >= settle) lo = std::min(lo, y[i]), hi = std::max(hi, y[i]);
      else if (std::abs(y[i]) > std::abs(peak)) peak = y[i], peak_t = t[i];
    }
  }
  ClippedRange c;
  if (!(hi > lo) || !(all_hi > all_lo)) return c;
  const double span = hi - lo;
  if (all_hi - all_lo > 3.0 * span) c = {lo - 0.1 * span, hi + 0.1 * span, peak, peak_t, true};
  return c;
}

/// Only the lowest panel of each grid column carries the time label, as in the thesis figures.
std::vector<bool> lowestInColumn(const TraceFigureSpec& spec) {
  std::vector<bool> lowest(spec.panels.size(), false);
  for (size_t i = 0; i < spec.panels.size(); ++i) {
    if (spec.panels[i].series.empty()) continue;
    bool below = false;
    for (size_t j = i + spec.columns; j < spec.panels.size(); j += spec.columns) below = below || !spec.panels[j].series.empty();
    lowest[i] = !below;
  }
  return lowest;
}

std::string seriesStyle(const TraceSeries& s, size_t colour_index, double line_width) {
  // The state machine is piecewise constant: steps show when it switches instead of ramps between states.
  const std::string with = s.column == "state" ? "steps" : "lines";
  return with + " lw " + number(line_width) + " lc rgb '" + (s.dashed ? dashedColour(colour_index) : colour(colour_index)) +
         "' dt " + (s.dashed ? "2" : "1");
}

/// How one rendering of a grid is drawn: over which rows, how finely, how thick.
struct GridView {
  double t_from_s = 0.0;
  size_t max_points = kMaxPlotPoints;
  double line_width = 1.5;
};

std::string panelScript(const TraceTable& trace, const TracePanel& p, const std::string& x_label_or_empty, const std::string& file,
                        size_t& block, const std::string& t_range, const GridView& view) {
  if (p.series.empty()) return "set multiplot next\n";
  const ClippedRange clip = transientClip(trace, p, view.t_from_s);
  std::string title = p.title;
  if (clip.clipped)
    title += " (clipped: " + [&] {
      std::ostringstream v;
      v.precision(3);
      v << clip.peak;
      return v.str();
    }() + " at t = " + number(std::round(clip.peak_t_s * 1000.0) / 1000.0) + " s)";
  std::ostringstream g;
  g << "set title " << quoted(title) << "\nset ylabel " << quoted(p.ylabel) << "\n"
    << (x_label_or_empty.empty() ? "unset xlabel\n" : "set xlabel " + quoted(x_label_or_empty) + "\n") << "set xrange " << t_range << "\n";
  const bool only_state = std::all_of(p.series.begin(), p.series.end(), [](const TraceSeries& s) { return s.column == "state"; });
  if (!p.state_names.empty()) {
    // Named states as the tic labels: "double support", not "1".
    int lo = p.state_names.front().first, hi = lo;
    g << "set ytics (";
    for (size_t i = 0; i < p.state_names.size(); ++i) {
      g << (i ? ", " : "") << quoted(p.state_names[i].second) << " " << p.state_names[i].first;
      lo = std::min(lo, p.state_names[i].first), hi = std::max(hi, p.state_names[i].first);
    }
    g << ")\nset yrange [" << lo - 0.5 << ":" << hi + 0.5 << "]\n";
  } else if (only_state) {
    g << "set ytics 1\nset yrange [*:*] extend\n";
  } else if (clip.clipped) {
    g << "set ytics autofreq\nset yrange [" << number(clip.lo) << ":" << number(clip.hi) << "]\n";
  } else {
    g << "set ytics autofreq\nset yrange [*:*]\n";
  }
  // A lone series is named by the panel title; a legend is drawn only to tell several apart, with
  // head room above the data so it covers none of it.
  const bool legend = p.series.size() > 1;
  g << (legend && !clip.clipped ? "set key\nset offsets 0, 0, graph 0.3, 0\n"
                                : legend ? "set key\nset offsets 0, 0, 0, 0\n" : "set key off\nset offsets 0, 0, 0, 0\n")
    << "plot ";
  size_t solid_before = 0, dashed_before = 0;
  for (size_t i = 0; i < p.series.size(); ++i) {
    const TraceSeries& s = p.series[i];
    const size_t colour_index = s.dashed ? dashed_before++ : solid_before++;
    g << (i ? ", \\\n     " : "") << quoted(file) << " index " << block++ << " using 1:2 with "
      << seriesStyle(s, colour_index, view.line_width) << " title " << quoted(s.label.empty() ? s.column : s.label);
  }
  return g.str() + "\n";
}

/// Characters of the longest state name shown as y tics in the first grid column, and in any
/// other column (they need a wider left margin, or a wider gap between the columns).
std::pair<size_t, size_t> longestStateNames(const TraceFigureSpec& spec) {
  size_t first = 0, other = 0;
  for (size_t i = 0; i < spec.panels.size(); ++i)
    for (const auto& [_, name] : spec.panels[i].state_names)
      (i % spec.columns == 0 ? first : other) = std::max(i % spec.columns == 0 ? first : other, name.size());
  return {first, other};
}

int gridRows(const TraceFigureSpec& spec) {
  return static_cast<int>((spec.panels.size() + spec.columns - 1) / spec.columns);
}

Figure traceFigure(const OutputDirectory& out, const TraceTable& trace, const TraceFigureSpec& spec,
                   const std::string& name, const std::string& title, const GridView& view) {
  const std::string file = name + ".dat";
  writeSeriesBlocks(out, file, trace, spec, view.t_from_s, view.max_points);
  const int rows = gridRows(spec);
  // The x range: the window's times, or the range of the x column over those rows (a distance).
  const std::vector<double> t = trace.values(kTime), x = trace.values(spec.x_column);
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL;
  for (size_t i = firstRowAt(t, view.t_from_s); i < x.size(); ++i)
    if (std::isfinite(x[i])) x_lo = std::min(x_lo, x[i]), x_hi = std::max(x_hi, x[i]);
  if (!(x_hi > x_lo)) x_lo = (std::isfinite(x_lo) ? x_lo : 0.0) - 0.5, x_hi = x_lo + 1.0;
  const std::string t_range = "[" + number(x_lo) + ":" + number(x_hi) + "]";
  const int width = std::max(1000, 420 * spec.columns), height = 235 * rows + 45;
  // Fixed margins and spacing keep the panels of one column aligned whatever their tic labels are;
  // in pixels, so that the y labels are never clipped (state names need more).
  const auto [first_names, other_names] = longestStateNames(spec);
  const double left = (100.0 + 6.5 * first_names) / width, gap = (95.0 + 6.5 * other_names) / width;
  const double top = 1.0 - 45.0 / height, cell = top / rows;
  std::ostringstream g;
  g << "set grid\nset key top right opaque samplen 3 font ',8'\nset tics font ',8'\n"
    << "set multiplot layout " << rows << "," << spec.columns << " rowsfirst title " << quoted(title) << " font ',12'"
    << " margins " << number(left) << "," << number(1.0 - 20.0 / width) << "," << number(0.25 * cell) << ","
    << number(top - 0.09 * cell) << " spacing " << number(gap) << "," << number(0.3 * cell) << "\n";
  const std::vector<bool> lowest = lowestInColumn(spec);
  size_t block = 0;
  for (size_t i = 0; i < spec.panels.size(); ++i)
    g << panelScript(trace, spec.panels[i], lowest[i] ? spec.x_label : "", file, block, t_range, view);
  g << "unset multiplot\n";
  Figure f{name, {}, g.str()};
  f.width_px = width;
  f.height_px = height;
  return f;
}

/// The scenario's grid; a run longer than kWindowAfter_s shows its last kWindow_s there and the
/// whole run, decimated, in NAME_overview.
std::vector<Figure> traceFigures(const OutputDirectory& out, const TraceTable& trace, const TraceFigureSpec& spec) {
  const std::vector<double> t = trace.values(kTime);
  const double duration = t.back() - t.front();
  if (duration <= kWindowAfter_s) return {traceFigure(out, trace, spec, spec.name, spec.title, GridView{})};
  GridView window{t.back() - kWindow_s, kMaxPlotPoints, 1.5}, overview{t.front(), kOverviewPoints, 0.8};
  return {traceFigure(out, trace, spec, spec.name, spec.title + ": the last " + number(kWindow_s) + " s", window),
          traceFigure(out, trace, spec, spec.name + "_overview",
                      spec.title + ": the whole " + number(std::round(duration)) + " s run (decimated)", overview)};
}

// ---- stick figures ----

struct Extent {
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL, z_lo = HUGE_VAL, z_hi = -HUGE_VAL;
  void add(double x, double z) {
    if (!std::isfinite(x) || !std::isfinite(z)) return;
    x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x), z_lo = std::min(z_lo, z), z_hi = std::max(z_hi, z);
  }
};

/// The row nearest each snapshot time: the first row, then one every period up to the last row.
std::vector<size_t> snapshotRows(const std::vector<double>& t, double period_s) {
  std::vector<size_t> rows;
  const size_t n = snapshotCount(t.back() - t.front(), period_s);
  for (size_t k = 0; k < n; ++k) {
    const double tk = t.front() + k * period_s;
    size_t i = std::lower_bound(t.begin(), t.end(), tk) - t.begin();
    if (i == t.size() || (i > 0 && tk - t[i - 1] <= t[i] - tk)) --i;
    rows.push_back(i);
  }
  return rows;
}

std::string chainLabel(const StickChain& c) {
  if (!c.label.empty()) return c.label;
  std::string s;
  for (const std::string& p : c.points) s += (s.empty() ? "" : "-") + p;
  return s;
}

/// One block per chain (gnuplot `index k`), one blank-line separated polyline per snapshot in it.
void writeSnapshots(const OutputDirectory& out, const std::string& file, const TraceTable& trace,
                    const StickFigureSpec& spec, Extent& extent) {
  std::ostringstream f;
  const std::vector<double> t = trace.values(kTime);
  const std::vector<size_t> rows = snapshotRows(t, spec.snapshot_period_s);
  for (const StickChain& c : spec.chains) {
    f << "# chain " << chainLabel(c) << ": x_m," << verticalSuffix(spec).substr(1) << "\n";
    for (size_t k = 0; k < rows.size(); ++k) {
      f << "# snapshot " << k << " t_s=" << number(t[rows[k]]) << "\n";
      for (const std::string& p : c.points) {
        const double x = trace.rows[rows[k]][trace.column(p + "_x_m")], z = trace.rows[rows[k]][trace.column(p + verticalSuffix(spec))];
        extent.add(x, z);
        f << number(x) << "," << number(z) << "\n";
      }
      f << "\n";
    }
    f << "\n";
  }
  out.writeFile(file, f.str());
}

/// Rows keeping the shape of a path in both coordinates: the union of what each one keeps.
std::vector<size_t> pathRows(const std::vector<double>& x, const std::vector<double>& z) {
  std::vector<size_t> a = plotRowIndices(x, kMaxPlotPoints / 2), b = plotRowIndices(z, kMaxPlotPoints / 2), both;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  return both;
}

/// One block per traced point, then (when given) a last block with the ground under the first one.
void writePaths(const OutputDirectory& out, const std::string& file, const TraceTable& trace,
                const StickFigureSpec& spec, Extent& extent) {
  std::ostringstream f;
  for (const std::string& p : spec.traced_paths) {
    const std::vector<double> x = trace.values(p + "_x_m"), z = trace.values(p + verticalSuffix(spec));
    f << "# path of " << p << ": x_m," << verticalSuffix(spec).substr(1) << "\n";
    for (size_t i : pathRows(x, z)) extent.add(x[i], z[i]), f << number(x[i]) << "," << number(z[i]) << "\n";
    f << "\n\n";
  }
  if (!spec.ground_column_or_empty.empty()) {
    const std::vector<double> x = trace.values(spec.traced_paths.front() + "_x_m");
    const std::vector<double> g = trace.values(spec.ground_column_or_empty);
    f << "# ground " << spec.ground_column_or_empty << " under " << spec.traced_paths.front() << ": x_m,z_m\n";
    for (size_t i : pathRows(x, g)) extent.add(x[i], g[i]), f << number(x[i]) << "," << number(g[i]) << "\n";
    f << "\n\n";
  }
  out.writeFile(file, f.str());
}

std::string stickPlotCommand(const StickFigureSpec& spec, const std::string& snapshots, const std::string& paths) {
  std::vector<std::string> items;
  for (size_t i = 0; i < spec.traced_paths.size(); ++i)
    items.push_back(quoted(paths) + " index " + std::to_string(i) + " using 1:2 with lines lw 1 lc rgb '" +
                    colour(i + 3) + "' title " + quoted("path of " + spec.traced_paths[i]));
  if (spec.top_view) {
    // Seen from above there is no ground line to draw.
  } else if (spec.ground_column_or_empty.empty())
    items.push_back("0 with lines lw 2 lc rgb '#606060' title \"ground (z = 0)\"");
  else
    items.push_back(quoted(paths) + " index " + std::to_string(spec.traced_paths.size()) +
                    " using 1:2 with lines lw 2 lc rgb '#606060' title " + quoted("ground (" + spec.ground_column_or_empty + ")"));
  for (size_t i = 0; i < spec.chains.size(); ++i)
    items.push_back(quoted(snapshots) + " index " + std::to_string(i) + " using 1:2 with linespoints lw 2 pt 7 ps 0.4 lc rgb '" +
                    colour(i) + "' dt " + (spec.chains[i].dashed ? "2" : "1") + " title " + quoted(chainLabel(spec.chains[i])));
  std::string plot = "plot ";
  for (size_t i = 0; i < items.size(); ++i) plot += (i ? ", \\\n     " : "") + items[i];
  return plot + "\n";
}

Figure stickFigure(const OutputDirectory& out, const TraceTable& trace, const StickFigureSpec& spec) {
  const std::string snapshots = spec.name + "_snapshots.dat", paths = spec.name + "_paths.dat";
  Extent e;
  writeSnapshots(out, snapshots, trace, spec, e);
  writePaths(out, paths, trace, spec, e);
  if (!spec.top_view && spec.ground_column_or_empty.empty()) e.z_lo = std::min(e.z_lo, 0.0);  // keeps flat ground in view
  if (!(e.x_hi > e.x_lo)) e.x_lo -= 0.5, e.x_hi += 0.5;
  if (!(e.z_hi > e.z_lo)) e.z_lo -= 0.5, e.z_hi += 0.5;
  const double x_pad = 0.03 * (e.x_hi - e.x_lo), z_pad = 0.1 * (e.z_hi - e.z_lo);
  std::ostringstream g;
  g << "set title " << quoted(spec.name + ": the robot every " + number(spec.snapshot_period_s) + " s, with the paths of " +
                              (spec.traced_paths.empty() ? std::string("no points") : "the traced points"))
    << " font ',12'\nset xlabel \"x (m)\"\nset ylabel " << (spec.top_view ? "\"y (m)\"" : "\"z (m)\"") << "\n"
    << "set size ratio -1\n"  // equal scales in x and z: the robot is drawn undistorted
    << "set xrange [" << number(e.x_lo - x_pad) << ":" << number(e.x_hi + x_pad) << "]\n"
    << "set yrange [" << number(e.z_lo - z_pad) << ":" << number(e.z_hi + z_pad) << "]\n"
    << "set key outside right top vertical\nset grid lc rgb '#e0e0e0'\n"
    << stickPlotCommand(spec, snapshots, paths);
  Figure f{spec.name, {}, g.str()};
  // The canvas fits the scene at equal scales: a small robot (the 30 cm foot) is enlarged to about
  // 1000 px across, a long walk gets 300 px per metre so that the robot stays legible; the legend
  // has its own column on the right.
  const double x_span = e.x_hi - e.x_lo + 2 * x_pad, z_span = e.z_hi - e.z_lo + 2 * z_pad;
  const double px_per_m = std::min(700.0 / z_span, std::max(300.0, 1000.0 / x_span));
  f.width_px = static_cast<int>(std::clamp(px_per_m * x_span + 330.0, 700.0, 6000.0));
  f.height_px = static_cast<int>(std::clamp(px_per_m * z_span + 150.0, 300.0, 1400.0));
  return f;
}

}  // namespace

std::vector<size_t> plotRowIndices(const std::vector<double>& values, size_t max_points) {
  const size_t n = values.size();
  max_points = std::max<size_t>(max_points, 4);
  std::vector<size_t> kept;
  if (n <= max_points) {
    for (size_t i = 0; i < n; ++i) kept.push_back(i);
    return kept;
  }
  // Plain striding would skip spikes (impacts, torque saturation); a bucket's extremes keep them.
  const size_t buckets = (max_points - 2) / 2, inner = n - 2;
  kept.push_back(0);
  for (size_t b = 0; b < buckets; ++b) {
    const size_t lo = 1 + inner * b / buckets, hi = 1 + inner * (b + 1) / buckets;
    size_t lo_at = lo, hi_at = lo;
    for (size_t i = lo; i < hi; ++i) {
      if (!std::isfinite(values[i])) continue;
      if (!std::isfinite(values[lo_at]) || values[i] < values[lo_at]) lo_at = i;
      if (!std::isfinite(values[hi_at]) || values[i] > values[hi_at]) hi_at = i;
    }
    kept.push_back(std::min(lo_at, hi_at));
    if (hi_at != lo_at) kept.push_back(std::max(lo_at, hi_at));
  }
  kept.push_back(n - 1);
  return kept;
}

size_t snapshotCount(double duration_s, double period_s) {
  if (!(duration_s >= 0.0) || !(period_s > 0.0)) return 1;
  // The tolerance keeps a snapshot due exactly at the end (3 s / 0.5 s) despite rounding in t_s.
  return static_cast<size_t>(std::floor(duration_s / period_s + 1e-9)) + 1;
}

TraceTable withAuditColumns(const TraceTable& trace) {
  TraceTable t = trace;
  const bool dissipation = trace.has("dissipation_w"), residual = trace.has("V_j") && trace.has("E_dissipated_j");
  if (!dissipation && !residual) return t;
  const int d = dissipation ? trace.column("dissipation_w") : -1;
  const int v = residual ? trace.column("V_j") : -1, e = residual ? trace.column("E_dissipated_j") : -1;
  if (dissipation) t.columns.push_back(kNegativeDissipation);
  if (residual) t.columns.push_back(kAuditResidual);
  const double v0 = residual && !trace.rows.empty() ? trace.rows.front()[v] : 0.0;
  const double e0 = residual && !trace.rows.empty() ? trace.rows.front()[e] : 0.0;
  for (auto& row : t.rows) {
    const std::vector<double> source = row;
    if (dissipation) row.push_back(-source[d]);
    if (residual) row.push_back(source[v] - v0 + (source[e] - e0));  // eq 5.9 integrated: 0 when V̇ = −dissipation
  }
  return t;
}

TraceFigureSpec energyFigureSpec(const TraceTable& trace, const std::string& name) {
  TraceFigureSpec spec{name, "Energy audit (chapter 5): V = kinetic + gravity + virtual springs + actuators", 2, {}};
  if (trace.has("V_j")) spec.panels.push_back({"Lyapunov function V", "V (J)", {{"V_j", "V", false}}});
  // Same sign: with only the virtual dampers taking energy out, dV/dt = −dissipation (eq 5.9).
  TracePanel rates{"dV/dt and −dissipation", "power (W)", {}};
  if (trace.has("dVdt_w")) rates.series.push_back({"dVdt_w", "dV/dt", false});
  if (trace.has("dissipation_w")) rates.series.push_back({kNegativeDissipation, "−dissipation", true});
  if (!rates.series.empty()) spec.panels.push_back(rates);
  if (trace.has("V_j") && trace.has("E_dissipated_j"))
    spec.panels.push_back({"residual V(t) − V(0) + ∫dissipation", "energy (J)",
                           {{kAuditResidual, "residual", false}}});
  TracePanel powers{"Power flows", "power (W)", {}};
  for (const std::string& c : trace.columns)
    if (startsWith(c, "power_")) {
      std::string label = c.substr(6);
      if (endsWith(label, "_w")) label.resize(label.size() - 2);
      powers.series.push_back({c, label, false});
    }
  if (!powers.series.empty()) spec.panels.push_back(powers);
  spec.columns = std::max<int>(1, std::min<int>(2, static_cast<int>(spec.panels.size())));
  return spec;
}

std::vector<TracePanel> jointPanels(const TraceTable& trace, int columns, const std::string& setpoint_prefix) {
  std::vector<TracePanel> panels;
  for (const std::string& c : trace.columns) {
    if (!startsWith(c, "q_") || startsWith(c, setpoint_prefix)) continue;
    const std::string joint = c.substr(2);
    TracePanel torque{joint + " torque", "torque (N m)", {}};
    if (trace.has("tau_d_" + joint)) torque.series.push_back({"tau_d_" + joint, "desired", true});
    if (trace.has("tau_" + joint)) torque.series.push_back({"tau_" + joint, "actual", false});
    if (torque.series.empty()) continue;  // unactuated (the planar root, a free joint): not a joint of Figure 9-6
    TracePanel position{joint + " position", "angle (rad)", {}};
    if (trace.has(setpoint_prefix + joint)) position.series.push_back({setpoint_prefix + joint, "swing set point", true});
    position.series.push_back({c, "actual", false});
    panels.push_back(torque);
    for (int k = 2; k < columns; ++k) panels.push_back({});
    panels.push_back(position);
  }
  return panels;
}

void writeSimulationPlots(const OutputDirectory& out, const TraceTable& trace, const std::vector<TraceFigureSpec>& figures,
                          const std::vector<StickFigureSpec>& sticks) {
  checkTraceShape(trace);
  // The figures may draw the audit's derived columns; trace.csv keeps what the engine recorded.
  const TraceTable plotted = withAuditColumns(trace);
  for (const TraceFigureSpec& f : figures) checkFigure(plotted, f);
  for (const StickFigureSpec& s : sticks) checkStick(plotted, s);
  writeCsv(out, "trace.csv", trace.columns, trace.rows);
  std::vector<Figure> rendered;
  for (const TraceFigureSpec& f : figures)
    for (Figure& g : traceFigures(out, plotted, f)) rendered.push_back(std::move(g));
  for (const StickFigureSpec& s : sticks) rendered.push_back(stickFigure(out, plotted, s));
  renderFigures(out, rendered);
}

void writeOverlayFigure(const OutputDirectory& out, const std::string& name, const std::string& title,
                        const std::vector<LabelledTrace>& runs, const std::vector<std::pair<std::string, std::string>>& columns) {
  std::vector<std::pair<std::string, std::string>> common;
  for (const auto& c : columns)
    if (std::all_of(runs.begin(), runs.end(), [&](const LabelledTrace& r) { return r.trace->has(c.first) && !r.trace->rows.empty(); }))
      common.push_back(c);
  if (common.empty() || runs.empty()) throw std::invalid_argument("overlay '" + name + "': no column common to every run");
  for (const LabelledTrace& r : runs) checkTraceShape(*r.trace);
  const std::string file = name + ".dat";
  std::ostringstream data;
  double t_lo = HUGE_VAL, t_hi = -HUGE_VAL;
  for (const auto& [column, _] : common)
    for (const LabelledTrace& r : runs) {
      const std::vector<double> t = r.trace->values(kTime), y = r.trace->values(column);
      t_lo = std::min(t_lo, t.front()), t_hi = std::max(t_hi, t.back());
      data << "# " << r.label << ": " << kTime << "," << column << "\n";
      for (size_t i : plotRowIndices(y, kOverviewPoints)) data << number(t[i]) << "," << number(y[i]) << "\n";
      data << "\n\n";
    }
  out.writeFile(file, data.str());  // checked; gnuplot reads it below
  const int columns_per_row = 2, rows = static_cast<int>((common.size() + 1) / 2);
  const int width = 1000, height = 235 * rows + 45;
  const double top = 1.0 - 45.0 / height, cell = top / rows;
  std::ostringstream g;
  g << "set grid\nset key top right opaque samplen 3 font ',8'\nset tics font ',8'\n"
    << "set multiplot layout " << rows << "," << columns_per_row << " rowsfirst title " << quoted(title) << " font ',12'"
    << " margins " << number(100.0 / width) << "," << number(1.0 - 20.0 / width) << "," << number(0.25 * cell) << ","
    << number(top - 0.09 * cell) << " spacing " << number(95.0 / width) << "," << number(0.3 * cell) << "\n";
  size_t block = 0;
  for (size_t k = 0; k < common.size(); ++k) {
    const bool lowest = k + columns_per_row >= common.size();
    g << "set title " << quoted(common[k].first) << "\nset ylabel " << quoted(common[k].second) << "\n"
      << (lowest ? "set xlabel \"t (s)\"\n" : "unset xlabel\n") << "set xrange [" << number(t_lo) << ":" << number(t_hi)
      << "]\nset offsets 0, 0, graph 0.3, 0\nplot ";
    for (size_t i = 0; i < runs.size(); ++i)
      g << (i ? ", \\\n     " : "") << quoted(file) << " index " << block++ << " using 1:2 with lines lw 1.2 lc rgb '"
        << (i == 0 ? colour(0) : dashedColour(i - 1)) << "' dt " << (i == 0 ? "1" : "2") << " title " << quoted(runs[i].label);
    g << "\n";
  }
  g << "unset multiplot\n";
  Figure f{name, {}, g.str()};
  f.width_px = width, f.height_px = height;
  renderFigures(out, {f});
}

}  // namespace vmc
