#pragma once
// What `vmc sim` reports about a scenario run: the JSON contract, the terminal table, and the
// output folder (trace, figures, summary).

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/output_directory.hpp"
#include "simulation/scenarios/scenario_runner.hpp"
#include "simulation/scenarios/scenario_search.hpp"

namespace vmc {

struct SimulationReportContext {
  std::string engine, actuator, control;
};

/// {"scenario","pass","criteria":[{name,value,limit,pass}],"metrics":{...},"sim_s","wall_s","rhs_evals"}
/// plus: complete, failure, stop_reason, engine, actuator, control, integrator statistics, events.
nlohmann::json simulationJson(const ScenarioRun& run, const SimulationReportContext& context);

/// Criteria as a table with PASS/FAIL, then the metrics and the cost.
void printSimulationSummary(std::ostream& out, const ScenarioRun& run, const SimulationReportContext& context);

/// Key metrics of two engines side by side (the `--engine both` second opinion).
nlohmann::json engineComparisonJson(const ScenarioRun& cvode, const ScenarioRun& mujoco);
void printEngineComparison(std::ostream& out, const ScenarioRun& cvode, const ScenarioRun& mujoco);

/// {"V0_j", "dissipated_j", "residual_max_j"}: V at the start, the energy the virtual dampers took
/// out, and the largest |V(t) − V(0) + ∫dissipation| (the audit's residual); null without V_j.
nlohmann::json energyAuditJson(const TraceTable& trace);

/// `--search`: {"parameter","result","bracketed","boundary","failing","note","tolerance","actuator",
/// "evaluations":[{"value","pass","why"}]} (NaN boundaries as null).
nlohmann::json searchJson(const SearchResult& result);
void printSearch(std::ostream& out, const nlohmann::json& search);

/// trace.csv, the scenario's figures, the energy audit figure, the stick figures (each over its
/// window_s, 8 s unless the scenario says otherwise), summary.json, and INCOMPLETE when the run failed.
/// With a second run (--engine both: MuJoCo's), also trace_mujoco.csv and the overlay `engines`.
void writeSimulationOutput(const OutputDirectory& out, const ScenarioRun& run, const nlohmann::json& summary,
                           const ScenarioRun* second = nullptr);

}  // namespace vmc
