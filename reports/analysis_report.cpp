#include "reports/analysis_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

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

json analysisJson(const RealisabilityReport& r, const std::map<std::string, double>& parameters,
                  const std::string& actuator) {
  json params = json::object();
  for (const auto& [k, v] : parameters) params[k] = jsonNumber(v);
  params["actuator"] = actuator;
  return {
      {"parameters", params},
      {"small_gain",
       {{"pass", r.small_gain.pass},
        {"margin", jsonNumber(r.small_gain.margin)},
        {"worst_w", jsonNumber(r.small_gain.worst_w_rad_s)},
        {"t_stable", r.small_gain.t_stable},
        {"applicable", r.small_gain.applicable},
        {"method", r.small_gain.method}}},
      {"passivity",
       {{"pass", r.passivity.pass},
        {"min_eig", r.passivity.min_eig},
        {"min_eig_w", jsonNumber(r.passivity.min_eig_w_rad_s)},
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
      {"units", "frequencies in rad/s; d_vm in N/m (VM units), d_cl in m/N (CL units)"},
  };
}

void printAnalysisTable(std::ostream& out, const RealisabilityReport& r,
                        const std::map<std::string, double>& parameters, const std::string& actuator) {
  out << std::setprecision(6);
  out << "Virtual model realisability (thesis ch. 7), actuator: " << actuator << "\n  parameters:";
  for (const auto& [k, v] : parameters)
    if (!std::isnan(v)) out << " " << k << "=" << v;
  out << "\n\n";
  out << "  small-gain (7.3)   " << passFail(r.small_gain.pass) << "  margin min 1/(smax[T] smax[E]) = "
      << r.small_gain.margin << " at w = " << r.small_gain.worst_w_rad_s << " rad/s"
      << (r.small_gain.t_stable ? "" : "  (T not stable: the certificate does not apply)") << "\n";
  out << "  passivity (7.7)    " << passFail(r.passivity.pass) << "  min eig of jwCL' + (jwCL')^H = " << r.passivity.min_eig
      << " at w = " << r.passivity.min_eig_w_rad_s << " rad/s" << (r.passivity.stable ? "" : "  (CL' unstable)");
  if (std::isfinite(r.passivity.w_env_rad_s)) out << ", checked for w <= " << r.passivity.w_env_rad_s << " rad/s";
  out << "\n";
  for (const auto& [lo, hi] : r.passivity.fail_bands)
    out << "                     not passive for " << lo << " <= w <= " << hi << " rad/s\n";
  out << "  spreads (7.2)      w <= wb = " << r.spreads.wb_rad_s << " rad/s:  d_vm = " << r.spreads.d_vm
      << " N/m (at " << r.spreads.d_vm_w_rad_s << " rad/s),  d_cl = " << r.spreads.d_cl << " m/N (at "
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
