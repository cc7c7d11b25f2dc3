#include "lti/state_space_to_tf.hpp"

#include <stdexcept>

namespace vmc {

TransferFunction transferFunctionOf(const StateSpace& sys) {
  sys.validate();
  if (sys.inputs() != 1 || sys.outputs() != 1) throw std::invalid_argument("transferFunctionOf needs one input and one output");
  const int n = sys.states();
  std::vector<double> den(n + 1, 0.0), num(n + 1, 0.0);
  den[n] = 1.0;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd M = I;  // M_1
  for (int k = 1; k <= n; ++k) {
    num[n - k] = (sys.C * M * sys.B)(0, 0);  // coefficient of s^{n-k} in C adj(sI - A) B
    const Eigen::MatrixXd AM = sys.A * M;
    den[n - k] = -AM.trace() / k;
    M = AM + den[n - k] * I;
  }
  const double d = sys.D(0, 0);
  for (int k = 0; k <= n; ++k) num[k] += d * den[k];
  return {Polynomial(num), Polynomial(den)};
}

}  // namespace vmc
