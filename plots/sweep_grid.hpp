#pragma once
// A finished Cartesian sweep read back from its CSV as a grid over its first two parameters (the
// first slice of any further ones): what the maps draw and the report summarises.

#include <string>
#include <vector>

#include "plots/quantity_labels.hpp"
#include "sweeps/sweep_spec.hpp"

namespace vmc {

struct SweepGridPoint {
  size_t ix = 0, iy = 0;  ///< indices into SweepGrid::x_values / y_values
  bool failed = false;    ///< the point's error field is set (its outputs are NaN)
};

struct SweepGrid {
  std::string x_name, y_name;
  QuantityLabel x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<double> x_values, y_values;  ///< sorted, distinct
  std::vector<std::string> outputs;
  std::vector<SweepGridPoint> points;      ///< one per grid cell present in the CSV
  /// points.size() x outputs.size(), one point's outputs after another (one block, not a vector per
  /// point: 10^6 points are read on rank 0 after every sweep); NaN where the CSV field is empty.
  std::vector<double> values;
  size_t further_parameters = 0;           ///< parameters beyond the first two (the map shows their first slice)

  double value(size_t point, size_t output) const { return values[point * outputs.size() + output]; }
};

/// Throws ParameterError("plots", ...) unless the spec is a grid or list sweep of two or more
/// parameters, and std::runtime_error naming the file when the CSV cannot be read or lacks a column.
SweepGrid readSweepGrid(const SweepSpec& spec, const std::string& csv_path);

/// Cell edges around sorted centres: midpoints between neighbours (geometric on a log axis), the
/// outer cells as wide as their neighbour; a lone centre gets ±10 %.
std::vector<double> cellEdges(const std::vector<double>& centres, bool log_axis);

}  // namespace vmc
