#pragma once
// Where a swept design passes and where it fails, in words: one line per output that has a pass
// level (plots/quantity_labels.hpp), e.g. "every criterion met: 2 of 25 points pass (stride 0.36 m:
// single-support fraction 0.5, 0.6)". `vmc sweep` prints the lines and the report shows them.

#include <string>
#include <vector>

#include "plots/sweep_grid.hpp"

namespace vmc {

/// For each output with a pass level: how many points pass, and for each value of the first
/// parameter the values of the second where it passes (runs of neighbouring grid values as
/// ranges; rows that pass nowhere or everywhere said so, and merged with their neighbours).
std::vector<std::string> sweepSummary(const SweepGrid& grid);

}  // namespace vmc
