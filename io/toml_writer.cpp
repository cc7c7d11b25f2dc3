#include "io/toml_writer.hpp"

#include <cmath>
#include <cstdio>

namespace vmc {

std::string tomlFloat(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  std::string s = buffer;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  // TOML wants a digit before an exponent's mantissa ends: "1e+300" is valid, so is "1.5e-07".
  return s;
}

std::string tomlMatrix(const Eigen::MatrixXd& m, bool multiline, const std::string& indent) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    if (i > 0) s += multiline ? ",\n" + indent : ", ";
    s += "[";
    for (Eigen::Index j = 0; j < m.cols(); ++j) s += (j ? ", " : "") + tomlFloat(m(i, j));
    s += "]";
  }
  return s + "]";
}

}  // namespace vmc
