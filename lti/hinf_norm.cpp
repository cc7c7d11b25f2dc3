#include "lti/hinf_norm.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "lti/eigenvalues.hpp"
#include "lti/frequency_response.hpp"

namespace vmc {

using Eigen::MatrixXd;

PeakGain peakGain(const StateSpace& sys, double rel_tol) {
  sys.validate();
  PeakGain best;
  const FrequencyResponseEvaluator eval(sys);
  const auto gainAt = [&eval](double w) { return maxSingularValue(eval.at(w)); };
  best.gain = maxSingularValue(sys.D.cast<Complex>());
  best.w_rad_s = HUGE_VAL;
  const int n = sys.states();
  if (n == 0) return best;
  // Test frequencies: 0 and every pole's natural frequency; a pole on the axis makes the peak infinite.
  const std::vector<Complex> poles = balancedEigenvaluesList(sys.A);
  std::vector<double> tests{0.0};
  for (const Complex& p : poles) {
    if (std::abs(p.real()) <= 1e-12 * std::abs(p)) return {HUGE_VAL, std::abs(p.imag()), 0};
    tests.push_back(std::abs(p));
  }
  for (double w : tests) {
    const double g = gainAt(w);
    if (g > best.gain) best.gain = g, best.w_rad_s = w;
  }
  if (best.gain == 0.0) return best;
  const int m = sys.inputs(), p = sys.outputs();
  for (int it = 0; it < 50; ++it) {
    best.iterations = it + 1;
    const double gamma = (1.0 + 2.0 * rel_tol) * best.gain;
    const MatrixXd r = gamma * gamma * MatrixXd::Identity(m, m) - sys.D.transpose() * sys.D;
    const Eigen::LDLT<MatrixXd> r_ldlt(r);
    const MatrixXd rinv_dt_c = r_ldlt.solve(sys.D.transpose() * sys.C), rinv_bt = r_ldlt.solve(sys.B.transpose());
    const MatrixXd a_hat = sys.A + sys.B * rinv_dt_c;
    MatrixXd h(2 * n, 2 * n);
    h.topLeftCorner(n, n) = a_hat;
    h.topRightCorner(n, n) = sys.B * rinv_bt;
    h.bottomLeftCorner(n, n) =
        -sys.C.transpose() * (MatrixXd::Identity(p, p) + sys.D * r_ldlt.solve(sys.D.transpose())) * sys.C;
    h.bottomRightCorner(n, n) = -a_hat.transpose();
    std::vector<double> crossings;
    for (const Complex& e : balancedEigenvaluesList(h))
      if (e.imag() > 0.0 && std::abs(e.real()) <= 1e-8 * std::abs(e)) crossings.push_back(e.imag());
    std::sort(crossings.begin(), crossings.end());
    if (crossings.size() < 2) {
      // No interval where sigma_max > gamma (a single crossing is a tangency to round-off): converged.
      break;
    }
    bool improved = false;
    for (size_t i = 0; i + 1 < crossings.size(); ++i) {
      const double mid = std::sqrt(crossings[i] * crossings[i + 1]);
      const double g = gainAt(mid);
      if (g > best.gain) best.gain = g, best.w_rad_s = mid, improved = true;
    }
    if (!improved) break;
  }
  return best;
}

}  // namespace vmc
