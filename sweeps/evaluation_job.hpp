#pragma once
// What a sweep or a tuning run evaluates at each point: the `vmc analyze` quantities of a linear
// problem, or the metrics of a `vmc sim` scenario. Both read from the spec's top level:
//
//   job = "analyze"          # default; [base] holds vmc analyze keys
//
//   job = "sim"              # [sim] says which scenario and how; [base] holds scenario parameters
//   [sim]
//   scenario = "stupid-walking"
//   engine = "cvode"         # or "mujoco"
//   actuator = ""            # "" (the scenario's), ideal, sea, bandlimited
//   control = "sampled"      # or "continuous"
//   t_end = 8.0              # s; 0: the scenario's
//   [[sim.perturbation]]     # optional, any number: one more run per table with these scenario
//   friction = 0.6           # parameters on top of the point's (robust tuning: the worst case)
//
// Simulation outputs: every metric the scenario reports (steps, mean_speed, ...), and pass (1/0:
// completed with every criterion met), fell (1/0), complete (1/0), sim_s, wall_s. A run the
// integrator could not finish throws, so the sweep records its message in the error column.
// With perturbations every output NAME also comes as min_NAME and max_NAME over the nominal run
// and the perturbed ones (min_steps, max_height_dev_max, max_fell: the worst cases).

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

namespace vmc {

class EvaluationJob {
 public:
  virtual ~EvaluationJob() = default;
  virtual std::string description() const = 0;                 ///< "vmc analyze", "vmc sim stupid-walking"
  virtual bool hasParameter(const std::string& name) const = 0;
  /// The unit of a parameter ("m", "N s/m"; "" when unknown or dimensionless), for axis labels.
  virtual std::string parameterUnit(const std::string& name) const = 0;
  virtual std::vector<std::string> outputNames() const = 0;     ///< every output it can give
  /// An output of outputNames(), or one a job gives only when asked by name.
  virtual bool hasOutput(const std::string& name) const;
  /// What the job computes from, as (key, value) pairs in a fixed order: the base problem or the
  /// scenario and its options, every number exact (%.17g). A sweep journal records it so that
  /// --resume can refuse, naming the key, rows computed by another job.
  virtual std::vector<std::pair<std::string, std::string>> record() const = 0;
  /// The outputs at the point names[i] = values[i]; throws for an invalid point or a failed run.
  virtual std::vector<double> evaluate(const std::vector<std::string>& names, const std::vector<double>& values,
                                       const std::vector<std::string>& outputs) const = 0;
};

/// Reads `job`, `[sim]` and `[base]` from a spec's root table (other keys are the caller's).
/// Throws ParameterError naming the key at fault.
std::shared_ptr<const EvaluationJob> loadEvaluationJob(const toml::table& root, const std::string& path);

/// Keys loadEvaluationJob consumes, so that spec readers can reject the others.
bool isEvaluationJobKey(const std::string& key);

}  // namespace vmc
