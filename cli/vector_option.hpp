#pragma once
// Comma-separated vector options (`--joints=0.1,-0.5,1.0`) with their count checked: the `=`
// form lets negative values through CLI11's option parser.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Dense>

#include "config/toml_reader.hpp"
#include "models/parameter_error.hpp"

namespace vmc::cli {

inline CLI::Option* addVectorOption(CLI::App& app, const std::string& name, std::vector<double>& target,
                                    const std::string& description) {
  return app.add_option(name, target, description)->delimiter(',')->expected(1, 1000);
}

/// Lengths of the worked mechanisms' links and offsets: a robot of any size (1 mm to 100 m), while
/// the products of lengths their singularity tests compare stay far above round-off.
inline const NumberRange kLinkLengthRange{1e-3, 100.0, false, false, false, "m"};
/// Joint angles: any number of turns a user may mean, but not 1e308 (whose sine is noise).
inline const NumberRange kJointAngleRange{-1e3, 1e3, false, false, false, "rad"};
/// Forces, moments and torque limits: up to 1e9 N (N m), so that products with lengths stay finite.
inline const NumberRange kForceRange{-1e9, 1e9, false, false, false, "N, N m"};

/// The values as a fixed-size vector; throws ParameterError naming the option when the count is off
/// or a value is outside range.
inline Eigen::VectorXd requireCount(const std::string& field, const std::vector<double>& values, size_t count,
                                    const NumberRange& range = {-1e300, 1e300, false, false, false, ""}) {
  if (values.size() != count)
    throw ParameterError(field, "needs " + std::to_string(count) + " comma-separated values, got " +
                                    std::to_string(values.size()));
  for (double v : values) requireInRange(field, v, range);
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace vmc::cli
