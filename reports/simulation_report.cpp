#include "reports/simulation_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "plots/plot_writer.hpp"
#include "plots/simulation_plots.hpp"
#include "reports/json_numbers.hpp"

namespace vmc {

nlohmann::json simulationJson(const ScenarioRun& run, const SimulationReportContext& ctx) {
  nlohmann::json criteria = nlohmann::json::array();
  for (const auto& c : run.evaluation.criteria)
    criteria.push_back({{"name", c.name}, {"value", jsonNumber(c.value)}, {"limit", c.limit}, {"pass", c.pass}});
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : run.evaluation.metrics) metrics[name] = jsonNumber(value);
  if (metrics.contains("steps") && metrics["steps"].is_number()) metrics["steps"] = static_cast<long>(metrics["steps"].get<double>());
  for (const auto& [name, value] : run.evaluation.flags) metrics[name] = value;
  if (!run.evaluation.segments.empty()) {
    nlohmann::json segments = nlohmann::json::array();
    auto triple = [](const Eigen::Vector3d& v) { return nlohmann::json::array({jsonNumber(v(0)), jsonNumber(v(1)), jsonNumber(v(2))}); };
    for (const SegmentSummary& g : run.evaluation.segments)
      segments.push_back({{"name", g.name}, {"t0", g.t0_s}, {"t1", g.t1_s}, {"command", triple(g.command)},
                          {"mean", triple(g.mean)}, {"rms_error", triple(g.rms_error)}});
    metrics["segments"] = segments;
  }
  const IntegratorStats& s = run.sim.stats;
  nlohmann::json audit = energyAuditJson(run.sim.trace);
  long touchdowns = 0;
  for (const auto& e : run.sim.events) touchdowns += e.touchdown;
  return {{"scenario", run.scenario},
          {"pass", run.pass},
          {"criteria", criteria},
          {"metrics", metrics},
          {"sim_s", run.sim.t_reached_s},
          {"wall_s", run.sim.wall_s},
          {"rhs_evals", s.rhs_evals},
          {"complete", run.sim.complete},
          {"failure", run.sim.failure},
          {"stop_reason", run.sim.stop_reason},
          {"engine", ctx.engine},
          {"actuator", ctx.actuator},
          {"control", ctx.control},
          {"integrator",
           {{"name", run.sim.integrator},
            {"steps", s.steps},
            {"jacobian_evals", s.jacobian_evals},
            {"jacobian_reuses", s.jacobian_reuses},
            {"error_test_failures", s.error_test_failures},
            {"nonlinear_failures", s.nonlinear_failures},
            {"restarts", s.restarts}}},
          {"contact_events", {{"touchdowns", touchdowns}, {"liftoffs", static_cast<long>(run.sim.events.size()) - touchdowns}}},
          {"energy_audit", audit}};
}

nlohmann::json energyAuditJson(const TraceTable& trace) {
  if (trace.rows.empty() || !trace.has("V_j") || !trace.has("E_dissipated_j")) return nullptr;
  const TraceTable t = withAuditColumns(trace);
  const int v = t.column("V_j"), e = t.column("E_dissipated_j"), residual = t.column(kAuditResidual);
  double worst = 0.0;
  for (const auto& row : t.rows)
    if (std::isfinite(row[residual])) worst = std::max(worst, std::abs(row[residual]));
  return {{"V0_j", jsonNumber(t.rows.front()[v])},
          {"dissipated_j", jsonNumber(t.rows.back()[e] - t.rows.front()[e])},
          {"residual_max_j", jsonNumber(worst)}};
}

void printSimulationSummary(std::ostream& out, const ScenarioRun& run, const SimulationReportContext& ctx) {
  out << "vmc sim " << run.scenario << " (" << ctx.engine << ", " << ctx.actuator << " actuators, " << ctx.control
      << " control): " << (run.pass ? "PASS" : "FAIL") << "\n";
  if (!run.sim.complete) out << "  INCOMPLETE: " << run.sim.failure << "\n";
  if (!run.sim.stop_reason.empty()) out << "  stopped: " << run.sim.stop_reason << "\n";
  size_t width = 10;
  for (const auto& c : run.evaluation.criteria) width = std::max(width, c.name.size());
  for (const auto& c : run.evaluation.criteria)
    out << "  " << (c.pass ? "PASS " : "FAIL ") << std::left << std::setw(static_cast<int>(width)) << c.name << std::right
        << "  " << std::setw(12) << std::setprecision(5) << c.value << "  (" << c.limit << ")\n";
  out << "  metrics:";
  for (const auto& [name, value] : run.evaluation.metrics) out << " " << name << "=" << std::setprecision(5) << value;
  for (const auto& [name, value] : run.evaluation.flags) out << " " << name << "=" << (value ? "yes" : "no");
  if (!run.evaluation.segments.empty()) {
    out << "\n  segments (mean over each window; command in brackets):";
    for (const SegmentSummary& g : run.evaluation.segments)
      out << "\n    " << std::left << std::setw(20) << g.name << std::right << " t " << std::setprecision(4) << g.t0_s << "-"
          << g.t1_s << " s: " << std::setprecision(3) << g.mean(0) << " [" << g.command(0) << "], " << g.mean(1) << " ["
          << g.command(1) << "], " << g.mean(2) << " [" << g.command(2) << "]";
  }
  out << "\n  cost: " << run.sim.t_reached_s << " s simulated in " << std::setprecision(3) << run.sim.wall_s << " s wall, "
      << run.sim.stats.steps << " integrator steps, " << run.sim.stats.rhs_evals << " dynamics evaluations\n";
}

nlohmann::json engineComparisonJson(const ScenarioRun& a, const ScenarioRun& b) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : a.evaluation.metrics) j[name]["cvode"] = jsonNumber(value);
  for (const auto& [name, value] : b.evaluation.metrics) j[name]["mujoco"] = jsonNumber(value);
  for (const auto& [name, value] : a.evaluation.flags) j[name]["cvode"] = value;
  for (const auto& [name, value] : b.evaluation.flags) j[name]["mujoco"] = value;
  j["pass"] = {{"cvode", a.pass}, {"mujoco", b.pass}};
  j["wall_s"] = {{"cvode", a.sim.wall_s}, {"mujoco", b.sim.wall_s}};
  j["sim_s"] = {{"cvode", a.sim.t_reached_s}, {"mujoco", b.sim.t_reached_s}};
  return j;
}

void printEngineComparison(std::ostream& out, const ScenarioRun& a, const ScenarioRun& b) {
  out << "second opinion: " << a.scenario << "\n  " << std::left << std::setw(26) << "metric" << std::right << std::setw(14)
      << "cvode" << std::setw(14) << "mujoco" << "\n";
  for (const auto& [name, value] : a.evaluation.metrics) {
    double other = std::nan("");
    for (const auto& [n2, v2] : b.evaluation.metrics)
      if (n2 == name) other = v2;
    out << "  " << std::left << std::setw(26) << name << std::right << std::setw(14) << std::setprecision(5) << value
        << std::setw(14) << other << "\n";
  }
  out << "  " << std::left << std::setw(26) << "pass" << std::right << std::setw(14) << (a.pass ? "yes" : "no") << std::setw(14)
      << (b.pass ? "yes" : "no") << "\n  " << std::left << std::setw(26) << "wall per simulated s" << std::right << std::setw(14)
      << a.sim.wall_s / std::max(1e-9, a.sim.t_reached_s) << std::setw(14) << b.sim.wall_s / std::max(1e-9, b.sim.t_reached_s) << "\n";
}

nlohmann::json searchJson(const SearchResult& r) {
  nlohmann::json evaluations = nlohmann::json::array();
  for (const SearchEvaluation& e : r.evaluations) evaluations.push_back({{"value", e.value}, {"pass", e.pass}, {"why", e.why}});
  return {{"parameter", r.search.parameter}, {"result", r.search.result}, {"doc", r.search.doc},
          {"actuator", r.search.actuator}, {"tolerance", r.search.tolerance}, {"bracketed", r.bracketed},
          {"boundary", jsonNumber(r.boundary)}, {"failing", jsonNumber(r.failing)}, {"note", r.note},
          {"evaluations", evaluations}};
}

void printSearch(std::ostream& out, const nlohmann::json& s) {
  const auto text = [](const nlohmann::json& v) { return v.is_null() ? std::string("none") : v.dump(); };
  out << "search: " << s["result"].get<std::string>() << " = " << text(s["boundary"]) << " (" << s["parameter"].get<std::string>()
      << "; " << (s["bracketed"].get<bool>() ? "fails at " + text(s["failing"]) + ", bracket <= " + s["tolerance"].dump()
                                              : s["note"].get<std::string>())
      << "; " << s["evaluations"].size() << " runs)\n  " << s["doc"].get<std::string>() << "\n";
}

namespace {
TraceTable firstSeconds(const TraceTable& t, double seconds) {
  TraceTable out;
  out.columns = t.columns;
  for (const auto& r : t.rows)
    if (r[0] <= seconds) out.rows.push_back(r);
  return out;
}
}  // namespace

namespace {
/// The curves two engines are compared on: body height, pitch, x and speed, and every actuated joint.
std::vector<std::pair<std::string, std::string>> overlayColumns(const TraceTable& trace) {
  std::vector<std::pair<std::string, std::string>> c = {{"q_root_z", "height z (m)"},
                                                        {"q_root_pitch", "pitch θ (rad)"},
                                                        {"q_root_x", "x (m)"},
                                                        {"speed_m_s", "speed (m/s)"}};
  for (const std::string& col : trace.columns)
    if (col.rfind("q_", 0) == 0 && col.rfind("q_set_", 0) != 0 && trace.has("tau_" + col.substr(2)))
      c.push_back({col, "angle (rad)"});
  return c;
}
}  // namespace

void writeSimulationOutput(const OutputDirectory& out, const ScenarioRun& run, const nlohmann::json& summary,
                           const ScenarioRun* second) {
  const TraceTable& trace = run.sim.trace;
  std::vector<TraceFigureSpec> figures = run.figures;
  const TraceFigureSpec energy = energyFigureSpec(trace);
  if (!energy.panels.empty()) figures.push_back(energy);
  if (trace.rows.size() >= 2) {
    // Stick figures first, each over its own window (8 s by default); the full trace.csv is written after them.
    for (const StickFigureSpec& stick : run.sticks) writeSimulationPlots(out, firstSeconds(trace, stick.window_s), {}, {stick});
    writeSimulationPlots(out, trace, figures, {});
  } else {
    writeCsv(out, "trace.csv", trace.columns, trace.rows);  // too short to plot, still the evidence
  }
  if (second) {
    // --engine both: the second engine's whole trace beside the first's, and the key curves overlaid.
    writeCsv(out, "trace_mujoco.csv", second->sim.trace.columns, second->sim.trace.rows);
    if (trace.rows.size() >= 2 && second->sim.trace.rows.size() >= 2)
      writeOverlayFigure(out, "engines", run.scenario + ": CVODE (solid) and MuJoCo's own stepping (dashed)",
                         {{"cvode", &trace}, {"mujoco", &second->sim.trace}}, overlayColumns(trace));
  }
  out.writeFile("summary.json", summary.dump(2) + "\n");
  if (!run.sim.complete) {
    std::ostringstream note;
    note << "the run ended early: " << run.sim.failure << "\ntrace.csv holds the samples up to t = " << run.sim.t_reached_s
         << " s (" << trace.rows.size() << " rows)\n";
    out.writeFile("INCOMPLETE", note.str());
  }
}

}  // namespace vmc
