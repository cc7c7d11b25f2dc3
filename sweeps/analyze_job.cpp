#include "sweeps/analyze_job.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/passivity.hpp"
#include "analysis/realisability/prepared_problem.hpp"
#include "analysis/realisability/small_gain.hpp"
#include "analysis/realisability/spreads.hpp"

namespace vmc {

const std::vector<std::string>& analyzeOutputNames() {
  static const std::vector<std::string> names = {"small_gain_margin", "small_gain_pass", "passivity_pass",
                                                 "passivity_min_eig", "passivity_fail_lo", "d_vm",
                                                 "d_cl",              "cl_max_re",         "stable",
                                                 "passivity_margin",  "passivity_index"};
  return names;
}

std::vector<double> evaluateAnalyzeOutputs(const ProblemConfig& config, const std::vector<std::string>& outputs) {
  const PreparedProblem problem(config.build());  // roots and realisations once for every output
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
  std::vector<double> result;
  for (const std::string& name : outputs) result.push_back(v.at(name));
  return result;
}

}  // namespace vmc
