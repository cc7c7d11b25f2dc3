#pragma once
// The results of `vmc analyze` and `vmc locus` as JSON (the contract of issue 2) and as tables.

#include <map>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/realisability_report.hpp"

namespace vmc {

nlohmann::json analysisJson(const RealisabilityReport& r, const std::map<std::string, double>& parameters,
                            const std::string& actuator);
void printAnalysisTable(std::ostream& out, const RealisabilityReport& r,
                        const std::map<std::string, double>& parameters, const std::string& actuator);

nlohmann::json locusJson(const Locus& locus, const std::string& param, double from, double to);
void printLocusTable(std::ostream& out, const Locus& locus, const std::string& param, double from, double to);

}  // namespace vmc
