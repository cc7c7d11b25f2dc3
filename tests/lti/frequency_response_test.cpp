// Tests of frequency responses: the Hessenberg-based evaluator against a dense LU solve and closed
// forms, logspace grids, singular values of matrices with known SVDs, and Bode magnitude/phase.

#include "lti/frequency_response.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "lti_test_support.hpp"

namespace vmc {
namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using lti_test::randomComplexPoints;
using lti_test::randomMatrix;
using lti_test::randomStableSystem;
using lti_test::relativeError;

constexpr double kRadToDeg = 180.0 / M_PI;

/// A random orthogonal matrix (Q of a QR factorisation), to hide structure behind a similarity.
MatrixXd randomOrthogonal(std::mt19937& rng, int n) {
  return Eigen::HouseholderQR<MatrixXd>(randomMatrix(rng, n, n)).householderQ() * MatrixXd::Identity(n, n);
}

/// A random unitary matrix.
MatrixXcd randomUnitary(std::mt19937& rng, int n) {
  const MatrixXcd m = randomMatrix(rng, n, n).cast<Complex>() + Complex(0.0, 1.0) * randomMatrix(rng, n, n).cast<Complex>();
  return Eigen::HouseholderQR<MatrixXcd>(m).householderQ() * MatrixXcd::Identity(n, n);
}

TEST(FrequencyResponse, LogspaceEndpointsAndRatio) {
  const std::vector<double> w = logspace(0.1, 1000.0, 5);  // 0.1, 1, 10, 100, 1000
  ASSERT_EQ(w.size(), 5u);
  EXPECT_EQ(w.front(), 0.1);
  EXPECT_EQ(w.back(), 1000.0);
  const double expected[] = {0.1, 1.0, 10.0, 100.0, 1000.0};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(w[i], expected[i], 1e-13 * expected[i]);

  // Constant ratio between neighbours on a non-decade grid.
  const std::vector<double> g = logspace(0.3, 70.0, 37);
  const double ratio = std::pow(70.0 / 0.3, 1.0 / 36.0);
  for (size_t i = 1; i < g.size(); ++i) EXPECT_NEAR(g[i] / g[i - 1], ratio, 1e-12);
}

TEST(FrequencyResponse, LogspaceRejectsBadArguments) {
  EXPECT_THROW(logspace(0.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(logspace(-1.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(logspace(10.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(logspace(1.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(logspace(1.0, 10.0, 1), std::invalid_argument);
}

TEST(FrequencyResponse, EvaluatorMatchesDenseSolveForLargeMimoSystem) {
  // 24 states, 12 inputs, 12 outputs, every eigenvalue with real part < -0.5 (see
  // randomStableSystem). jw I - A is then well conditioned (cond ~ ||A|| / 0.5 ~ 40), so both the
  // Hessenberg solve and the dense LU are accurate to ~1e-14 relative; 1e-10 is the required bound.
  std::mt19937 rng(12345);
  const StateSpace sys = randomStableSystem(rng, 24, 12, 12);
  const FrequencyResponseEvaluator eval(sys);
  for (double w : logspace(1e-3, 1e3, 61)) {
    const MatrixXcd fast = eval.at(w), reference = sys.evaluate(Complex(0.0, w));
    ASSERT_EQ(fast.rows(), 12);
    ASSERT_EQ(fast.cols(), 12);
    EXPECT_LT(relativeError(fast, reference), 1e-10) << "w = " << w;
  }
  // At w = 0 the response is the DC gain -C A^-1 B + D.
  const MatrixXcd dc = (sys.D - sys.C * sys.A.partialPivLu().solve(sys.B)).cast<Complex>();
  EXPECT_LT(relativeError(eval.at(0.0), dc), 1e-10);
  // Off the imaginary axis too.
  for (const Complex& s : randomComplexPoints(rng, 10))
    EXPECT_LT(relativeError(eval.atPoint(s), sys.evaluate(s)), 1e-10) << "s = " << s;
}

TEST(FrequencyResponse, GridFunctionMatchesEvaluator) {
  std::mt19937 rng(77);
  const StateSpace sys = randomStableSystem(rng, 6, 2, 3);
  const std::vector<double> w = logspace(0.01, 100.0, 17);
  const std::vector<MatrixXcd> response = frequencyResponse(sys, w);
  ASSERT_EQ(response.size(), w.size());
  for (size_t i = 0; i < w.size(); ++i)
    EXPECT_LT(relativeError(response[i], sys.evaluate(Complex(0.0, w[i]))), 1e-10) << "w = " << w[i];
}

// The grid function takes the modal form where A's eigenvectors are well conditioned and checks
// each point against a round-off bound: it must agree with the per-point Hessenberg solve to
// 1e-10 relative everywhere, including D = 0 at high frequency, where the residue terms ~ 1/w
// cancel down to ~ 1/w^2 (the case the bound exists for), and on a defective A (a Jordan block:
// no eigenvector basis, the Hessenberg route throughout).
void expectGridMatchesEvaluator(const StateSpace& sys, const std::vector<double>& w) {
  const FrequencyResponseEvaluator eval(sys);
  const MatrixXcd stacked = frequencyResponseStacked(sys, w);
  ASSERT_EQ(stacked.rows(), sys.C.rows() * sys.B.cols());
  ASSERT_EQ(stacked.cols(), static_cast<Eigen::Index>(w.size()));
  const Eigen::MatrixXd sv = sigma(sys, w);
  for (size_t k = 0; k < w.size(); ++k) {
    const MatrixXcd expected = eval.at(w[k]);
    const MatrixXcd got = Eigen::Map<const MatrixXcd>(stacked.col(k).data(), sys.C.rows(), sys.B.cols());
    EXPECT_LT((got - expected).norm(), 1e-10 * expected.norm()) << "w = " << w[k];
    EXPECT_LT((sv.col(k) - singularValues(expected)).norm(), 1e-10 * expected.norm()) << "w = " << w[k];
  }
}

TEST(FrequencyResponse, ModalGridMatchesHessenbergSolve) {
  std::mt19937 rng(777);
  StateSpace sys = randomStableSystem(rng, 24, 12, 12);
  const std::vector<double> w = logspace(1e-3, 1e6, 400);
  expectGridMatchesEvaluator(sys, w);
  sys.D.setZero();  // strictly proper: G ~ CB / w at high w, and with CB = 0 below, ~ 1 / w^2
  expectGridMatchesEvaluator(sys, w);
  StateSpace chain;  // two integrator-like lags in series: C B = 0
  chain.A = (MatrixXd(2, 2) << -1.0, 0.0, 1.0, -2.0).finished();
  chain.B = (MatrixXd(2, 1) << 1.0, 0.0).finished();
  chain.C = (MatrixXd(1, 2) << 0.0, 1.0).finished();
  chain.D = MatrixXd::Zero(1, 1);
  expectGridMatchesEvaluator(chain, w);
}

TEST(FrequencyResponse, ModalGridFallsBackOnDefectiveMatrix) {
  StateSpace jordan;  // a triple pole at -1 with one eigenvector: 1 / (s + 1)^3 from input 1 to output 3
  jordan.A = (MatrixXd(3, 3) << -1.0, 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 1.0, -1.0).finished();
  jordan.B = (MatrixXd(3, 1) << 1.0, 0.0, 0.0).finished();
  jordan.C = (MatrixXd(1, 3) << 0.0, 0.0, 1.0).finished();
  jordan.D = MatrixXd::Zero(1, 1);
  const std::vector<double> w = logspace(1e-2, 1e3, 50);
  expectGridMatchesEvaluator(jordan, w);
  const MatrixXcd stacked = frequencyResponseStacked(jordan, w);
  for (size_t k = 0; k < w.size(); ++k)
    EXPECT_LT(relativeError(stacked(0, k), 1.0 / std::pow(Complex(1.0, w[k]), 3)), 1e-12) << "w = " << w[k];
}

TEST(FrequencyResponse, LightlyDampedResonances) {
  // Three modes w_i^2 / (s^2 + 2 zeta w_i s + w_i^2) at w_i = 1, 10, 100 with zeta = 1e-3, summed,
  // each in real modal form [sigma wd; -wd sigma] (sigma = -zeta w, wd = w sqrt(1 - zeta^2)),
  // B = [0; 1], C = [w^2 / wd, 0], whose transfer function is exactly the mode above. A random
  // orthogonal similarity then gives A a full Hessenberg form.
  const double zeta = 1e-3;
  const double modes[] = {1.0, 10.0, 100.0};
  StateSpace sys{MatrixXd::Zero(6, 6), MatrixXd::Zero(6, 1), MatrixXd::Zero(1, 6), MatrixXd::Zero(1, 1)};
  for (int i = 0; i < 3; ++i) {
    const double w = modes[i], sigma = -zeta * w, wd = w * std::sqrt(1.0 - zeta * zeta);
    sys.A.block(2 * i, 2 * i, 2, 2) << sigma, wd, -wd, sigma;
    sys.B(2 * i + 1, 0) = 1.0;
    sys.C(0, 2 * i) = w * w / wd;
  }
  std::mt19937 rng(31);
  const MatrixXd T = randomOrthogonal(rng, 6);
  const StateSpace rotated{T * sys.A * T.transpose(), T * sys.B, sys.C * T.transpose(), sys.D};
  const FrequencyResponseEvaluator eval(rotated);

  auto closedForm = [&](double w) {
    Complex sum = 0.0;
    const Complex s(0.0, w);
    for (double wi : modes) sum += wi * wi / (s * s + 2.0 * zeta * wi * s + wi * wi);
    return sum;
  };
  // Near each peak the resolvent has norm ~ 1 / (zeta w_i) and ||A|| = 100, so the computed
  // values carry ~ ||A|| / (zeta w_i) * eps <= 1e5 * 2e-16 = 2e-11 relative error; 1e-9 bounds it.
  std::vector<double> grid = logspace(0.1, 1000.0, 81);
  for (double wi : modes)
    for (double f : {0.999, 1.0, 1.0005}) grid.push_back(wi * f);
  for (double w : grid) {
    const Complex fast = eval.at(w)(0, 0);
    EXPECT_LT(relativeError(fast, rotated.evaluate(Complex(0.0, w))(0, 0)), 1e-9) << "w = " << w;
    EXPECT_LT(relativeError(fast, closedForm(w)), 1e-9) << "w = " << w;
  }
  // The peak of the isolated mode at w = w_i is -j / (2 zeta) (magnitude 500); the other modes
  // add at most ~1% there, so the peak magnitude must be within 2% of 500.
  for (double wi : modes) EXPECT_NEAR(std::abs(eval.at(wi)(0, 0)), 1.0 / (2.0 * zeta), 10.0) << "w_i = " << wi;
}

TEST(FrequencyResponse, EvaluatorOnBlockDiagonalAndTinySystems) {
  // A block-diagonal A already has zero subdiagonal entries (skipped elimination steps).
  const TransferFunction a(Polynomial{1.0}, Polynomial{1.0, 1.0});
  const TransferFunction b(Polynomial{2.0, 1.0}, Polynomial{5.0, 2.0, 1.0});
  const TransferFunction c(Polynomial{3.0}, Polynomial{4.0, 1.0});
  const StateSpace diag = append(append(StateSpace::fromTransferFunction(a), StateSpace::fromTransferFunction(b)),
                                 StateSpace::fromTransferFunction(c));
  const FrequencyResponseEvaluator eval(diag);
  for (double w : logspace(0.01, 100.0, 21)) {
    const MatrixXcd g = eval.at(w);
    EXPECT_LT(relativeError(g(0, 0), a.atFrequency(w)), 1e-12) << "w = " << w;
    EXPECT_LT(relativeError(g(1, 1), b.atFrequency(w)), 1e-12) << "w = " << w;
    EXPECT_LT(relativeError(g(2, 2), c.atFrequency(w)), 1e-12) << "w = " << w;
    EXPECT_EQ(g(0, 1), Complex(0.0, 0.0));
  }
  // One state, and no states at all.
  const FrequencyResponseEvaluator one(StateSpace::fromTransferFunction(a));
  EXPECT_LT(relativeError(one.at(2.0)(0, 0), 1.0 / Complex(1.0, 2.0)), 1e-15);
  MatrixXd d(1, 2);
  d << 2.0, -3.0;
  const FrequencyResponseEvaluator none(StateSpace::gain(d));
  EXPECT_EQ((none.at(5.0) - d.cast<Complex>()).norm(), 0.0);
}

TEST(FrequencyResponse, EvaluatorPivotsPastZeroDiagonal) {
  // Observable canonical forms are already upper Hessenberg with zeros on the diagonal (except the
  // last entry), so at w = 0 the first pivot of (jw I - H) is exactly zero: the solve must swap
  // rows instead of dividing by it. The response there is the DC gain, 2 / 4 = 0.5.
  const TransferFunction tf(Polynomial{2.0, 1.0}, Polynomial{4.0, 3.0, 2.0, 1.0});
  const StateSpace sys = StateSpace::fromTransferFunction(tf);
  const FrequencyResponseEvaluator eval(sys);
  const Complex dc = eval.at(0.0)(0, 0);
  EXPECT_TRUE(std::isfinite(dc.real()) && std::isfinite(dc.imag()));
  EXPECT_LT(relativeError(dc, Complex(0.5, 0.0)), 1e-14);
  for (double w : {0.0, 0.3, 1.0, 1.7320508075688772, 10.0})  // sqrt(3) is the phase-crossover
    EXPECT_LT(relativeError(eval.at(w)(0, 0), tf.atFrequency(w)), 1e-13) << "w = " << w;

  // A 2x2 A is its own Hessenberg form; at the real point s = A(0, 0) the first pivot vanishes
  // while s I - A = [0 -2; -3 -3] is invertible. C (sI - A)^-1 B with B = e1, C = e1^T is
  // (sI - A)^-1 (0, 0) = -3 / det = -3 / -6 = 0.5.
  StateSpace two{MatrixXd(2, 2), MatrixXd::Zero(2, 1), MatrixXd::Zero(1, 2), MatrixXd::Zero(1, 1)};
  two.A << 1.0, 2.0, 3.0, 4.0;
  two.B(0, 0) = 1.0;
  two.C(0, 0) = 1.0;
  EXPECT_LT(relativeError(FrequencyResponseEvaluator(two).atPoint(1.0)(0, 0), Complex(0.5, 0.0)), 1e-14);
}

TEST(FrequencyResponse, EvaluatorValidatesTheSystem) {
  StateSpace bad{MatrixXd::Zero(2, 2), MatrixXd::Zero(3, 1), MatrixXd::Zero(1, 2), MatrixXd::Zero(1, 1)};
  EXPECT_THROW(FrequencyResponseEvaluator{bad}, std::invalid_argument);
}

TEST(FrequencyResponse, TransferFunctionGrid) {
  const TransferFunction tf(Polynomial{1.0, 0.5}, Polynomial{2.0, 3.0, 1.0});
  const std::vector<double> w{0.0, 0.5, 2.0};
  const std::vector<Complex> r = frequencyResponse(tf, w);
  ASSERT_EQ(r.size(), 3u);
  for (size_t i = 0; i < w.size(); ++i) {
    const Complex s(0.0, w[i]);
    EXPECT_LT(relativeError(r[i], (1.0 + 0.5 * s) / (2.0 + 3.0 * s + s * s)), 1e-15);
  }
}

TEST(FrequencyResponse, SingularValuesOfRotatedDiagonal) {
  // U diag(3, 1) V^H with unitary U, V has singular values exactly 3 and 1; the SVD recovers them
  // to a few ulps of the largest (1e-13 is ample).
  std::mt19937 rng(8);
  const MatrixXcd U = randomUnitary(rng, 2), V = randomUnitary(rng, 2);
  const MatrixXcd m = U * Eigen::Vector2d(3.0, 1.0).cast<Complex>().asDiagonal() * V.adjoint();
  const Eigen::VectorXd sv = singularValues(m);
  ASSERT_EQ(sv.size(), 2);
  EXPECT_NEAR(sv(0), 3.0, 1e-13);  // largest first
  EXPECT_NEAR(sv(1), 1.0, 1e-13);
  EXPECT_NEAR(maxSingularValue(m), 3.0, 1e-13);
  EXPECT_NEAR(minSingularValue(m), 1.0, 1e-13);
}

// Against Eigen's one-sided Jacobi SVD (a different algorithm, high relative accuracy), on
// square, tall and wide random matrices, and on a column-graded one whose singular values span
// eleven decades: equal to a few ulps relative, down to the smallest (the reduction to a
// bidiagonal keeps a graded matrix's small values, and dqds keeps the bidiagonal's).
TEST(FrequencyResponse, SingularValuesMatchTheJacobiSvdRelativelyEvenWhenGraded) {
  std::mt19937 rng(10);
  std::normal_distribution<double> normal;
  const auto random = [&](int rows, int cols) {
    MatrixXcd m(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = Complex(normal(rng), normal(rng));
    return m;
  };
  const auto relative = [](const Eigen::VectorXd& got, const Eigen::VectorXd& want) {
    return ((got - want).array() / want.array()).abs().maxCoeff();
  };
  for (const auto& [rows, cols] : std::vector<std::pair<int, int>>{{12, 12}, {7, 3}, {3, 7}, {2, 1}, {1, 4}}) {
    const MatrixXcd m = random(rows, cols);
    const Eigen::VectorXd want = Eigen::JacobiSVD<MatrixXcd>(m).singularValues();
    const Eigen::VectorXd got = singularValues(m);
    ASSERT_EQ(got.size(), want.size()) << rows << "x" << cols;
    EXPECT_LT(relative(got, want), 1e-13) << rows << "x" << cols;
  }
  MatrixXcd graded = random(12, 12);
  for (int j = 0; j < 12; ++j) graded.col(j) *= std::pow(10.0, -j);
  const Eigen::VectorXd want = Eigen::JacobiSVD<MatrixXcd>(graded).singularValues();
  ASSERT_LT(want(11), 1e-9 * want(0));
  EXPECT_LT(relative(singularValues(graded), want), 1e-13);
  EXPECT_LT(relative(singularValues(graded.adjoint()), want), 1e-13);
}

// The reduction scales by a power of 2 before its sums of squares: matrices near the ends of the
// double range keep their values (relative to the same matrix at unit scale), and zero ones, or
// ones with a zero column, give zeros.
TEST(FrequencyResponse, SingularValuesAtTheEndsOfTheDoubleRange) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  MatrixXcd m(5, 4);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = Complex(normal(rng), normal(rng));
  const Eigen::VectorXd unit = singularValues(m);
  // The last scale puts the largest value at 3e307 (the double range ends at 1.8e308).
  for (const double scale : {1e300, 1e-300, 1e-310, std::ldexp(1.0, 1019)}) {
    const Eigen::VectorXd got = singularValues(MatrixXcd(m * scale));
    ASSERT_TRUE(got.allFinite()) << scale;
    const double tolerance = scale < 1e-300 ? 1e-8 : 1e-13;  // 1e-310 is subnormal: fewer digits in the input
    EXPECT_LT(((got / scale - unit).array() / unit.array()).abs().maxCoeff(), tolerance) << scale;
  }
  EXPECT_EQ(singularValues(MatrixXcd::Zero(4, 3)), Eigen::VectorXd::Zero(3));
  MatrixXcd zero_column = m;
  zero_column.col(2).setZero();
  EXPECT_LT(singularValues(zero_column)(3), 1e-14 * unit(0));  // zero, but for round-off of the largest
  EXPECT_NEAR(singularValues(zero_column)(0), Eigen::JacobiSVD<MatrixXcd>(zero_column).singularValues()(0), 1e-13 * unit(0));
}

TEST(FrequencyResponse, SingularValuesOfRectangularAndSingularMatrices) {
  std::mt19937 rng(9);
  // 3x2 with singular values 5 and 0.5.
  MatrixXcd sigma = MatrixXcd::Zero(3, 2);
  sigma(0, 0) = 5.0;
  sigma(1, 1) = 0.5;
  const MatrixXcd m = randomUnitary(rng, 3) * sigma * randomUnitary(rng, 2).adjoint();
  const Eigen::VectorXd sv = singularValues(m);
  ASSERT_EQ(sv.size(), 2);
  EXPECT_NEAR(sv(0), 5.0, 1e-13);
  EXPECT_NEAR(sv(1), 0.5, 1e-13);

  // Rank one: u v^H has singular values |u||v| and 0.
  const Eigen::VectorXcd u = randomUnitary(rng, 3).col(0) * 2.0, v = randomUnitary(rng, 3).col(1) * 1.5;
  const MatrixXcd rank_one = u * v.adjoint();
  EXPECT_NEAR(maxSingularValue(rank_one), 3.0, 1e-13);
  EXPECT_NEAR(minSingularValue(rank_one), 0.0, 1e-13);

  // A scalar: |3 - 4j| = 5.
  EXPECT_DOUBLE_EQ(maxSingularValue(MatrixXcd::Constant(1, 1, Complex(3.0, -4.0))), 5.0);
  EXPECT_DOUBLE_EQ(minSingularValue(MatrixXcd::Constant(1, 1, Complex(3.0, -4.0))), 5.0);
}

TEST(FrequencyResponse, BodeOfFirstOrderLag) {
  // 1 / (s + 1): |G(jw)| = 1 / sqrt(1 + w^2), arg = -atan(w). At the corner w = 1: -10 log10(2)
  // = -3.0103 dB and -45 degrees.
  const TransferFunction lag(Polynomial{1.0}, Polynomial{1.0, 1.0});
  const std::vector<double> w{0.001, 1.0, 1000.0};
  const Bode b = bode(w, frequencyResponse(lag, w));
  ASSERT_EQ(b.magnitude_db.size(), 3u);
  ASSERT_EQ(b.phase_deg.size(), 3u);
  EXPECT_EQ(b.w_rad_s, w);
  EXPECT_NEAR(b.magnitude_db[1], -3.0103, 1e-4);
  EXPECT_NEAR(b.magnitude_db[1], -10.0 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(b.phase_deg[1], -45.0, 1e-12);
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(b.magnitude_db[i], -10.0 * std::log10(1.0 + w[i] * w[i]), 1e-12) << "w = " << w[i];
    EXPECT_NEAR(b.phase_deg[i], -std::atan(w[i]) * kRadToDeg, 1e-10) << "w = " << w[i];
  }
}

TEST(FrequencyResponse, BodePhaseUnwrapsContinuouslyThroughMinus180) {
  // 1 / (s + 1)^4: |G| = (1 + w^2)^-2 and phase -4 atan(w), from ~0 to ~-360 degrees; arg() alone would jump from -180
  // to +180 where the phase crosses -180 (at w = 1).
  const TransferFunction g(Polynomial{1.0}, Polynomial{1.0, 4.0, 6.0, 4.0, 1.0});
  const std::vector<double> w = logspace(0.01, 1000.0, 300);
  const Bode b = bode(w, frequencyResponse(g, w));
  ASSERT_EQ(b.phase_deg.size(), w.size());
  for (size_t i = 0; i < w.size(); ++i) {
    // Closed form to ~1e-12 degrees (round-off in arg and atan); 1e-9 is loose but still exact
    // compared with a 360 degree wrapping error.
    EXPECT_NEAR(b.phase_deg[i], -4.0 * std::atan(w[i]) * kRadToDeg, 1e-9) << "w = " << w[i];
    EXPECT_NEAR(b.magnitude_db[i], -40.0 * std::log10(1.0 + w[i] * w[i]), 1e-9) << "w = " << w[i];
    if (i > 0) {
      EXPECT_LE(b.phase_deg[i], b.phase_deg[i - 1]) << "phase must decrease monotonically";
      EXPECT_LT(b.phase_deg[i - 1] - b.phase_deg[i], 10.0) << "no jumps between neighbours";
    }
  }
  EXPECT_LT(b.phase_deg.back(), -359.0);  // -4 atan(1000) = -359.77 degrees
  EXPECT_GT(b.phase_deg.front(), -3.0);   // -4 atan(0.01) = -2.29 degrees
}

TEST(FrequencyResponse, BodeUnwrapsAPureDelayOverManyTurns) {
  // e^{-j w T} on a linear grid: phase -w T exactly, several full turns, steps of 5.7 degrees.
  const double T = 1.0;
  std::vector<double> w;
  std::vector<Complex> r;
  for (int k = 1; k <= 200; ++k) {
    w.push_back(0.1 * k);
    r.push_back(std::polar(2.0, -w.back() * T));
  }
  const Bode b = bode(w, r);
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(b.phase_deg[i], -w[i] * T * kRadToDeg, 1e-9) << "w = " << w[i];
    EXPECT_NEAR(b.magnitude_db[i], 20.0 * std::log10(2.0), 1e-12);
  }
  EXPECT_LT(b.phase_deg.back(), -1100.0);  // 20 rad = -1145.9 degrees
}

}  // namespace
}  // namespace vmc
