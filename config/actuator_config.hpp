#pragma once
// One joint's actuator as a config describes it: a type and its parameters, or the user's own G and
// Z (type "tf"), and how it becomes an ActuatorModel (models/actuators). A MIMO config gives each
// joint its own with an [[actuator]] array or with per-key arrays (ks = [300.0, 200.0, 50.0]);
// one table, or scalars, apply to every joint.
//
//   [[actuator]]                      # joint 1
//   type = "sea"
//   ks = 300.0
//   [[actuator]]                      # joint 2: the user's own transfer functions
//   type = "tf"
//   G = { num = [900.0], den = [1.0, 42.4, 900.0] }
//   Z = { num = [-50.0, 0.0, 0.0], den = [1.0, 42.4, 900.0] }

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "models/actuators/actuator.hpp"

namespace vmc {

/// The actuator types a config may name.
const std::vector<std::string>& actuatorTypes();
/// The scalar keys an actuator's parameters use (ks, wn, zn, mm, bs, kp, kd, bw).
const std::vector<std::string>& actuatorParameterKeys();

struct ActuatorSpec {
  std::string type;                      ///< "" = the config's top-level actuator
  std::map<std::string, double> values;  ///< this joint's own values; other keys come from the config
  std::optional<TransferFunction> G, Z;  ///< type "tf"
  std::string prefix;                    ///< names this joint's keys in messages: "[[actuator]] 2: ", "joint 2: "
};

/// One [[actuator]] table (the index-th, from 1), its numbers range-checked by `range_of(key)`.
ActuatorSpec readActuatorTable(const toml::table& table, const std::string& prefix,
                               const std::function<void(const std::string& key, double value, const std::string& field)>& check);

/// The actuator of one joint: type and values (the joint's own over the config's `fallback`).
/// Throws ParameterError naming prefix + key for inconsistent values.
ActuatorModel buildActuator(const ActuatorSpec& spec, const std::string& fallback_type,
                            const std::map<std::string, double>& fallback);

}  // namespace vmc
