// Tests of impulse and step responses against closed-form solutions of first- and second-order
// systems, and of the final value against the DC gain.

#include "lti/time_response.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "lti_test_support.hpp"

namespace vmc {
namespace {

using Eigen::MatrixXd;

// The responses are sampled by repeated multiplication with e^{A dt} (Pade approximant, accurate
// to ~eps), so after k steps the error is ~k eps relative to the response scale: ~1e-13 for the
// few hundred steps used here. 1e-10 is a margin of 1000 that still rejects e.g. a forward-Euler
// discretisation (error ~dt ~ 1e-2) or an off-by-one sample time (error ~dt * |y'|).
constexpr double kSampleTol = 1e-10;

StateSpace secondOrder(double zeta, double wn) {
  return StateSpace::fromTransferFunction(TransferFunction(Polynomial{wn * wn}, Polynomial{wn * wn, 2.0 * zeta * wn, 1.0}));
}

TEST(TimeResponse, TimeGridIsUniformAndIncludesTheEnd) {
  const TimeResponse r = stepResponse(StateSpace::fromTransferFunction(TransferFunction(Polynomial{1.0}, Polynomial{1.0, 1.0})), 2.0, 5);
  ASSERT_EQ(r.t_s.size(), 5u);
  ASSERT_EQ(r.y.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(r.t_s[k], 0.5 * k, 1e-15);
}

TEST(TimeResponse, RejectsBadArguments) {
  const StateSpace sys = secondOrder(0.5, 1.0);
  EXPECT_THROW(impulseResponse(sys, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(impulseResponse(sys, -1.0, 10), std::invalid_argument);
  EXPECT_THROW(impulseResponse(sys, 1.0, 1), std::invalid_argument);
  EXPECT_THROW(stepResponse(sys, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(stepResponse(sys, 1.0, 1), std::invalid_argument);
}

TEST(TimeResponse, ImpulseOfFirstOrderIsExponential) {
  // 1 / (s + a): h(t) = e^{-a t}.
  const double a = 2.0;
  const StateSpace sys = StateSpace::fromTransferFunction(TransferFunction(Polynomial{1.0}, Polynomial{a, 1.0}));
  const TimeResponse r = impulseResponse(sys, 5.0, 201);
  for (size_t k = 0; k < r.t_s.size(); ++k)
    EXPECT_NEAR(r.y[k](0, 0), std::exp(-a * r.t_s[k]), kSampleTol) << "t = " << r.t_s[k];
  EXPECT_DOUBLE_EQ(r.y[0](0, 0), 1.0);  // h(0+) = C B
}

TEST(TimeResponse, ImpulseLeavesOutTheFeedthroughDelta) {
  // (s + 3) / (s + 1) = 1 + 2 / (s + 1): on samples, h(t) = 2 e^{-t} (the delta from D = 1 is
  // not representable and is documented as left out).
  const StateSpace sys = StateSpace::fromTransferFunction(TransferFunction(Polynomial{3.0, 1.0}, Polynomial{1.0, 1.0}));
  const TimeResponse r = impulseResponse(sys, 4.0, 81);
  for (size_t k = 0; k < r.t_s.size(); ++k)
    EXPECT_NEAR(r.y[k](0, 0), 2.0 * std::exp(-r.t_s[k]), kSampleTol) << "t = " << r.t_s[k];
}

TEST(TimeResponse, ImpulseOfUnderdampedSecondOrder) {
  // w^2 / (s^2 + 2 zeta w s + w^2): h(t) = w / sqrt(1 - zeta^2) e^{-zeta w t} sin(wd t).
  const double zeta = 0.2, wn = 3.0, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const TimeResponse r = impulseResponse(secondOrder(zeta, wn), 10.0, 401);
  for (size_t k = 0; k < r.t_s.size(); ++k) {
    const double t = r.t_s[k];
    const double expected = wn / std::sqrt(1.0 - zeta * zeta) * std::exp(-zeta * wn * t) * std::sin(wd * t);
    EXPECT_NEAR(r.y[k](0, 0), expected, kSampleTol * wn) << "t = " << t;  // response scale ~ wn
  }
}

TEST(TimeResponse, StepOfFirstOrder) {
  // K / (tau s + 1): y(t) = K (1 - e^{-t / tau}).
  const double K = 2.5, tau = 0.4;
  const StateSpace sys = StateSpace::fromTransferFunction(TransferFunction(Polynomial{K}, Polynomial{1.0, tau}));
  const TimeResponse r = stepResponse(sys, 3.0, 151);
  for (size_t k = 0; k < r.t_s.size(); ++k)
    EXPECT_NEAR(r.y[k](0, 0), K * (1.0 - std::exp(-r.t_s[k] / tau)), kSampleTol * K) << "t = " << r.t_s[k];
  EXPECT_EQ(r.y[0](0, 0), 0.0);  // from rest, no feedthrough
}

TEST(TimeResponse, StepOfUnderdampedSecondOrderMatchesClosedForm) {
  // y(t) = 1 - e^{-zeta w t} (cos(wd t) + zeta / sqrt(1 - zeta^2) sin(wd t)).
  for (double zeta : {0.05, 0.2, 0.7}) {
    const double wn = 3.0, wd = wn * std::sqrt(1.0 - zeta * zeta);
    const TimeResponse r = stepResponse(secondOrder(zeta, wn), 10.0, 501);
    for (size_t k = 0; k < r.t_s.size(); ++k) {
      const double t = r.t_s[k];
      const double expected =
          1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
      EXPECT_NEAR(r.y[k](0, 0), expected, kSampleTol) << "zeta = " << zeta << ", t = " << t;
    }
    // The overshoot peak at t = pi / wd is exp(-zeta pi / sqrt(1 - zeta^2)) above 1.
    const double t_peak = M_PI / wd;
    const double overshoot = std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta));
    const TimeResponse at_peak = stepResponse(secondOrder(zeta, wn), t_peak, 2);
    EXPECT_NEAR(at_peak.y[1](0, 0), 1.0 + overshoot, kSampleTol) << "zeta = " << zeta;
  }
}

TEST(TimeResponse, StepIncludesFeedthrough) {
  // (s + 3) / (s + 1): y(t) = 3 - 2 e^{-t}, starting at D = 1.
  const StateSpace sys = StateSpace::fromTransferFunction(TransferFunction(Polynomial{3.0, 1.0}, Polynomial{1.0, 1.0}));
  const TimeResponse r = stepResponse(sys, 4.0, 81);
  EXPECT_DOUBLE_EQ(r.y[0](0, 0), 1.0);
  for (size_t k = 0; k < r.t_s.size(); ++k)
    EXPECT_NEAR(r.y[k](0, 0), 3.0 - 2.0 * std::exp(-r.t_s[k]), kSampleTol) << "t = " << r.t_s[k];
}

TEST(TimeResponse, FinalValueEqualsDcGain) {
  // (3 s^2 + 2 s + 5) / ((s + 1)(s + 2)(s + 0.5)): DC gain 5 / (1 * 2 * 0.5) = 5. The slowest
  // pole is -0.5, so after 80 s the transient is ~e^{-40} ~ 4e-18 of its initial size.
  const TransferFunction tf(Polynomial{5.0, 2.0, 3.0}, Polynomial::fromRoots({-1.0, -2.0, -0.5}));
  ASSERT_DOUBLE_EQ(tf.dcGain(), 5.0);
  const TimeResponse r = stepResponse(StateSpace::fromTransferFunction(tf), 80.0, 801);
  EXPECT_NEAR(r.y.back()(0, 0), 5.0, kSampleTol * 5.0);
  // And the impulse response has decayed to zero.
  const TimeResponse h = impulseResponse(StateSpace::fromTransferFunction(tf), 80.0, 801);
  EXPECT_NEAR(h.y.back()(0, 0), 0.0, 1e-12);
}

TEST(TimeResponse, MimoFinalValueIsTheDcGainMatrix) {
  // Random stable 4-state, 3-input, 2-output system with ||e^{At}|| <= e^{-0.5 t} (see
  // randomStableSystem): after 80 s the step response equals -C A^-1 B + D to round-off.
  std::mt19937 rng(4);
  const StateSpace sys = lti_test::randomStableSystem(rng, 4, 3, 2);
  const MatrixXd dc = sys.D - sys.C * sys.A.partialPivLu().solve(sys.B);
  const TimeResponse r = stepResponse(sys, 80.0, 401);
  ASSERT_EQ(r.y.back().rows(), 2);
  ASSERT_EQ(r.y.back().cols(), 3);
  EXPECT_LT((r.y.back() - dc).norm(), kSampleTol * std::max(1.0, dc.norm()));
  // From rest: the first sample is the feedthrough alone.
  EXPECT_EQ((r.y.front() - sys.D).norm(), 0.0);
}

TEST(TimeResponse, ColumnsAreResponsesToEachInput) {
  // diag(1 / (s + 1), 4 / (s^2 + 2 s + 4)): column j responds to a step on input j only.
  const double zeta = 0.5, wn = 2.0, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const StateSpace sys = append(StateSpace::fromTransferFunction(TransferFunction(Polynomial{1.0}, Polynomial{1.0, 1.0})),
                                secondOrder(zeta, wn));
  const TimeResponse r = stepResponse(sys, 6.0, 121);
  for (size_t k = 0; k < r.t_s.size(); ++k) {
    const double t = r.t_s[k];
    const MatrixXd& y = r.y[k];
    ASSERT_EQ(y.rows(), 2);
    ASSERT_EQ(y.cols(), 2);
    EXPECT_NEAR(y(0, 0), 1.0 - std::exp(-t), kSampleTol) << "t = " << t;
    const double second =
        1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
    EXPECT_NEAR(y(1, 1), second, kSampleTol) << "t = " << t;
    // The cross terms are structurally zero (the block-diagonal exponential keeps them so up to
    // round-off of the Pade approximant of the zero blocks).
    EXPECT_NEAR(y(0, 1), 0.0, 1e-14) << "t = " << t;
    EXPECT_NEAR(y(1, 0), 0.0, 1e-14) << "t = " << t;
  }
}

TEST(TimeResponse, StepOfStaticGainIsTheGain) {
  MatrixXd d(2, 1);
  d << 2.0, -0.5;
  const TimeResponse r = stepResponse(StateSpace::gain(d), 1.0, 3);
  ASSERT_EQ(r.y.size(), 3u);
  for (const MatrixXd& y : r.y) EXPECT_EQ((y - d).norm(), 0.0);
}

// Regression: a system with no states (StateSpace::gain) once reached Eigen's matrix exponential
// of a 0x0 matrix (an assertion without NDEBUG). The documented result, C e^{At} B with the
// D delta(t) left out, is identically zero.
TEST(TimeResponse, ImpulseOfStaticGainIsZero) {
  MatrixXd d(2, 1);
  d << 2.0, -0.5;
  const TimeResponse r = impulseResponse(StateSpace::gain(d), 1.0, 3);
  ASSERT_EQ(r.y.size(), 3u);
  for (const MatrixXd& y : r.y) {
    ASSERT_EQ(y.rows(), 2);
    ASSERT_EQ(y.cols(), 1);
    EXPECT_EQ(y.norm(), 0.0);
  }
}

}  // namespace
}  // namespace vmc
