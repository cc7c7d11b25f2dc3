#pragma once
// Plots of a simulation trace (`vmc sim`), drawn like the figures of Pratt 1995 chapter 9:
//  - time-history grids (Figures 9-2, 9-6, 4-2): rows of panels sharing the time axis t_s, set
//    points dashed over the actual values;
//  - elapsed-time stick figures (Figure 9-5): the robot drawn every snapshot period where it is in
//    the world, with the paths of the feet and the body and the ground line;
//  - the chapter 5 Lyapunov energy audit.
// The plots read only the trace contract of simulation/trace.hpp (column names and units); the
// figures are described as data by simulation/figure_specs.hpp.

#include <cstddef>
#include <string>
#include <vector>

#include "io/output_directory.hpp"
#include "simulation/figure_specs.hpp"
#include "simulation/trace.hpp"

namespace vmc {

/// At most this many points of one series go to a plot; trace.csv keeps every row.
constexpr std::size_t kMaxPlotPoints = 5000;

/// Rows of `values` to plot: all of them when they fit, else the first, the last and, per bucket,
/// the smallest and largest value in time order (so spikes survive), at most max_points in all.
std::vector<std::size_t> plotRowIndices(const std::vector<double>& values, std::size_t max_points = kMaxPlotPoints);

/// Number of snapshots a stick figure draws over a trace lasting duration_s: one at the start and one
/// every period after it.
std::size_t snapshotCount(double duration_s, double period_s);

/// Columns the energy figure derives from the trace (withAuditColumns adds them when their sources
/// are there): −dissipation_w, to compare with dV/dt at the same sign, and the audit's residual
/// V(t) − V(0) + E_dissipated(t) − E_dissipated(0) (J), zero when dV/dt = −dissipation (eq 5.9).
inline const std::string kNegativeDissipation = "neg_dissipation_w", kAuditResidual = "audit_residual_j";
TraceTable withAuditColumns(const TraceTable& trace);

/// The chapter 5 audit from whichever of V_j, dVdt_w, dissipation_w, E_dissipated_j and power_*
/// the trace has; no panels when it has none of them.
TraceFigureSpec energyFigureSpec(const TraceTable& trace, const std::string& name = "energy");

/// The bottom rows of Figure 9-6, one row per actuated joint (a column q_<joint> with tau_d_<joint>
/// or tau_<joint>; unactuated root coordinates are left out): the desired
/// (tau_d_<joint>, dashed) and applied (tau_<joint>) torque in the first cell, the position with its
/// swing set point (<setpoint_prefix><joint>, dashed, when present) in the last cell, blanks between.
std::vector<TracePanel> jointPanels(const TraceTable& trace, int columns, const std::string& setpoint_prefix = "q_set_");

/// Writes trace.csv (every row and column), the decimated data each figure needs, and renders every
/// figure as NAME.png, NAME.svg and NAME.gp. A trace longer than 20 s shows its last 10 s in NAME
/// and the whole run, decimated, in NAME_overview. A panel whose range the first moments of the
/// run would stretch more than threefold is scaled to the rest, and its title says what was clipped. Throws std::invalid_argument naming the column and the
/// figure when a spec names a column the trace lacks; all specs are checked before anything is written.
void writeSimulationPlots(const OutputDirectory& out, const TraceTable& trace, const std::vector<TraceFigureSpec>& figures,
                          const std::vector<StickFigureSpec>& sticks);

/// One run of an overlay.
struct LabelledTrace {
  std::string label;  ///< "cvode", "mujoco"
  const TraceTable* trace;
};

/// One panel per (column, y label) present in every run, each run in its own colour, over the
/// whole duration: the key curves of two engines on one figure. Data in NAME.dat. Throws
/// std::invalid_argument when no column is common to all runs.
void writeOverlayFigure(const OutputDirectory& out, const std::string& name, const std::string& title,
                        const std::vector<LabelledTrace>& runs, const std::vector<std::pair<std::string, std::string>>& columns);

}  // namespace vmc
