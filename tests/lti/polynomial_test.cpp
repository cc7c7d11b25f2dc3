// Tests of vmc::Polynomial: coefficient arithmetic against hand expansions, Horner evaluation,
// roots, Euclidean division, derivative and trimming.

#include "lti/polynomial.hpp"

#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "lti_test_support.hpp"

namespace vmc {
namespace {

using lti_test::expectSameRoots;

// Small integer coefficients make every product and sum below exact in binary floating point,
// so these comparisons are exact (operator== compares coefficient vectors bit for bit).

TEST(Polynomial, StoresAscendingCoefficients) {
  const Polynomial p{1.0, 2.0, 3.0};  // 1 + 2 s + 3 s^2
  EXPECT_EQ(p.degree(), 2);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[1], 2.0);
  EXPECT_EQ(p[2], 3.0);
  EXPECT_EQ(p.leading(), 3.0);
  // Beyond the stored range the coefficients are zero, on both sides.
  EXPECT_EQ(p[3], 0.0);
  EXPECT_EQ(p[-1], 0.0);
  EXPECT_EQ(Polynomial::s(), (Polynomial{0.0, 1.0}));
  EXPECT_EQ(Polynomial::constant(4.0).degree(), 0);
}

TEST(Polynomial, ZeroPolynomialHasDegreeMinusOne) {
  EXPECT_EQ(Polynomial().degree(), -1);
  EXPECT_TRUE(Polynomial().isZero());
  // Explicit zeros are trimmed away completely.
  const Polynomial zeros{0.0, 0.0, 0.0};
  EXPECT_TRUE(zeros.isZero());
  EXPECT_EQ(zeros.degree(), -1);
  EXPECT_EQ(zeros.leading(), 0.0);
}

TEST(Polynomial, TrimsLeadingZeros) {
  const Polynomial p{1.0, 2.0, 0.0, 0.0};
  EXPECT_EQ(p.degree(), 1);
  EXPECT_EQ(p.leading(), 2.0);
  EXPECT_EQ(p.coefficients().size(), 2u);
}

TEST(Polynomial, SubtractionCancellingTheLeadingTermLowersTheDegree) {
  // (s^2 + 1) - s^2 = 1: degree 0, not a degree-2 polynomial with a zero leading coefficient.
  const Polynomial difference = Polynomial{1.0, 0.0, 1.0} - Polynomial{0.0, 0.0, 1.0};
  EXPECT_EQ(difference.degree(), 0);
  EXPECT_EQ(difference, Polynomial{1.0});
  EXPECT_EQ(difference.leading(), 1.0);

  const Polynomial p{3.0, -1.0, 2.0};
  EXPECT_TRUE((p - p).isZero());
  EXPECT_EQ((p + (-p)).degree(), -1);
}

TEST(Polynomial, AdditionMatchesHandSum) {
  // (1 + 2 s + 3 s^2) + (4 + 5 s) = 5 + 7 s + 3 s^2
  EXPECT_EQ((Polynomial{1.0, 2.0, 3.0} + Polynomial{4.0, 5.0}), (Polynomial{5.0, 7.0, 3.0}));
  // Order of the operands, and the shorter one on the left.
  EXPECT_EQ((Polynomial{4.0, 5.0} + Polynomial{1.0, 2.0, 3.0}), (Polynomial{5.0, 7.0, 3.0}));
  // (1 + 2 s + 3 s^2) - (4 + 5 s) = -3 - 3 s + 3 s^2
  EXPECT_EQ((Polynomial{1.0, 2.0, 3.0} - Polynomial{4.0, 5.0}), (Polynomial{-3.0, -3.0, 3.0}));
  // Adding the zero polynomial changes nothing.
  EXPECT_EQ((Polynomial{1.0, 2.0} + Polynomial()), (Polynomial{1.0, 2.0}));
}

TEST(Polynomial, MultiplicationMatchesHandExpansion) {
  // (1 + 2 s)(3 - s + s^2) = 3 - s + s^2 + 6 s - 2 s^2 + 2 s^3 = 3 + 5 s - s^2 + 2 s^3
  EXPECT_EQ((Polynomial{1.0, 2.0} * Polynomial{3.0, -1.0, 1.0}), (Polynomial{3.0, 5.0, -1.0, 2.0}));
  // (s - 1)(s + 1) = s^2 - 1
  EXPECT_EQ((Polynomial{-1.0, 1.0} * Polynomial{1.0, 1.0}), (Polynomial{-1.0, 0.0, 1.0}));
  // (1 + s)^3 = 1 + 3 s + 3 s^2 + s^3
  const Polynomial one_plus_s{1.0, 1.0};
  EXPECT_EQ(one_plus_s * one_plus_s * one_plus_s, (Polynomial{1.0, 3.0, 3.0, 1.0}));
  // In-place form agrees with the binary operator.
  Polynomial p{1.0, 2.0};
  p *= Polynomial{3.0, -1.0, 1.0};
  EXPECT_EQ(p, (Polynomial{3.0, 5.0, -1.0, 2.0}));
}

TEST(Polynomial, ScalarAndZeroProducts) {
  EXPECT_EQ((2.0 * Polynomial{1.0, -3.0, 0.5}), (Polynomial{2.0, -6.0, 1.0}));
  EXPECT_TRUE((0.0 * Polynomial{1.0, 2.0}).isZero());
  EXPECT_TRUE((Polynomial{1.0, 2.0} * Polynomial()).isZero());
  EXPECT_TRUE((Polynomial() * Polynomial{1.0, 2.0}).isZero());
  EXPECT_EQ((-Polynomial{1.0, -2.0}), (Polynomial{-1.0, 2.0}));
}

TEST(Polynomial, EvaluatesAtRealAndComplexPoints) {
  const Polynomial p{1.0, 2.0, 3.0};  // 1 + 2 s + 3 s^2
  EXPECT_DOUBLE_EQ(p(2.0), 17.0);     // 1 + 4 + 12
  EXPECT_DOUBLE_EQ(p(0.0), 1.0);
  // s = 1 + 2j: s^2 = -3 + 4j, so p = 1 + (2 + 4j) + (-9 + 12j) = -6 + 16j.
  const Complex value = p(Complex(1.0, 2.0));
  EXPECT_DOUBLE_EQ(value.real(), -6.0);
  EXPECT_DOUBLE_EQ(value.imag(), 16.0);
  // s^2 + 1 vanishes at s = +-j.
  const Polynomial q{1.0, 0.0, 1.0};
  EXPECT_EQ(q(Complex(0.0, 1.0)), Complex(0.0, 0.0));
  EXPECT_EQ(q(Complex(0.0, -1.0)), Complex(0.0, 0.0));
  // The zero polynomial is zero everywhere.
  EXPECT_EQ(Polynomial()(Complex(1.5, -0.5)), Complex(0.0, 0.0));
}

TEST(Polynomial, EvaluationAgreesWithExplicitPowerSum) {
  // Horner evaluation versus the defining sum c_k s^k at random complex points; the two orders
  // of summation differ only by round-off, which for degree 6 and |s| <= 3 is far below 1e-12.
  std::mt19937 rng(11);
  const Polynomial p = lti_test::randomPolynomial(rng, 6);
  for (const Complex& s : lti_test::randomComplexPoints(rng, 20)) {
    Complex sum = 0.0;
    for (int k = 0; k <= p.degree(); ++k) sum += p[k] * std::pow(s, k);
    EXPECT_LT(lti_test::relativeError(p(s), sum), 1e-12) << "s = " << s;
  }
}

TEST(Polynomial, DerivativeMatchesHandDerivative) {
  // d/ds (5 + 3 s - 2 s^2 + 4 s^3) = 3 - 4 s + 12 s^2
  EXPECT_EQ((Polynomial{5.0, 3.0, -2.0, 4.0}).derivative(), (Polynomial{3.0, -4.0, 12.0}));
  EXPECT_EQ((Polynomial{0.0, 7.0}).derivative(), Polynomial{7.0});
  EXPECT_TRUE(Polynomial{5.0}.derivative().isZero());
  EXPECT_TRUE(Polynomial().derivative().isZero());
}

TEST(Polynomial, FromRootsBuildsTheMonicProduct) {
  // (s - 1)(s - 2) = s^2 - 3 s + 2
  EXPECT_EQ(Polynomial::fromRoots({1.0, 2.0}), (Polynomial{2.0, -3.0, 1.0}));
  // (s - (1 + 2j))(s - (1 - 2j)) = s^2 - 2 s + 5
  EXPECT_EQ(Polynomial::fromRoots({Complex(1.0, 2.0), Complex(1.0, -2.0)}), (Polynomial{5.0, -2.0, 1.0}));
  // s^2 (s + 3) = s^3 + 3 s^2
  EXPECT_EQ(Polynomial::fromRoots({0.0, 0.0, -3.0}), (Polynomial{0.0, 0.0, 3.0, 1.0}));
  // No roots: the constant 1.
  EXPECT_EQ(Polynomial::fromRoots({}), Polynomial{1.0});
}

// Simple, well-separated roots of a degree <= 6 polynomial with O(1) coefficients are computed
// by the companion-matrix eigenvalues to ~1e-14 relative; 1e-10 leaves a wide margin without
// admitting a wrong root (the closest pair of expected roots below is 0.5 apart).
constexpr double kSimpleRootTol = 1e-10;

TEST(Polynomial, RootsOfRealRoots) {
  const std::vector<Complex> roots{-1.0, -2.0, -3.0, 4.0, 0.5};
  expectSameRoots(Polynomial::fromRoots(roots).roots(), roots, kSimpleRootTol);
}

TEST(Polynomial, RootsOfComplexConjugatePairs) {
  const std::vector<Complex> roots{Complex(-1.0, 2.0), Complex(-1.0, -2.0), Complex(3.0, 0.5), Complex(3.0, -0.5),
                                   -4.0};
  const std::vector<Complex> computed = Polynomial::fromRoots(roots).roots();
  expectSameRoots(computed, roots, kSimpleRootTol);
}

TEST(Polynomial, RootsDoNotDependOnTheLeadingCoefficient) {
  const std::vector<Complex> roots{Complex(-0.5, 1.5), Complex(-0.5, -1.5), 2.0};
  expectSameRoots((-7.5 * Polynomial::fromRoots(roots)).roots(), roots, kSimpleRootTol);
}

TEST(Polynomial, RepeatedRootAtZeroIsSplitOffExactly) {
  // s^3 (s + 1)(s - 2): the triple root at 0 would only come out of the companion matrix to
  // ~eps^(1/3) ~ 6e-6; it must instead be exactly zero.
  const Polynomial p = Polynomial::fromRoots({0.0, 0.0, 0.0, -1.0, 2.0});
  ASSERT_EQ(p[0], 0.0);
  const std::vector<Complex> computed = p.roots();
  ASSERT_EQ(computed.size(), 5u);
  int exact_zeros = 0;
  for (const Complex& r : computed)
    if (r == Complex(0.0, 0.0)) ++exact_zeros;
  EXPECT_EQ(exact_zeros, 3);
  expectSameRoots(computed, {0.0, 0.0, 0.0, -1.0, 2.0}, kSimpleRootTol);
}

TEST(Polynomial, RootsOfPureMonomialAreAllZero) {
  // s^4: nothing left for the companion matrix.
  const std::vector<Complex> computed = (Polynomial{0.0, 0.0, 0.0, 0.0, 2.0}).roots();
  ASSERT_EQ(computed.size(), 4u);
  for (const Complex& r : computed) EXPECT_EQ(r, Complex(0.0, 0.0));
}

TEST(Polynomial, ConstantsHaveNoRoots) {
  EXPECT_TRUE(Polynomial{3.0}.roots().empty());
  EXPECT_TRUE(Polynomial().roots().empty());
}

TEST(Polynomial, DivideExactQuotients) {
  Polynomial q, r;
  // (s^3 - 1) / (s - 1) = s^2 + s + 1, remainder 0.
  (Polynomial{-1.0, 0.0, 0.0, 1.0}).divide(Polynomial{-1.0, 1.0}, q, r);
  EXPECT_EQ(q, (Polynomial{1.0, 1.0, 1.0}));
  EXPECT_TRUE(r.isZero());
  // (s^2 + 1) / (s + 1) = (s - 1) remainder 2.
  (Polynomial{1.0, 0.0, 1.0}).divide(Polynomial{1.0, 1.0}, q, r);
  EXPECT_EQ(q, (Polynomial{-1.0, 1.0}));
  EXPECT_EQ(r, Polynomial{2.0});
  // (4 s^2 + 2) / 2 = 2 s^2 + 1, and a constant divisor leaves no remainder.
  (Polynomial{2.0, 0.0, 4.0}).divide(Polynomial{2.0}, q, r);
  EXPECT_EQ(q, (Polynomial{1.0, 0.0, 2.0}));
  EXPECT_TRUE(r.isZero());
}

TEST(Polynomial, DivideByHigherDegreeGivesZeroQuotient) {
  Polynomial q, r;
  const Polynomial p{1.0, 2.0};
  p.divide(Polynomial{1.0, 0.0, 1.0}, q, r);
  EXPECT_TRUE(q.isZero());
  EXPECT_EQ(r, p);
}

TEST(Polynomial, DivideSatisfiesTheDivisionIdentity) {
  // Random dividends and divisors: quotient * divisor + remainder must rebuild the dividend, with
  // deg(remainder) < deg(divisor). Divisors are monic-ish with |lead| >= 0.5 and the quotient
  // stays O(1..100), so the identity holds to a few hundred ulps of the largest coefficient.
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 30; ++trial) {
    const int deg_p = 1 + trial % 7;
    const int deg_d = 1 + (trial / 7) % 4;
    const Polynomial p = lti_test::randomPolynomial(rng, deg_p);
    const Polynomial d = lti_test::randomPolynomial(rng, deg_d);
    Polynomial q, r;
    p.divide(d, q, r);
    EXPECT_LT(r.degree(), d.degree()) << "trial " << trial;
    EXPECT_EQ(q.degree(), std::max(deg_p - deg_d, -1)) << "trial " << trial;
    const Polynomial rebuilt = q * d + r;
    const double scale = std::max({p.maxAbsCoefficient(), (q * d).maxAbsCoefficient(), r.maxAbsCoefficient()});
    for (int k = 0; k <= std::max(p.degree(), rebuilt.degree()); ++k)
      EXPECT_NEAR(rebuilt[k], p[k], 1e-12 * scale) << "trial " << trial << ", coefficient " << k;
  }
}

TEST(Polynomial, DivideByZeroThrows) {
  Polynomial q, r;
  EXPECT_THROW((Polynomial{1.0, 1.0}).divide(Polynomial(), q, r), std::invalid_argument);
}

TEST(Polynomial, ApproxEqualUsesRelativeTolerance) {
  const Polynomial a{1.0, 2.0, 1000.0};
  // 1e-10 absolute on a polynomial of scale 1000 is 1e-13 relative: equal at 1e-12 ...
  EXPECT_TRUE(a.approxEqual(Polynomial{1.0 + 1e-10, 2.0, 1000.0}, 1e-12));
  // ... but 1e-6 absolute is 1e-9 relative: not equal at 1e-12.
  EXPECT_FALSE(a.approxEqual(Polynomial{1.0 + 1e-6, 2.0, 1000.0}, 1e-12));
  // A different degree is a difference in the top coefficient.
  EXPECT_FALSE(a.approxEqual(Polynomial{1.0, 2.0, 1000.0, 1.0}, 1e-12));
  EXPECT_TRUE(Polynomial().approxEqual(Polynomial()));
}

TEST(Polynomial, MaxAbsCoefficient) {
  EXPECT_EQ((Polynomial{1.0, -7.0, 3.0}).maxAbsCoefficient(), 7.0);
  EXPECT_EQ(Polynomial().maxAbsCoefficient(), 0.0);
}

}  // namespace
}  // namespace vmc
