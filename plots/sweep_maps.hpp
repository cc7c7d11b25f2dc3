#pragma once
// 2-D maps of a finished sweep: one map per output over the first two parameters, one cell per
// grid point centred on it and coloured by that point's value (a two-colour scale for 0/1 flags),
// a labelled colour bar with the unit, the points that failed with an error marked, and the
// pass/fail boundary (plots/quantity_labels.hpp: small-gain margin 1, passivity 0, largest real
// pole 0, flags 0.5, steps 7.5) drawn between the cells on either side of it.

#include <string>
#include <vector>

#include "io/output_directory.hpp"
#include "plots/sweep_grid.hpp"

namespace vmc {

/// The grid of a Cartesian sweep of two or more parameters, as readSweepGrid reads it. Writes map_OUTPUT.csv (one row per drawn cell: centre, edges, value), map_OUTPUT_failed.csv and
/// map_OUTPUT_boundary.csv when there are any, and the figure map_OUTPUT (PNG, SVG, .gp). An
/// output with no finite value over the map (passivity_fail_lo where every point is passive) has
/// nothing to draw: it is skipped, and the returned notes say so, one line each.
std::vector<std::string> writeSweepMaps(const OutputDirectory& out, const SweepGrid& grid);

}  // namespace vmc
