// Tests of positiveSignChanges (lti/on_axis_polynomials.hpp): the sign changes on x > 0 of
// polynomials built from known roots, against those roots, and against the companion-matrix route
// (positiveRealRoots) on random ones.

#include "lti/on_axis_polynomials.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace vmc {
namespace {

/// c * prod (x - r_i) * prod (x^2 - 2 Re z x + |z|^2).
Polynomial fromRoots(double c, const std::vector<double>& real, const std::vector<Complex>& pairs = {}) {
  Polynomial p{c};
  for (double r : real) p *= Polynomial{-r, 1.0};
  for (const Complex& z : pairs) p *= Polynomial{std::norm(z), -2.0 * z.real(), 1.0};
  return p;
}

void expectRoots(const std::vector<double>& got, std::vector<double> expected, double rel) {
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], rel * expected[i]) << "root " << i;
}

TEST(PositiveSignChanges, FindsThePositiveSimpleRootsOnly) {
  // Positive roots over six decades, negative roots and a complex pair that must not appear.
  const Polynomial p = fromRoots(-2.5, {1e-3, 0.7, 3.0, 250.0, -1.0, -40.0}, {Complex(0.5, 2.0)});
  expectRoots(positiveSignChanges(p), {1e-3, 0.7, 3.0, 250.0}, 1e-13);
}

TEST(PositiveSignChanges, SeparatesCloseRootsAndKeepsTangenciesAtTheirRoot) {
  // Two roots 1e-6 apart are both sign changes; a double root is a tangency, a triple one a crossing.
  expectRoots(positiveSignChanges(fromRoots(1.0, {2.0, 2.000002, 5.0})), {2.0, 2.000002, 5.0}, 1e-9);
  // In floating point a double root is a tangency only to within round-off: p may dip below 0 next to
  // it, and then the dip's two ends are reported, within sqrt(eps) of the root (candidates either way).
  const std::vector<double> tangent = positiveSignChanges(fromRoots(1.0, {0.3, 4.0, 4.0}));
  ASSERT_FALSE(tangent.empty());
  EXPECT_NEAR(tangent.front(), 0.3, 1e-13);
  EXPECT_TRUE(tangent.size() == 1 || tangent.size() == 3) << tangent.size();
  for (size_t i = 1; i < tangent.size(); ++i) EXPECT_NEAR(tangent[i], 4.0, 4.0 * 1e-7);
  const std::vector<double> triple = positiveSignChanges(fromRoots(1.0, {1.5, 1.5, 1.5, 9.0}));
  ASSERT_FALSE(triple.empty());
  EXPECT_NEAR(triple.front(), 1.5, 1e-4);  // a triple root is known to eps^(1/3) at best
  EXPECT_NEAR(triple.back(), 9.0, 1e-12);
}

TEST(PositiveSignChanges, RootsAtZeroAndConstantsAreNotPositiveRoots) {
  expectRoots(positiveSignChanges(Polynomial{0.0, 0.0, -6.0, 1.0}), {6.0}, 1e-15);  // x^2 (x - 6)
  EXPECT_TRUE(positiveSignChanges(Polynomial{3.0}).empty());
  EXPECT_TRUE(positiveSignChanges(Polynomial{}).empty());
  EXPECT_TRUE(positiveSignChanges(Polynomial{1.0, 0.0, 1.0}).empty());  // 1 + x^2
}

TEST(PositiveSignChanges, AgreesWithTheCompanionMatrixOnRandomPolynomials) {
  std::mt19937 rng(20261219);
  std::uniform_real_distribution<double> log_root(-3.0, 3.0), sign(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> real;
    const int n_real = 1 + trial % 5;
    for (int i = 0; i < n_real; ++i) real.push_back((sign(rng) < 0.3 ? 1.0 : -1.0) * std::pow(10.0, log_root(rng)));
    std::vector<Complex> pairs;
    if (trial % 2) pairs.emplace_back(std::pow(10.0, log_root(rng)) * sign(rng), std::pow(10.0, log_root(rng)));
    const Polynomial p = fromRoots(sign(rng) < 0 ? -1.7 : 0.9, real, pairs);
    std::vector<double> expected;
    for (double r : real)
      if (r > 0.0) expected.push_back(r);
    std::sort(expected.begin(), expected.end());
    // Roots closer than 1e-6 relative are left out: companion eigenvalues and sign changes both
    // resolve them only to about sqrt(eps).
    bool separated = true;
    for (size_t i = 1; i < expected.size(); ++i) separated &= expected[i] - expected[i - 1] > 1e-6 * expected[i];
    if (!separated) continue;
    const std::vector<double> got = positiveSignChanges(p), companion = positiveRealRoots(p);
    ASSERT_EQ(got.size(), expected.size()) << "trial " << trial;
    ASSERT_EQ(companion.size(), expected.size()) << "trial " << trial;
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_NEAR(got[i], expected[i], 1e-10 * expected[i]) << "trial " << trial;
      EXPECT_NEAR(got[i], companion[i], 1e-10 * expected[i]) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace vmc
