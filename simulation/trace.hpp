#pragma once
// A simulation trace: one row per recorded sample, named columns (SI units, named in the column:
// "_m", "_rad", "_n", "_n_m", "_j", "_w"). The engine fills it, reports and plots read it.
//
// Column conventions the plots rely on:
//   t_s                       time
//   state                     state-machine state (integer as double)
//   q_<joint>, qd_<joint>     joint positions and velocities (MuJoCo joint names)
//   tau_d_<joint>, tau_<joint> desired and applied joint torque (N m or N)
//   <point>_x_m, _y_m, _z_m   world positions of named points, for stick figures (side: x-z, top: x-y)
//   V_j, dVdt_w, dissipation_w  Lyapunov energy audit (chapter 5)

#include <stdexcept>
#include <string>
#include <vector>

namespace vmc {

struct TraceTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  /// Index of a column; throws std::out_of_range naming it when absent.
  int column(const std::string& name) const {
    for (size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    throw std::out_of_range("trace has no column '" + name + "'");
  }
  bool has(const std::string& name) const {
    for (const auto& c : columns)
      if (c == name) return true;
    return false;
  }
  std::vector<double> values(const std::string& name) const {
    const int c = column(name);
    std::vector<double> v;
    v.reserve(rows.size());
    for (const auto& r : rows) v.push_back(r[c]);
    return v;
  }
};

}  // namespace vmc
