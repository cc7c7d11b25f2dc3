#include "plots/analysis_plots.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/lti/frequency_response.hpp"
#include "analysis/lti/time_response.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "plots/plot_writer.hpp"

namespace vmc {

namespace {

double db(double magnitude) { return 20.0 * std::log10(magnitude); }

/// Unwrapped phase (deg) of one entry along the grid.
std::vector<double> phaseDeg(const std::vector<double>& w, const std::vector<Complex>& values) {
  return bode(w, values).phase_deg;
}

std::vector<double> plotGrid(const LinearVmcProblem& p) {
  const std::vector<Complex> roots = characteristicRoots(p);
  FrequencyRange range = defaultSearchRange(roots);
  // Plots: a decade beyond the dynamics on each side shows the asymptotes; at least the thesis's
  // 0.1 to 1000 rad/s of Figures 6-3 and 8-1 to 8-3.
  range.lo_rad_s = std::min(range.lo_rad_s * 10.0, 0.1);
  range.hi_rad_s = std::max(range.hi_rad_s / 100.0, 1e3);
  return searchGrid(range, roots, 600);
}

void writeFrequencyTable(const OutputDirectory& out, const LinearVmcProblem& p) {
  const std::vector<double> w = plotGrid(p);
  std::vector<Complex> g, z, vm, vma, cl, cla;
  std::vector<Row> rows;
  for (double wi : w) {
    const Complex s(0.0, wi);
    const ChapterSevenResponses r = evaluateAll(p, s);
    g.push_back(r.G(0, 0)), z.push_back(r.Z(0, 0)), vm.push_back(r.VM(0, 0));
    vma.push_back(r.VM_actual(0, 0)), cl.push_back(r.CL(0, 0)), cla.push_back(r.CL_actual(0, 0));
    const Eigen::MatrixXcd y = portAdmittance(p, s), h = y + y.adjoint();
    const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(h, Eigen::EigenvaluesOnly).eigenvalues()(0);
    rows.push_back({wi, db(std::abs(r.G(0, 0))), 0.0, db(std::abs(r.Z(0, 0))), 0.0,
                    db(maxSingularValue(r.VM)), db(minSingularValue(r.VM)), 0.0,
                    db(maxSingularValue(r.VM_actual)), db(minSingularValue(r.VM_actual)), 0.0,
                    db(maxSingularValue(r.CL)), db(minSingularValue(r.CL)), 0.0,
                    db(maxSingularValue(r.CL_actual)), db(minSingularValue(r.CL_actual)), 0.0,
                    maxSingularValue(loopTransfer(p, s)), 1.0 / maxSingularValue(multiplicativeError(p, s)),
                    lambda, lambda / (2.0 * maxSingularValue(y))});
  }
  const std::vector<std::vector<double>> phases = {phaseDeg(w, g), phaseDeg(w, z), phaseDeg(w, vm),
                                                   phaseDeg(w, vma), phaseDeg(w, cl), phaseDeg(w, cla)};
  const int phase_columns[] = {2, 4, 7, 10, 13, 16};
  for (size_t k = 0; k < rows.size(); ++k)
    for (int i = 0; i < 6; ++i) rows[k][phase_columns[i]] = phases[i][k];
  writeCsv(out, "frequency.csv",
           {"w_rad_s", "G_db", "G_deg", "Z_db", "Z_deg", "VM_smax_db", "VM_smin_db", "VM11_deg", "VMa_smax_db",
            "VMa_smin_db", "VMa11_deg", "CL_smax_db", "CL_smin_db", "CL11_deg", "CLa_smax_db", "CLa_smin_db",
            "CLa11_deg", "T_smax", "inv_E_smax", "herm_min_eig", "herm_min_eig_normalized"},
           rows);
}

double impulseHorizon(const std::vector<Complex>& poles) {
  double slowest = HUGE_VAL;
  for (const Complex& pole : poles)
    if (pole.real() < 0.0) slowest = std::min(slowest, -pole.real());
  return std::isfinite(slowest) ? std::min(8.0 / slowest, 1e3) : 10.0;
}

void writeImpulseTable(const OutputDirectory& out, const LinearVmcProblem& p, const RealisabilityReport& r) {
  const double t_end = impulseHorizon(r.cl_poles);
  const TimeResponse cl = impulseResponse(desiredClosedLoopSystem(p), t_end, 1001);
  const TimeResponse cla = impulseResponse(actualClosedLoopSystem(p), t_end, 1001);
  std::vector<Row> rows;
  for (size_t k = 0; k < cl.t_s.size(); ++k) rows.push_back({cl.t_s[k], cl.y[k](0, 0), cla.y[k](0, 0)});
  writeCsv(out, "impulse.csv", {"t_s", "CL11_m_per_Ns", "CLa11_m_per_Ns"}, rows);
}

void writeRoots(const OutputDirectory& out, const std::string& name, const std::vector<Complex>& roots) {
  std::vector<Row> rows;
  for (const Complex& c : roots) rows.push_back({c.real(), c.imag()});
  writeCsv(out, name, {"re_rad_s", "im_rad_s"}, rows);
}

Series line(const std::string& csv, int x, int y, const std::string& title, const std::string& style = "lines lw 2") {
  return {csv, x, y, title, style, "", 0};
}

std::vector<Figure> analysisFigures(bool siso, const RealisabilityReport& r) {
  const std::string f = "frequency.csv", w = "w (rad/s)";
  const std::string mag = siso ? "magnitude (dB)" : "singular values (dB)";
  Figure actuator{"actuator_bode",
                  {{"Actuator G(s) (desired to actual torque) and Z(s) (output impedance), eqs 6.2-6.3", w, "magnitude (dB)", true, false,
                    {line(f, 1, 2, "|G|"), line(f, 1, 4, "|Z| (dB re 1 N/m)")}, ""},
                   {"", w, "phase (deg)", true, false, {line(f, 1, 3, "phase G"), line(f, 1, 5, "phase Z")}, ""}}};
  Panel vm_mag{"Virtual model VM against realised VM' = G VM - Z (7.4)", w, mag, true, false,
               {line(f, 1, 6, siso ? "|VM|" : "smax VM"), line(f, 1, 9, siso ? "|VM'|" : "smax VM'", "lines lw 2 dt 2")}, ""};
  Panel cl_mag{"Closed loop CL (7.5) against CL' (7.6)", w, mag, true, false,
               {line(f, 1, 12, siso ? "|CL|" : "smax CL"), line(f, 1, 15, siso ? "|CL'|" : "smax CL'", "lines lw 2 dt 2")}, ""};
  if (!siso) {
    vm_mag.series.push_back(line(f, 1, 7, "smin VM"));
    vm_mag.series.push_back(line(f, 1, 10, "smin VM'", "lines lw 2 dt 2"));
    cl_mag.series.push_back(line(f, 1, 13, "smin CL"));
    cl_mag.series.push_back(line(f, 1, 16, "smin CL'", "lines lw 2 dt 2"));
  }
  const std::string phase_label = siso ? "phase (deg)" : "phase of entry (1,1) (deg)";
  Figure vm{"virtual_model_bode",
            {vm_mag, {"", w, phase_label, true, false, {line(f, 1, 8, "VM"), line(f, 1, 11, "VM'", "lines lw 2 dt 2")}, ""}}};
  Figure cl{"closed_loop_bode",
            {cl_mag, {"", w, phase_label, true, false, {line(f, 1, 14, "CL"), line(f, 1, 17, "CL'", "lines lw 2 dt 2")}, ""}}};
  Figure small_gain{"small_gain",
                    {{"Small-gain test (7.3): stable if smax[T] < 1/smax[E] at every w", w, "gain", true, true,
                      {line(f, 1, 18, "smax[T]"), line(f, 1, 19, "1/smax[E]")}, ""}}};
  Panel phase{"Passivity (corrected 7.8): CL' passive iff -180 <= phase CL' <= 0 deg", w, "phase CL' (deg)", true, false,
              {line(f, 1, 17, "phase CL'")},
              "set arrow from graph 0, first -180 to graph 1, first -180 nohead dt 3 lc rgb 'red'\n"
              "set arrow from graph 0, first 0 to graph 1, first 0 nohead dt 3 lc rgb 'red'"};
  Panel herm{"Hermitian part of Y = jw CL': lambda_min / (2 smax Y) (>= 0: passive)", w, "normalized lambda_min", true, false,
             {line(f, 1, 21, "lambda_min(Y + Y^H) / (2 smax Y)")},
             "set arrow from graph 0, first 0 to graph 1, first 0 nohead dt 3 lc rgb 'red'"};
  Figure passivity{"passivity_phase", siso ? std::vector<Panel>{phase, herm} : std::vector<Panel>{herm}};
  Figure impulse{"impulse",
                 {{"Impulse responses of CL and CL' (entry 1,1)", "t (s)", "position per impulse (m/(N s))", false, false,
                   {line("impulse.csv", 1, 2, "CL"), line("impulse.csv", 1, 3, "CL'", "lines lw 2 dt 2")}, ""}}};
  Panel pz{"Poles (x) and zeros (o) of CL and CL'", "Re (rad/s)", "Im (rad/s)", false, false, {},
           "set xzeroaxis\nset yzeroaxis\nset xrange [*:0<*]\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05"};
  const std::pair<const std::vector<Complex>*, Series> roots[] = {
      {&r.cl_poles, line("poles_cl.csv", 1, 2, "poles CL", "points pt 2 ps 2 lw 2")},
      {&r.cl_actual_poles, line("poles_cl_actual.csv", 1, 2, "poles CL'", "points pt 2 ps 2 lw 2 lc rgb 'red'")},
      {&r.cl_zeros, line("zeros_cl.csv", 1, 2, "zeros CL", "points pt 6 ps 2 lw 2")},
      {&r.cl_actual_zeros, line("zeros_cl_actual.csv", 1, 2, "zeros CL'", "points pt 6 ps 2 lw 2 lc rgb 'red'")}};
  for (const auto& [values, series] : roots)
    if (!values->empty()) pz.series.push_back(series);
  return {actuator, vm, cl, small_gain, passivity, impulse, {"pole_zero", {pz}}};
}

}  // namespace

void writeAnalysisPlots(const OutputDirectory& out, const LinearVmcProblem& p, const RealisabilityReport& r) {
  writeFrequencyTable(out, p);
  writeImpulseTable(out, p, r);
  writeRoots(out, "poles_cl.csv", r.cl_poles);
  writeRoots(out, "poles_cl_actual.csv", r.cl_actual_poles);
  writeRoots(out, "zeros_cl.csv", r.cl_zeros);
  writeRoots(out, "zeros_cl_actual.csv", r.cl_actual_zeros);
  renderFigures(out, analysisFigures(p.joints() == 1, r));
}

void writeLocusPlots(const OutputDirectory& out, const Locus& locus, const std::string& param) {
  std::vector<Row> rows;
  for (size_t b = 0; b < locus.branches.size(); ++b)
    for (const LocusPoint& pt : locus.branches[b])
      rows.push_back({static_cast<double>(b), pt.parameter, pt.pole.real(), pt.pole.imag()});
  writeCsv(out, "locus.csv", {"branch", param, "re_rad_s", "im_rad_s"}, rows);
  std::vector<Row> crossings;
  for (double c : locus.rhp_crossings) crossings.push_back({c});
  writeCsv(out, "rhp_crossings.csv", {param}, crossings);
  Panel plane{"Locus of the poles of CL' as " + param + " moves (colour: " + param + ")", "Re (rad/s)", "Im (rad/s)",
              false, false, {{"locus.csv", 3, 4, "poles", "points pt 7 ps 0.4 palette", "", 2}},
              "set xzeroaxis\nset yzeroaxis\nset cblabel '" + param + "'"};
  Panel real{"Real parts of the poles against " + param, param, "Re (rad/s)", false, false,
             {{"locus.csv", 2, 3, "Re(pole)", "points pt 7 ps 0.3", "", 0}}, "set xzeroaxis"};
  Figure f{"root_locus", {plane, real}};
  renderFigures(out, {f});
}

}  // namespace vmc
