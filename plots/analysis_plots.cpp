#include "plots/analysis_plots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lti/frequency_response.hpp"
#include "lti/time_response.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "plots/plot_writer.hpp"
#include "plots/quantity_labels.hpp"

namespace vmc {

namespace {

constexpr double kPi = 3.14159265358979323846;

double db(double magnitude) { return 20.0 * std::log10(magnitude); }

/// Entry (1,1)'s units (impulse response, Z): joint 1's kind.
JointUnits firstJointUnits(const LinearVmcProblem& p) {
  return jointUnits(p.joint_kinds.empty() ? JointKind::linear : p.joint_kinds[0]);
}

std::string number(double v, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

/// Unwrapped phase (deg) of one entry along the grid.
std::vector<double> phaseDeg(const std::vector<double>& w, const std::vector<Complex>& values) {
  return bode(w, values).phase_deg;
}

}  // namespace

std::vector<double> plotGrid(const LinearVmcProblem& p, const FrequencyGridOptions& options) {
  const std::vector<Complex> roots = characteristicRoots(p);
  FrequencyRange range = defaultSearchRange(roots);
  // Plots: a decade beyond the dynamics on each side shows the asymptotes; at least the thesis's
  // 0.1 to 1000 rad/s of Figures 6-3 and 8-1 to 8-3.
  range.lo_rad_s = std::min(range.lo_rad_s * 10.0, 0.1);
  range.hi_rad_s = std::max(range.hi_rad_s / 100.0, 1e3);
  if (!std::isnan(options.w_min_rad_s)) range.lo_rad_s = options.w_min_rad_s;
  if (!std::isnan(options.w_max_rad_s)) range.hi_rad_s = options.w_max_rad_s;
  if (!(range.hi_rad_s > range.lo_rad_s)) return {range.lo_rad_s, range.hi_rad_s};  // the caller refuses it
  if (options.points <= 0) return searchGrid(range, roots, 600);
  // Exactly `points` log-spaced frequencies, as MATLAB's bode(sys, logspace(...)): no resonance seeding.
  std::vector<double> w(options.points);
  const double a = std::log10(range.lo_rad_s), b = std::log10(range.hi_rad_s);
  for (int k = 0; k < options.points; ++k)
    w[k] = options.points == 1 ? range.lo_rad_s : std::pow(10.0, a + (b - a) * k / (options.points - 1));
  return w;
}

namespace {

struct Range {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
};

/// What the figures need to know about the tabulated data to place ranges and marks.
struct FrequencyExtents {
  Range cl_phase_deg, cla_phase_deg;
};

}  // namespace

FrequencyTable analysisFrequencyTable(const LinearVmcProblem& p, const FrequencyGridOptions& options) {
  const std::vector<double> w = plotGrid(p, options);
  std::vector<Complex> g, z, vm, vma, cl, cla;
  std::vector<Row> rows;
  for (double wi : w) {
    const Complex s(0.0, wi);
    const ChapterSevenResponses r = evaluateAll(p, s);
    g.push_back(r.G(0, 0)), z.push_back(r.Z(0, 0)), vm.push_back(r.VM(0, 0));
    vma.push_back(r.VM_actual(0, 0)), cl.push_back(r.CL(0, 0)), cla.push_back(r.CL_actual(0, 0));
    const Eigen::MatrixXcd y = portAdmittance(p, s), h = y + y.adjoint();
    const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(h, Eigen::EigenvaluesOnly).eigenvalues()(0);
    const double t = maxSingularValue(loopTransfer(p, s)), inv_e = 1.0 / maxSingularValue(multiplicativeError(p, s));
    rows.push_back({wi, db(std::abs(r.G(0, 0))), 0.0, db(std::abs(r.Z(0, 0))), 0.0,
                    db(maxSingularValue(r.VM)), db(minSingularValue(r.VM)), 0.0,
                    db(maxSingularValue(r.VM_actual)), db(minSingularValue(r.VM_actual)), 0.0,
                    db(maxSingularValue(r.CL)), db(minSingularValue(r.CL)), 0.0,
                    db(maxSingularValue(r.CL_actual)), db(minSingularValue(r.CL_actual)), 0.0,
                    t, inv_e, lambda, lambda / (2.0 * maxSingularValue(y)), db(t), db(inv_e)});
  }
  const std::vector<std::vector<double>> phases = {phaseDeg(w, g), phaseDeg(w, z), phaseDeg(w, vm),
                                                   phaseDeg(w, vma), phaseDeg(w, cl), phaseDeg(w, cla)};
  const int phase_columns[] = {2, 4, 7, 10, 13, 16};
  FrequencyTable t;
  for (size_t k = 0; k < rows.size(); ++k)
    for (int i = 0; i < 6; ++i) rows[k][phase_columns[i]] = phases[i][k];
  t.header = {"w_rad_s", "G_db", "G_deg", "Z_db", "Z_deg", "VM_smax_db", "VM_smin_db", "VM11_deg", "VMa_smax_db",
              "VMa_smin_db", "VMa11_deg", "CL_smax_db", "CL_smin_db", "CL11_deg", "CLa_smax_db", "CLa_smin_db",
              "CLa11_deg", "T_smax", "inv_E_smax", "herm_min_eig", "herm_min_eig_normalized", "T_smax_db", "inv_E_smax_db"};
  t.rows = std::move(rows);
  return t;
}

namespace {

FrequencyExtents writeFrequencyTable(const OutputDirectory& out, const LinearVmcProblem& p, const FrequencyGridOptions& options) {
  const FrequencyTable t = analysisFrequencyTable(p, options);
  FrequencyExtents e;
  for (const Row& row : t.rows) e.cl_phase_deg.add(row[13]), e.cla_phase_deg.add(row[16]);
  writeCsv(out, "frequency.csv", t.header, t.rows);
  return e;
}

/// 5/|Re p| of the slowest pole of CL or CL′: its envelope has decayed to e⁻⁵ (0.7 %) by then, so
/// the slowest mode of either system is seen to its end (an unstable one has grown e⁵-fold).
double impulseHorizon(const RealisabilityReport& r) {
  double slowest = HUGE_VAL;
  for (const auto* poles : {&r.cl_poles, &r.cl_actual_poles})
    for (const Complex& pole : *poles)
      if (std::abs(pole.real()) > 1e-9) slowest = std::min(slowest, std::abs(pole.real()));
  return std::isfinite(slowest) ? std::min(5.0 / slowest, 1e3) : 10.0;
}

/// Enough samples to draw the fastest oscillation over the horizon (40 per period), at least 1001.
int impulseSamples(const RealisabilityReport& r, double t_end_s) {
  double fastest = 0.0;
  for (const auto* poles : {&r.cl_poles, &r.cl_actual_poles})
    for (const Complex& pole : *poles) fastest = std::max(fastest, std::abs(pole.imag()));
  const double periods = t_end_s * fastest / (2.0 * kPi);
  return static_cast<int>(std::clamp(40.0 * periods, 1001.0, 20001.0));
}

void writeImpulseTable(const OutputDirectory& out, const LinearVmcProblem& p, const RealisabilityReport& r) {
  const double t_end = impulseHorizon(r);
  const int samples = impulseSamples(r, t_end);
  const TimeResponse cl = impulseResponse(desiredClosedLoopSystem(p), t_end, samples);
  const TimeResponse cla = impulseResponse(actualClosedLoopSystem(p), t_end, samples);
  std::vector<Row> rows;
  for (size_t k = 0; k < cl.t_s.size(); ++k) rows.push_back({cl.t_s[k], cl.y[k](0, 0), cla.y[k](0, 0)});
  const std::string unit = firstJointUnits(p).csv_suffix + "s";  // m_per_Ns or rad_per_Nms
  writeCsv(out, "impulse.csv", {"t_s", "CL11_" + unit, "CLa11_" + unit}, rows);
}

void writeRoots(const OutputDirectory& out, const std::string& name, const std::vector<Complex>& roots) {
  std::vector<Row> rows;
  for (const Complex& c : roots) rows.push_back({c.real(), c.imag()});
  writeCsv(out, name, {"re_rad_s", "im_rad_s"}, rows);
}

Series line(const std::string& csv, int x, int y, const std::string& title, const std::string& style = "lines lw 2") {
  return {csv, x, y, title, style, "", 0};
}

const std::string kDesired = "lc rgb '#0060ad'", kActual = "lc rgb '#dd181f'";

/// A phase axis padded beyond [−180°, 0°] and the data, with both passivity boundaries drawn over
/// the curves: the question "does the phase leave [−180°, 0°]?" must stay visible at the frame.
std::string phaseBoundaries(const Range& data) {
  const double lo = std::min(data.lo, -180.0), hi = std::max(data.hi, 0.0), pad = 0.08 * (hi - lo);
  std::ostringstream g;
  g << "set yrange [" << number(lo - pad) << ":" << number(hi + pad) << "]\nset ytics 45\n"
    << "set arrow from graph 0, first -180 to graph 1, first -180 nohead front lw 1.5 dt 2 lc rgb '#808080'\n"
    << "set arrow from graph 0, first 0 to graph 1, first 0 nohead front lw 1.5 dt 2 lc rgb '#808080'\n"
    << "set label '−180°' at graph 1, first -180 offset 0.5,0 left front tc rgb '#606060'\n"
    << "set label '0°' at graph 1, first 0 offset 0.5,0 left front tc rgb '#606060'\n";
  return g.str();
}

/// A vertical line at the worst frequency of the small-gain test between the two curves there,
/// labelled with the margin in linear and dB.
std::string smallGainMark(const LinearVmcProblem& p, const SmallGainResult& sg) {
  if (!std::isfinite(sg.margin) || !(sg.worst_w_rad_s > 0.0)) return "";
  const double w = sg.worst_w_rad_s, t = db(loopGain(p, w)), e = db(inverseErrorGain(p, w));
  if (!std::isfinite(t) || !std::isfinite(e)) return "";
  std::ostringstream g;
  g << "set arrow from " << number(w) << ", graph 0 to " << number(w) << ", graph 1 nohead back dt 3 lc rgb '#00a040'\n";
  g << "set arrow from " << number(w) << ", first " << number(t) << " to " << number(w) << ", first " << number(e)
    << " heads size screen 0.01,90 front lw 2 lc rgb '#00a040'\n"
    << "set label " << '"' << "margin " << number(sg.margin, 4) << " (" << number(db(sg.margin), 3) << " dB) at ω = "
    << number(w, 4) << " rad/s" << '"' << " at graph 0.03, graph 0.08 left front tc rgb '#00a040'\n";
  return g.str();
}

/// The pole-zero plane with the imaginary axis inside the frame: 8 % of the span either side of
/// the roots and of Re = 0.
std::string poleZeroRange(const RealisabilityReport& r) {
  Range re, im;
  re.add(0.0), im.add(0.0);
  for (const auto* v : {&r.cl_poles, &r.cl_actual_poles, &r.cl_zeros, &r.cl_actual_zeros})
    for (const Complex& c : *v) re.add(c.real()), im.add(c.imag());
  const double dx = std::max(re.hi - re.lo, 1e-6), dy = std::max(im.hi - im.lo, 1e-6);
  std::ostringstream g;
  g << "set xrange [" << number(re.lo - 0.08 * dx) << ":" << number(re.hi + 0.08 * dx) << "]\n"
    << "set yrange [" << number(im.lo - 0.08 * dy) << ":" << number(im.hi + 0.08 * dy) << "]\n"
    << "set arrow from 0, graph 0 to 0, graph 1 nohead back lw 1 dt 2 lc rgb '#606060'\nset xzeroaxis\n";
  return g.str();
}

struct AnalysisFigures {
  Figure actuator, vm, cl, small_gain, passivity, impulse, pole_zero;
};

AnalysisFigures analysisFigures(const LinearVmcProblem& p, const RealisabilityReport& r, const FrequencyExtents& e) {
  const bool siso = p.joints() == 1;
  const std::string f = "frequency.csv", w = "ω (rad/s)";
  const std::string mag = siso ? "magnitude (dB)" : "singular values (dB)";
  // dB relative to one unit of the joints' kind: VM is a stiffness, CL a compliance (joint_units.hpp)
  const JointUnits units = jointUnits(p.joint_kinds);
  const std::string vm_axis = (siso ? "magnitude (dB re 1 " : "singular values (dB re 1 ") + units.stiffness + ")";
  const std::string cl_axis = (siso ? "magnitude (dB re 1 " : "singular values (dB re 1 ") + units.compliance + ")";
  AnalysisFigures a;
  a.actuator = {"actuator_bode",
                {{"Actuator G(s) (desired to actual torque) and Z(s) (output impedance), eqs 6.2–6.3", w, "magnitude (dB)",
                  true, false, {line(f, 1, 2, "|G|", "lines lw 2 " + kDesired), line(f, 1, 4, "|Z| (dB re 1 " + firstJointUnits(p).stiffness + ")", "lines lw 2 " + kActual)}, ""},
                 {"", w, "phase (°)", true, false,
                  {line(f, 1, 3, "phase G", "lines lw 2 " + kDesired), line(f, 1, 5, "phase Z", "lines lw 2 " + kActual)}, "set ytics 45"}}};
  Panel vm_mag{"Virtual model VM against realised VM′ = G VM − Z (7.4)", w, vm_axis, true, false,
               {line(f, 1, 6, siso ? "|VM|" : "σ_max VM", "lines lw 2 " + kDesired),
                line(f, 1, 9, siso ? "|VM′|" : "σ_max VM′", "lines lw 2 dt 2 " + kActual)}, ""};
  Panel cl_mag{"Closed loop CL (7.5) against CL′ (7.6)", w, cl_axis, true, false,
               {line(f, 1, 12, siso ? "|CL|" : "σ_max CL", "lines lw 2 " + kDesired),
                line(f, 1, 15, siso ? "|CL′|" : "σ_max CL′", "lines lw 2 dt 2 " + kActual)}, ""};
  if (!siso) {
    vm_mag.series.push_back(line(f, 1, 7, "σ_min VM", "lines lw 1 " + kDesired));
    vm_mag.series.push_back(line(f, 1, 10, "σ_min VM′", "lines lw 1 dt 2 " + kActual));
    cl_mag.series.push_back(line(f, 1, 13, "σ_min CL", "lines lw 1 " + kDesired));
    cl_mag.series.push_back(line(f, 1, 16, "σ_min CL′", "lines lw 1 dt 2 " + kActual));
  }
  const std::string phase_label = siso ? "phase (°)" : "phase of entry (1,1) (°)";
  a.vm = {"virtual_model_bode",
          {vm_mag, {"", w, phase_label, true, false,
                    {line(f, 1, 8, "VM", "lines lw 2 " + kDesired), line(f, 1, 11, "VM′", "lines lw 2 dt 2 " + kActual)}, "set ytics 45"}}};
  Range cl_phases = e.cl_phase_deg;
  cl_phases.add(e.cla_phase_deg.lo), cl_phases.add(e.cla_phase_deg.hi);
  a.cl = {"closed_loop_bode",
          {cl_mag, {"", w, phase_label, true, false,
                    {line(f, 1, 14, "CL", "lines lw 2 " + kDesired), line(f, 1, 17, "CL′", "lines lw 2 dt 2 " + kActual)},
                    phaseBoundaries(cl_phases)}}};
  a.small_gain = {"small_gain",
                  {{"Small-gain test (7.3): stable if σ_max[T] < 1/σ_max[E] at every ω", w, "gain (dB)", true, false,
                    {line(f, 1, 22, "σ_max[T]", "lines lw 2 " + kDesired), line(f, 1, 23, "1/σ_max[E]", "lines lw 2 " + kActual)},
                    smallGainMark(p, r.small_gain)}}};
  Panel phase{"Passivity (corrected 7.8): CL′ passive iff −180° ≤ phase CL′ ≤ 0°", w, "phase CL′ (°)", true, false,
              {line(f, 1, 17, "phase CL′", "lines lw 2 " + kActual)}, phaseBoundaries(e.cla_phase_deg)};
  Panel herm{"Hermitian part of Y = jω CL′: λ_min / (2 σ_max Y) (≥ 0: passive)", w, "normalized λ_min", true, false,
             {line(f, 1, 21, "λ_min(Y + Yᴴ) / (2 σ_max Y)", "lines lw 2 " + kActual)},
             "set offsets 0, 0, graph 0.05, graph 0.05\n"
             "set arrow from graph 0, first 0 to graph 1, first 0 nohead front lw 1.5 dt 2 lc rgb '#808080'"};
  a.passivity = {"passivity_phase", siso ? std::vector<Panel>{phase, herm} : std::vector<Panel>{herm}};
  a.impulse = {"impulse",
               {{"Impulse responses of CL and CL′ (entry 1,1), over 5/|Re p| of the slowest pole", "t (s)",
                 "position per impulse (" + firstJointUnits(p).impulse_response + ")", false, false,
                 {line("impulse.csv", 1, 2, "CL", "lines lw 2 " + kDesired),
                  line("impulse.csv", 1, 3, "CL′", "lines lw 2 dt 2 " + kActual)}, ""}}};
  Panel pz{"Poles (×) and zeros (○) of CL (blue) and CL′ (red)", "Re (rad/s)", "Im (rad/s)", false, false, {},
           poleZeroRange(r), "below horizontal"};
  // CL's marks are drawn larger, so a pole of CL′ on top of one of CL leaves both visible.
  const std::pair<const std::vector<Complex>*, Series> roots[] = {
      {&r.cl_poles, line("poles_cl.csv", 1, 2, "poles CL", "points pt 2 ps 2.6 lw 2 " + kDesired)},
      {&r.cl_zeros, line("zeros_cl.csv", 1, 2, "zeros CL", "points pt 6 ps 2.6 lw 2 " + kDesired)},
      {&r.cl_actual_poles, line("poles_cl_actual.csv", 1, 2, "poles CL′", "points pt 2 ps 1.6 lw 2 " + kActual)},
      {&r.cl_actual_zeros, line("zeros_cl_actual.csv", 1, 2, "zeros CL′", "points pt 6 ps 1.6 lw 2 " + kActual)}};
  for (const auto& [values, series] : roots)
    if (!values->empty()) pz.series.push_back(series);
  a.pole_zero = {"pole_zero", {pz}};
  return a;
}

/// Figures 8-1 to 8-3 as the thesis prints them: one composite per ω_v of the Bode diagrams of VM
/// and CL, the small-gain test, the passivity phase, the impulse responses and the pole-zero plane.
Figure compositeFigure(const AnalysisFigures& a, const std::map<std::string, double>& parameters) {
  std::vector<Panel> panels = {a.vm.panels[0], a.vm.panels[1], a.cl.panels[0], a.cl.panels[1],
                               a.small_gain.panels[0], a.passivity.panels[0], a.impulse.panels[0], a.pole_zero.panels[0]};
  const std::string short_titles[] = {"VM and VM′: magnitude", "VM and VM′: phase", "CL and CL′: magnitude",
                                      "CL and CL′: phase", "small gain: σ_max[T] against 1/σ_max[E]",
                                      a.passivity.panels.size() > 1 ? "passivity: phase CL′" : "passivity: λ_min",
                                      "impulse responses", "poles (×) and zeros (○): CL blue, CL′ red"};
  for (size_t i = 0; i < panels.size(); ++i) panels[i].title = short_titles[i];
  panels[7].key = "off";  // the title says which marks and colours are which
  std::string caption = "Simple SISO example";
  const auto wv = parameters.find("wv");
  if (wv != parameters.end()) caption += " with ω_v = " + number(wv->second, 4) + " rad/s";
  Figure f{"composite", panels};
  f.columns = 2;
  f.title = caption + " (the layout of Figures 8-1 to 8-3)";
  f.height_px = 4 * 300 + 60;
  return f;
}

}  // namespace

void writeAnalysisPlots(const OutputDirectory& out, const LinearVmcProblem& p, const RealisabilityReport& r,
                        const std::map<std::string, double>& parameters, const FrequencyGridOptions& grid) {
  const FrequencyExtents extents = writeFrequencyTable(out, p, grid);
  writeImpulseTable(out, p, r);
  writeRoots(out, "poles_cl.csv", r.cl_poles);
  writeRoots(out, "poles_cl_actual.csv", r.cl_actual_poles);
  writeRoots(out, "zeros_cl.csv", r.cl_zeros);
  writeRoots(out, "zeros_cl_actual.csv", r.cl_actual_zeros);
  const AnalysisFigures a = analysisFigures(p, r, extents);
  std::vector<Figure> figures = {a.actuator, a.vm, a.cl, a.small_gain, a.passivity, a.impulse, a.pole_zero};
  if (p.joints() == 1) figures.push_back(compositeFigure(a, parameters));
  renderFigures(out, figures);
}

// ---- root locus (Figure 8-4) ----

namespace {

/// Where each branch crosses Re = 0 near a crossing parameter: (parameter, Im) by linear
/// interpolation between the two locus points either side of it.
std::vector<std::pair<double, double>> crossingPoints(const Locus& locus) {
  std::vector<std::pair<double, double>> points;
  for (const auto& branch : locus.branches)
    for (size_t i = 1; i < branch.size(); ++i) {
      const double a = branch[i - 1].pole.real(), b = branch[i].pole.real();
      if ((a < 0.0) == (b < 0.0) || a == b) continue;
      const double u = a / (a - b);
      points.push_back({branch[i - 1].parameter + u * (branch[i].parameter - branch[i - 1].parameter),
                        branch[i - 1].pole.imag() + u * (branch[i].pole.imag() - branch[i - 1].pole.imag())});
    }
  return points;
}

/// Arrow heads at a third and two thirds of each branch's length, pointing the way the parameter
/// moves; branches that hardly move get none.
std::string directionArrows(const Locus& locus, double plane_span) {
  std::ostringstream g;
  for (const auto& branch : locus.branches) {
    std::vector<double> s(1, 0.0);
    for (size_t i = 1; i < branch.size(); ++i) s.push_back(s.back() + std::abs(branch[i].pole - branch[i - 1].pole));
    if (branch.size() < 3 || s.back() < 0.02 * plane_span) continue;
    for (double at : {1.0 / 3.0, 2.0 / 3.0}) {
      const size_t i = std::min<size_t>(branch.size() - 1, std::lower_bound(s.begin(), s.end(), at * s.back()) - s.begin());
      const size_t j = i == 0 ? 1 : i;
      const Complex from = branch[j - 1].pole, to = branch[j].pole;
      if (std::abs(to - from) == 0.0) continue;
      g << "set arrow from " << number(from.real()) << "," << number(from.imag()) << " to " << number(to.real()) << ","
        << number(to.imag()) << " head filled size screen 0.012,25 fixed front lw 1.5 lc rgb '#303030'\n";
    }
  }
  return g.str();
}

}  // namespace

void writeLocusPlots(const OutputDirectory& out, const Locus& locus, const std::string& param) {
  std::vector<Row> rows;
  Range re, im;
  for (size_t b = 0; b < locus.branches.size(); ++b)
    for (const LocusPoint& pt : locus.branches[b]) {
      rows.push_back({static_cast<double>(b), pt.parameter, pt.pole.real(), pt.pole.imag()});
      re.add(pt.pole.real()), im.add(pt.pole.imag());
    }
  writeCsv(out, "locus.csv", {"branch", param, "re_rad_s", "im_rad_s"}, rows);
  std::vector<Row> crossings;
  for (double c : locus.rhp_crossings) crossings.push_back({c});
  writeCsv(out, "rhp_crossings.csv", {param}, crossings);
  std::vector<Row> starts, ends, marks;
  for (const auto& branch : locus.branches) {
    if (branch.empty()) continue;
    starts.push_back({branch.front().pole.real(), branch.front().pole.imag(), branch.front().parameter});
    ends.push_back({branch.back().pole.real(), branch.back().pole.imag(), branch.back().parameter});
  }
  for (const auto& [at, imag] : crossingPoints(locus)) marks.push_back({0.0, imag, at});
  writeCsv(out, "locus_starts.csv", {"re_rad_s", "im_rad_s", param}, starts);
  writeCsv(out, "locus_ends.csv", {"re_rad_s", "im_rad_s", param}, ends);
  writeCsv(out, "locus_crossings.csv", {"re_rad_s", "im_rad_s", param}, marks);

  const QuantityLabel q = quantityLabel(param);
  const std::string p_label = axisLabel(q), unit = q.unit.empty() ? "" : " " + q.unit;
  const double from = locus.parameters.empty() ? 0.0 : locus.parameters.front();
  const double to = locus.parameters.empty() ? 0.0 : locus.parameters.back();
  // The same rule as the stepping (analysis/loci/parameter_locus.hpp): log when positive over a decade.
  const bool log_param = from > 0.0 && to > 0.0 && std::max(from, to) / std::min(from, to) > 10.0;
  std::ostringstream plane_extra, real_extra;
  plane_extra << "set cblabel " << '"' << p_label << '"' << "\n" << (log_param ? "set logscale cb\n" : "")
              << "set xzeroaxis\nset arrow from 0, graph 0 to 0, graph 1 nohead back lw 1 dt 2 lc rgb '#606060'\n"
              << "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
              << directionArrows(locus, std::max(re.hi - re.lo, im.hi - im.lo));
  for (const auto& [at, imag] : crossingPoints(locus)) {
    if (imag < 0.0) continue;
    // Labelled with the bisected crossing (to 1e-12), not the interpolated one between locus points.
    double exact = at;
    for (double c : locus.rhp_crossings)
      if (std::abs(c - at) < std::abs(exact - at) || exact == at) exact = c;
    plane_extra << "set label " << '"' << "  crosses at " << q.symbol << " = " << number(exact, 6) << unit << '"' << " at 0,"
                << number(imag) << " left offset 1,-0.8 front tc rgb '#dd181f'\n";
  }
  real_extra << "set xzeroaxis lw 1.5\n";
  for (double c : locus.rhp_crossings)
    real_extra << "set arrow from " << number(c) << ", graph 0 to " << number(c) << ", graph 1 nohead front dt 2 lc rgb '#dd181f'\n"
               << "set label " << '"' << q.symbol << " = " << number(c, 6) << unit << '"' << " at " << number(c)
               << ", graph 0.92 offset 0.5,0 left front tc rgb '#dd181f'\n";
  Panel plane{"Locus of the poles of CL′ as " + q.symbol + " goes from " + number(from, 4) + " to " + number(to, 4) + unit +
                  " (colour: " + q.symbol + ")",
              "Re (rad/s)", "Im (rad/s)", false, false,
              {{"locus.csv", 3, 4, "poles", "points pt 7 ps 0.4 palette", "", 2},
               {"locus_starts.csv", 1, 2, "start (" + q.symbol + " = " + number(from, 4) + unit + ")", "points pt 2 ps 2.2 lw 2 lc rgb 'black'", "", 0},
               {"locus_ends.csv", 1, 2, "end (" + q.symbol + " = " + number(to, 4) + unit + ")", "points pt 4 ps 2 lw 2 lc rgb 'black'", "", 0}},
              plane_extra.str(), "below horizontal"};  // the colour bar takes the right margin
  if (!marks.empty())
    plane.series.push_back({"locus_crossings.csv", 1, 2, "crossing into the right half plane", "points pt 12 ps 2.6 lw 2 lc rgb '#dd181f'", "", 0});
  Panel real{"Real parts of the poles against " + q.symbol, p_label, "Re (rad/s)", log_param, false,
             {{"locus.csv", 2, 3, "Re(pole)", "points pt 7 ps 0.3 lc rgb '#0060ad'", "", 0}}, real_extra.str()};
  Figure f{"root_locus", {plane, real}};
  renderFigures(out, {f});
}

}  // namespace vmc
