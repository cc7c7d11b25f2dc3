#include "reports/analysis_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "models/actuators/actuator_bandwidth.hpp"
#include "reports/json_numbers.hpp"

namespace vmc {

using nlohmann::json;

namespace {
json bandsJson(const std::vector<std::pair<double, double>>& bands) {
  json out = json::array();
  for (const auto& [lo, hi] : bands) out.push_back({jsonNumber(lo), jsonNumber(hi)});  // null: +infinity
  return out;
}

std::string formatComplex(const Complex& c) {
  std::ostringstream s;
  s << std::setprecision(6) << c.real() << (c.imag() < 0 ? " - " : " + ") << std::abs(c.imag()) << "j";
  return s.str();
}

std::string passFail(bool pass) { return pass ? "PASS" : "FAIL"; }
}  // namespace

bool requirementsMet(const RealisabilityReport& r, const AnalysisContext& c) {
  for (const std::string& name : c.required)
    if (!requirementHolds(r, name)) return false;
  return true;
}

namespace {

std::vector<JointKind> kindsOf(const AnalysisContext& c) {
  return c.problem ? c.problem->joint_kinds : std::vector<JointKind>{};
}

/// Per joint: type, kind and the SEA-equivalent quantities (models/actuators/actuator_bandwidth.hpp).
json actuatorsJson(const AnalysisContext& c) {
  json out = json::array();
  if (!c.problem) return out;
  for (size_t j = 0; j < c.problem->actuators.size(); ++j) {
    const ActuatorModel& a = c.problem->actuators[j];
    const SeaEquivalent e = seaEquivalent(a);
    const JointKind kind = j < c.problem->joint_kinds.size() ? c.problem->joint_kinds[j] : JointKind::linear;
    json own = json::object();
    if (j < c.joint_parameters.size())
      for (const auto& [k, v] : c.joint_parameters[j]) own[k] = jsonNumber(v);
    out.push_back({{"joint", j + 1},
                   {"parameters", own},
                   {"type", a.name},
                   {"joint_kind", jointKindName(kind)},
                   {"force_bandwidth_rad_s", jsonNumber(e.force_bandwidth_rad_s)},
                   {"force_bandwidth_hz", jsonNumber(e.force_bandwidth_hz)},
                   {"equivalent_wn_rad_s", e.second_order ? jsonNumber(e.wn_rad_s) : json(nullptr)},
                   {"equivalent_zn", e.second_order ? jsonNumber(e.zn) : json(nullptr)},
                   {"equivalent_ks", jsonNumber(e.ks_n_per_m)},
                   {"ks_unit", jointUnits(kind).stiffness}});
  }
  return out;
}

}  // namespace

json analysisJson(const RealisabilityReport& r, const AnalysisContext& c) {
  json params = json::object();
  for (const auto& [k, v] : c.parameters) params[k] = jsonNumber(v);
  params["actuator"] = c.actuator;
  json checks = json::object();
  for (const std::string& name : requirementNames()) checks[name] = requirementHolds(r, name);
  const JointUnits u = jointUnits(kindsOf(c));
  return {
      {"verdict", verdictName(verdictOf(r))},
      {"checks", checks},
      {"required", c.required},
      {"requirements_met", requirementsMet(r, c)},
      {"parameters", params},
      {"actuators", actuatorsJson(c)},
      {"small_gain",
       {{"pass", r.small_gain.pass},
        {"margin", jsonNumber(r.small_gain.margin)},
        {"worst_w", jsonNumber(r.small_gain.worst_w_rad_s)},
        {"t_stable", r.small_gain.t_stable},
        {"applicable", r.small_gain.applicable},
        {"sufficient_only", true},
        {"method", r.small_gain.method}}},
      {"passivity",
       {{"pass", r.passivity.pass},
        {"min_eig", r.passivity.min_eig},
        {"min_eig_w", jsonNumber(r.passivity.min_eig_w_rad_s)},
        {"bounded_min_eig", r.passivity.bounded_min_eig},
        {"bounded_min_eig_w", jsonNumber(r.passivity.bounded_min_eig_w_rad_s)},
        {"bounded_range", {jsonNumber(r.passivity.bounded_lo_rad_s), jsonNumber(r.passivity.bounded_hi_rad_s)}},
        {"infimum_at_infinity", r.passivity.infimum_at_infinity},
        {"fail_bands", bandsJson(r.passivity.fail_bands)},
        {"stable", r.passivity.stable},
        {"index", r.passivity_index},
        {"margin", r.passivity_margin},
        {"w_env", jsonNumber(r.passivity.w_env_rad_s)}}},
      {"spreads",
       {{"wb", r.spreads.wb_rad_s},
        {"d_vm", jsonNumber(r.spreads.d_vm)},
        {"d_vm_w", r.spreads.d_vm_w_rad_s},
        {"d_cl", jsonNumber(r.spreads.d_cl)},
        {"d_cl_w", r.spreads.d_cl_w_rad_s}}},
      {"poles", {{"cl", jsonComplexList(r.cl_poles)}, {"cl_actual", jsonComplexList(r.cl_actual_poles)}}},
      {"zeros", {{"cl", jsonComplexList(r.cl_zeros)}, {"cl_actual", jsonComplexList(r.cl_actual_zeros)}}},
      {"units", "frequencies in rad/s; d_vm in " + u.stiffness + " (VM units), d_cl in " + u.compliance + " (CL units)"},
      {"joint_units", {{"stiffness", u.stiffness}, {"compliance", u.compliance}, {"position", u.position}, {"effort", u.effort},
                       {"inertia", u.inertia}}},
  };
}

namespace {

std::string verdictReason(const RealisabilityReport& r) {
  switch (verdictOf(r)) {
    case Verdict::unstable: return "CL' has a pole with Re >= 0";
    case Verdict::not_passive: return "CL' is stable, but the port is not passive (7.7)";
    case Verdict::stable_not_certified:
      return "every pole of CL' is stable, but the small-gain test (7.3), which is only sufficient, fails";
    case Verdict::realisable: return "stable, small-gain certified and passive";
  }
  return "";
}

void printPassivity(std::ostream& out, const RealisabilityReport& r) {
  const PassivityResult& p = r.passivity;
  out << "  passivity (7.7)    " << passFail(p.pass);
  if (!p.pass) {
    out << "  min eig of jwCL' + (jwCL')^H = " << p.min_eig << " at w = " << p.min_eig_w_rad_s << " rad/s";
  } else {
    out << "  smallest eig of jwCL' + (jwCL')^H over " << p.bounded_lo_rad_s << " <= w <= " << p.bounded_hi_rad_s
        << " rad/s = " << p.bounded_min_eig << " at w = " << p.bounded_min_eig_w_rad_s << " rad/s"
        << (p.bounded_min_eig_w_rad_s >= p.bounded_hi_rad_s * (1 - 1e-9) ? " (its upper end)"
            : p.bounded_min_eig_w_rad_s <= p.bounded_lo_rad_s * (1 + 1e-9) ? " (its lower end)" : "");
    if (p.infimum_at_infinity) out << "; its infimum (0) is approached as w -> inf";
  }
  out << (p.stable ? "" : "  (CL' unstable)");
  if (std::isfinite(p.w_env_rad_s)) out << ", checked for w <= " << p.w_env_rad_s << " rad/s";
  out << "\n";
  for (const auto& [lo, hi] : p.fail_bands) out << "                     not passive for " << lo << " <= w <= " << hi << " rad/s\n";
}

void printActuators(std::ostream& out, const AnalysisContext& c) {
  if (!c.problem) return;
  const size_t n = c.problem->actuators.size();
  for (size_t j = 0; j < n; ++j) {
    const ActuatorModel& a = c.problem->actuators[j];
    if (a.name == "ideal") continue;
    if (j > 0 && a.G.num() == c.problem->actuators[0].G.num() && a.G.den() == c.problem->actuators[0].G.den() &&
        a.Z.num() == c.problem->actuators[0].Z.num() && a.name == c.problem->actuators[0].name)
      continue;  // the same actuator as joint 1: said once
    const SeaEquivalent e = seaEquivalent(a);
    const JointKind kind = j < c.problem->joint_kinds.size() ? c.problem->joint_kinds[j] : JointKind::linear;
    out << "  actuator " << (n > 1 ? "joint " + std::to_string(j + 1) + " " : std::string()) << "(" << a.name << ", "
        << jointKindName(kind) << "): force bandwidth (-3 dB of G) " << e.force_bandwidth_rad_s << " rad/s ("
        << e.force_bandwidth_hz << " Hz)";
    if (e.second_order) out << "; equivalent wn = " << e.wn_rad_s << " rad/s, zn = " << e.zn;
    if (std::isfinite(e.ks_n_per_m) && e.ks_n_per_m != 0.0) out << ", ks = " << e.ks_n_per_m << " " << jointUnits(kind).stiffness;
    out << "\n";
  }
}

}  // namespace

void printAnalysisTable(std::ostream& out, const RealisabilityReport& r, const AnalysisContext& c) {
  out << std::setprecision(6);
  out << "Virtual model realisability (thesis ch. 7), actuator: " << c.actuator << "\n  parameters:";
  for (const auto& [k, v] : c.parameters)
    if (!std::isnan(v)) out << " " << k << "=" << v;
  out << "\n\n  verdict: " << verdictName(verdictOf(r)) << " (" << verdictReason(r) << ")\n";
  if (!c.required.empty()) {
    out << "  required:";
    for (const std::string& name : c.required) out << " " << name << " " << (requirementHolds(r, name) ? "ok" : "FAILED");
    out << "\n";
  }
  out << "\n";
  printActuators(out, c);
  const JointUnits u = jointUnits(kindsOf(c));
  out << "  small-gain (7.3)   " << (r.small_gain.pass ? "PASS" : "not certified") << "  margin min 1/(smax[T] smax[E]) = "
      << r.small_gain.margin << " at w = " << r.small_gain.worst_w_rad_s << " rad/s"
      << (r.small_gain.t_stable ? "" : "  (T not stable: the certificate does not apply)")
      << (r.small_gain.pass || !r.small_gain.t_stable ? "" : "  (sufficient only: this alone does not mean unstable)") << "\n";
  printPassivity(out, r);
  out << "  spreads (7.2)      w <= wb = " << r.spreads.wb_rad_s << " rad/s:  d_vm = " << r.spreads.d_vm << " " << u.stiffness
      << " (at " << r.spreads.d_vm_w_rad_s << " rad/s),  d_cl = " << r.spreads.d_cl << " " << u.compliance << " (at "
      << r.spreads.d_cl_w_rad_s << " rad/s)\n\n";
  const auto list = [&out](const char* title, const std::vector<Complex>& values) {
    out << "  " << title << "\n";
    for (const Complex& v : values) out << "      " << formatComplex(v) << "\n";
    if (values.empty()) out << "      (none)\n";
  };
  list("poles of CL  (desired):", r.cl_poles);
  list("poles of CL' (actual):", r.cl_actual_poles);
  list("zeros of CL' (actual):", r.cl_actual_zeros);
}

json locusJson(const Locus& locus, const std::string& param, double from, double to) {
  json branches = json::array();
  for (const auto& branch : locus.branches) {
    json b = json::array();
    for (const LocusPoint& pt : branch) b.push_back({pt.parameter, pt.pole.real(), pt.pole.imag()});
    branches.push_back(b);
  }
  return {{"param", param},   {"from", from},
          {"to", to},         {"rhp_crossings", locus.rhp_crossings},
          {"break_points", locus.break_points},
          {"points", locus.parameters.size()},
          {"branches", branches}};
}

void printLocusTable(std::ostream& out, const Locus& locus, const std::string& param, double from, double to) {
  out << std::setprecision(10);
  out << "Locus of the poles of CL' as " << param << " goes from " << from << " to " << to << ": "
      << locus.branches.size() << " branches, " << locus.parameters.size() << " adaptive steps\n";
  if (locus.rhp_crossings.empty()) out << "  no pole crosses the imaginary axis in this range\n";
  for (double c : locus.rhp_crossings) out << "  a pole crosses the imaginary axis at " << param << " = " << c << "\n";
  for (double b : locus.break_points) out << "  real poles meet (break point) at " << param << " = " << b << "\n";
  out << std::setprecision(6) << "\n  " << std::setw(12) << param << "   poles\n";
  const size_t n = locus.parameters.size();
  const size_t stride = std::max<size_t>(1, n / 12);
  for (size_t k = 0; k < n; k += stride) {
    out << "  " << std::setw(12) << locus.parameters[k] << "  ";
    for (const auto& branch : locus.branches) out << " " << formatComplex(branch[k].pole) << ";";
    out << "\n";
  }
}

}  // namespace vmc
