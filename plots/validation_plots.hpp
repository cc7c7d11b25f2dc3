#pragma once
// The figure of `vmc validate`: the simulated growth rate of the nonlinear robot against the
// swept parameter, one curve per case, with the linear predictions as vertical lines.

#include <string>
#include <utility>
#include <vector>

#include "io/output_directory.hpp"

namespace vmc {

struct CertificateCurve {
  std::string title;
  std::vector<std::pair<double, double>> points;  ///< (parameter, growth rate 1/s); +inf drawn at the top
  std::string style = "";  ///< gnuplot style; empty: lines and points in the curve's colour
};

/// Writes certificate_<case>.csv, certificate.gp/.png/.svg. Vertical lines at finite values only.
void writeCertificatePlot(const OutputDirectory& out, const std::string& param, const std::string& unit,
                          const std::vector<CertificateCurve>& curves,
                          const std::vector<std::pair<std::string, double>>& predictions);

}  // namespace vmc
