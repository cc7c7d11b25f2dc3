#pragma once
// gnuplot figures (PNG and SVG) drawn from CSV tables (io/csv.hpp) in an OutputDirectory.
//
// Each figure is saved as NAME.gp next to its CSV data, so a user can restyle it for a paper and
// re-run `gnuplot NAME.gp` in the folder; vmc pipes the same script to gnuplot through
// gnuplot-iostream, which renders NAME.png and NAME.svg.
//
// A series whose data has nothing gnuplot can draw (no finite value; none > 0 on a log axis,
// e.g. |Z| of an ideal actuator) is left out of its panel, and a panel left with no series is
// drawn empty with a note saying so: valid input never fails for want of data to draw.

#include <string>
#include <vector>

#include "io/csv.hpp"
#include "io/output_directory.hpp"

namespace vmc {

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

/// Renders every figure with one gnuplot process. Throws, with one line naming the image and the
/// real cause: IoError when an image could not be written (a full disk: "No space left on
/// device"), std::runtime_error when gnuplot is missing or reports an error (its first message).
void renderFigures(const OutputDirectory& out, const std::vector<Figure>& figures);

}  // namespace vmc
