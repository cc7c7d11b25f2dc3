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

/// Line colours, black first as in the thesis figures.
const char* const kColours[] = {"#000000", "#0060ad", "#dd181f", "#00a040", "#9400d3", "#e69f00", "#56b4e9", "#8b4513"};

std::string colour(size_t i) { return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))]; }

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
  if (spec.columns < 1) throw std::invalid_argument("figure '" + spec.name + "': columns must be at least 1");
  bool any = false;
  for (const TracePanel& p : spec.panels)
    for (const TraceSeries& s : p.series) requireColumn(trace, s.column, spec.name), any = true;
  if (!any) throw std::invalid_argument("figure '" + spec.name + "': no series to plot");
}

void checkStick(const TraceTable& trace, const StickFigureSpec& spec) {
  if (spec.name.empty()) throw std::invalid_argument("simulation plots: a stick figure has no name");
  if (!(spec.snapshot_period_s > 0.0))
    throw std::invalid_argument("stick figure '" + spec.name + "': snapshot_period_s must be positive");
  if (spec.chains.empty()) throw std::invalid_argument("stick figure '" + spec.name + "': no chains to draw");
  auto requirePoint = [&](const std::string& p) {
    requireColumn(trace, p + "_x_m", spec.name);
    requireColumn(trace, p + "_z_m", spec.name);
  };
  for (const StickChain& c : spec.chains)
    for (const std::string& p : c.points) requirePoint(p);
  for (const std::string& p : spec.traced_paths) requirePoint(p);
  if (!spec.ground_column_or_empty.empty()) {
    requireColumn(trace, spec.ground_column_or_empty, spec.name);
    if (spec.traced_paths.empty())
      throw std::invalid_argument("stick figure '" + spec.name + "': a ground column needs a traced point to stand under");
  }
}

// ---- time-history grids ----

/// One data block per series (gnuplot `index k`), each decimated on its own values.
void writeSeriesBlocks(const OutputDirectory& out, const std::string& file, const TraceTable& trace,
                       const TraceFigureSpec& spec) {
  std::ostringstream f;
  const std::vector<double> t = trace.values(kTime);
  for (const TracePanel& p : spec.panels)
    for (const TraceSeries& s : p.series) {
      const std::vector<double> y = trace.values(s.column);
      f << "# " << kTime << "," << s.column << "\n";
      for (size_t i : plotRowIndices(y)) f << number(t[i]) << "," << number(y[i]) << "\n";
      f << "\n\n";
    }
  out.writeFile(file, f.str());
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

std::string seriesStyle(const TraceSeries& s, size_t colour_index) {
  // The state machine is piecewise constant: steps show when it switches instead of ramps between states.
  const std::string with = s.column == "state" ? "steps" : "lines";
  return with + " lw 1.5 lc rgb '" + colour(colour_index) + "' dt " + (s.dashed ? "2" : "1");
}

std::string panelScript(const TracePanel& p, bool time_label, const std::string& file, size_t& block,
                        const std::string& t_range) {
  if (p.series.empty()) return "set multiplot next\n";
  std::ostringstream g;
  g << "set title " << quoted(p.title) << "\nset ylabel " << quoted(p.ylabel) << "\n"
    << (time_label ? "set xlabel \"t (s)\"\n" : "unset xlabel\n") << "set xrange " << t_range << "\n";
  const bool only_state = std::all_of(p.series.begin(), p.series.end(), [](const TraceSeries& s) { return s.column == "state"; });
  g << (only_state ? "set ytics 1\nset yrange [*:*] extend\n" : "set ytics autofreq\nset yrange [*:*]\n");
  // A lone series is named by the panel title; a legend is drawn only to tell several apart, with
  // head room above the data so it covers none of it.
  const bool legend = p.series.size() > 1;
  g << (legend ? "set key\nset offsets 0, 0, graph 0.3, 0\n" : "set key off\nset offsets 0, 0, 0, 0\n") << "plot ";
  size_t solid_before = 0;
  for (size_t i = 0; i < p.series.size(); ++i) {
    const TraceSeries& s = p.series[i];
    // A dashed set point takes the colour of the solid series next to it, so the pair reads as one.
    const size_t colour_index = s.dashed ? (solid_before > 0 ? solid_before - 1 : 0) : solid_before++;
    g << (i ? ", \\\n     " : "") << quoted(file) << " index " << block++ << " using 1:2 with " << seriesStyle(s, colour_index)
      << " title " << quoted(s.label.empty() ? s.column : s.label);
  }
  return g.str() + "\n";
}

int gridRows(const TraceFigureSpec& spec) {
  return static_cast<int>((spec.panels.size() + spec.columns - 1) / spec.columns);
}

Figure traceFigure(const OutputDirectory& out, const TraceTable& trace, const TraceFigureSpec& spec) {
  const std::string file = spec.name + ".dat";
  writeSeriesBlocks(out, file, trace, spec);
  const int rows = gridRows(spec), t = trace.column(kTime);
  const std::string t_range = "[" + number(trace.rows.front()[t]) + ":" + number(trace.rows.back()[t]) + "]";
  // Fixed margins and spacing keep the panels of one column aligned whatever their tic labels are.
  const double top = 1.0 - 45.0 / (235.0 * rows + 45.0), cell = top / rows;
  std::ostringstream g;
  g << "set grid\nset key top right opaque samplen 3 font ',8'\nset tics font ',8'\n"
    << "set multiplot layout " << rows << "," << spec.columns << " rowsfirst title " << quoted(spec.title) << " font ',12'"
    << " margins 0.07,0.98," << number(0.25 * cell) << "," << number(top - 0.09 * cell) << " spacing 0.08,"
    << number(0.3 * cell) << "\n";
  const std::vector<bool> lowest = lowestInColumn(spec);
  size_t block = 0;
  for (size_t i = 0; i < spec.panels.size(); ++i) g << panelScript(spec.panels[i], lowest[i], file, block, t_range);
  g << "unset multiplot\n";
  Figure f{spec.name, {}, g.str()};
  f.width_px = std::max(1000, 420 * spec.columns);
  f.height_px = 235 * rows + 45;
  return f;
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
    f << "# chain " << chainLabel(c) << ": x_m,z_m\n";
    for (size_t k = 0; k < rows.size(); ++k) {
      f << "# snapshot " << k << " t_s=" << number(t[rows[k]]) << "\n";
      for (const std::string& p : c.points) {
        const double x = trace.rows[rows[k]][trace.column(p + "_x_m")], z = trace.rows[rows[k]][trace.column(p + "_z_m")];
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
    const std::vector<double> x = trace.values(p + "_x_m"), z = trace.values(p + "_z_m");
    f << "# path of " << p << ": x_m,z_m\n";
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
  if (spec.ground_column_or_empty.empty())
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
  if (spec.ground_column_or_empty.empty()) e.z_lo = std::min(e.z_lo, 0.0);  // keeps flat ground in view
  if (!(e.x_hi > e.x_lo)) e.x_lo -= 0.5, e.x_hi += 0.5;
  if (!(e.z_hi > e.z_lo)) e.z_lo -= 0.5, e.z_hi += 0.5;
  const double x_pad = 0.03 * (e.x_hi - e.x_lo), z_pad = 0.1 * (e.z_hi - e.z_lo);
  std::ostringstream g;
  g << "set title " << quoted(spec.name + ": the robot every " + number(spec.snapshot_period_s) + " s, with the paths of " +
                              (spec.traced_paths.empty() ? std::string("no points") : "the traced points"))
    << " font ',12'\nset xlabel \"x (m)\"\nset ylabel \"z (m)\"\n"
    << "set size ratio -1\n"  // equal scales in x and z: the robot is drawn undistorted
    << "set xrange [" << number(e.x_lo - x_pad) << ":" << number(e.x_hi + x_pad) << "]\n"
    << "set yrange [" << number(e.z_lo - z_pad) << ":" << number(e.z_hi + z_pad) << "]\n"
    << "set key below horizontal\nset grid lc rgb '#e0e0e0'\n"
    << stickPlotCommand(spec, snapshots, paths);
  Figure f{spec.name, {}, g.str()};
  // A long walk gets a wider picture (about 300 px per metre) so the robot stays legible.
  const double x_span = e.x_hi - e.x_lo + 2 * x_pad, z_span = e.z_hi - e.z_lo + 2 * z_pad;
  f.width_px = static_cast<int>(std::clamp(300.0 * x_span + 200.0, 1400.0, 6000.0));
  f.height_px = static_cast<int>(std::clamp((f.width_px - 120.0) * z_span / x_span + 170.0, 360.0, 1400.0));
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

TraceFigureSpec energyFigureSpec(const TraceTable& trace, const std::string& name) {
  TraceFigureSpec spec{name, "Lyapunov energy audit (chapter 5): V = kinetic + gravity potential + virtual spring and force potentials + actuator energy", 3, {}};
  if (trace.has("V_j")) spec.panels.push_back({"Lyapunov function V", "V (J)", {{"V_j", "V", false}}});
  TracePanel rates{"Rate of V against the power the virtual dampers dissipate", "power (W)", {}};
  if (trace.has("dVdt_w")) rates.series.push_back({"dVdt_w", "dV/dt", false});
  if (trace.has("dissipation_w")) rates.series.push_back({"dissipation_w", "damper dissipation", true});
  if (!rates.series.empty()) spec.panels.push_back(rates);
  TracePanel powers{"Power flows", "power (W)", {}};
  for (const std::string& c : trace.columns)
    if (startsWith(c, "power_")) {
      std::string label = c.substr(6);
      if (endsWith(label, "_w")) label.resize(label.size() - 2);
      powers.series.push_back({c, label, false});
    }
  if (!powers.series.empty()) spec.panels.push_back(powers);
  spec.columns = std::max<int>(1, static_cast<int>(spec.panels.size()));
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
  for (const TraceFigureSpec& f : figures) checkFigure(trace, f);
  for (const StickFigureSpec& s : sticks) checkStick(trace, s);
  writeCsv(out, "trace.csv", trace.columns, trace.rows);
  std::vector<Figure> rendered;
  for (const TraceFigureSpec& f : figures) rendered.push_back(traceFigure(out, trace, f));
  for (const StickFigureSpec& s : sticks) rendered.push_back(stickFigure(out, trace, s));
  renderFigures(out, rendered);
}

}  // namespace vmc
