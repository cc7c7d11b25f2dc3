#include "cli/problem_flags.hpp"

namespace vmc::cli {

ProblemFlags::ProblemFlags(CLI::App& app) {
  app.add_option("--config", config_path_, "TOML config file with any of the keys below (flags override it)")
      ->check(CLI::ExistingFile);
  actuator_option_ = app.add_option("--actuator", actuator_, "actuator model: sea (eqs 6.2-6.3, default), "
                                                             "sea-physical (Figure 6-1), ideal, bandlimited");
  for (const ScalarParameter& p : scalarParameters()) {
    flag_values_[p.key] = p.default_value;
    flag_options_[p.key] = app.add_option("--" + p.key, flag_values_[p.key], p.description);
  }
}

ProblemConfig ProblemFlags::resolve() const {
  ProblemConfig c = ProblemConfig::defaults();
  if (!config_path_.empty()) c.mergeFile(config_path_);
  if (actuator_option_->count()) {
    checkActuatorName("actuator", actuator_);
    c.actuator = actuator_;
  }
  for (const ScalarParameter& p : scalarParameters())
    if (flag_options_.at(p.key)->count()) {
      checkScalarValue(p, flag_values_.at(p.key));
      c.values[p.key] = flag_values_.at(p.key);
    }
  return c;
}

}  // namespace vmc::cli
