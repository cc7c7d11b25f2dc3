// The chapter-7 identities, checked numerically at random frequencies through independent
// routes (pointwise complex algebra, SISO transfer-function algebra, the closed-loop state space),
// and the corrected chapter-8 closed forms.

#include <random>

#include <gtest/gtest.h>

#include "analysis/realisability/closed_loop.hpp"
#include "analysis/realisability/linear_vmc_system.hpp"
#include "test_problems.hpp"

namespace vmc {
namespace {

using Eigen::MatrixXcd;

double relativeError(const MatrixXcd& a, const MatrixXcd& b) { return (a - b).norm() / std::max(b.norm(), 1e-300); }

std::vector<Complex> randomFrequencies(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> log_w(-1.0, 3.0);
  std::vector<Complex> s;
  for (int i = 0; i < count; ++i) s.emplace_back(0.0, std::pow(10.0, log_w(rng)));
  return s;
}

TEST(ChapterSevenIdentities, ActualVirtualModelIsGTimesVmMinusZ) {
  const Chapter8Parameters c;
  const LinearVmcProblem p = chapter8Problem(c);
  // SISO route: the same product and difference in transfer-function algebra (eq 7.4).
  const TransferFunction vm({c.mr * c.wv * c.wv, 2.0 * c.zv * c.wv * c.mr}, Polynomial{1.0});
  const TransferFunction vm_actual = p.actuators[0].G * vm - p.actuators[0].Z;
  EXPECT_EQ(vm_actual.den().degree(), 2) << "shared denominator lost: the actuator order doubled";
  for (const Complex& s : randomFrequencies(1, 50))
    EXPECT_LT(std::abs(actualVirtualModel(p, s)(0, 0) - vm_actual(s)), 1e-12 * std::abs(vm_actual(s)));
}

TEST(ChapterSevenIdentities, ClosedLoopsMatchTheStateSpaceRealisation) {
  for (int n : {1, 2, 3}) {
    const LinearVmcProblem p = n == 1 ? chapter8Problem({}) : testing::randomMimoProblem(n, 10 + n);
    const StateSpace cl_actual = actualClosedLoopSystem(p), cl = desiredClosedLoopSystem(p);
    for (const Complex& s : randomFrequencies(2 + n, 40)) {
      // CL' = (I + R VM')^-1 R (7.6 with the MIMO order of the loop), pointwise, against
      // C (sI - A)^-1 B of the realisation.
      const MatrixXcd r = robotAdmittance(p, s), vma = actualVirtualModel(p, s);
      const MatrixXcd I = MatrixXcd::Identity(n, n);
      const MatrixXcd formula = (I + r * vma).inverse() * r;
      if (n > 1) {  // the printed order R (I + R VM')^-1 is not the closed loop once R, VM' do not commute
        EXPECT_GT(relativeError(r * (I + r * vma).inverse(), formula), 1e-6);
      } else {
        EXPECT_LT(relativeError(r * (I + r * vma).inverse(), formula), 1e-12);
      }
      EXPECT_LT(relativeError(cl_actual.evaluate(s), formula), 1e-9) << "n=" << n << " s=" << s;
      EXPECT_LT(relativeError(actualClosedLoop(p, s), formula), 1e-12);
      EXPECT_LT(relativeError(cl.evaluate(s), desiredClosedLoop(p, s)), 1e-9);
    }
  }
}

TEST(ChapterSevenIdentities, MultiplicativeErrorAndLoopTransfer) {
  for (int n : {1, 2, 3}) {
    const LinearVmcProblem p = n == 1 ? chapter8Problem({}) : testing::randomMimoProblem(n, 20 + n);
    const MatrixXcd I = MatrixXcd::Identity(n, n);
    for (const Complex& s : randomFrequencies(5 + n, 40)) {
      const MatrixXcd vm = virtualModel(p, s), r = robotAdmittance(p, s);
      // E defined by VM' = (I - E) VM, with E = (I - G) + Z VM^-1 (7.1).
      EXPECT_LT(relativeError((I - multiplicativeError(p, s)) * vm, actualVirtualModel(p, s)), 1e-11);
      // T = -VM R (I + VM R)^-1 (7.2), and the loop it closes with E reproduces CL':
      // theta = R(tau_env + w), w = E VM theta  =>  CL' = (I - R E VM)^-1 R ... = R (I + R VM')^-1.
      const MatrixXcd t = loopTransfer(p, s);
      EXPECT_LT(relativeError(t, -vm * r * (I + vm * r).inverse()), 1e-11);
      const MatrixXcd cl_via_error = (I + r * vm - r * multiplicativeError(p, s) * vm).inverse() * r;
      EXPECT_LT(relativeError(cl_via_error, actualClosedLoop(p, s)), 1e-10);
    }
  }
}

/// The chapter-8 quantities in closed form, re-derived with the sign of eq 6.3 throughout
/// (the printed 8.6 and 8.9 carry -k_s where +k_s follows from 6.3 and 7.4; 8.7 lacks an s on
/// 2 zeta_v w_v, and 8.8 has a spurious 1/M_r).
struct Chapter8ClosedForms {
  Chapter8Parameters c;
  Complex den(Complex s) const { return s * s + 2.0 * c.zn * c.wn * s + c.wn * c.wn; }
  Complex vm(Complex s) const { return c.mr * (2.0 * c.zv * c.wv * s + c.wv * c.wv); }
  Complex vmActual(Complex s) const {  // corrected 8.6
    const double a2 = c.ks + c.mr * (2.0 * c.zn * c.wn) * (2.0 * c.zv * c.wv);
    const double a1 = c.mr * (2.0 * c.zv * c.wv * c.wn * c.wn + 2.0 * c.zn * c.wn * c.wv * c.wv);
    const double a0 = c.mr * c.wv * c.wv * c.wn * c.wn;
    return (a2 * s * s + a1 * s + a0) / den(s);
  }
  Complex error(Complex s) const { return s * s * (vm(s) - c.ks) / (den(s) * vm(s)); }  // corrected 8.7
  Complex loop(Complex s) const {  // corrected 8.8 (up to the sign of 7.2)
    return (2.0 * c.zv * c.wv * s + c.wv * c.wv) / (s * s + 2.0 * c.zv * c.wv * s + c.wv * c.wv);
  }
  Polynomial characteristic() const {  // corrected denominator of 8.9
    const double m = c.mr, zn = c.zn, wn = c.wn, zv = c.zv, wv = c.wv;
    return Polynomial{m * wv * wv * wn * wn, m * (2 * zv * wv * wn * wn + 2 * zn * wn * wv * wv),
                      c.ks + m * ((2 * zn * wn) * (2 * zv * wv) + wn * wn), 2 * zn * wn * m, m};
  }
};

TEST(ChapterEightClosedForms, CorrectedEquations86To89) {
  for (double wv : {5.0, 10.0, 25.0}) {
    Chapter8ClosedForms f;
    f.c.wv = wv;
    const LinearVmcProblem p = chapter8Problem(f.c);
    for (const Complex& s : randomFrequencies(9, 30)) {
      EXPECT_LT(std::abs(actualVirtualModel(p, s)(0, 0) - f.vmActual(s)), 1e-12 * std::abs(f.vmActual(s)));
      EXPECT_LT(std::abs(multiplicativeError(p, s)(0, 0) - f.error(s)), 1e-12 * std::abs(f.error(s)));
      EXPECT_LT(std::abs(-loopTransfer(p, s)(0, 0) - f.loop(s)), 1e-12 * std::abs(f.loop(s)));
    }
    std::vector<Complex> expected = f.characteristic().roots(), actual = actualClosedLoopSystem(p).poles();
    ASSERT_EQ(expected.size(), actual.size());
    const auto order = [](Complex a, Complex b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); };
    std::sort(expected.begin(), expected.end(), order);
    std::sort(actual.begin(), actual.end(), order);
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_LT(std::abs(expected[i] - actual[i]), 1e-9 * std::abs(expected[i]));
  }
}

TEST(ChapterEightClosedForms, PureVirtualSpringTendsToThePhysicalSpring) {
  // With a pure virtual spring (zeta_v = 0) G VM -> 0 at high frequency and the robot feels only
  // -Z -> +k_s: the SEA's spring to ground, a restoring force (the physics behind the sign of 6.3).
  Chapter8Parameters c;
  c.zv = 0.0;
  const LinearVmcProblem p = chapter8Problem(c);
  const Complex high = actualVirtualModel(p, Complex(0.0, 1e7))(0, 0);
  EXPECT_NEAR(high.real(), c.ks, 1e-3 * c.ks);
  EXPECT_NEAR(actualVirtualModel(p, Complex(0.0, 1e-6))(0, 0).real(), c.mr * c.wv * c.wv, 1e-6);  // DC: VM' = k_v
}

}  // namespace
}  // namespace vmc
