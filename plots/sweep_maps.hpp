#pragma once
// 2-D maps of a finished sweep: one heatmap per output over the first two parameters, with the
// boundary drawn where the output crosses its pass/fail level (small-gain margin 1, passivity
// min eigenvalue 0, max real pole 0, pass flags 0.5).

#include <string>
#include <vector>

#include "io/output_directory.hpp"
#include "sweeps/sweep_spec.hpp"

namespace vmc {

/// Needs a Cartesian (grid or list) sweep of at least two parameters; reads the sweep's CSV. An
/// output with no finite value over the map (passivity_fail_lo where every point is passive) has
/// nothing to draw: it is skipped, and the returned notes say so, one line each.
std::vector<std::string> writeSweepMaps(const OutputDirectory& out, const SweepSpec& spec, const std::string& csv_path);

}  // namespace vmc
