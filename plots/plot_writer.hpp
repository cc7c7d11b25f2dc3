#pragma once
// CSV tables and gnuplot figures (PNG and SVG) written into an OutputDirectory.
//
// Each figure is saved as NAME.gp next to its CSV data, so a user can restyle it for a paper and
// re-run `gnuplot NAME.gp` in the folder; vmc pipes the same script to gnuplot through
// gnuplot-iostream, which renders NAME.png and NAME.svg.

#include <string>
#include <vector>

#include "reports/output_directory.hpp"

namespace vmc {

using Row = std::vector<double>;

/// Writes a CSV with a header line; non-finite values are written as empty fields.
void writeCsv(const OutputDirectory& out, const std::string& name, const std::vector<std::string>& header,
              const std::vector<Row>& rows);

struct Series {
  std::string csv;     ///< file name in the output folder
  int x_column = 1;    ///< 1-based, as gnuplot counts
  int y_column = 2;
  std::string title;
  std::string style = "lines lw 2";
  std::string filter;  ///< optional gnuplot `every`/`index` clause, e.g. "index 0"
  int color_column = 0;  ///< > 0: colour points by this column (style must use `palette`)
};

struct Panel {
  std::string title, xlabel, ylabel;
  bool log_x = false, log_y = false;
  std::vector<Series> series;
  std::string extra;   ///< further gnuplot commands for this panel (arrows, ranges)
  std::string key = "";  ///< legend placement; empty: outside right (one column), inside top right (a grid)
};

struct Figure {
  std::string name;    ///< file stem: NAME.gp, NAME.png, NAME.svg
  std::vector<Panel> panels;  ///< stacked vertically
  std::string script = "";  ///< if set, gnuplot commands drawing the figure instead of the panels (e.g. splot maps)
  int width_px = 0, height_px = 0;  ///< image size; 0: 1000 wide, as tall as the panels need (700 for a script)
  int columns = 1;  ///< panels fill a grid of this many columns, row by row (a composite figure)
  std::string title = "";  ///< over the whole figure (a composite's caption)
};

/// Renders every figure with one gnuplot process; throws std::runtime_error naming the figure
/// when gnuplot reports an error or an image is missing.
void renderFigures(const OutputDirectory& out, const std::vector<Figure>& figures);

}  // namespace vmc
