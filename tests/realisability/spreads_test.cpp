// Performance spreads below w_b (section 7.2).

#include <gtest/gtest.h>

#include "lti/frequency_response.hpp"
#include "analysis/realisability/spreads.hpp"
#include "models/linear/chapter8.hpp"

namespace vmc {
namespace {

TEST(Spreads, IdealActuatorsHaveNoSpread) {
  LinearVmcProblem p = chapter8Problem({});
  p.actuators = {idealTorqueSource()};
  const SpreadResult r = performanceSpreads(p, 10.0);
  EXPECT_NEAR(r.d_vm, 0.0, 1e-12);
  EXPECT_NEAR(r.d_cl, 0.0, 1e-18);
}

TEST(Spreads, MatchBruteForceMaximumBelowTheBreakFrequency) {
  for (double wv : {5.0, 25.0}) {
    Chapter8Parameters c;
    c.wv = wv;
    const LinearVmcProblem p = chapter8Problem(c);
    const SpreadResult r = performanceSpreads(p, 10.0);
    double vm = 0.0, cl = 0.0;
    for (double w : logspace(1e-3, 10.0, 100000)) {
      vm = std::max(vm, virtualModelSpread(p, w));
      cl = std::max(cl, closedLoopSpread(p, w));
    }
    EXPECT_NEAR(r.d_vm, vm, 1e-7 * vm);
    EXPECT_NEAR(r.d_cl, cl, 1e-7 * cl);
    EXPECT_LE(r.d_vm_w_rad_s, 10.0);
  }
}

TEST(Spreads, RejectNonPositiveBreakFrequency) {
  EXPECT_THROW(performanceSpreads(chapter8Problem({}), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace vmc
