#pragma once
// Numbers and matrices written as TOML values that read back to the same doubles (17 significant
// digits; always a float literal, never an integer; inf and nan as TOML spells them).

#include <string>

#include <Eigen/Dense>

namespace vmc {

/// A TOML float literal: "1.0", "-2.5e-07", "inf", "-inf", "nan".
std::string tomlFloat(double value);
/// A TOML array of rows, `[[a, b], [c, d]]`, one row per line after the first when multiline.
std::string tomlMatrix(const Eigen::MatrixXd& m, bool multiline = false, const std::string& indent = "  ");

}  // namespace vmc
