#include "analysis/realisability/passivity.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "analysis/lti/frequency_response.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace {
Eigen::VectorXd hermitianPartEigenvalues(const LinearVmcProblem& p, double w) {
  const Eigen::MatrixXcd y = portAdmittance(p, Complex(0.0, w));
  const Eigen::MatrixXcd h = y + y.adjoint();
  if (h.size() == 1) return Eigen::VectorXd::Constant(1, h(0, 0).real());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(h, Eigen::EigenvaluesOnly).eigenvalues();
}
}  // namespace

double hermitianPartMinEigenvalue(const LinearVmcProblem& p, double w) {
  return hermitianPartEigenvalues(p, w).minCoeff();
}

PassivityResult passivityTest(const LinearVmcProblem& p, double w_env) {
  requirePositive("wenv", w_env == HUGE_VAL ? 1.0 : w_env, "environment roll-off frequency, rad/s");
  const std::vector<Complex> roots = characteristicRoots(p);
  FrequencyRange range = defaultSearchRange(roots);
  range.hi_rad_s = std::min(range.hi_rad_s, w_env);
  range.lo_rad_s = std::min(range.lo_rad_s, range.hi_rad_s * 1e-3);
  const std::vector<double> grid = searchGrid(range, roots);

  PassivityResult r;
  r.w_env_rad_s = w_env;
  r.stable = isStable(actualClosedLoopSystem(p).poles());
  const FrequencyFunction lambda_min = [&p](double w) { return hermitianPartMinEigenvalue(p, w); };
  const Extremum lowest = minimize(lambda_min, grid);
  r.min_eig = lowest.value;
  r.min_eig_w_rad_s = lowest.w_rad_s;
  // Bands are found on lambda_min(H) / (2 sigma_max(Y)), which has the sign of lambda_min(H) but
  // is scale-free (the cosine of the phase of Y in SISO): Y rolls off by decades at high frequency,
  // where an absolute tolerance would hide a genuine loss of passivity.
  r.tolerance = 1e-9;
  const FrequencyFunction normalized = [&p](double w) {
    const Eigen::MatrixXcd y = portAdmittance(p, Complex(0.0, w));
    const double size = 2.0 * singularValues(y)(0);
    return size > 0.0 ? hermitianPartMinEigenvalue(p, w) / size : 0.0;
  };
  r.fail_bands = bandsBelow(normalized, grid, -r.tolerance);
  r.pass = r.stable && r.fail_bands.empty();
  return r;
}

}  // namespace vmc
