// Tests of vmc::TransferFunction: algebra checked pointwise against complex arithmetic on the
// values, exact denominators for shared-denominator sums (VM' = G VM - Z), cancellation of
// common factors, poles/zeros and relative degree.

#include "lti/transfer_function.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "lti_test_support.hpp"

namespace vmc {
namespace {

using lti_test::expectSameRoots;
using lti_test::randomComplexPoints;
using lti_test::randomPolynomial;
using lti_test::relativeError;

// Pointwise checks compare two evaluation orders of the same rational function at |s| in
// [0.3, 3] for polynomials of degree <= 4 with O(1) coefficients: both sides carry a few tens of
// ulps of round-off, amplified at worst by the conditioning of the sum. The tolerance 1e-10 is
// ~10^6 ulps, generous for round-off but far below any algebraic mistake (which gives O(1) errors).
constexpr double kPointwiseTol = 1e-10;

struct RandomPair {
  TransferFunction a, b;
};

// Random proper and improper pairs with unrelated denominators.
std::vector<RandomPair> randomPairs(std::mt19937& rng, int count) {
  std::vector<RandomPair> pairs;
  for (int i = 0; i < count; ++i) {
    const int da = 1 + i % 4, db = 1 + (i + 2) % 4;
    pairs.push_back({TransferFunction(randomPolynomial(rng, i % (da + 1)), randomPolynomial(rng, da)),
                     TransferFunction(randomPolynomial(rng, (i + 1) % (db + 2)), randomPolynomial(rng, db))});
  }
  return pairs;
}

TEST(TransferFunction, ZeroDenominatorThrows) {
  EXPECT_THROW(TransferFunction(Polynomial{1.0}, Polynomial()), std::invalid_argument);
  EXPECT_THROW(TransferFunction(Polynomial{1.0}, Polynomial{0.0, 0.0}), std::invalid_argument);
}

TEST(TransferFunction, DefaultIsZeroAndGainIsConstant) {
  const TransferFunction zero;
  EXPECT_EQ(zero(Complex(1.0, 2.0)), Complex(0.0, 0.0));
  const TransferFunction k = TransferFunction::gain(2.5);
  EXPECT_EQ(k(Complex(-3.0, 7.0)), Complex(2.5, 0.0));
  EXPECT_EQ(k.relativeDegree(), 0);
  const TransferFunction s = TransferFunction::s();
  EXPECT_EQ(s(Complex(0.5, -2.0)), Complex(0.5, -2.0));
}

TEST(TransferFunction, DcGainAndFrequencyValue) {
  // (3 s + 6) / (s^2 + 2 s + 4) at s = 0 is 6 / 4.
  const TransferFunction g(Polynomial{6.0, 3.0}, Polynomial{4.0, 2.0, 1.0});
  EXPECT_DOUBLE_EQ(g.dcGain(), 1.5);
  // 1 / (s + 1) at s = j is 1 / (1 + j) = (1 - j) / 2.
  const TransferFunction lag(Polynomial{1.0}, Polynomial{1.0, 1.0});
  const Complex value = lag.atFrequency(1.0);
  EXPECT_DOUBLE_EQ(value.real(), 0.5);
  EXPECT_DOUBLE_EQ(value.imag(), -0.5);
  // An integrator has an infinite DC gain.
  EXPECT_TRUE(std::isinf(TransferFunction(Polynomial{1.0}, Polynomial::s()).dcGain()));
}

TEST(TransferFunction, RelativeDegreeAndProperness) {
  const double b = 3.0, k = 40.0;
  // A damper-spring impedance b s + k is improper: relative degree -1.
  const TransferFunction vm(Polynomial{k, b}, Polynomial{1.0});
  EXPECT_EQ(vm.relativeDegree(), -1);
  EXPECT_FALSE(vm.isProper());
  EXPECT_EQ((b * TransferFunction::s() + TransferFunction::gain(k)).relativeDegree(), -1);

  const TransferFunction strictly(Polynomial{1.0}, Polynomial{1.0, 1.0, 1.0});
  EXPECT_EQ(strictly.relativeDegree(), 2);
  EXPECT_TRUE(strictly.isProper());
  const TransferFunction biproper(Polynomial{2.0, 1.0}, Polynomial{1.0, 1.0});
  EXPECT_EQ(biproper.relativeDegree(), 0);
  EXPECT_TRUE(biproper.isProper());
}

TEST(TransferFunction, PolesAndZeros) {
  // 2 (s + 1)(s - 3) / ((s + 2)(s^2 + 2 s + 5)): zeros -1, 3; poles -2, -1 +- 2j.
  const TransferFunction g(2.0 * Polynomial::fromRoots({-1.0, 3.0}), Polynomial{2.0, 1.0} * Polynomial{5.0, 2.0, 1.0});
  // Simple, well-separated roots of low-degree polynomials: see kSimpleRootTol in polynomial_test.
  expectSameRoots(g.zeros(), {-1.0, 3.0}, 1e-10, "zeros");
  expectSameRoots(g.poles(), {-2.0, Complex(-1.0, 2.0), Complex(-1.0, -2.0)}, 1e-10, "poles");
  // A constant numerator has no zeros.
  EXPECT_TRUE(TransferFunction(Polynomial{4.0}, Polynomial{1.0, 1.0}).zeros().empty());
}

TEST(TransferFunction, NormalizedMakesDenominatorMonicWithoutChangingValues) {
  const TransferFunction g(Polynomial{1.0, 4.0}, Polynomial{6.0, -2.0, 4.0});
  const TransferFunction n = g.normalized();
  EXPECT_DOUBLE_EQ(n.den().leading(), 1.0);
  EXPECT_EQ(n.den().degree(), 2);
  std::mt19937 rng(3);
  for (const Complex& s : randomComplexPoints(rng, 5)) EXPECT_LT(relativeError(n(s), g(s)), kPointwiseTol);
}

TEST(TransferFunction, SumDifferenceProductQuotientPointwise) {
  std::mt19937 rng(42);
  for (const RandomPair& pair : randomPairs(rng, 12)) {
    const TransferFunction& a = pair.a;
    const TransferFunction& b = pair.b;
    const TransferFunction sum = a + b, difference = a - b, product = a * b, quotient = a / b;
    for (const Complex& s : randomComplexPoints(rng, 6)) {
      const Complex as = a(s), bs = b(s);
      // A sum can cancel; its natural error scale is the size of the terms, not of the result.
      const double term_scale = std::abs(as) + std::abs(bs);
      EXPECT_LE(std::abs(sum(s) - (as + bs)), kPointwiseTol * term_scale) << "s = " << s;
      EXPECT_LE(std::abs(difference(s) - (as - bs)), kPointwiseTol * term_scale) << "s = " << s;
      EXPECT_LT(relativeError(product(s), as * bs), kPointwiseTol) << "s = " << s;
      EXPECT_LT(relativeError(quotient(s), as / bs), kPointwiseTol) << "s = " << s;
      EXPECT_LT(relativeError((-a)(s), -as), kPointwiseTol) << "s = " << s;
      EXPECT_LT(relativeError((2.5 * a)(s), 2.5 * as), kPointwiseTol) << "s = " << s;
      EXPECT_LT(relativeError(a.inverse()(s), 1.0 / as), kPointwiseTol) << "s = " << s;
    }
  }
}

TEST(TransferFunction, FeedbackPointwise) {
  std::mt19937 rng(7);
  for (const RandomPair& pair : randomPairs(rng, 12)) {
    const TransferFunction loop = feedback(pair.a, pair.b);
    for (const Complex& s : randomComplexPoints(rng, 6)) {
      const Complex as = pair.a(s), bs = pair.b(s);
      EXPECT_LT(relativeError(loop(s), as / (1.0 + as * bs)), kPointwiseTol) << "s = " << s;
    }
  }
}

TEST(TransferFunction, FeedbackClosedFormPolynomials) {
  // Unity feedback around 1 / (s (s + 1)): 1 / (s^2 + s + 1), poles -1/2 +- j sqrt(3)/2.
  const TransferFunction plant(Polynomial{1.0}, Polynomial{0.0, 1.0, 1.0});
  const TransferFunction loop = feedback(plant, TransferFunction::gain(1.0));
  EXPECT_TRUE(loop.num().approxEqual(Polynomial{1.0}));
  EXPECT_TRUE(loop.den().approxEqual(Polynomial{1.0, 1.0, 1.0}));
  expectSameRoots(loop.poles(), {Complex(-0.5, std::sqrt(3.0) / 2), Complex(-0.5, -std::sqrt(3.0) / 2)}, 1e-10);

  // Dynamic feedback K / (s + p): n1 d2 / (d1 d2 + n1 n2) = (s + p) / (s (s + 1)(s + p) + K).
  const double K = 2.0, p = 3.0;
  const TransferFunction loop2 = feedback(plant, TransferFunction(Polynomial{K}, Polynomial{p, 1.0}));
  EXPECT_TRUE(loop2.num().approxEqual(Polynomial{p, 1.0}));
  // s (s + 1)(s + 3) + 2 = s^3 + 4 s^2 + 3 s + 2
  EXPECT_TRUE(loop2.den().approxEqual(Polynomial{2.0, 3.0, 4.0, 1.0}));
}

TEST(TransferFunction, SharedDenominatorSumKeepsTheDenominator) {
  // VM' = G VM - Z (7.4): G = (2 zeta wn s + wn^2) / (s^2 + 2 zeta wn s + wn^2), VM = b s + k,
  // Z = -ks s^2 / (same denominator). All three share the actuator's denominator, so the result
  // must have that degree-2 denominator, not its square.
  const double zeta = 0.7, wn = 30.0, b = 5.0, k = 200.0, ks = 1500.0;
  const Polynomial den{wn * wn, 2.0 * zeta * wn, 1.0};
  const TransferFunction G(Polynomial{wn * wn, 2.0 * zeta * wn}, den);
  const TransferFunction VM(Polynomial{k, b}, Polynomial{1.0});
  const TransferFunction Z(Polynomial{0.0, 0.0, -ks}, den);

  const TransferFunction vm_prime = G * VM - Z;
  EXPECT_EQ(vm_prime.den().degree(), 2);
  EXPECT_TRUE(vm_prime.den().approxEqual(den, 1e-14));
  // Numerator by hand: (2 zeta wn s + wn^2)(b s + k) + ks s^2
  //   = wn^2 k + (2 zeta wn k + wn^2 b) s + (2 zeta wn b + ks) s^2.
  const Polynomial expected_num{wn * wn * k, 2.0 * zeta * wn * k + wn * wn * b, 2.0 * zeta * wn * b + ks};
  EXPECT_TRUE(vm_prime.num().approxEqual(expected_num, 1e-13));
  EXPECT_EQ(vm_prime.relativeDegree(), 0);

  std::mt19937 rng(5);
  for (const Complex& s0 : randomComplexPoints(rng, 6)) {
    const Complex s = 20.0 * s0;  // around the actuator bandwidth
    EXPECT_LT(relativeError(vm_prime(s), G(s) * VM(s) - Z(s)), kPointwiseTol) << "s = " << s;
  }
}

TEST(TransferFunction, SumWithIdenticalDenominatorsAddsNumerators) {
  const Polynomial den = Polynomial::fromRoots({-1.0, -2.0, Complex(-0.5, 3.0), Complex(-0.5, -3.0)});
  const TransferFunction a(Polynomial{1.0, 2.0}, den), b(Polynomial{-4.0, 0.0, 3.0}, den);
  const TransferFunction sum = a + b;
  EXPECT_EQ(sum.den(), den);
  EXPECT_EQ(sum.num(), (Polynomial{-3.0, 2.0, 3.0}));
  const TransferFunction difference = a - b;
  EXPECT_EQ(difference.den(), den);
  EXPECT_EQ(difference.num(), (Polynomial{5.0, 2.0, -3.0}));
}

TEST(TransferFunction, SumWithConstantKeepsTheDenominator) {
  // 1 / (s + 1) + 2 = (2 s + 3) / (s + 1), from either side, and with a non-unit constant
  // denominator: 1 / (s + 1) + 6 / 3.
  const TransferFunction lag(Polynomial{1.0}, Polynomial{1.0, 1.0});
  for (const TransferFunction& sum :
       {lag + TransferFunction::gain(2.0), TransferFunction::gain(2.0) + lag,
        lag + TransferFunction(Polynomial{6.0}, Polynomial{3.0})}) {
    EXPECT_EQ(sum.den().degree(), 1);
    // Compare the ratio num/den independently of a common scaling of both.
    const double scale = sum.den().leading();
    EXPECT_TRUE(((1.0 / scale) * sum.den()).approxEqual(Polynomial{1.0, 1.0}));
    EXPECT_TRUE(((1.0 / scale) * sum.num()).approxEqual(Polynomial{3.0, 2.0}));
  }
}

TEST(TransferFunction, SumWithDifferentDenominatorsMultipliesThem) {
  // 1/(s+1) + 1/(s+2) = (2 s + 3) / (s^2 + 3 s + 2).
  const TransferFunction sum = TransferFunction(Polynomial{1.0}, Polynomial{1.0, 1.0}) +
                               TransferFunction(Polynomial{1.0}, Polynomial{2.0, 1.0});
  EXPECT_TRUE(sum.den().approxEqual(Polynomial{2.0, 3.0, 1.0}));
  EXPECT_TRUE(sum.num().approxEqual(Polynomial{3.0, 2.0}));
}

TEST(TransferFunction, MinimalRealizationCancelsExactCommonFactor) {
  // 3 (s + 2)(s + 3) / (2 (s + 2)(s + 1)(s + 4)) = 1.5 (s + 3) / ((s + 1)(s + 4)).
  const TransferFunction g(3.0 * Polynomial::fromRoots({-2.0, -3.0}), 2.0 * Polynomial::fromRoots({-2.0, -1.0, -4.0}));
  const TransferFunction m = g.minimalRealization();
  ASSERT_EQ(m.den().degree(), 2);
  ASSERT_EQ(m.num().degree(), 1);
  // High-frequency gain: lim s->inf s G(s) = 3/2, unchanged.
  EXPECT_NEAR(m.num().leading() / m.den().leading(), 1.5, 1e-12);
  expectSameRoots(m.poles(), {-1.0, -4.0}, 1e-10, "poles");
  expectSameRoots(m.zeros(), {-3.0}, 1e-10, "zeros");
  std::mt19937 rng(9);
  for (const Complex& s : randomComplexPoints(rng, 6)) EXPECT_LT(relativeError(m(s), g(s)), 1e-9) << "s = " << s;
}

TEST(TransferFunction, MinimalRealizationOfPureCommonFactorIsItsGain) {
  // (s + 2) / (s + 2) = 1, and 4 (s + 2) / (2 (s + 2)) = 2.
  const TransferFunction one = TransferFunction(Polynomial{2.0, 1.0}, Polynomial{2.0, 1.0}).minimalRealization();
  EXPECT_EQ(one.num().degree(), 0);
  EXPECT_EQ(one.den().degree(), 0);
  EXPECT_NEAR(std::abs(one(Complex(0.3, 5.0)) - 1.0), 0.0, 1e-14);

  const TransferFunction two = TransferFunction(Polynomial{8.0, 4.0}, Polynomial{4.0, 2.0}).minimalRealization();
  EXPECT_EQ(two.den().degree(), 0);
  EXPECT_NEAR(std::abs(two(Complex(-1.0, 1.0)) - 2.0), 0.0, 1e-14);
}

TEST(TransferFunction, MinimalRealizationCancelsRootsAtZeroAndComplexPairs) {
  // s (s^2 + 2 s + 5)(s + 1) / (s (s^2 + 2 s + 5)(s + 3)(s + 4)) = (s + 1) / ((s + 3)(s + 4)).
  const Polynomial common = Polynomial::s() * Polynomial{5.0, 2.0, 1.0};
  const TransferFunction g(common * Polynomial{1.0, 1.0}, common * Polynomial{3.0, 1.0} * Polynomial{4.0, 1.0});
  const TransferFunction m = g.minimalRealization();
  EXPECT_EQ(m.den().degree(), 2);
  EXPECT_EQ(m.num().degree(), 1);
  expectSameRoots(m.poles(), {-3.0, -4.0}, 1e-10, "poles");
  expectSameRoots(m.zeros(), {-1.0}, 1e-10, "zeros");
  // The cancelled factor included s itself, so the DC value is now finite: 1 / (3 * 4).
  EXPECT_NEAR(m.dcGain(), 1.0 / 12.0, 1e-12);
}

// Regression: an exact *repeated* common factor must cancel at the default tolerance. The
// companion-matrix roots of a double root are only accurate to ~sqrt(eps) ~ 1e-8 (here about
// -1 +- 1e-8 j for both poles and zeros), which a 1e-8 tolerance once missed. A critically damped
// actuator (s + wn)^2 hits exactly this case.
TEST(TransferFunction, MinimalRealizationCancelsRepeatedCommonFactor) {
  // (s + 1)^2 (s + 3) / ((s + 1)^2 (s + 2)(s + 4)) = (s + 3) / ((s + 2)(s + 4)).
  const TransferFunction g(Polynomial::fromRoots({-1.0, -1.0, -3.0}), Polynomial::fromRoots({-1.0, -1.0, -2.0, -4.0}));
  const TransferFunction m = g.minimalRealization();
  EXPECT_EQ(m.num().degree(), 1);
  EXPECT_EQ(m.den().degree(), 2);
  expectSameRoots(m.poles(), {-2.0, -4.0}, 1e-6, "poles");
  expectSameRoots(m.zeros(), {-3.0}, 1e-6, "zeros");
}

TEST(TransferFunction, MinimalRealizationLeavesCoprimeFunctionUnchanged) {
  const TransferFunction g(Polynomial{1.0, 2.0}, Polynomial{3.0, 4.0, 1.0});  // zero -1/2, poles -1, -3
  const TransferFunction m = g.minimalRealization();
  EXPECT_EQ(m.num(), g.num());
  EXPECT_EQ(m.den(), g.den());
}

TEST(TransferFunction, InverseSwapsNumeratorAndDenominator) {
  const TransferFunction g(Polynomial{1.0, 2.0}, Polynomial{3.0, 4.0, 1.0});
  const TransferFunction inv = g.inverse();
  EXPECT_EQ(inv.num(), g.den());
  EXPECT_EQ(inv.den(), g.num());
  EXPECT_THROW(TransferFunction().inverse(), std::invalid_argument);
  EXPECT_THROW(TransferFunction::gain(1.0) / TransferFunction(), std::invalid_argument);
}

}  // namespace
}  // namespace vmc
