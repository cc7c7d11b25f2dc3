// Tests of vmc::StateSpace: realisations of transfer functions, interconnections checked
// pointwise against the corresponding matrix formulas, poles, invariant zeros and validation.

#include "lti/state_space.hpp"

#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "lti_test_support.hpp"

namespace vmc {
namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using lti_test::expectSameRoots;
using lti_test::randomComplexPoints;
using lti_test::randomPolynomial;
using lti_test::randomStableSystem;
using lti_test::relativeError;

// The realisation is evaluated by an LU solve with a companion-type A, the transfer function by
// Horner; for random degree <= 6 polynomials with O(1) coefficients at |s| in [0.3, 3] the two
// agree to ~1e-13. 1e-9 leaves room for the worse conditioning of companion matrices at degree 6.
constexpr double kRealisationTol = 1e-9;
// Random 2..5-state interconnections evaluated by dense LU on both sides: round-off ~1e-14;
// 1e-10 is a generous margin that still catches any wrong block (which gives O(1) errors).
constexpr double kInterconnectTol = 1e-10;

MatrixXcd toMatrix(Complex value) { return MatrixXcd::Constant(1, 1, value); }

TEST(StateSpace, FromTransferFunctionReproducesStrictlyProperAndBiproper) {
  std::mt19937 rng(1);
  for (int n = 1; n <= 6; ++n) {
    for (int num_degree : {0, n - 1, n}) {  // strictly proper (two numerator degrees) and biproper
      const TransferFunction tf(randomPolynomial(rng, num_degree), randomPolynomial(rng, n));
      const StateSpace sys = StateSpace::fromTransferFunction(tf);
      ASSERT_NO_THROW(sys.validate());
      EXPECT_EQ(sys.states(), n);
      EXPECT_EQ(sys.inputs(), 1);
      EXPECT_EQ(sys.outputs(), 1);
      if (num_degree < n) {
        EXPECT_EQ(sys.D(0, 0), 0.0) << "strictly proper must have D = 0";
      } else {
        // Biproper: D is the high-frequency gain, the ratio of the leading coefficients.
        EXPECT_DOUBLE_EQ(sys.D(0, 0), tf.num().leading() / tf.den().leading());
      }
      for (const Complex& s : randomComplexPoints(rng, 8))
        EXPECT_LT(relativeError(sys.evaluate(s), toMatrix(tf(s))), kRealisationTol)
            << "degree " << n << ", numerator degree " << num_degree << ", s = " << s;
    }
  }
}

TEST(StateSpace, FromTransferFunctionFirstOrderByHand) {
  // (b1 s + b0) / (a1 s + a0) = 2 (s + 3) / (4 s + 2): A = -a0/a1 = -0.5, D = b1/a1 = 0.5,
  // B = b0/a1 - (a0/a1) D = 1.5 - 0.25 = 1.25, C = 1.
  const StateSpace sys = StateSpace::fromTransferFunction(TransferFunction(Polynomial{6.0, 2.0}, Polynomial{2.0, 4.0}));
  ASSERT_EQ(sys.states(), 1);
  EXPECT_DOUBLE_EQ(sys.A(0, 0), -0.5);
  EXPECT_DOUBLE_EQ(sys.B(0, 0), 1.25);
  EXPECT_DOUBLE_EQ(sys.C(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(sys.D(0, 0), 0.5);
}

TEST(StateSpace, PolesEqualTransferFunctionPoles) {
  const std::vector<Complex> roots{-1.0, Complex(-0.5, 2.0), Complex(-0.5, -2.0), -3.0, Complex(-2.0, 0.7),
                                   Complex(-2.0, -0.7)};
  const TransferFunction tf(Polynomial{1.0, -1.0, 0.5}, 3.0 * Polynomial::fromRoots(roots));
  const std::vector<Complex> poles = StateSpace::fromTransferFunction(tf).poles();
  // Simple, separated poles of a degree-6 companion matrix: ~1e-13 accurate; see polynomial_test.
  expectSameRoots(poles, roots, 1e-9, "vs known roots");
  expectSameRoots(poles, tf.poles(), 1e-9, "vs TransferFunction::poles");
}

TEST(StateSpace, ConstantTransferFunctionIsAStaticGain) {
  const StateSpace sys = StateSpace::fromTransferFunction(TransferFunction(Polynomial{3.0}, Polynomial{-2.0}));
  EXPECT_EQ(sys.states(), 0);
  ASSERT_NO_THROW(sys.validate());
  EXPECT_DOUBLE_EQ(sys.D(0, 0), -1.5);
  EXPECT_EQ(sys.evaluate(Complex(1.0, 1.0))(0, 0), Complex(-1.5, 0.0));
  EXPECT_TRUE(sys.poles().empty());
}

TEST(StateSpace, ImproperTransferFunctionThrows) {
  EXPECT_THROW(StateSpace::fromTransferFunction(TransferFunction(Polynomial{40.0, 3.0}, Polynomial{1.0})),
               std::invalid_argument);
}

TEST(StateSpace, FromCommonDenominatorColumnsAreTheIndividualFunctions) {
  const Polynomial den = Polynomial::fromRoots({-1.0, Complex(-2.0, 1.0), Complex(-2.0, -1.0)});
  const std::vector<Polynomial> nums{Polynomial{1.0, 2.0}, Polynomial{-1.0, 0.0, 0.0, 2.0}, Polynomial{0.5}};
  const StateSpace sys = StateSpace::fromCommonDenominator(nums, den);
  ASSERT_NO_THROW(sys.validate());
  EXPECT_EQ(sys.states(), 3);  // one shared set of states, not one per input
  EXPECT_EQ(sys.inputs(), 3);
  EXPECT_EQ(sys.outputs(), 1);
  std::mt19937 rng(2);
  for (const Complex& s : randomComplexPoints(rng, 6)) {
    const MatrixXcd g = sys.evaluate(s);
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(lti_test::relativeError(g(0, k), nums[k](s) / den(s)), kRealisationTol) << "input " << k << ", s = " << s;
  }
}

TEST(StateSpace, EvaluateDiagonalSystemByHand) {
  // A = diag(-1, -2): G(s) = C diag(1/(s+1), 1/(s+2)) B + D.
  StateSpace sys{MatrixXd(2, 2), MatrixXd(2, 1), MatrixXd(1, 2), MatrixXd(1, 1)};
  sys.A << -1.0, 0.0, 0.0, -2.0;
  sys.B << 1.0, 3.0;
  sys.C << 2.0, -1.0;
  sys.D << 0.5;
  const Complex s(0.5, 1.5);
  const Complex expected = 2.0 / (s + 1.0) - 3.0 / (s + 2.0) + 0.5;
  EXPECT_LT(relativeError(sys.evaluate(s)(0, 0), expected), 1e-14);
}

TEST(StateSpace, SeriesIsSecondTimesFirst) {
  std::mt19937 rng(100);
  const StateSpace g1 = randomStableSystem(rng, 3, 2, 2), g2 = randomStableSystem(rng, 2, 2, 2);
  const StateSpace sys = series(g1, g2);
  ASSERT_NO_THROW(sys.validate());
  EXPECT_EQ(sys.states(), 5);
  for (const Complex& s : randomComplexPoints(rng, 8))
    EXPECT_LT(relativeError(sys.evaluate(s), g2.evaluate(s) * g1.evaluate(s)), kInterconnectTol) << "s = " << s;
}

TEST(StateSpace, SeriesWithNonSquareBlocks) {
  // 2 inputs -> 3 signals -> 1 output: G2 (1x3) * G1 (3x2) is 1x2. A transposition bug in a block
  // would not even have matching sizes here.
  std::mt19937 rng(101);
  const StateSpace g1 = randomStableSystem(rng, 3, 2, 3), g2 = randomStableSystem(rng, 2, 3, 1);
  const StateSpace sys = series(g1, g2);
  ASSERT_NO_THROW(sys.validate());
  EXPECT_EQ(sys.inputs(), 2);
  EXPECT_EQ(sys.outputs(), 1);
  for (const Complex& s : randomComplexPoints(rng, 8))
    EXPECT_LT(relativeError(sys.evaluate(s), g2.evaluate(s) * g1.evaluate(s)), kInterconnectTol) << "s = " << s;
}

TEST(StateSpace, SeriesOfRealisationsIsTheProductTransferFunction) {
  const TransferFunction a(Polynomial{1.0, 1.0}, Polynomial{2.0, 3.0, 1.0});
  const TransferFunction b(Polynomial{4.0, 0.0, 1.0}, Polynomial{1.0, 2.0, 2.0});
  const StateSpace sys = series(StateSpace::fromTransferFunction(a), StateSpace::fromTransferFunction(b));
  std::mt19937 rng(102);
  for (const Complex& s : randomComplexPoints(rng, 8))
    EXPECT_LT(relativeError(sys.evaluate(s), toMatrix((a * b)(s))), kInterconnectTol) << "s = " << s;
}

TEST(StateSpace, ParallelIsTheSum) {
  std::mt19937 rng(200);
  const StateSpace g1 = randomStableSystem(rng, 3, 2, 2), g2 = randomStableSystem(rng, 4, 2, 2);
  const StateSpace sys = parallel(g1, g2);
  ASSERT_NO_THROW(sys.validate());
  EXPECT_EQ(sys.states(), 7);
  for (const Complex& s : randomComplexPoints(rng, 8)) {
    const MatrixXcd a = g1.evaluate(s), b = g2.evaluate(s);
    // Scale by the terms, as a sum may cancel.
    EXPECT_LE((sys.evaluate(s) - (a + b)).norm(), kInterconnectTol * (a.norm() + b.norm())) << "s = " << s;
  }
}

TEST(StateSpace, FeedbackIsNegativeClosedLoop) {
  // y = F (u - B y)  =>  Y = (I + F B)^-1 F U.
  std::mt19937 rng(300);
  for (int trial = 0; trial < 5; ++trial) {
    const StateSpace f = randomStableSystem(rng, 3, 2, 2), b = randomStableSystem(rng, 2 + trial % 2, 2, 2);
    const StateSpace sys = feedback(f, b);
    ASSERT_NO_THROW(sys.validate());
    EXPECT_EQ(sys.states(), f.states() + b.states());
    for (const Complex& s : randomComplexPoints(rng, 8)) {
      const MatrixXcd F = f.evaluate(s), B = b.evaluate(s);
      const MatrixXcd expected = (MatrixXcd::Identity(2, 2) + F * B).partialPivLu().solve(F);
      EXPECT_LT(relativeError(sys.evaluate(s), expected), kInterconnectTol) << "trial " << trial << ", s = " << s;
    }
  }
}

TEST(StateSpace, FeedbackWithNonSquareLoop) {
  // F: 3 inputs -> 2 outputs, B: 2 -> 3. Closed loop (I2 + F B)^-1 F is 2x3.
  std::mt19937 rng(301);
  const StateSpace f = randomStableSystem(rng, 3, 3, 2), b = randomStableSystem(rng, 2, 2, 3);
  const StateSpace sys = feedback(f, b);
  ASSERT_NO_THROW(sys.validate());
  for (const Complex& s : randomComplexPoints(rng, 8)) {
    const MatrixXcd F = f.evaluate(s), B = b.evaluate(s);
    const MatrixXcd expected = (MatrixXcd::Identity(2, 2) + F * B).partialPivLu().solve(F);
    EXPECT_LT(relativeError(sys.evaluate(s), expected), kInterconnectTol) << "s = " << s;
  }
}

TEST(StateSpace, FeedbackOfRealisationsMatchesTransferFunctionFeedback) {
  const TransferFunction plant(Polynomial{1.0}, Polynomial{0.0, 1.0, 1.0});
  const TransferFunction sensor(Polynomial{2.0, 1.0}, Polynomial{3.0, 1.0});  // biproper: exercises D_b
  const StateSpace sys = feedback(StateSpace::fromTransferFunction(plant), StateSpace::fromTransferFunction(sensor));
  const TransferFunction expected = feedback(plant, sensor);
  std::mt19937 rng(302);
  for (const Complex& s : randomComplexPoints(rng, 8))
    EXPECT_LT(relativeError(sys.evaluate(s), toMatrix(expected(s))), kInterconnectTol) << "s = " << s;
  // Closed-loop poles are the roots of d1 d2 + n1 n2.
  expectSameRoots(sys.poles(), expected.poles(), 1e-9);
}

TEST(StateSpace, FeedbackAlgebraicLoopThrows) {
  // D_f = 1, D_b = -1: I + D_f D_b = 0.
  const StateSpace f = StateSpace::gain(MatrixXd::Constant(1, 1, 1.0));
  const StateSpace b = StateSpace::gain(MatrixXd::Constant(1, 1, -1.0));
  EXPECT_THROW(feedback(f, b), std::invalid_argument);
}

TEST(StateSpace, InverseIsTheMatrixInverse) {
  std::mt19937 rng(400);
  const StateSpace g = randomStableSystem(rng, 3, 2, 2);
  const StateSpace inv = inverse(g);
  ASSERT_NO_THROW(inv.validate());
  EXPECT_EQ(inv.states(), 3);
  for (const Complex& s : randomComplexPoints(rng, 8)) {
    const MatrixXcd G = g.evaluate(s);
    EXPECT_LT(relativeError(inv.evaluate(s), G.inverse()), kInterconnectTol) << "s = " << s;
    // And series(g, inverse(g)) is the identity.
    EXPECT_LT((series(g, inv).evaluate(s) - MatrixXcd::Identity(2, 2)).norm(), kInterconnectTol) << "s = " << s;
  }
}

TEST(StateSpace, InverseOfBiproperSisoIsTheReciprocal) {
  const TransferFunction tf(Polynomial{2.0, 3.0, 1.0}, Polynomial{5.0, 1.0, 2.0});
  const StateSpace inv = inverse(StateSpace::fromTransferFunction(tf));
  std::mt19937 rng(401);
  for (const Complex& s : randomComplexPoints(rng, 8))
    EXPECT_LT(relativeError(inv.evaluate(s), toMatrix(1.0 / tf(s))), kInterconnectTol) << "s = " << s;
  // The poles of the inverse are the zeros of the original: roots of s^2 + 3 s + 2.
  expectSameRoots(inv.poles(), {-1.0, -2.0}, 1e-10);
}

TEST(StateSpace, InverseNeedsSquareInvertibleD) {
  std::mt19937 rng(402);
  EXPECT_THROW(inverse(randomStableSystem(rng, 2, 2, 3)), std::invalid_argument);
  StateSpace singular = randomStableSystem(rng, 2, 2, 2);
  singular.D << 1.0, 2.0, 2.0, 4.0;
  EXPECT_THROW(inverse(singular), std::invalid_argument);
  // A strictly proper SISO function has no proper inverse.
  EXPECT_THROW(inverse(StateSpace::fromTransferFunction(TransferFunction(Polynomial{1.0}, Polynomial{1.0, 1.0}))),
               std::invalid_argument);
}

TEST(StateSpace, AppendIsBlockDiagonal) {
  std::mt19937 rng(500);
  const StateSpace a = randomStableSystem(rng, 3, 2, 1), b = randomStableSystem(rng, 2, 1, 2);
  const StateSpace sys = append(a, b);
  ASSERT_NO_THROW(sys.validate());
  EXPECT_EQ(sys.states(), 5);
  EXPECT_EQ(sys.inputs(), 3);
  EXPECT_EQ(sys.outputs(), 3);
  for (const Complex& s : randomComplexPoints(rng, 8)) {
    MatrixXcd expected = MatrixXcd::Zero(3, 3);
    expected.topLeftCorner(1, 2) = a.evaluate(s);
    expected.bottomRightCorner(2, 1) = b.evaluate(s);
    const MatrixXcd g = sys.evaluate(s);
    EXPECT_LT(relativeError(g, expected), kInterconnectTol) << "s = " << s;
    // Off-diagonal blocks are structurally zero, not just small.
    EXPECT_EQ(g.topRightCorner(1, 1).norm(), 0.0);
    EXPECT_EQ(g.bottomLeftCorner(2, 2).norm(), 0.0);
  }
}

TEST(StateSpace, ZerosOfSisoEqualNumeratorRoots) {
  // Strictly proper: (s + 2)(s + 3) / ((s + 1)(s + 4)(s + 5)); the pencil also has infinite
  // eigenvalues (relative degree 1), which must be discarded.
  const TransferFunction strictly(Polynomial::fromRoots({-2.0, -3.0}), Polynomial::fromRoots({-1.0, -4.0, -5.0}));
  const std::vector<Complex> z1 = StateSpace::fromTransferFunction(strictly).zeros();
  // Generalized eigenvalues of a well-conditioned 4x4 pencil: ~1e-14; 1e-8 margin.
  expectSameRoots(z1, {-2.0, -3.0}, 1e-8, "strictly proper");
  expectSameRoots(z1, strictly.zeros(), 1e-8, "vs TransferFunction::zeros");

  // Biproper, complex zeros: 2 (s^2 + 2 s + 10) / ((s + 1)(s + 2)).
  const TransferFunction biproper(2.0 * Polynomial{10.0, 2.0, 1.0}, Polynomial::fromRoots({-1.0, -2.0}));
  expectSameRoots(StateSpace::fromTransferFunction(biproper).zeros(), {Complex(-1.0, 3.0), Complex(-1.0, -3.0)},
                  1e-8, "biproper");

  // Relative degree 3 with no finite zeros.
  const TransferFunction no_zeros(Polynomial{6.0}, Polynomial::fromRoots({-1.0, -2.0, -3.0}));
  EXPECT_TRUE(StateSpace::fromTransferFunction(no_zeros).zeros().empty());
}

TEST(StateSpace, ZerosOfAppendedSystemAreTheUnion) {
  const TransferFunction a(Polynomial::fromRoots({-2.0}), Polynomial::fromRoots({-1.0, -3.0}));
  const TransferFunction b(Polynomial::fromRoots({-5.0, 0.5}), Polynomial::fromRoots({-4.0, -6.0, -7.0}));
  const StateSpace sys = append(StateSpace::fromTransferFunction(a), StateSpace::fromTransferFunction(b));
  expectSameRoots(sys.zeros(), {-2.0, -5.0, 0.5}, 1e-8);
}

TEST(StateSpace, ZerosNeedSquareSystem) {
  std::mt19937 rng(600);
  EXPECT_THROW(randomStableSystem(rng, 2, 1, 2).zeros(), std::invalid_argument);
}

TEST(StateSpace, ValidateRejectsMismatchedSizes) {
  std::mt19937 rng(700);
  const StateSpace good = randomStableSystem(rng, 3, 2, 1);
  EXPECT_NO_THROW(good.validate());

  StateSpace bad = good;
  bad.A = MatrixXd::Zero(3, 2);  // A not square
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = good;
  bad.B = MatrixXd::Zero(2, 2);  // B rows != states
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = good;
  bad.C = MatrixXd::Zero(1, 4);  // C cols != states
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = good;
  bad.D = MatrixXd::Zero(2, 2);  // D rows != outputs
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = good;
  bad.D = MatrixXd::Zero(1, 3);  // D cols != inputs
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(StateSpace, GainSystemHasNoStates) {
  MatrixXd d(2, 3);
  d << 1, 2, 3, 4, 5, 6;
  const StateSpace g = StateSpace::gain(d);
  EXPECT_NO_THROW(g.validate());
  EXPECT_EQ(g.states(), 0);
  EXPECT_EQ(g.inputs(), 3);
  EXPECT_EQ(g.outputs(), 2);
  EXPECT_EQ((g.evaluate(Complex(0.0, 1.0)) - d.cast<Complex>()).norm(), 0.0);
  // Interconnections with a static gain: series with G scales it.
  std::mt19937 rng(701);
  const StateSpace plant = randomStableSystem(rng, 2, 2, 3);
  const StateSpace scaled = series(plant, g);
  for (const Complex& s : randomComplexPoints(rng, 4))
    EXPECT_LT(relativeError(scaled.evaluate(s), d.cast<Complex>() * plant.evaluate(s)), kInterconnectTol);
}

}  // namespace
}  // namespace vmc
