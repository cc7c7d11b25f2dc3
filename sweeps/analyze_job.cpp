#include "sweeps/analyze_job.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/realisability/actuator_demand.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/implementation_spread.hpp"
#include "analysis/realisability/large_force_bandwidth.hpp"
#include "analysis/realisability/passivity.hpp"
#include "analysis/realisability/prepared_problem.hpp"
#include "analysis/realisability/small_gain.hpp"
#include "analysis/realisability/spreads.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

const std::vector<std::string>& analyzeOutputNames() {
  static const std::vector<std::string> names = {"small_gain_margin", "small_gain_pass", "passivity_pass",
                                                 "passivity_min_eig", "passivity_fail_lo", "d_vm",
                                                 "d_cl",              "cl_max_re",         "stable",
                                                 "passivity_margin",  "passivity_index"};
  return names;
}

const std::vector<std::string>& referenceOutputNames() {
  static const std::vector<std::string> names = {"peak_actuator_torque", "peak_spring_deflection", "peak_motor_speed"};
  return names;
}

const std::vector<std::string>& largeForceOutputNames() {
  static const std::vector<std::string> names = {"large_force_bandwidth"};
  return names;
}

const std::vector<std::string>& implementationParameterNames() {
  static const std::vector<std::string> names = {"vm_k_scale", "vm_b_scale"};
  return names;
}

const std::vector<std::string>& implementationOutputNames() {
  static const std::vector<std::string> names = {"d_cl_desired"};
  return names;
}

std::vector<std::string> analyzeOutputNames(const AnalyzeOutputSettings& settings) {
  std::vector<std::string> names = analyzeOutputNames();
  if (settings.reference) names.insert(names.end(), referenceOutputNames().begin(), referenceOutputNames().end());
  if (settings.large_force) names.insert(names.end(), largeForceOutputNames().begin(), largeForceOutputNames().end());
  return names;
}

namespace {

/// The SEA's spring as the problem states it; none for a rigid actuator.
std::optional<SeaSpring> springOf(const ProblemConfig& config) {
  if (config.actuator == "sea") return SeaSpring{config["ks"], 0.0};
  if (config.actuator == "sea-physical") return SeaSpring{config["ks"], config["bs"]};
  return std::nullopt;
}

}  // namespace

std::vector<double> evaluateAnalyzeOutputs(const ProblemConfig& config, const std::vector<std::string>& outputs,
                                           const AnalyzeOutputSettings& settings) {
  const LinearVmcProblem desired = config.build();
  LinearVmcProblem implemented = desired;
  if (settings.vm_k_scale != 1.0 || settings.vm_b_scale != 1.0) {
    implemented.virtual_model = scaledVirtualModel(desired.virtual_model, settings.vm_k_scale, settings.vm_b_scale);
    implemented.validate();
  }
  const PreparedProblem problem(implemented);  // roots and realisations once for every output
  const auto wants = [&outputs](std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (std::find(outputs.begin(), outputs.end(), n) != outputs.end()) return true;
    return false;
  };
  std::map<std::string, double> v;
  if (wants({"small_gain_margin", "small_gain_pass"})) {
    const SmallGainResult sg = smallGainTest(problem);
    v["small_gain_margin"] = sg.margin;
    v["small_gain_pass"] = sg.pass ? 1.0 : 0.0;
  }
  if (wants({"passivity_pass", "passivity_min_eig", "passivity_fail_lo"})) {
    const PassivityResult pa = passivityTest(problem, config["wenv"]);
    v["passivity_pass"] = pa.pass ? 1.0 : 0.0;
    v["passivity_min_eig"] = pa.min_eig;
    v["passivity_fail_lo"] = pa.fail_bands.empty() ? NAN : pa.fail_bands.front().first;
  }
  if (wants({"d_vm", "d_cl"})) {
    const SpreadResult sp = performanceSpreads(problem, config["wb"]);
    v["d_vm"] = sp.d_vm;
    v["d_cl"] = sp.d_cl;
  }
  if (wants({"passivity_margin"})) v["passivity_margin"] = passivityMargin(problem);
  if (wants({"passivity_index"})) v["passivity_index"] = passivityIndex(problem);
  if (wants({"cl_max_re", "stable"})) {
    v["cl_max_re"] = maxRealPart(problem.actualPoles());
    v["stable"] = isStable(problem.actualPoles()) ? 1.0 : 0.0;
  }
  if (wants({"peak_actuator_torque", "peak_spring_deflection", "peak_motor_speed"})) {
    if (!settings.reference) throw ParameterError("reference", "the peak_* outputs need a [reference] table");
    if (!problem.isSiso())
      throw ParameterError("peak_actuator_torque", "the actuator-demand outputs are for one joint (mr, zv, wv), not mimo");
    const ActuatorDemand d = actuatorDemand(problem.siso(), springOf(config), *settings.reference);
    v["peak_actuator_torque"] = d.peak_torque;
    v["peak_spring_deflection"] = d.peak_spring_deflection;
    v["peak_motor_speed"] = d.peak_motor_speed;
  }
  if (wants({"large_force_bandwidth"})) {
    if (!settings.large_force) throw ParameterError("large_force", "large_force_bandwidth needs a [large_force] table");
    if (config.actuator != "sea-physical")
      throw ParameterError("large_force_bandwidth", "needs actuator = \"sea-physical\" (its motor mass mm), not \"" +
                                                        config.actuator + "\"");
    v["large_force_bandwidth"] = largeForceBandwidth(config["mm"], config["ks"], config["bs"],
                                                     settings.large_force->motor_force_limit,
                                                     settings.large_force->force_amplitude);
  }
  if (wants({"d_cl_desired"})) v["d_cl_desired"] = desiredClosedLoopSpread(desired, implemented.virtual_model, config["wb"]);
  std::vector<double> result;
  for (const std::string& name : outputs) result.push_back(v.at(name));
  return result;
}

}  // namespace vmc
