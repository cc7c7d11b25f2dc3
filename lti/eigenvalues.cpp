#include "lti/eigenvalues.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include <stdexcept>

#include <Eigen/Eigenvalues>

#ifdef VMC_HAVE_LAPACKE
#include <lapacke.h>
#endif

namespace vmc {

namespace {
using LongComplex = std::complex<long double>;
using LongComplexMatrix = Eigen::Matrix<LongComplex, Eigen::Dynamic, Eigen::Dynamic>;

constexpr long double kLongEps = std::numeric_limits<long double>::epsilon();

/// Distance from eigs[i] to the nearest other entry (|eigs[i]| when it is alone), the Newton guard.
double nearestNeighbour(const Eigen::VectorXcd& eigs, int i) {
  double d = std::max(std::abs(eigs[i]), 1e-300);
  for (int j = 0; j < eigs.size(); ++j)
    if (j != i) d = std::min(d, std::abs(eigs[i] - eigs[j]));
  return d;
}

/// Newton on det(sI - A) as described in the header; returns the estimate when refused.
Complex polishEigenvalue(const LongComplexMatrix& a, Complex estimate, double guard) {
  const int n = static_cast<int>(a.rows());
  LongComplex s(estimate.real(), estimate.imag());
  const LongComplex start = s;
  const LongComplexMatrix identity = LongComplexMatrix::Identity(n, n);
  for (int it = 0; it < 12; ++it) {
    LongComplexMatrix shifted = -a;
    shifted.diagonal().array() += s;
    const Eigen::PartialPivLU<LongComplexMatrix> lu(shifted);
    const LongComplex trace = lu.solve(identity).trace();
    if (trace == LongComplex(0.0L) || !std::isfinite(std::abs(trace))) break;  // s is (numerically) exact
    const LongComplex step = 1.0L / trace;
    s -= step;
    if (std::abs(s - start) > 0.25L * guard) return estimate;
    if (std::abs(step) <= 8.0L * kLongEps * std::abs(s)) break;
  }
  return {static_cast<double>(s.real()), static_cast<double>(s.imag())};
}
}  // namespace

Eigen::VectorXd balancingScales(const Eigen::MatrixXd& a) {
  // LAPACK dgebal's scaling loop (radix 2, convergence factor 0.95), without the permutations.
  const int n = static_cast<int>(a.rows());
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  Eigen::MatrixXd m = a;
  for (bool converged = false; !converged;) {
    converged = true;
    for (int i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (int j = 0; j < n; ++j)
        if (j != i) c += std::abs(m(j, i)), r += std::abs(m(i, j));
      if (c == 0.0 || r == 0.0) continue;
      double g = r / 2.0, f = 1.0;
      const double s = c + r;
      while (c < g) f *= 2.0, c *= 4.0;
      g = r * 2.0;
      while (c >= g) f /= 2.0, c /= 4.0;
      if ((c + r) / f < 0.95 * s) {
        converged = false;
        d[i] *= f;
        m.row(i) /= f;
        m.col(i) *= f;
      }
    }
  }
  return d;
}

Eigen::VectorXcd balancedEigenvalues(const Eigen::MatrixXd& a) {
  if (a.rows() == 0) return {};
  const Eigen::VectorXd d = balancingScales(a);
  const Eigen::MatrixXd balanced = d.cwiseInverse().asDiagonal() * a * d.asDiagonal();
  return Eigen::EigenSolver<Eigen::MatrixXd>(balanced, false).eigenvalues();
}

std::vector<Complex> balancedEigenvaluesList(const Eigen::MatrixXd& a) {
  const Eigen::VectorXcd e = balancedEigenvalues(a);
  return {e.data(), e.data() + e.size()};
}

std::vector<Complex> polishEach(const Eigen::VectorXcd& eigs, const std::function<Complex(Complex, double)>& polish) {
  const int n = static_cast<int>(eigs.size());
  std::vector<Complex> result(eigs.data(), eigs.data() + n);
  std::vector<bool> done(n, false);
  for (int i = 0; i < n; ++i) {
    if (done[i]) continue;
    Complex polished = polish(eigs[i], nearestNeighbour(eigs, i));
    if (eigs[i].imag() == 0.0) polished = Complex(polished.real(), 0.0);
    result[i] = polished;
    done[i] = true;
    if (eigs[i].imag() == 0.0) continue;
    for (int j = i + 1; j < n; ++j)  // the conjugate partner: exactly the conjugate
      if (!done[j] && eigs[j] == std::conj(eigs[i])) {
        result[j] = std::conj(polished);
        done[j] = true;
        break;
      }
  }
  return result;
}

std::vector<Complex> accurateEigenvalues(const Eigen::MatrixXd& a) {
  if (a.rows() == 0) return {};
  const Eigen::VectorXd d = balancingScales(a);
  const Eigen::MatrixXd balanced = d.cwiseInverse().asDiagonal() * a * d.asDiagonal();
  const Eigen::VectorXcd eigs = Eigen::EigenSolver<Eigen::MatrixXd>(balanced, false).eigenvalues();
  // Polish on the balanced matrix: an exact similarity of A (powers of 2), better scaled for LU.
  const LongComplexMatrix along = balanced.cast<long double>().cast<LongComplex>();
  return polishEach(eigs, [&along](Complex e, double guard) { return polishEigenvalue(along, e, guard); });
}

GeneralizedEigenvalues generalizedEigenvalues(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const int n = static_cast<int>(a.rows());
  GeneralizedEigenvalues out{Eigen::VectorXcd(n), Eigen::VectorXd(n)};
  if (n == 0) return out;
#ifdef VMC_HAVE_LAPACKE
  Eigen::MatrixXd wa = a, wb = b;  // overwritten
  Eigen::VectorXd alphar(n), alphai(n), lscale(n), rscale(n), rconde(n), rcondv(n);
  lapack_int ilo = 0, ihi = 0;
  double abnrm = 0.0, bbnrm = 0.0;
  const lapack_int info = LAPACKE_dggevx(LAPACK_COL_MAJOR, 'B', 'N', 'N', 'N', n, wa.data(), n, wb.data(), n,
                                         alphar.data(), alphai.data(), out.betas.data(), nullptr, 1, nullptr, 1,
                                         &ilo, &ihi, lscale.data(), rscale.data(), &abnrm, &bbnrm, rconde.data(),
                                         rcondv.data());
  if (info != 0) throw std::runtime_error("generalised eigenvalues: LAPACK dggevx failed (info " + std::to_string(info) + ")");
  for (int i = 0; i < n; ++i) out.alphas[i] = Complex(alphar[i], alphai[i]);
#else
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> solver(a, b, false);
  if (solver.info() != Eigen::Success) throw std::runtime_error("generalised eigenvalues: the QZ iteration did not converge");
  out.alphas = solver.alphas();
  out.betas = solver.betas();
#endif
  return out;
}

Complex polishRoot(const Polynomial& p, Complex estimate, double guard_distance) {
  const std::vector<double>& c = p.coefficients();
  if (c.size() < 2) return estimate;
  LongComplex s(estimate.real(), estimate.imag());
  const LongComplex start = s;
  for (int it = 0; it < 20; ++it) {
    LongComplex value = static_cast<long double>(c.back()), slope = 0.0L;
    for (size_t k = c.size() - 1; k-- > 0;) {
      slope = slope * s + value;
      value = value * s + static_cast<long double>(c[k]);
    }
    if (value == LongComplex(0.0L)) break;
    if (slope == LongComplex(0.0L)) return estimate;
    // value / slope and the tests below in squared magnitudes: the library's complex division and
    // hypot for long double (overflow-safe, which these O(1)-scaled roots do not need) were a
    // tenth of a chapter-8 analysis.
    const LongComplex step = value * std::conj(slope) / std::norm(slope);
    s -= step;
    const long double guard = 0.25L * guard_distance, tolerance = 8.0L * kLongEps;
    if (std::norm(s - start) > guard * guard) return estimate;
    if (std::norm(step) <= tolerance * tolerance * std::norm(s)) break;
  }
  return {static_cast<double>(s.real()), static_cast<double>(s.imag())};
}

}  // namespace vmc
