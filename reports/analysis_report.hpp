#pragma once
// The results of `vmc analyze` and `vmc locus` as JSON (the contract of issue 2) and as tables.

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/realisability_report.hpp"

namespace vmc {

/// What the report says beside the results: the parameters that matter, the actuator name, the
/// problem (its per-joint actuators and joint kinds) and the checks --require named.
struct AnalysisContext {
  std::map<std::string, double> parameters;
  std::string actuator;
  const LinearVmcProblem* problem = nullptr;
  std::vector<std::string> required;
  std::vector<std::map<std::string, double>> joint_parameters;  ///< per joint: the actuator values it uses
};

nlohmann::json analysisJson(const RealisabilityReport& r, const AnalysisContext& context);
void printAnalysisTable(std::ostream& out, const RealisabilityReport& r, const AnalysisContext& context);
/// True when every check in context.required holds.
bool requirementsMet(const RealisabilityReport& r, const AnalysisContext& context);

nlohmann::json locusJson(const Locus& locus, const std::string& param, double from, double to);
void printLocusTable(std::ostream& out, const Locus& locus, const std::string& param, double from, double to);

}  // namespace vmc
