#include "reports/html_report.hpp"

#include "io/checked_write.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "models/parameter_error.hpp"
#include "plots/quantity_labels.hpp"
#include "reports/run_metadata.hpp"

namespace vmc {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json readJson(const fs::path& p, const std::string& folder) {
  try {
    return json::parse(slurp(p));
  } catch (const json::exception& e) {
    throw ParameterError("DIR '" + folder + "'", p.filename().string() + " is not valid JSON: " + e.what());
  }
}

std::string num(const json& v, int precision = 6) {
  if (v.is_null()) return "∞";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (!v.is_number()) return v.is_string() ? v.get<std::string>() : v.dump();
  std::ostringstream s;
  s << std::setprecision(precision) << v.get<double>();
  return s.str();
}

std::string num(double v, int precision = 6) {
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

std::string verdict(bool pass) { return pass ? "<span class='pass'>PASS</span>" : "<span class='fail'>FAIL</span>"; }

/// A gnuplot SVG, inline: the XML prolog dropped, every id (and every reference to one) prefixed
/// with `prefix`, so that figures sharing gnuplot's ids (gpPt0, gnuplot_canvas) stay separate.
std::string inlineSvg(const fs::path& file, const std::string& prefix) {
  std::string svg = slurp(file);
  const size_t start = svg.find("<svg");
  if (start == std::string::npos) return "";
  svg = svg.substr(start);
  svg = std::regex_replace(svg, std::regex(R"(\bid=(['"]))"), "id=$1" + prefix);
  svg = std::regex_replace(svg, std::regex(R"(href=(['"])#)"), "href=$1#" + prefix);
  svg = std::regex_replace(svg, std::regex(R"(url\(#)"), "url(#" + prefix);
  return svg;
}

class Page {
 public:
  void figure(const fs::path& folder, const std::string& stem, const std::string& caption) {
    const fs::path file = folder / (stem + ".svg");
    if (!fs::exists(file)) return;
    const std::string prefix = "f" + std::to_string(++figures_) + "_";
    body_ << "<figure class='vmc-figure' data-figure='" << escape(stem) << "'>" << inlineSvg(file, prefix)
          << "<figcaption>" << escape(caption) << " <span class='file'>(" << escape(stem) << ".svg)</span></figcaption></figure>\n";
  }
  std::ostringstream& body() { return body_; }
  int figures() const { return figures_; }

 private:
  std::ostringstream body_;
  int figures_ = 0;
};

void runHeader(Page& page, const json& j) {
  auto& b = page.body();
  if (j.contains("run") && j["run"].is_object()) {
    b << "<p class='command'>Reproduce with <code>" << escape(j["run"].value("command", "")) << "</code> (vmc "
      << escape(j["run"].value("vmc_version", "?")) << ")</p>\n";
  } else {
    b << "<p class='command'>The command line was not recorded (written by a vmc without run records).</p>\n";
  }
}

void parameterTable(Page& page, const json& params) {
  auto& b = page.body();
  b << "<table><tr><th>parameter</th><th>symbol</th><th>value</th><th>unit</th><th>meaning</th></tr>\n";
  for (const auto& [key, value] : params.items()) {
    const QuantityLabel q = quantityLabel(key);
    b << "<tr><td><code>" << escape(key) << "</code></td><td>" << escape(q.symbol) << "</td><td>" << escape(num(value))
      << "</td><td>" << escape(q.unit) << "</td><td>" << escape(q.meaning) << "</td></tr>\n";
  }
  b << "</table>\n";
}

std::string complexList(const json& list) {
  std::string s;
  for (const auto& c : list) {
    if (!s.empty()) s += ", ";
    const double re = c[0].is_number() ? c[0].get<double>() : NAN, im = c[1].is_number() ? c[1].get<double>() : NAN;
    s += num(re, 5) + (im < 0 ? " − " : " + ") + num(std::abs(im), 5) + "j";
  }
  return s.empty() ? "(none)" : s;
}

void analyzeSection(Page& page, const fs::path& folder, const json& j) {
  auto& b = page.body();
  const json& sg = j["small_gain"];
  const json& pa = j["passivity"];
  const json& sp = j["spreads"];
  const bool stable = !j["poles"]["cl_actual"].empty() &&
                      std::all_of(j["poles"]["cl_actual"].begin(), j["poles"]["cl_actual"].end(),
                                  [](const json& p) { return p[0].is_number() && p[0].get<double>() < 0.0; });
  b << "<p class='verdict'>" << (j.contains("verdict") ? "Verdict: <b>" + escape(j["verdict"].get<std::string>()) + "</b>. " : "")
    << (sg.value("pass", false) ? "Stable by the small-gain certificate" : "Not certified by small gain (a sufficient test only)")
    << (stable ? " (CL′ stable)" : " (CL′ unstable)") << "; "
    << (pa.value("pass", false) ? "passive: stable against any passive environment" : "not passive: an environment can destabilise it")
    << ".</p>\n";
  b << "<table><tr><th>test</th><th>verdict</th><th>numbers</th></tr>\n";
  b << "<tr><td>small gain (7.3)</td><td>" << (sg.value("pass", false) ? verdict(true) : "<span class='fail'>not certified</span>")
    << "</td><td>margin min 1/(σ_max[T] σ_max[E]) = "
    << num(sg["margin"]) << " at ω = " << num(sg["worst_w"]) << " rad/s</td></tr>\n";
  std::string bands;
  for (const auto& band : pa["fail_bands"])
    bands += (bands.empty() ? "" : ", ") + std::string("[") + num(band[0], 5) + ", " + num(band[1], 5) + "] rad/s";
  // min_eig where the test fails; where it holds, the smallest value over the bounded range (issue 13)
  const bool bounded = pa.value("pass", false) && pa.contains("bounded_min_eig");  // else min_eig, as the text
  b << "<tr><td>passivity (7.7)</td><td>" << verdict(pa.value("pass", false)) << "</td><td>"
    << (bounded ? "smallest λ_min of jωCL′ + (jωCL′)ᴴ over " + num(pa["bounded_range"][0]) + " ≤ ω ≤ " + num(pa["bounded_range"][1]) +
                      " rad/s = " + num(pa["bounded_min_eig"]) + " at ω = " + num(pa["bounded_min_eig_w"]) + " rad/s" +
                      (pa.value("infimum_at_infinity", false) ? "; its infimum 0 is approached as ω → ∞" : "")
                : "λ_min of jωCL′ + (jωCL′)ᴴ = " + num(pa["min_eig"]) + " at ω = " + num(pa["min_eig_w"]) + " rad/s")
    << (bands.empty() ? "" : "; not passive for ω in " + bands) << "</td></tr>\n";
  // rotary joints report N m/rad and rad/(N m) (joint_kind); folders written before it have N/m, m/N
  const std::string stiffness = j.contains("joint_units") ? j["joint_units"].value("stiffness", "N/m") : "N/m";
  const std::string compliance = j.contains("joint_units") ? j["joint_units"].value("compliance", "m/N") : "m/N";
  b << "<tr><td>spreads (7.2), ω ≤ " << num(sp["wb"]) << " rad/s</td><td></td><td>δ_VM = " << num(sp["d_vm"]) << " "
    << escape(stiffness) << " at " << num(sp["d_vm_w"]) << " rad/s; δ_CL = " << num(sp["d_cl"]) << " " << escape(compliance)
    << " at " << num(sp["d_cl_w"]) << " rad/s</td></tr>\n";
  b << "<tr><td>poles of CL</td><td></td><td>" << escape(complexList(j["poles"]["cl"])) << " rad/s</td></tr>\n";
  b << "<tr><td>poles of CL′</td><td></td><td>" << escape(complexList(j["poles"]["cl_actual"])) << " rad/s</td></tr>\n";
  b << "<tr><td>zeros of CL′</td><td></td><td>" << escape(complexList(j["zeros"]["cl_actual"])) << " rad/s</td></tr>\n";
  b << "</table>\n<h3>Parameters</h3>\n";
  parameterTable(page, j["parameters"]);
  b << "<h3>Figures</h3>\n";
  page.figure(folder, "composite", "Figures 8-1 to 8-3 layout: Bode diagrams of VM and CL, small gain, passivity, impulse, poles and zeros");
  page.figure(folder, "actuator_bode", "Actuator G(s) and Z(s) (Figure 6-3)");
  page.figure(folder, "virtual_model_bode", "VM against VM′");
  page.figure(folder, "closed_loop_bode", "CL against CL′");
  page.figure(folder, "small_gain", "Small-gain test (7.3)");
  page.figure(folder, "passivity_phase", "Passivity (7.7, 7.8)");
  page.figure(folder, "impulse", "Impulse responses");
  page.figure(folder, "pole_zero", "Poles and zeros");
}

void locusSection(Page& page, const fs::path& folder, const json& j) {
  auto& b = page.body();
  const std::string param = j.value("param", "");
  const QuantityLabel q = quantityLabel(param);
  const std::string unit = q.unit.empty() ? "" : " " + q.unit;
  b << "<p class='verdict'>Poles of CL′ as " << escape(q.symbol) << " goes from " << num(j["from"]) << " to " << num(j["to"])
    << escape(unit) << " (" << num(j["points"]) << " adaptive steps, " << j["branches"].size() << " branches).</p>\n<ul>\n";
  if (j["rhp_crossings"].empty()) b << "<li>No pole crosses the imaginary axis in this range.</li>\n";
  for (const auto& c : j["rhp_crossings"])
    b << "<li>A pole crosses the imaginary axis at " << escape(q.symbol) << " = " << num(c, 10) << escape(unit) << ".</li>\n";
  for (const auto& c : j["break_points"])
    b << "<li>Real poles meet (break point) at " << escape(q.symbol) << " = " << num(c, 8) << escape(unit) << ".</li>\n";
  b << "</ul>\n";
  page.figure(folder, "root_locus", "Root locus (Figure 8-4)");
}

void simulationSection(Page& page, const fs::path& folder, const json& j) {
  auto& b = page.body();
  b << "<p class='verdict'>" << escape(j.value("scenario", "")) << ": " << verdict(j.value("pass", false)) << " (engine "
    << escape(j.value("engine", "")) << ", " << escape(j.value("actuator", "")) << " actuators, " << escape(j.value("control", ""))
    << " control; " << num(j["sim_s"]) << " s simulated in " << num(j["wall_s"], 3) << " s wall)"
    << (j.value("complete", true) ? "" : " — INCOMPLETE: " + escape(j.value("failure", ""))) << "</p>\n";
  b << "<table><tr><th>criterion</th><th>value</th><th>limit</th><th>verdict</th></tr>\n";
  for (const auto& c : j["criteria"])
    b << "<tr><td>" << escape(c.value("name", "")) << "</td><td>" << num(c["value"], 5) << "</td><td>" << escape(c.value("limit", ""))
      << "</td><td>" << verdict(c.value("pass", false)) << "</td></tr>\n";
  b << "</table>\n<h3>Metrics</h3>\n<table><tr><th>metric</th><th>value</th><th>unit</th></tr>\n";
  for (const auto& [name, value] : j["metrics"].items())
    b << "<tr><td><code>" << escape(name) << "</code></td><td>" << num(value, 5) << "</td><td>" << escape(quantityLabel(name).unit)
      << "</td></tr>\n";
  b << "</table>\n";
  if (j.contains("parameters")) {
    b << "<h3>Scenario parameters</h3>\n<table><tr><th>parameter</th><th>value</th><th>unit</th><th>meaning</th></tr>\n";
    for (const auto& [name, p] : j["parameters"].items())
      b << "<tr><td><code>" << escape(name) << "</code></td><td>" << num(p["value"]) << "</td><td>" << escape(p.value("unit", ""))
        << "</td><td>" << escape(p.value("doc", "")) << "</td></tr>\n";
    b << "</table>\n";
  }
  if (j.contains("energy_audit")) {
    const json& e = j["energy_audit"];
    b << "<h3>Energy audit (chapter 5)</h3>\n<p>V(0) = " << num(e["V0_j"], 5) << " J; the virtual dampers dissipated "
      << num(e["dissipated_j"], 5) << " J; the largest |V(t) − V(0) + ∫dissipation| is " << num(e["residual_max_j"], 4)
      << " J: the energy that entered or left other than through the virtual dampers (actuators, ground, the sampled hold).</p>\n";
  }
  if (j.contains("comparison")) {
    b << "<h3>Second opinion: both engines</h3>\n<table><tr><th>metric</th><th>cvode</th><th>mujoco</th></tr>\n";
    for (const auto& [name, v] : j["comparison"].items())
      b << "<tr><td><code>" << escape(name) << "</code></td><td>" << num(v.value("cvode", json())) << "</td><td>"
        << num(v.value("mujoco", json())) << "</td></tr>\n";
    b << "</table>\n";
  }
  b << "<h3>Figures</h3>\n";
  std::vector<std::string> main, overview;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() != ".svg") continue;
    const std::string stem = e.path().stem().string();
    if (stem == "energy" || stem == "engines" || stem.find("stick") != std::string::npos) continue;
    (stem.size() > 9 && stem.compare(stem.size() - 9, 9, "_overview") == 0 ? overview : main).push_back(stem);
  }
  std::sort(main.begin(), main.end());
  std::sort(overview.begin(), overview.end());
  for (const std::string& s : main) page.figure(folder, s, "Time histories (Figure 9-2/9-6 layout)");
  for (const std::string& s : overview) page.figure(folder, s, "The whole run, decimated");
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() == ".svg" && stem.find("stick") != std::string::npos)
      page.figure(folder, stem, "Stick figure (Figure 9-5 layout)");
  }
  page.figure(folder, "energy", "Energy audit (chapter 5)");
  page.figure(folder, "engines", "CVODE and MuJoCo's own stepping, overlaid");
}

void tuneSection(Page& page, const fs::path& folder, const json& j) {
  auto& b = page.body();
  const json& best = j["best"];
  b << "<p class='verdict'>" << escape(j.value("objective", "")) << " with " << escape(j.value("algorithm", "")) << ": best "
    << (best.value("feasible", false) ? "feasible" : "infeasible") << " objective " << num(best["objective"], 10) << " after "
    << num(j["evaluations"]) << " evaluations (" << num(j["starts"]) << " start(s), seed " << num(j["seed"]) << ").</p>\n";
  if (j.contains("stop_reasons")) {
    b << "<p>Stop reason" << (j["stop_reasons"].size() > 1 ? "s (per start)" : "") << ": ";
    std::string reasons;
    for (const auto& r : j["stop_reasons"]) reasons += (reasons.empty() ? "" : "; ") + r.get<std::string>();
    b << escape(reasons) << ".</p>\n";
  }
  b << "<table><tr><th>variable</th><th>start</th><th>best</th><th>unit</th></tr>\n";
  for (const auto& [name, value] : best["params"].items())
    b << "<tr><td><code>" << escape(name) << "</code></td><td>" << num(j["start"]["params"].value(name, json()), 10) << "</td><td>"
      << num(value, 10) << "</td><td>" << escape(quantityLabel(name).unit) << "</td></tr>\n";
  b << "</table>\n<h3>Constraints</h3>\n<table><tr><th>constraint</th><th>at the start</th><th>at the best point</th><th>active</th></tr>\n";
  const json bounds = j.value("constraint_bounds", json::object());
  for (const auto& [name, value] : best["constraints"].items()) {
    std::string bound_text, active = "";
    if (bounds.contains(name)) {
      const json& c = bounds[name];
      bound_text = " " + c.value("sense", std::string()) + " " + num(c["bound"]);
      if (value.is_number() && c["bound"].is_number()) {
        const double v = value.get<double>(), bound = c["bound"].get<double>();
        active = std::abs(v - bound) <= 1e-3 * std::max(1.0, std::abs(bound)) ? "active (at its bound)" : "inactive";
      }
    }
    b << "<tr><td><code>" << escape(name) << "</code>" << escape(bound_text) << "</td><td>"
      << num(j["start"]["constraints"].value(name, json()), 6) << "</td><td>" << num(value, 6) << "</td><td>" << active << "</td></tr>\n";
  }
  b << "</table>\n";
  page.figure(folder, "convergence", "Convergence of the best feasible objective");
}

void sweepSection(Page& page, const fs::path& folder, const json& j) {
  auto& b = page.body();
  b << "<p class='verdict'>" << escape(j.value("job", "")) << " at " << num(j["points"]) << " points (" << num(j["failed"])
    << " failed with an error).</p>\n";
  b << "<table><tr><th>parameter</th><th>grid</th><th>unit</th></tr>\n";
  for (const auto& p : j["parameters"])
    b << "<tr><td><code>" << escape(p.value("name", "")) << "</code></td><td>" << escape(p.value("grid", "")) << "</td><td>"
      << escape(p.value("unit", "")) << "</td></tr>\n";
  b << "</table>\n<h3>Where the design fails</h3>\n<ul>\n";
  for (const auto& line : j["summary"]) b << "<li>" << escape(line.get<std::string>()) << "</li>\n";
  b << "</ul>\n<h3>Maps</h3>\n";
  for (const auto& o : j["outputs"]) page.figure(folder, "map_" + o.get<std::string>(), "Map of " + quantityLabel(o.get<std::string>()).symbol);
}

const char* kStyle = R"(
body { font-family: 'DejaVu Sans', sans-serif; max-width: 1150px; margin: 1em auto; padding: 0 1em; color: #202020; }
h1 { font-size: 1.6em; } h2 { border-bottom: 2px solid #0060ad; padding-bottom: 0.2em; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.5em 0; } td, th { border: 1px solid #c0c0c0; padding: 0.2em 0.6em; text-align: left; }
th { background: #eef3f8; } code { background: #f4f4f4; padding: 0 0.2em; }
.pass { color: #1a7f37; font-weight: bold; } .fail { color: #c0151b; font-weight: bold; }
.verdict { font-size: 1.1em; } .command code { font-size: 0.95em; }
figure.vmc-figure { margin: 1em 0; } figure.vmc-figure svg { width: 100%; height: auto; display: block; }
figcaption { color: #505050; font-size: 0.9em; } .file { color: #909090; }
@media print { h2 { page-break-before: always; } figure.vmc-figure { page-break-inside: avoid; } }
)";

}  // namespace

std::string htmlReport(const std::vector<fs::path>& folders) {
  if (folders.empty()) throw ParameterError("DIR", "give at least one vmc output folder");
  Page page;
  std::ostringstream toc;
  int section = 0;
  for (const fs::path& folder : folders) {
    const std::string name = folder.string();
    if (!fs::is_directory(folder)) throw ParameterError("DIR '" + name + "'", "is not a folder");
    struct Kind {
      const char* file;
      const char* title;
      void (*draw)(Page&, const fs::path&, const json&);
    };
    const Kind kinds[] = {{"analysis.json", "vmc analyze", analyzeSection}, {"locus.json", "vmc locus", locusSection},
                          {"summary.json", "vmc sim", simulationSection},    {"tune.json", "vmc tune", tuneSection},
                          {"sweep.json", "vmc sweep", sweepSection}};
    const Kind* kind = nullptr;
    for (const Kind& k : kinds)
      if (fs::exists(folder / k.file)) kind = &k;
    if (!kind)
      throw ParameterError("DIR '" + name + "'", "is not a vmc output folder (no analysis.json, locus.json, summary.json, "
                                                 "tune.json or sweep.json)");
    const json j = readJson(folder / kind->file, name);
    const std::string anchor = "run" + std::to_string(++section);
    toc << "<li><a href='#" << anchor << "'>" << kind->title << ": " << escape(name) << "</a></li>\n";
    page.body() << "<section class='run' id='" << anchor << "'>\n<h2>" << kind->title << ": " << escape(name) << "</h2>\n";
    runHeader(page, j);
    try {
      kind->draw(page, folder, j);
    } catch (const json::exception& e) {
      throw ParameterError("DIR '" + name + "'", std::string(kind->file) + " lacks a field the report needs: " + e.what());
    }
    page.body() << "</section>\n";
  }
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n<title>vmc report</title>\n<style>" << kStyle
       << "</style>\n</head>\n<body>\n<h1>vmc report</h1>\n<p>Written by vmc " << escape(vmcVersion()) << " from " << folders.size()
       << " output folder" << (folders.size() > 1 ? "s" : "") << "; " << page.figures()
       << " figures. Frequencies in rad/s, everything else in SI units.</p>\n<ul class='toc'>\n"
       << toc.str() << "</ul>\n" << page.body().str() << "</body>\n</html>\n";
  return html.str();
}

void writeHtmlReport(const std::vector<fs::path>& folders, const fs::path& html) {
  const std::string page = htmlReport(folders);  // every folder read before anything is written
  const fs::path target = fs::absolute(html);
  if (!fs::is_directory(target.parent_path()))
    throw ParameterError("--out '" + html.string() + "'", "its folder does not exist");
  AtomicFile file(target);  // checked, and never a half page in place
  file.write(page);
  file.commit();
}

std::string chromiumExecutable() {
  if (const char* env = std::getenv("VMC_CHROMIUM"); env && *env) return env;
  for (const char* name : {"chromium", "chromium-browser"}) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin");
    for (std::string dir; std::getline(dirs, dir, ':');)
      if (!dir.empty() && ::access((fs::path(dir) / name).c_str(), X_OK) == 0) return (fs::path(dir) / name).string();
  }
  return "";
}

void printHtmlToPdf(const fs::path& html, const fs::path& pdf) {
  const std::string chromium = chromiumExecutable();
  if (chromium.empty()) throw std::runtime_error("--pdf needs Debian's chromium (apt-get install chromium)");
  const fs::path target = fs::absolute(pdf);
  if (!fs::is_directory(target.parent_path())) throw ParameterError("--pdf '" + pdf.string() + "'", "its folder does not exist");
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()) + ".pdf");
  std::string profile = (fs::temp_directory_path() / "vmc-chromium-XXXXXX").string();
  if (!::mkdtemp(profile.data())) throw std::runtime_error("cannot make a temporary chromium profile");
  // Headless, offline: no sandbox (root in CI), no GPU, no background traffic, no first-run UI, a
  // throw-away profile.
  const std::string cmd = "'" + chromium + "' --headless --no-sandbox --disable-gpu --disable-background-networking "
                          "--disable-extensions --disable-sync --no-first-run --no-default-browser-check "
                          "--user-data-dir='" + profile + "' --no-pdf-header-footer --print-to-pdf='" + tmp.string() +
                          "' 'file://" + fs::absolute(html).string() + "' >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  std::error_code ignored;
  fs::remove_all(profile, ignored);
  if (status != 0 || !fs::exists(tmp) || fs::file_size(tmp) == 0) {
    fs::remove(tmp, ignored);
    throw std::runtime_error("chromium could not print " + html.string() + " to PDF");
  }
  fs::rename(tmp, target);
}

}  // namespace vmc
