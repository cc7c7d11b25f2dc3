#include "plots/sweep_maps.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/csv.hpp"
#include "plots/plot_writer.hpp"
#include "plots/sweep_grid.hpp"

namespace vmc {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

struct Cell {
  double x, y, x_lo, x_hi, y_lo, y_hi;
};

Cell cellOf(const SweepGrid& g, const SweepGridPoint& p, const std::vector<double>& xe, const std::vector<double>& ye) {
  return {g.x_values[p.ix], g.y_values[p.iy], xe[p.ix], xe[p.ix + 1], ye[p.iy], ye[p.iy + 1]};
}

void writeCellRow(std::ostream& f, const Cell& c) {
  f << number(c.x) << "," << number(c.y) << "," << number(c.x_lo) << "," << number(c.x_hi) << "," << number(c.y_lo) << ","
    << number(c.y_hi);
}

/// Segments on the shared edge of every pair of neighbouring cells on opposite sides of the pass
/// level: the boundary as the grid resolves it, no finer (a contour would invent the values between
/// the points, and a flag has none).
std::string boundarySegments(const SweepGrid& g, size_t k, const PassLevel& level, const std::vector<double>& xe,
                             const std::vector<double>& ye) {
  std::vector<std::vector<double>> value(g.x_values.size(), std::vector<double>(g.y_values.size(), NAN));
  for (size_t i = 0; i < g.points.size(); ++i) {
    const SweepGridPoint& p = g.points[i];
    value[p.ix][p.iy] = p.failed ? NAN : g.value(i, k);
  }
  const auto side = [&](double v) { return v >= level.level; };
  std::ostringstream s;
  for (size_t i = 0; i < g.x_values.size(); ++i)
    for (size_t j = 0; j < g.y_values.size(); ++j) {
      const double v = value[i][j];
      if (std::isnan(v)) continue;
      if (i + 1 < g.x_values.size() && !std::isnan(value[i + 1][j]) && side(v) != side(value[i + 1][j]))
        s << number(xe[i + 1]) << "," << number(ye[j]) << "\n" << number(xe[i + 1]) << "," << number(ye[j + 1]) << "\n\n";
      if (j + 1 < g.y_values.size() && !std::isnan(value[i][j + 1]) && side(v) != side(value[i][j + 1]))
        s << number(xe[i]) << "," << number(ye[j + 1]) << "\n" << number(xe[i + 1]) << "," << number(ye[j + 1]) << "\n\n";
    }
  return s.str();
}

std::string colourScale(const std::string& output, const std::vector<double>& finite) {
  std::ostringstream g;
  const QuantityLabel q = quantityLabel(output);
  g << "set cblabel " << quoted(axisLabel(q)) << "\n";
  if (isFlagOutput(output)) {
    // Two colours, one per value: a flag has no values in between to shade.
    const bool good_high = passLevel(output)->pass_above;
    const std::string low = good_high ? "'#d7301f'" : "'#1a9850'", high = good_high ? "'#1a9850'" : "'#d7301f'";
    g << "set palette defined (0 " << low << ", 1 " << high << ")\nset palette maxcolors 2\nset cbrange [-0.5:1.5]\n"
      << "set cbtics (\"0 (no)\" 0, \"1 (yes)\" 1)\n";
    return g.str();
  }
  // Viridis (gnuplot 5.4 has no name for it): perceptually uniform, readable in grey.
  g << "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')\n";
  const bool positive = !finite.empty() && *std::min_element(finite.begin(), finite.end()) > 0.0;
  if (positive && (output == "small_gain_margin" || output == "d_vm" || output == "d_cl")) g << "set logscale cb\n";
  if (!finite.empty() && *std::min_element(finite.begin(), finite.end()) == *std::max_element(finite.begin(), finite.end()))
    g << "set cbrange [" << number(finite.front() - 0.5) << ":" << number(finite.front() + 0.5) << "]\n";
  return g.str();
}

Figure mapFigure(const OutputDirectory& out, const SweepGrid& g, size_t k) {
  const std::string& output = g.outputs[k];
  const std::string stem = "map_" + output;
  const std::vector<double> xe = cellEdges(g.x_values, g.log_x), ye = cellEdges(g.y_values, g.log_y);
  std::vector<double> finite;
  for (size_t i = 0; i < g.points.size(); ++i)
    if (!g.points[i].failed && std::isfinite(g.value(i, k))) finite.push_back(g.value(i, k));
  const double lo = finite.empty() ? 0.0 : *std::min_element(finite.begin(), finite.end());
  const double hi = finite.empty() ? 1.0 : *std::max_element(finite.begin(), finite.end());
  std::ostringstream cells, failed, blank;
  cells << "# " << g.x_name << "," << g.y_name << ",x_lo,x_hi,y_lo,y_hi," << output << "\n";
  failed << "# " << g.x_name << "," << g.y_name << ",x_lo,x_hi,y_lo,y_hi (points that failed with an error)\n";
  blank << "# " << g.x_name << "," << g.y_name << ",x_lo,x_hi,y_lo,y_hi (points without a value)\n";
  size_t n_cells = 0, n_failed = 0, n_blank = 0;
  for (size_t i = 0; i < g.points.size(); ++i) {
    const Cell c = cellOf(g, g.points[i], xe, ye);
    const double v = g.value(i, k);
    if (g.points[i].failed) writeCellRow(failed, c), failed << "\n", ++n_failed;
    else if (std::isnan(v)) writeCellRow(blank, c), blank << "\n", ++n_blank;
    else {
      // An infinite margin (an ideal actuator) is drawn at the end of the colour scale.
      writeCellRow(cells, c), cells << "," << number(std::isfinite(v) ? v : v > 0 ? hi : lo) << "\n", ++n_cells;
    }
  }
  const QuantityLabel q = quantityLabel(output);
  const std::optional<PassLevel> level = passLevel(output);
  std::string boundary = level ? boundarySegments(g, k, *level, xe, ye) : "";
  std::ostringstream s;
  s << "set title " << quoted(q.symbol + " over " + g.x_label.symbol + " and " + g.y_label.symbol +
                              (g.further_parameters ? " (first slice of the further parameters)" : ""))
    << " font ',12'\n"
    << "set xlabel " << quoted(axisLabel(g.x_label)) << "\nset ylabel " << quoted(axisLabel(g.y_label)) << "\n"
    << (g.log_x ? "set logscale x\n" : "") << (g.log_y ? "set logscale y\n" : "") << "set xrange [" << number(xe.front())
    << ":" << number(xe.back()) << "]\nset yrange [" << number(ye.front()) << ":" << number(ye.back()) << "]\n"
    << "set tics out\nset style fill solid 1.0 noborder\nset key below horizontal\nset bmargin 5\n"
    << colourScale(output, finite);
  std::vector<std::string> items;
  out.writeFile(stem + ".csv", cells.str());
  // One cell per grid point, centred on it and coloured by its own value (not by an average of
  // corners, which turns flags into 0.25/0.5/0.75 and drops a row and a column).
  if (n_cells) items.push_back(quoted(stem + ".csv") + " using 1:2:3:4:5:6:7 with boxxyerror lc palette notitle");
  if (n_blank) {
    out.writeFile(stem + "_blank.csv", blank.str());
    items.push_back(quoted(stem + "_blank.csv") + " using 1:2:3:4:5:6 with boxxyerror lc rgb '#f0f0f0' title \"no value\"");
  }
  if (n_failed) {
    out.writeFile(stem + "_failed.csv", failed.str());
    items.push_back(quoted(stem + "_failed.csv") + " using 1:2:3:4:5:6 with boxxyerror lc rgb '#bdbdbd' notitle");
    items.push_back(quoted(stem + "_failed.csv") + " using 1:2 with points pt 2 ps 2 lw 2 lc rgb 'black' title " +
                    quoted("point failed with an error (" + std::to_string(n_failed) + ")"));
  }
  if (!boundary.empty()) {
    out.writeFile(stem + "_boundary.csv", "# boundary segments: x,y\n" + boundary);
    // Black on the two flag colours; magenta on viridis, which runs from dark purple to yellow.
    const std::string colour = isFlagOutput(output) ? "black" : "#e7298a";
    items.push_back(quoted(stem + "_boundary.csv") + " using 1:2 with lines lw 3 lc rgb '" + colour + "' title " +
                    quoted("boundary: " + q.symbol + (level->pass_above ? " ≥ " : " < ") + number(level->level) + " passes"));
  }
  if (items.empty()) items.push_back("NaN notitle");  // no point has a value: an empty, labelled frame
  s << "plot ";
  for (size_t i = 0; i < items.size(); ++i) s << (i ? ", \\\n     " : "") << items[i];
  s << "\n";
  Figure f{stem, {}, s.str()};
  f.width_px = 900, f.height_px = 700;
  return f;
}

}  // namespace

std::vector<std::string> writeSweepMaps(const OutputDirectory& out, const SweepGrid& grid) {
  std::vector<Figure> figures;
  std::vector<std::string> notes;
  for (size_t k = 0; k < grid.outputs.size(); ++k) {
    bool any_value = false;
    for (size_t i = 0; i < grid.points.size() && !any_value; ++i) any_value = !grid.points[i].failed && std::isfinite(grid.value(i, k));
    if (any_value) figures.push_back(mapFigure(out, grid, k));
    else notes.push_back("map of " + grid.outputs[k] + " skipped: no point has a finite value to draw");
  }
  renderFigures(out, figures);
  return notes;
}

}  // namespace vmc
