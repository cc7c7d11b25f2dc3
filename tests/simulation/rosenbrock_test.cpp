// The Rosenbrock-W integrator (rosw-ros34pw2): its order with any W, as a W-method must keep it,
// and large steps on a stiff problem with a lagged W. Its root location, restarts and counters are
// tested with every other method in integrator_test.cpp.
#include <cmath>

#include <gtest/gtest.h>

#include "simulation/engine/integrator.hpp"
#include "simulation/engine/rosenbrock_integrator.hpp"

namespace vmc {
namespace {

/// A nonlinear, non-autonomous scalar-pair test: y1' = -y2 + cos(t) y1 y2, y2' = y1 - y2^2 / 2 + sin(t).
int testRhs(double t, Integrator::ConstState y, Integrator::StateRate ydot) {
  ydot(0) = -y(1) + std::cos(t) * y(0) * y(1);
  ydot(1) = y(0) - 0.5 * y(1) * y(1) + std::sin(t);
  return 0;
}

/// Steps of h from y0 with W given: at tolerances so loose that every step is accepted, the
/// output times at multiples of h set the step.
Eigen::VectorXd integrateFixed(const Eigen::MatrixXd& w, double h, double t_end) {
  IntegratorOptions o;
  o.method = "rosw-ros34pw2";
  o.relative_tolerance = 1e3;
  o.absolute_tolerance = 1e3;
  o.jacobian_max_age_s = 1e9;
  auto jacobian = [w](double, Integrator::ConstState, Eigen::Ref<Eigen::MatrixXd> j) {
    j = w;
    return 0;
  };
  auto integrator = makeIntegrator(2, 0, testRhs, {}, o, jacobian);
  integrator->restart(0.0, Eigen::Vector2d(0.4, -0.3), 0);
  const int steps = static_cast<int>(std::lround(t_end / h));
  for (int k = 1; k <= steps; ++k) {
    const Integrator::Result r = integrator->advance(k * h, true, 10);
    EXPECT_EQ(r.status, Integrator::Status::kReached) << r.failure;
  }
  // The run begins with the initial-step estimate and grows to h within a few steps (smaller
  // steps, of smaller error); every later interval is a single step of h.
  EXPECT_LE(integrator->stats().steps, steps + 6);
  return integrator->state();
}

TEST(RosenbrockW, IsThirdOrderWithAnyApproximationOfTheJacobian) {
  // Reference: the same method at a 32x smaller step (its error there is 32^3 times smaller).
  const double t_end = 1.0;
  Eigen::MatrixXd random(2, 2);
  random << 0.7, -1.3, 2.1, 0.4;
  for (const Eigen::MatrixXd& w : {Eigen::MatrixXd(Eigen::MatrixXd::Zero(2, 2)), random}) {
    const Eigen::VectorXd reference = integrateFixed(w, 1.0 / 1024, t_end);
    const double e1 = (integrateFixed(w, 1.0 / 16, t_end) - reference).norm();
    const double e2 = (integrateFixed(w, 1.0 / 32, t_end) - reference).norm();
    const double order = std::log2(e1 / e2);
    EXPECT_GT(order, 2.8) << "W =\n" << w << "\nerrors " << e1 << " " << e2;
    EXPECT_LT(order, 3.3) << "W =\n" << w << "\nerrors " << e1 << " " << e2;
  }
}

TEST(RosenbrockW, FollowsAStiffProblemWithLargeStepsAndALaggedJacobian) {
  // Prothero-Robinson, y' = -k (y - cos t) - sin t, y = cos t: stiffness k = 1e6, far beyond any
  // explicit method's 1e-6 s step limit. The Jacobian is cached across restarts (every 1 ms, as a
  // sampled controller's ticks) for up to 20 ms.
  const double k = 1e6;
  auto rhs = [k](double t, Integrator::ConstState y, Integrator::StateRate ydot) {
    ydot(0) = -k * (y(0) - std::cos(t)) - std::sin(t);
    return 0;
  };
  IntegratorOptions o;
  o.method = "rosw-ros34pw2";
  o.relative_tolerance = 1e-6;
  o.absolute_tolerance = 1e-8;
  auto integrator = makeIntegrator(1, 0, rhs, {}, o);
  integrator->restart(0.0, Eigen::VectorXd::Constant(1, 1.0), 0);
  double worst = 0.0;
  for (int tick = 1; tick <= 1000; ++tick) {
    const Integrator::Result r = integrator->advance(1e-3 * tick, true, 1000);
    ASSERT_EQ(r.status, Integrator::Status::kReached) << r.failure;
    worst = std::max(worst, std::abs(integrator->state()(0) - std::cos(r.t)));
    integrator->restart(r.t, integrator->state(), 0);
  }
  EXPECT_LT(worst, 1e-6);
  const IntegratorStats s = integrator->stats();
  EXPECT_LT(s.steps, 3000);           // about one a tick
  EXPECT_LT(s.jacobian_evals, 200);   // the cache serves most ticks
  EXPECT_GT(s.jacobian_reuses, 500);
}

}  // namespace
}  // namespace vmc
