#pragma once
// The figure sets of `vmc analyze --out` (Figures 6-3 and 8-1 to 8-3 of the thesis, generalised to
// MIMO through singular values) and `vmc locus --out` (Figure 8-4).

#include <cmath>
#include <map>
#include <string>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/realisability_report.hpp"
#include "io/csv.hpp"
#include "io/output_directory.hpp"

namespace vmc {

/// The frequency grid of the plots and frequency.csv: by default the pole-seeded grid (600 base
/// points) over a decade beyond the dynamics, at least 0.1 to 1000 rad/s; w_min / w_max replace the
/// ends, and points > 0 asks for exactly that many log-spaced frequencies instead.
struct FrequencyGridOptions {
  double w_min_rad_s = NAN, w_max_rad_s = NAN;
  int points = 0;
};
std::vector<double> plotGrid(const LinearVmcProblem& p, const FrequencyGridOptions& options);

/// frequency.csv's columns over that grid (G, Z, VM, VM', CL, CL' magnitudes in dB and phases in
/// degrees, singular values for MIMO, the small-gain curves and the Hermitian part's lambda_min).
struct FrequencyTable {
  std::vector<std::string> header;
  std::vector<Row> rows;
};
FrequencyTable analysisFrequencyTable(const LinearVmcProblem& p, const FrequencyGridOptions& options);

/// frequency.csv, impulse.csv, poles/zeros CSVs and the figures actuator_bode, virtual_model_bode,
/// closed_loop_bode, small_gain, passivity_phase, impulse and pole_zero (PNG + SVG + .gp), and for
/// one joint `composite`: Figures 8-1 to 8-3's layout in one image, captioned with ω_v from
/// `parameters` (the analyze parameters by key).
void writeAnalysisPlots(const OutputDirectory& out, const LinearVmcProblem& p, const RealisabilityReport& r,
                        const std::map<std::string, double>& parameters, const FrequencyGridOptions& grid = {});

/// locus.csv, rhp_crossings.csv, the start, end and crossing marks (locus_starts.csv,
/// locus_ends.csv, locus_crossings.csv) and the figure root_locus: the poles coloured by the
/// parameter, × at the start and □ at the end of every branch, arrows the way the parameter moves,
/// the right-half-plane crossings marked and labelled, and the real parts against the parameter
/// (log axis when the stepping was logarithmic).
void writeLocusPlots(const OutputDirectory& out, const Locus& locus, const std::string& param);

}  // namespace vmc
