#pragma once
// `--set NAME=VALUE`: a scenario parameter override as typed (vmc sim, vmc validate).

#include <stdexcept>
#include <string>
#include <utility>

#include "models/parameter_error.hpp"

namespace vmc::cli {

/// "name=value" -> (name, value), the value a finite number.
inline std::pair<std::string, double> parseSet(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw ParameterError("--set '" + text + "'", "must be NAME=VALUE");
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  try {
    size_t used = 0;
    const double v = std::stod(value, &used);
    if (used != value.size()) throw std::invalid_argument(value);
    return {name, v};
  } catch (const std::exception&) {
    throw ParameterError("--set " + name, "value '" + value + "' is not a number");
  }
}

}  // namespace vmc::cli
