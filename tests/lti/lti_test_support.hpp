#pragma once
// Small helpers shared by the LTI tests: random points and systems, and tolerant comparisons.
// Everything is inline so the header can be included by several translation units of the same
// test executable.

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "lti/polynomial.hpp"
#include "lti/state_space.hpp"

namespace vmc::lti_test {

/// Relative distance |a - b| / max(|a|, |b|, floor); floor avoids dividing by ~0.
inline double relativeError(Complex a, Complex b, double floor = 1e-300) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), floor});
}

/// Matrix version, in the Frobenius norm.
inline double relativeError(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, double floor = 1e-300) {
  return (a - b).norm() / std::max({a.norm(), b.norm(), floor});
}

/// Complex points in the annulus 0.3 <= |s| <= 3 at random angles: away from the origin so that
/// relative comparisons are meaningful, and in the range where the test polynomials are well scaled.
inline std::vector<Complex> randomComplexPoints(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> radius(0.3, 3.0), angle(-M_PI, M_PI);
  std::vector<Complex> points;
  for (int i = 0; i < count; ++i) points.push_back(std::polar(radius(rng), angle(rng)));
  return points;
}

inline Eigen::MatrixXd randomMatrix(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = normal(rng);
  return m;
}

/// A random system whose A is shifted left by more than its spectral norm, so every eigenvalue
/// has real part < -0.5 (a cheap guarantee of stability that does not depend on the seed).
inline StateSpace randomStableSystem(std::mt19937& rng, int states, int inputs, int outputs) {
  StateSpace sys;
  const Eigen::MatrixXd m = randomMatrix(rng, states, states);
  const double norm2 = states > 0 ? Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues()(0) : 0.0;
  sys.A = m - (norm2 + 0.5) * Eigen::MatrixXd::Identity(states, states);
  sys.B = randomMatrix(rng, states, inputs);
  sys.C = randomMatrix(rng, outputs, states);
  sys.D = randomMatrix(rng, outputs, inputs);
  return sys;
}

/// Random polynomial of exact degree n with coefficients in [-2, 2] and a leading coefficient
/// bounded away from zero (so that the degree, and the scale of the roots, are well defined).
inline Polynomial randomPolynomial(std::mt19937& rng, int degree) {
  std::uniform_real_distribution<double> coeff(-2.0, 2.0), lead(0.5, 2.0);
  std::vector<double> c(degree + 1);
  for (int k = 0; k < degree; ++k) c[k] = coeff(rng);
  c[degree] = (rng() % 2 ? 1.0 : -1.0) * lead(rng);
  return Polynomial(c);
}

/// Multiset comparison of root lists: each expected root is paired with the nearest unused
/// computed root, and the pair must agree to tol * max(1, |expected|). With well-separated
/// expected roots (separation >> tol) this is equivalent to comparing the two sorted lists, but
/// does not depend on how round-off orders conjugate pairs or equal real parts.
inline void expectSameRoots(const std::vector<Complex>& computed, const std::vector<Complex>& expected, double tol,
                            const std::string& what = "") {
  ASSERT_EQ(computed.size(), expected.size()) << what;
  std::vector<bool> used(computed.size(), false);
  for (const Complex& e : expected) {
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < computed.size(); ++i) {
      if (used[i]) continue;
      const double d = std::abs(computed[i] - e);
      if (d < best_distance) {
        best_distance = d;
        best = static_cast<int>(i);
      }
    }
    ASSERT_GE(best, 0) << what;
    used[best] = true;
    EXPECT_LE(best_distance, tol * std::max(1.0, std::abs(e)))
        << what << ": expected root " << e << ", nearest computed " << computed[best];
  }
}

}  // namespace vmc::lti_test
