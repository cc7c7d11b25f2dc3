#include "analysis/lti/frequency_response.hpp"

#include "analysis/lti/on_axis_polynomials.hpp"

#include <cmath>
#include <stdexcept>

#include <algorithm>

#include <Eigen/Eigenvalues>

#ifdef VMC_HAVE_LAPACKE
#include <lapacke.h>
#endif

namespace vmc {

std::vector<double> logspace(double w_lo, double w_hi, int n) {
  if (!(w_lo > 0.0) || !(w_hi > w_lo) || n < 2) throw std::invalid_argument("logspace: need 0 < w_lo < w_hi and n >= 2");
  std::vector<double> w(n);
  const double a = std::log10(w_lo), b = std::log10(w_hi);
  // A constant ratio from w_lo, recomputed exactly every 64 points: the product's round-off
  // (64 eps) is far below any grid spacing, and a transcendental call per point is not.
  const double ln10 = std::log(10.0), step = ln10 * (b - a) / (n - 1);
  const double ratio = std::exp(step);
  for (int i = 0; i < n; ++i) w[i] = (i % 64 == 0) ? std::exp(ln10 * a + step * i) : w[i - 1] * ratio;
  w.front() = w_lo;
  w.back() = w_hi;
  return w;
}

FrequencyResponseEvaluator::FrequencyResponseEvaluator(const StateSpace& sys) : d_(sys.D.cast<Complex>()) {
  sys.validate();
  if (sys.states() == 0) return;
  Eigen::HessenbergDecomposition<Eigen::MatrixXd> hess(sys.A);
  const Eigen::MatrixXd h = hess.matrixH();
  minus_hessenberg_ = -h.cast<Complex>();
  const Eigen::MatrixXd q = hess.matrixQ();
  b_in_basis_ = (q.transpose() * sys.B).cast<Complex>();
  c_in_basis_ = (sys.C * q).cast<Complex>();
}

namespace {
// Solve (s I - H) X = RHS in place for upper-Hessenberg H (given as -H, complex) by Gaussian
// elimination with partial pivoting between adjacent rows (the only candidates): O(n^2) per
// right-hand side. `m` and `rhs` are caller-owned scratch, so a grid allocates nothing per point.
void solveShiftedHessenberg(const Eigen::MatrixXcd& minus_h, Complex s, Eigen::MatrixXcd& m, Eigen::MatrixXcd& rhs) {
  const int n = static_cast<int>(minus_h.rows());
  m = minus_h;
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
  m.triangularView<Eigen::Upper>().solveInPlace(rhs);
}
}  // namespace

void FrequencyResponseEvaluator::atPoint(Complex s, Eigen::MatrixXcd& out) const {
  if (minus_hessenberg_.size() == 0) {
    out = d_;
    return;
  }
  thread_local Eigen::MatrixXcd m, x;
  x = b_in_basis_;
  solveShiftedHessenberg(minus_hessenberg_, s, m, x);
  out = d_;
  out.noalias() += c_in_basis_ * x;
}

Eigen::MatrixXcd FrequencyResponseEvaluator::atPoint(Complex s) const {
  Eigen::MatrixXcd out;
  atPoint(s, out);
  return out;
}

Eigen::MatrixXcd FrequencyResponseEvaluator::at(double w) const { return atPoint(Complex(0.0, w)); }

std::vector<Eigen::MatrixXcd> frequencyResponse(const StateSpace& sys, const std::vector<double>& w) {
  const FrequencyResponseEvaluator eval(sys);
  std::vector<Eigen::MatrixXcd> out(w.size());
  for (size_t i = 0; i < w.size(); ++i) eval.atPoint(Complex(0.0, w[i]), out[i]);
  return out;
}

std::vector<Complex> frequencyResponse(const TransferFunction& tf, const std::vector<double>& w) {
  const AxisPolynomial num(tf.num()), den(tf.den());
  std::vector<Complex> out(w.size());
  for (size_t i = 0; i < w.size(); ++i) {
    const Complex n = num.at(w[i]), d = den.at(w[i]);
    const double d2 = std::norm(d);
    // n conj(d) / |d|^2 avoids the library's scaled complex division, unless |d|^2 would overflow.
    out[i] = (d2 > 0.0 && d2 < 1e300) ? n * std::conj(d) / d2 : n / d;
  }
  return out;
}

Eigen::VectorXd singularValues(const Eigen::MatrixXcd& m) {
  if (m.size() == 1) return Eigen::VectorXd::Constant(1, std::abs(m(0, 0)));
#ifdef VMC_HAVE_LAPACKE
  // zgesdd without vectors (divide and conquer; values by the dqds algorithm): full relative
  // accuracy like the Jacobi SVD, measured several times faster (README, "Performance").
  Eigen::MatrixXcd work = m;  // overwritten by LAPACK
  Eigen::VectorXd values(std::min(m.rows(), m.cols()));
  const lapack_int info =
      LAPACKE_zgesdd(LAPACK_COL_MAJOR, 'N', static_cast<lapack_int>(m.rows()), static_cast<lapack_int>(m.cols()),
                     reinterpret_cast<lapack_complex_double*>(work.data()), static_cast<lapack_int>(work.outerStride()),
                     values.data(), nullptr, 1, nullptr, 1);
  if (info == 0) return values;  // else (no convergence, never seen) fall through to Jacobi
#endif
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
