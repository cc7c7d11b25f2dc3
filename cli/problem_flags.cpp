#include "cli/problem_flags.hpp"

#include <cmath>

namespace vmc::cli {

std::string rangeHelp(const ScalarParameter& p) {
  std::string help = p.description + "; " + p.range.describe();
  if (!std::isnan(p.default_value)) help += "; default " + formatNumber(p.default_value);
  return help;
}

ProblemFlags::ProblemFlags(CLI::App& app) {
  app.add_option("--config", config_path_, "TOML config file with any of the keys below (flags override it)")
      ->check(CLI::ExistingFile);
  actuator_option_ = app.add_option("--actuator", actuator_, "actuator model: sea (eqs 6.2-6.3, default), "
                                                             "sea-physical (Figure 6-1), ideal, bandlimited (per joint, and tf, in a --config)");
  for (const ScalarParameter& p : scalarParameters())
    flag_options_[p.key] = app.add_option("--" + p.key, flag_text_[p.key], rangeHelp(p));
}

ProblemConfig ProblemFlags::resolve() const {
  ProblemConfig c = ProblemConfig::defaults();
  if (!config_path_.empty()) c.mergeFile(config_path_);
  if (actuator_option_->count()) {
    checkActuatorName("--actuator", actuator_);
    c.actuator = actuator_;
    c.given["actuator"] = "--actuator";
    for (ActuatorSpec& spec : c.joint_actuators) spec.type.clear(), spec.G.reset(), spec.Z.reset();  // the flag wins on every joint
  }
  for (const ScalarParameter& p : scalarParameters())
    if (flag_options_.at(p.key)->count()) {
      const std::string flag = "--" + p.key;
      const std::string& text = flag_text_.at(p.key);
      const double v = parseNumber(flag, text);
      // Named with the text as typed: --wenv = 4.9e-324, not the 6-digit rounding of the denormal.
      if (!p.range.contains(v)) throw ParameterError(flag, text, "must be a number " + p.range.describe());
      c.values[p.key] = v;
      c.given[p.key] = flag;
      for (ActuatorSpec& spec : c.joint_actuators) spec.values.erase(p.key);  // the flag wins on every joint
    }
  c.checkVirtualModelKeys();
  return c;
}

}  // namespace vmc::cli
