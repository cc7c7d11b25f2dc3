#pragma once
// The figure sets of `vmc analyze --out` (Figures 6-3 and 8-1 to 8-3 of the thesis, generalised to
// MIMO through singular values) and `vmc locus --out` (Figure 8-4).

#include <string>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/realisability_report.hpp"
#include "io/output_directory.hpp"

namespace vmc {

/// frequency.csv, impulse.csv, poles/zeros CSVs and the figures actuator_bode, virtual_model_bode,
/// closed_loop_bode, small_gain, passivity_phase, impulse and pole_zero (PNG + SVG + .gp).
void writeAnalysisPlots(const OutputDirectory& out, const LinearVmcProblem& p, const RealisabilityReport& r);

/// locus.csv, rhp_crossings.csv and the figure root_locus.
void writeLocusPlots(const OutputDirectory& out, const Locus& locus, const std::string& param);

}  // namespace vmc
