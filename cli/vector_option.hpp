#pragma once
// Comma-separated vector options (`--joints=0.1,-0.5,1.0`) with their count checked: the `=`
// form lets negative values through CLI11's option parser.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Dense>

#include "models/parameter_error.hpp"

namespace vmc::cli {

inline CLI::Option* addVectorOption(CLI::App& app, const std::string& name, std::vector<double>& target,
                                    const std::string& description) {
  return app.add_option(name, target, description)->delimiter(',')->expected(1, 1000);
}

/// The values as a fixed-size vector; throws ParameterError naming the option when the count is off.
inline Eigen::VectorXd requireCount(const std::string& field, const std::vector<double>& values, size_t count) {
  if (values.size() != count)
    throw ParameterError(field, "needs " + std::to_string(count) + " comma-separated values, got " +
                                    std::to_string(values.size()));
  for (double v : values)
    if (!std::isfinite(v)) throw ParameterError(field, v, "every value must be finite");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace vmc::cli
