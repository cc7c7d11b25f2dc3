// Poles to full accuracy: balancing, polishing, against 50-digit references.

#include <random>

#include <gtest/gtest.h>

#include "lti/eigenvalues.hpp"
#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/prepared_problem.hpp"
#include "models/linear/chapter8.hpp"
#include "tests/lti/multiprecision.hpp"

namespace vmc {
namespace {

using testing::Mp;

/// Largest relative distance from each computed root to its nearest reference root.
double worstRelativeError(const std::vector<Complex>& computed, const std::vector<Complex>& reference) {
  EXPECT_EQ(computed.size(), reference.size());
  double worst = 0.0;
  for (const Complex& c : computed) {
    double nearest = HUGE_VAL;
    for (const Complex& r : reference) nearest = std::min(nearest, std::abs(c - r) / std::abs(r));
    worst = std::max(worst, nearest);
  }
  return worst;
}

TEST(Eigenvalues, BalancingIsAnExactSimilarityByPowersOfTwo) {
  Eigen::MatrixXd a(3, 3);
  a << 1.0, 1e6, 0.0, 1e-6, 2.0, 1e4, 0.0, 1e-4, 3.0;
  const Eigen::VectorXd d = balancingScales(a);
  for (int i = 0; i < 3; ++i) {
    int exponent = 0;
    EXPECT_EQ(std::frexp(d[i], &exponent), 0.5) << d[i];  // a power of two
  }
  const Eigen::MatrixXd b = d.cwiseInverse().asDiagonal() * a * d.asDiagonal();
  EXPECT_LT(b.cwiseAbs().maxCoeff(), 1e3);  // rows and columns now of comparable size
  EXPECT_EQ(b.diagonal(), a.diagonal());
}

TEST(Eigenvalues, IssueExampleRealPartToTwelveDigits) {
  // vmc analyze --ks 150 --wn 80 --zn 0.3 --mr 12 --zv 0.6 --wb 30 --wv 37.632037: the unbalanced
  // QR gave Re = 0.2440799339 for the pole whose exact real part is 0.24408026511597...
  Chapter8Parameters c;
  c.ks = 150, c.wn = 80, c.zn = 0.3, c.mr = 12, c.zv = 0.6, c.wv = 37.632037;
  const std::vector<Complex> exact =
      testing::exactRoots(testing::chapterEightQuartic(c.ks, c.wn, c.zn, c.mr, c.zv, c.wv));
  double exact_re = -HUGE_VAL;
  for (const Complex& r : exact) exact_re = std::max(exact_re, r.real());
  EXPECT_NEAR(exact_re, 0.2440802651, 1e-10);
  const LinearVmcProblem p = chapter8Problem(c);
  for (const std::vector<Complex>& poles : {actualClosedLoopSystem(p).poles(), PreparedProblem(p).actualPoles()}) {
    double re = -HUGE_VAL;
    for (const Complex& r : poles) re = std::max(re, r.real());
    EXPECT_NEAR(re, exact_re, 1e-12 * exact_re);
    EXPECT_LT(worstRelativeError(poles, exact), 1e-13);
  }
}

TEST(Eigenvalues, ChapterEightPolesOnRandomParametersToTwelveDigits) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> logu(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    Chapter8Parameters c;
    c.ks = 10.0 * std::pow(10.0, logu(rng)), c.wn = 30.0 * std::pow(10.0, logu(rng));
    c.zn = 0.05 + 0.9 * (logu(rng) + 1.0) / 2.0, c.mr = 10.0 * std::pow(10.0, logu(rng));
    c.zv = 0.01 + (logu(rng) + 1.0) / 2.0, c.wv = 20.0 * std::pow(10.0, logu(rng));
    const std::vector<Complex> exact =
        testing::exactRoots(testing::chapterEightQuartic(c.ks, c.wn, c.zn, c.mr, c.zv, c.wv));
    const LinearVmcProblem p = chapter8Problem(c);
    EXPECT_LT(worstRelativeError(actualClosedLoopSystem(p).poles(), exact), 1e-12) << "trial " << trial;
    EXPECT_LT(worstRelativeError(PreparedProblem(p).actualPoles(), exact), 1e-12) << "trial " << trial;
  }
}

TEST(Eigenvalues, PolynomialRootsToTwelveDigitsAcrossDecades) {
  // Roots spread over six decades and a lightly damped pair: a companion matrix far from balanced.
  const std::vector<Complex> roots{-1e-3, -0.5, Complex(-0.02, 40.0), Complex(-0.02, -40.0), -300.0, -2e3};
  const Polynomial p = Polynomial::fromRoots(roots);
  std::vector<Mp> c;
  for (double x : p.coefficients()) c.push_back(Mp(x));
  EXPECT_LT(worstRelativeError(p.roots(), testing::exactRoots(c)), 1e-12);
}

TEST(Eigenvalues, ConjugatePairsStayExactlyConjugate) {
  const std::vector<Complex> poles = actualClosedLoopSystem(chapter8Problem({})).poles();
  for (const Complex& p : poles) {
    if (p.imag() == 0.0) continue;
    EXPECT_NE(std::find(poles.begin(), poles.end(), std::conj(p)), poles.end());
  }
}

TEST(Eigenvalues, RepeatedEigenvalueIsLeftAsQrGaveIt) {
  // A Jordan block: Newton converges only linearly there; the guard keeps the QR estimates.
  Eigen::MatrixXd a(2, 2);
  a << -3.0, 1.0, 0.0, -3.0;
  for (const Complex& e : accurateEigenvalues(a)) EXPECT_NEAR(std::abs(e + 3.0), 0.0, 1e-7);
}

}  // namespace
}  // namespace vmc
