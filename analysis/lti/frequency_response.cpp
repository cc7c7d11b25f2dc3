#include "analysis/lti/frequency_response.hpp"

#include <cmath>
#include <stdexcept>

#include <algorithm>

#include <Eigen/Eigenvalues>

namespace vmc {

std::vector<double> logspace(double w_lo, double w_hi, int n) {
  if (!(w_lo > 0.0) || !(w_hi > w_lo) || n < 2) throw std::invalid_argument("logspace: need 0 < w_lo < w_hi and n >= 2");
  std::vector<double> w(n);
  const double a = std::log10(w_lo), b = std::log10(w_hi);
  for (int i = 0; i < n; ++i) w[i] = std::pow(10.0, a + (b - a) * i / (n - 1));
  w.front() = w_lo;
  w.back() = w_hi;
  return w;
}

FrequencyResponseEvaluator::FrequencyResponseEvaluator(const StateSpace& sys) : d_(sys.D.cast<Complex>()) {
  sys.validate();
  if (sys.states() == 0) return;
  Eigen::HessenbergDecomposition<Eigen::MatrixXd> hess(sys.A);
  hessenberg_ = hess.matrixH();
  const Eigen::MatrixXd q = hess.matrixQ();
  b_in_basis_ = (q.transpose() * sys.B).cast<Complex>();
  c_in_basis_ = (sys.C * q).cast<Complex>();
}

namespace {
// Solve (s I - H) X = RHS for upper-Hessenberg H by Gaussian elimination with partial pivoting
// between adjacent rows (the only candidates): O(n^2) per right-hand side.
Eigen::MatrixXcd solveShiftedHessenberg(const Eigen::MatrixXd& h, Complex s, Eigen::MatrixXcd rhs) {
  const int n = static_cast<int>(h.rows());
  Eigen::MatrixXcd m = -h.cast<Complex>();
  m.diagonal().array() += s;
  for (int k = 0; k < n - 1; ++k) {
    if (std::abs(m(k + 1, k)) > std::abs(m(k, k))) {
      m.row(k).tail(n - k).swap(m.row(k + 1).tail(n - k));
      rhs.row(k).swap(rhs.row(k + 1));
    }
    if (m(k + 1, k) == Complex(0.0)) continue;
    const Complex factor = m(k + 1, k) / m(k, k);
    m.row(k + 1).tail(n - k) -= factor * m.row(k).tail(n - k);
    rhs.row(k + 1) -= factor * rhs.row(k);
  }
  return m.triangularView<Eigen::Upper>().solve(rhs);
}
}  // namespace

Eigen::MatrixXcd FrequencyResponseEvaluator::atPoint(Complex s) const {
  if (hessenberg_.size() == 0) return d_;
  return c_in_basis_ * solveShiftedHessenberg(hessenberg_, s, b_in_basis_) + d_;
}

Eigen::MatrixXcd FrequencyResponseEvaluator::at(double w) const { return atPoint(Complex(0.0, w)); }

std::vector<Eigen::MatrixXcd> frequencyResponse(const StateSpace& sys, const std::vector<double>& w) {
  const FrequencyResponseEvaluator eval(sys);
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(w.size());
  for (double wi : w) out.push_back(eval.at(wi));
  return out;
}

std::vector<Complex> frequencyResponse(const TransferFunction& tf, const std::vector<double>& w) {
  std::vector<Complex> out;
  out.reserve(w.size());
  for (double wi : w) out.push_back(tf.atFrequency(wi));
  return out;
}

Eigen::VectorXd singularValues(const Eigen::MatrixXcd& m) {
  if (m.size() == 1) return Eigen::VectorXd::Constant(1, std::abs(m(0, 0)));
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues();
}

double maxSingularValue(const Eigen::MatrixXcd& m) {
  if (m.size() == 1) return std::abs(m(0, 0));
  // sqrt(lambda_max(M^H M)): the largest singular value keeps full relative accuracy this way
  // (only small ones lose it), and a Hermitian eigensolver is ~10x cheaper than a Jacobi SVD.
  const Eigen::MatrixXcd gram = m.rows() >= m.cols() ? Eigen::MatrixXcd(m.adjoint() * m) : Eigen::MatrixXcd(m * m.adjoint());
  const double top = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(gram, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  return std::sqrt(std::max(top, 0.0));
}

double minSingularValue(const Eigen::MatrixXcd& m) {
  const Eigen::VectorXd sv = singularValues(m);
  return sv(sv.size() - 1);
}

Bode bode(const std::vector<double>& w, const std::vector<Complex>& response) {
  Bode b;
  b.w_rad_s = w;
  double previous = 0.0;
  for (size_t i = 0; i < response.size(); ++i) {
    b.magnitude_db.push_back(20.0 * std::log10(std::abs(response[i])));
    double phase = std::arg(response[i]) * 180.0 / M_PI;
    if (i > 0) phase += 360.0 * std::round((previous - phase) / 360.0);
    b.phase_deg.push_back(phase);
    previous = phase;
  }
  return b;
}

}  // namespace vmc
