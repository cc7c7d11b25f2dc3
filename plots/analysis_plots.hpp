#pragma once
// The figure sets of `vmc analyze --out` (Figures 6-3 and 8-1 to 8-3 of the thesis, generalised to
// MIMO through singular values) and `vmc locus --out` (Figure 8-4).

#include <map>
#include <string>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/realisability_report.hpp"
#include "io/output_directory.hpp"

namespace vmc {

/// frequency.csv, impulse.csv, poles/zeros CSVs and the figures actuator_bode, virtual_model_bode,
/// closed_loop_bode, small_gain, passivity_phase, impulse and pole_zero (PNG + SVG + .gp), and for
/// one joint `composite`: Figures 8-1 to 8-3's layout in one image, captioned with ω_v from
/// `parameters` (the analyze parameters by key).
void writeAnalysisPlots(const OutputDirectory& out, const LinearVmcProblem& p, const RealisabilityReport& r,
                        const std::map<std::string, double>& parameters);

/// locus.csv, rhp_crossings.csv, the start, end and crossing marks (locus_starts.csv,
/// locus_ends.csv, locus_crossings.csv) and the figure root_locus: the poles coloured by the
/// parameter, × at the start and □ at the end of every branch, arrows the way the parameter moves,
/// the right-half-plane crossings marked and labelled, and the real parts against the parameter
/// (log axis when the stepping was logarithmic).
void writeLocusPlots(const OutputDirectory& out, const Locus& locus, const std::string& param);

}  // namespace vmc
