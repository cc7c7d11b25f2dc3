#include "lti/singular_values.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#ifdef VMC_HAVE_LAPACKE
// dqds for a real bidiagonal (LAPACK); LAPACKE has no wrapper for it. lapack_int is int here.
extern "C" void dlasq1_(const int* n, double* d, double* e, double* work, int* info);
#endif

namespace vmc {

namespace {

/// Turns x (split into re, im; len entries) into the Householder vector v = x + e^{i arg x0} |x| e1
/// of H = I - c v v^H, for which H x = -e^{i arg x0} |x| e1; returns |x| and sets c = 2 / v^H v,
/// which is 1 / (|x| (|x| + |x0|)). A zero x gives c = 0 (H = I).
double makeReflector(double* re, double* im, int len, double& c) {
  double norm2 = 0.0;
  for (int k = 0; k < len; ++k) norm2 += re[k] * re[k] + im[k] * im[k];
  // Entries are at most sqrt(2) in modulus (the caller's scaling): the squares cannot overflow, and those
  // that underflow are below 1e-154 of the largest entry, inside the reduction's backward error.
  const double norm = std::sqrt(norm2);
  if (norm == 0.0) {
    c = 0.0;
    return 0.0;
  }
  const double head = std::hypot(re[0], im[0]);
  const double phase_re = head > 0.0 ? re[0] / head : 1.0, phase_im = head > 0.0 ? im[0] / head : 0.0;
  re[0] += phase_re * norm;  // no cancellation: v0 = x0 (1 + |x| / |x0|)
  im[0] += phase_im * norm;
  c = 1.0 / (norm * (norm + head));
  return norm;
}

/// A(:, j) -= c v (v^H A(:, j)) for the len trailing rows of columns j = 0..count-1 (stride ld).
void reflectColumnsFromTheLeft(const double* vr, const double* vi, double c, int len, double* ar, double* ai, int count,
                               int ld) {
  for (int j = 0; j < count; ++j, ar += ld, ai += ld) {
    double sr = 0.0, si = 0.0;  // v^H a
    for (int k = 0; k < len; ++k) {
      sr += vr[k] * ar[k] + vi[k] * ai[k];
      si += vr[k] * ai[k] - vi[k] * ar[k];
    }
    sr *= c, si *= c;
    for (int k = 0; k < len; ++k) {
      ar[k] -= sr * vr[k] - si * vi[k];
      ai[k] -= sr * vi[k] + si * vr[k];
    }
  }
}

/// A := A (I - c u u^H) on a rows x count block (stride ld): t = A u, then A(:, j) -= t c conj(u_j).
void reflectFromTheRight(const double* ur, const double* ui, double c, double* ar, double* ai, int rows, int count,
                         int ld, double* tr, double* ti) {
  std::fill(tr, tr + rows, 0.0);
  std::fill(ti, ti + rows, 0.0);
  for (int j = 0; j < count; ++j) {
    const double* colr = ar + j * ld;
    const double* coli = ai + j * ld;
    for (int k = 0; k < rows; ++k) {
      tr[k] += colr[k] * ur[j] - coli[k] * ui[j];
      ti[k] += colr[k] * ui[j] + coli[k] * ur[j];
    }
  }
  for (int j = 0; j < count; ++j) {
    double* colr = ar + j * ld;
    double* coli = ai + j * ld;
    const double wr = c * ur[j], wi = -c * ui[j];  // c conj(u_j)
    for (int k = 0; k < rows; ++k) {
      colr[k] -= tr[k] * wr - ti[k] * wi;
      coli[k] -= tr[k] * wi + ti[k] * wr;
    }
  }
}

/// The per-thread buffers of the reduction, grown to the largest shape seen.
struct Workspace {
  std::vector<double> re, im;    // the matrix, column-major, rows >= cols
  std::vector<double> ur, ui;    // a row's reflector
  std::vector<double> tr, ti;    // A u
  std::vector<double> d, e;      // the bidiagonal's moduli; e has n entries, dlasq1's workspace
  std::vector<double> dqds;      // dlasq1's 4n
  void resize(int rows, int cols) {
    const size_t n = static_cast<size_t>(rows) * static_cast<size_t>(cols);
    if (re.size() < n) re.resize(n), im.resize(n);
    if (ur.size() < static_cast<size_t>(cols)) ur.resize(cols), ui.resize(cols);
    if (tr.size() < static_cast<size_t>(rows)) tr.resize(rows), ti.resize(rows);
    if (d.size() < static_cast<size_t>(cols)) d.resize(cols), e.resize(cols);
    if (dqds.size() < 4 * static_cast<size_t>(cols)) dqds.resize(4 * static_cast<size_t>(cols));
  }
};

Workspace& workspace() {
  thread_local Workspace w;
  return w;
}

/// Copies m (or its adjoint, if wide) into the split arrays, scaled by 2^-exponent so that the
/// largest part is in [0.5, 1): the sums of squares can then not overflow (see makeReflector for
/// underflow), and the power of 2 makes the scaling exact. Returns the exponent.
int loadScaled(const Eigen::Ref<const Eigen::MatrixXcd>& m, bool tall, int rows, Workspace& w) {
  double largest = 0.0;
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      largest = std::max({largest, std::abs(m(i, j).real()), std::abs(m(i, j).imag())});
  int exponent = 0;  // frexp gives 0 for a zero matrix; the caller passes finite ones only
  std::frexp(largest, &exponent);
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      const size_t at = tall ? static_cast<size_t>(j * rows + i) : static_cast<size_t>(i * rows + j);
      w.re[at] = std::ldexp(m(i, j).real(), -exponent);
      w.im[at] = std::ldexp(tall ? m(i, j).imag() : -m(i, j).imag(), -exponent);
    }
  return exponent;
}

/// zgebd2's loop on the scaled split matrix (rows >= cols): column i's reflector from the left,
/// then row i's (right of the diagonal) from the right; the moduli into w.d and w.e.
void reduceToBidiagonal(Workspace& w, int rows, int cols) {
  double* re = w.re.data();
  double* im = w.im.data();
  for (int i = 0; i < cols; ++i) {
    double* vr = re + i * rows + i;
    double* vi = im + i * rows + i;
    double c = 0.0;
    w.d[i] = makeReflector(vr, vi, rows - i, c);
    reflectColumnsFromTheLeft(vr, vi, c, rows - i, vr + rows, vi + rows, cols - i - 1, rows);
    if (i + 1 == cols) return;
    const int width = cols - i - 1;
    for (int j = 0; j < width; ++j) {  // the row's adjoint: a column to reflect onto e1
      w.ur[j] = re[(i + 1 + j) * rows + i];
      w.ui[j] = -im[(i + 1 + j) * rows + i];
    }
    w.e[i] = makeReflector(w.ur.data(), w.ui.data(), width, c);
    const int below = (i + 1) * rows + i + 1;
    reflectFromTheRight(w.ur.data(), w.ui.data(), c, re + below, im + below, rows - i - 1, width, rows, w.tr.data(),
                        w.ti.data());
  }
}

/// The moduli of the upper bidiagonal B = U^H M V (unitary U, V; a wide matrix is reduced as its
/// adjoint) of m / 2^exponent into w.d (min(m, n) entries) and w.e (one fewer); returns exponent.
int scaledBidiagonalModuli(const Eigen::Ref<const Eigen::MatrixXcd>& m, Workspace& w) {
  const bool tall = m.rows() >= m.cols();
  const int rows = static_cast<int>(tall ? m.rows() : m.cols()), cols = static_cast<int>(tall ? m.cols() : m.rows());
  w.resize(rows, cols);
  const int exponent = loadScaled(m, tall, rows, w);
  reduceToBidiagonal(w, rows, cols);
  return exponent;
}

}  // namespace

Eigen::VectorXd singularValues(const Eigen::Ref<const Eigen::MatrixXcd>& m) {
  if (m.size() == 1) return Eigen::VectorXd::Constant(1, std::abs(m(0, 0)));
#ifdef VMC_HAVE_LAPACKE
  if (m.size() > 0 && m.allFinite()) {
    Workspace& w = workspace();
    const int exponent = scaledBidiagonalModuli(m, w);
    const int n = static_cast<int>(std::min(m.rows(), m.cols()));
    int info = 0;
    dlasq1_(&n, w.d.data(), w.e.data(), w.dqds.data(), &info);
    // Decreasing order; the scaling by a power of 2 undone exactly (per value: 2^exponent itself
    // overflows for entries near the largest double). Else (dqds did not converge,
    // never seen) the Jacobi SVD.
    if (info == 0)
      return Eigen::Map<const Eigen::VectorXd>(w.d.data(), n).unaryExpr([exponent](double v) { return std::ldexp(v, exponent); });
  }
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

}  // namespace vmc
