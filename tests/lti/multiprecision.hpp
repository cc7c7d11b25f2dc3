#pragma once
// Independent references in 50-digit arithmetic (Boost.Multiprecision, header-only in Debian's
// libboost-dev): the roots of a real polynomial by the Durand-Kerner iteration, and bisection.
// Nothing here shares code with the library under test.

#include <complex>
#include <functional>
#include <vector>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/cpp_complex.hpp>

namespace vmc::testing {

using Mp = boost::multiprecision::cpp_bin_float_50;
using MpComplex = boost::multiprecision::cpp_complex_50;

/// All roots of sum_k c[k] s^k (c.back() != 0), rounded to double at the end.
inline std::vector<std::complex<double>> exactRoots(const std::vector<Mp>& c) {
  const int n = static_cast<int>(c.size()) - 1;
  Mp bound = 0;  // Cauchy's bound on |root|: a circle that encloses every root
  for (int k = 0; k < n; ++k) bound = std::max(bound, Mp(abs(c[k] / c[n])));
  bound += 1;
  std::vector<MpComplex> z(n);
  const MpComplex seed(Mp("0.4"), Mp("0.9"));  // the usual non-real, non-unit seed powers
  MpComplex power(1);
  for (int i = 0; i < n; ++i, power *= seed) z[i] = power * bound;
  for (int it = 0; it < 2000; ++it) {
    Mp largest = 0;
    for (int i = 0; i < n; ++i) {
      MpComplex value(c[n]);
      for (int k = n - 1; k >= 0; --k) value = value * z[i] + MpComplex(c[k]);
      MpComplex den(c[n]);
      for (int j = 0; j < n; ++j)
        if (j != i) den *= (z[i] - z[j]);
      const MpComplex step = value / den;
      z[i] -= step;
      largest = std::max(largest, Mp(abs(step) / (abs(z[i]) + 1)));
    }
    if (largest < Mp("1e-45")) break;
  }
  std::vector<std::complex<double>> out;
  for (const MpComplex& r : z) out.emplace_back(static_cast<double>(r.real()), static_cast<double>(r.imag()));
  return out;
}

/// The point in [a, b] where f changes sign, to 40 digits.
inline Mp bisect(const std::function<Mp(const Mp&)>& f, Mp a, Mp b) {
  const bool negative_at_a = f(a) < 0;
  for (int it = 0; it < 200; ++it) {
    const Mp mid = (a + b) / 2;
    ((f(mid) < 0) == negative_at_a ? a : b) = mid;
  }
  return (a + b) / 2;
}

/// Chapter-8 characteristic quartic of CL' (corrected 8.9), ascending, from the double parameters.
inline std::vector<Mp> chapterEightQuartic(double ks, double wn, double zn, double mr, double zv, double wv) {
  const Mp m(mr), kv = Mp(mr) * Mp(wv) * Mp(wv), bv = Mp(2) * Mp(zv) * Mp(wv) * Mp(mr);
  const Mp a = Mp(2) * Mp(zn) * Mp(wn), w2 = Mp(wn) * Mp(wn);
  return {w2 * kv, a * kv + w2 * bv, m * w2 + a * bv + Mp(ks), a * m, m};
}

/// Its Hurwitz determinant a3 a2 a1 - a1^2 a4 - a3^2 a0: > 0 iff stable (all a_i > 0).
inline Mp hurwitzDeterminant(const std::vector<Mp>& c) {
  return c[3] * c[2] * c[1] - c[1] * c[1] * c[4] - c[3] * c[3] * c[0];
}

}  // namespace vmc::testing
