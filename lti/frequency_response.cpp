#include "lti/frequency_response.hpp"

#include "lti/on_axis_polynomials.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <algorithm>
#include <limits>
#include <optional>

#include <Eigen/Eigenvalues>

#ifdef VMC_HAVE_LAPACKE
#include <cblas.h>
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

namespace {

/// The modal (partial-fraction) form G(s) = D + sum_i r_i / (s - lambda_i), r_i = (C v_i)(V^-1 B)_i,
/// from A = V diag(lambda) V^-1; residues stored one column per pole, each the p x m r_i stacked.
struct ModalForm {
  Eigen::VectorXcd poles;
  Eigen::MatrixXcd residues;         ///< (outputs * inputs) x states
  Eigen::VectorXd residue_norms;     ///< ||r_i||_F, for the round-off bound
  double eigenvector_condition = 0;  ///< 1-norm condition estimate of V
};

/// Eigenvectors this well conditioned at most: beyond, the modal form loses too many digits to be
/// worth trying (every point would fall back to the Hessenberg solve).
constexpr double kMaxEigenvectorCondition = 1e8;

std::optional<ModalForm> modalForm(const StateSpace& sys) {
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(sys.A, true);
  if (eig.info() != Eigen::Success) return std::nullopt;
  const Eigen::MatrixXcd v = eig.eigenvectors();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(v);
  const double rcond = lu.rcond();
  if (!(rcond * kMaxEigenvectorCondition > 1.0)) return std::nullopt;  // also NaN: a defective A
  const Eigen::MatrixXcd b_modal = lu.solve(sys.B.cast<Complex>()), c_modal = sys.C.cast<Complex>() * v;
  const Eigen::Index p = sys.C.rows(), m = sys.B.cols(), n = sys.A.rows();
  ModalForm f{eig.eigenvalues(), Eigen::MatrixXcd(p * m, n), Eigen::VectorXd(n), 1.0 / rcond};
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Map<Eigen::MatrixXcd>(f.residues.col(i).data(), p, m).noalias() = c_modal.col(i) * b_modal.row(i);
    f.residue_norms(i) = f.residues.col(i).norm();
  }
  return f;
}

/// out (count columns) = a * b.leftCols(count): OpenBLAS's zgemm where it is linked (its kernels
/// use the machine's vector units; Eigen's complex product, built for generic x86-64, measured
/// about twice slower here), Eigen otherwise.
template <class Out>
void multiply(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, Eigen::Index count, Out& out) {
#ifdef VMC_HAVE_LAPACKE
  const Complex one(1.0), zero(0.0);
  cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, static_cast<blasint>(a.rows()), static_cast<blasint>(count),
              static_cast<blasint>(a.cols()), &one, a.data(), static_cast<blasint>(a.outerStride()), b.data(),
              static_cast<blasint>(b.outerStride()), &zero, out.data(), static_cast<blasint>(out.outerStride()));
#else
  out.noalias() = a * b.leftCols(count);
#endif
}

}  // namespace

Eigen::MatrixXcd frequencyResponseStacked(const StateSpace& sys, const std::vector<double>& w) {
  const Eigen::Index p = sys.C.rows(), m = sys.B.cols(), n = sys.A.rows(), points = static_cast<Eigen::Index>(w.size());
  const FrequencyResponseEvaluator eval(sys);
  Eigen::MatrixXcd out(p * m, points), g;
  const auto hessenbergInto = [&](Eigen::Index k) {
    eval.atPoint(Complex(0.0, w[k]), g);
    out.col(k) = Eigen::Map<const Eigen::VectorXcd>(g.data(), p * m);
  };
  const std::optional<ModalForm> modal = n > 0 ? modalForm(sys) : std::nullopt;
  if (!modal) {
    for (Eigen::Index k = 0; k < points; ++k) hessenbergInto(k);
    return out;
  }
  // The whole grid as matrix products, a block of frequencies at a time: G(jw_k) stacked is
  // residues * W with W(i, k) = 1 / (jw_k - lambda_i) (one complex GEMM, no per-point solve). Its
  // round-off is of order eps cond(V) sum_i ||r_i|| / |jw_k - lambda_i| (the terms' sizes, which
  // may cancel), evaluated at every point by one more product: a point where 4 times that exceeds
  // 1e-10 of its ||G||_F (cancellation, ill-conditioned eigenvectors) is recomputed by the
  // Hessenberg solve, so every response agrees with the backward-stable route to about 1e-10
  // relative (tests/lti/frequency_response_test.cpp compares them).
  const Eigen::Index block = 128;
  const Eigen::VectorXcd d = Eigen::Map<const Eigen::VectorXd>(sys.D.data(), p * m).cast<Complex>();
  const double eps_bound = 4.0 * std::numeric_limits<double>::epsilon() * modal->eigenvector_condition;
  Eigen::MatrixXcd weights(n, block);
  Eigen::MatrixXd weight_sizes(n, block);
  Eigen::RowVectorXd bounds(block);
  for (Eigen::Index first = 0; first < points; first += block) {
    const Eigen::Index count = std::min(block, points - first);
    for (Eigen::Index k = 0; k < count; ++k)
      for (Eigen::Index i = 0; i < n; ++i) {
        // 1 / z = conj(z) / |z|^2 for z = jw - lambda: no scaled complex division, no hypot.
        const double re = -modal->poles(i).real(), im = w[first + k] - modal->poles(i).imag();
        const double size2 = re * re + im * im;
        weights(i, k) = Complex(re / size2, -im / size2);
        weight_sizes(i, k) = 1.0 / std::sqrt(size2);
      }
    Eigen::Map<Eigen::MatrixXcd, 0, Eigen::OuterStride<>> target(out.col(first).data(), p * m, count, Eigen::OuterStride<>(p * m));
    multiply(modal->residues, weights, count, target);
    bounds.head(count).noalias() = eps_bound * modal->residue_norms.transpose() * weight_sizes.leftCols(count);
    for (Eigen::Index k = 0; k < count; ++k) {
      out.col(first + k) += d;
      if (!(bounds(k) <= 1e-10 * out.col(first + k).norm())) hessenbergInto(first + k);
    }
  }
  return out;
}

std::vector<Eigen::MatrixXcd> frequencyResponse(const StateSpace& sys, const std::vector<double>& w) {
  const Eigen::MatrixXcd stacked = frequencyResponseStacked(sys, w);
  std::vector<Eigen::MatrixXcd> out(w.size());
  for (size_t k = 0; k < w.size(); ++k)
    out[k] = Eigen::Map<const Eigen::MatrixXcd>(stacked.col(static_cast<Eigen::Index>(k)).data(), sys.C.rows(), sys.B.cols());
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

Eigen::MatrixXd sigma(const StateSpace& sys, const std::vector<double>& w) {
  const Eigen::Index p = sys.C.rows(), m = sys.B.cols();
  const Eigen::MatrixXcd stacked = frequencyResponseStacked(sys, w);
  Eigen::MatrixXd out(std::min(p, m), stacked.cols());
  for (Eigen::Index k = 0; k < stacked.cols(); ++k)
    out.col(k) = singularValues(Eigen::Map<const Eigen::MatrixXcd>(stacked.col(k).data(), p, m));
  return out;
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
