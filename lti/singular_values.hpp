#pragma once
// Singular values of complex matrices: all of them (Householder bidiagonal reduction, then the
// dqds algorithm on the real bidiagonal), or only the largest (Hermitian eigenvalues).
//
// The reduction is LAPACK's zgebd2 (Golub & Kahan 1965) with Hermitian reflectors
// H = I - c v v^H, which leave singular values unchanged; only the moduli of the bidiagonal's
// entries are kept, because a complex bidiagonal has the singular values of its moduli (unitary
// diagonal scalings on either side make it real). dqds (Fernando & Parlett 1994, LAPACK dlasq1)
// then gives every value of the bidiagonal to high relative accuracy. zgesdd without vectors does
// the same two steps; written out here on split real/imaginary arrays the 12x12 reduction
// vectorises: 10^4 such matrices took 108-177 ms against zgesdd's 147-185 ms in the same processes
// (benchmark SingularValuesOnly12x12*; README, "Performance of the analysis").

#include <Eigen/Dense>

namespace vmc {

/// Singular values, largest first.
Eigen::VectorXd singularValues(const Eigen::Ref<const Eigen::MatrixXcd>& m);
/// Via the Hermitian eigenvalues of M^H M: accurate for the largest value, ~10x faster than an SVD.
double maxSingularValue(const Eigen::MatrixXcd& m);
double minSingularValue(const Eigen::MatrixXcd& m);

}  // namespace vmc
