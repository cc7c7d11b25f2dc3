// The Integrator interface (CVODE and ARKODE behind one name each), the stiff Jacobian the
// implicit methods use, the whole-run budgets and the up-front bounds of issue 9 case 7.
#include <cmath>

#include <gtest/gtest.h>

#include "simulation_test_support.hpp"

#include "models/parameter_error.hpp"
#include "simulation/engine/ground_contact.hpp"
#include "simulation/engine/integrator.hpp"
#include "simulation/engine/mujoco_stepper.hpp"
#include "simulation/engine/simulator.hpp"
#include "simulation/engine/sundials_support.hpp"

namespace vmc {
namespace {

/// y = (x, v), x'' = -w^2 x from x = 1, v = 0: x = cos(w t), with one root where x falls through 0.
struct Oscillator {
  double w = 3.0;
  Integrator::Rhs rhs() const {
    return [w = w](double, Integrator::ConstState y, Integrator::StateRate ydot) {
      ydot(0) = y(1);
      ydot(1) = -w * w * y(0);
      return 0;
    };
  }
  Integrator::Roots roots() const {
    return [](double, Integrator::ConstState y, Integrator::StateRate g) { g(0) = y(0); };
  }
};

std::unique_ptr<Integrator> oscillatorIntegrator(const std::string& method, const Oscillator& osc) {
  IntegratorOptions o;
  o.method = method;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  auto integrator = makeIntegrator(2, 1, osc.rhs(), osc.roots(), o);
  integrator->restart(0.0, Eigen::Vector2d(1.0, 0.0), 0);
  return integrator;
}

TEST(Integrators, EveryNamedMethodFollowsTheOscillatorFindsItsRootAndCountsItsWork) {
  const Oscillator osc;
  ASSERT_GE(integratorNames().size(), 7u);
  for (const IntegratorInfo& info : integratorNames()) {
    SCOPED_TRACE(info.name);
    auto integrator = oscillatorIntegrator(info.name, osc);
    EXPECT_EQ(integrator->name(), info.name);
    // The first root, x = 0 at t = pi / (2 w), located as a falling sign change.
    const Integrator::Result root = integrator->advance(2.0, true, 2000000);
    ASSERT_EQ(root.status, Integrator::Status::kRoot) << root.failure;
    // Local error control: an L-stable 3rd-order pair's global error on an undamped oscillator is
    // a few 1e-6 after a quarter period at these tolerances.
    EXPECT_NEAR(root.t, M_PI / (2.0 * osc.w), 1e-5);
    ASSERT_EQ(root.roots.size(), 1u);
    EXPECT_EQ(root.roots[0], -1);
    // Restart past the root (as the simulator does at an event) and reach a stop time exactly.
    const Eigen::Vector2d y_root = integrator->state();
    integrator->restart(root.t, y_root, 1);
    const Integrator::Result end = integrator->advance(1.0, true, 2000000);
    ASSERT_EQ(end.status, Integrator::Status::kReached) << end.failure;
    EXPECT_DOUBLE_EQ(end.t, 1.0);
    EXPECT_NEAR(integrator->state()(0), std::cos(osc.w * 1.0), 1e-5);
    EXPECT_NEAR(integrator->state()(1), -osc.w * std::sin(osc.w * 1.0), 1e-4);
    const IntegratorStats s = integrator->stats();
    EXPECT_GT(s.steps, 5);
    EXPECT_GE(s.rhs_evals, s.steps);
    EXPECT_EQ(s.restarts, 1);
    EXPECT_GT(s.root_evals, 0);
    if (info.implicit) EXPECT_GT(s.jacobian_evals, 0);
    else EXPECT_EQ(s.jacobian_evals, 0);
  }
}

TEST(Integrators, ARestartKeepsTheCountersOfEveryMethod) {
  // ARKODE's Reset keeps its counters, CVODE's ReInit clears them: both must report the sum.
  const Oscillator osc;
  for (const std::string method : {"cvode-bdf", "erk-dp54", "dirk-ark32"}) {
    SCOPED_TRACE(method);
    auto integrator = oscillatorIntegrator(method, osc);
    long previous = 0;
    for (int k = 1; k <= 10; ++k) {
      ASSERT_NE(integrator->advance(0.05 * k, true, 100000).status, Integrator::Status::kFailed);
      const long steps = integrator->stats().steps;
      EXPECT_GT(steps, previous);
      previous = steps;
      integrator->restart(0.05 * k, integrator->state(), 0);
    }
    EXPECT_EQ(integrator->stats().restarts, 10);
  }
}

TEST(Integrators, StepLimitEndsTheCallWithTooMuchWork) {
  const Oscillator osc;
  for (const std::string method : {"cvode-bdf", "erk-bs32", "dirk-sdirk21"}) {
    auto integrator = oscillatorIntegrator(method, osc);
    const Integrator::Result r = integrator->advance(100.0, true, 20);
    EXPECT_EQ(r.status, Integrator::Status::kFailed) << method;
    EXPECT_NE(r.failure.find("too much work: 20 steps"), std::string::npos) << r.failure;
  }
}

TEST(Integrators, AnUnknownNameListsTheKnownOnes) {
  IntegratorOptions o;
  o.method = "rk4";
  try {
    validate(o);
    FAIL() << "accepted an unknown integrator";
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("integrator 'rk4'"), std::string::npos) << what;
    for (const auto& info : integratorNames()) EXPECT_NE(what.find(info.name), std::string::npos) << what;
  }
}

TEST(EigenDenseSolver, SolvesTheNewtonSystemAndReportsAZeroPivotAsRecoverable) {
  const sundials::Context ctx;
  const int n = 5;
  SUNMatrix a = SUNDenseMatrix(n, n, ctx.get());
  SUNLinearSolver solver = sundials::eigenDenseSolver(n, ctx);
  ASSERT_EQ(SUNLinSolGetType(solver), SUNLINEARSOLVER_DIRECT);  // the integrators' gamma rescaling relies on it
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(n, n) + 3.0 * Eigen::MatrixXd::Identity(n, n);
  m(0, 0) = 0.0;  // a pivot only row exchanges find
  for (int j = 0; j < n; ++j) Eigen::Map<Eigen::VectorXd>(SUNDenseMatrix_Column(a, j), n) = m.col(j);
  ASSERT_EQ(SUNLinSolSetup(solver, a), SUNLS_SUCCESS);
  const Eigen::VectorXd expected = Eigen::VectorXd::LinSpaced(n, -2.0, 2.0);
  sundials::Vector x(n, ctx), b(n, ctx);
  sundials::view(b.get()) = m * expected;
  ASSERT_EQ(SUNLinSolSolve(solver, a, x.get(), b.get(), 0.0), SUNLS_SUCCESS);
  EXPECT_LT((sundials::view(x.get()) - expected).norm(), 1e-12);
  // The same vector as right-hand side and solution, as a caller may pass it.
  ASSERT_EQ(SUNLinSolSolve(solver, a, b.get(), b.get(), 0.0), SUNLS_SUCCESS);
  EXPECT_LT((sundials::view(b.get()) - expected).norm(), 1e-12);
  // A singular matrix: column 3 is zero, so its pivot is exactly zero.
  Eigen::Map<Eigen::VectorXd>(SUNDenseMatrix_Column(a, 2), n).setZero();
  EXPECT_EQ(SUNLinSolSetup(solver, a), SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolLastFlag(solver), 3);
  SUNLinSolFree(solver);
  SUNMatDestroy(a);
}

// The factorisation kept across setups (ARKODE's Reset at every control tick): the same Jacobian
// (setNewtonMatrix's version) with gamma within 20 % keeps it, and the solution gets SUNDIALS'
// stale-gamma scaling 2 / (1 + gamma / gamma_factored); another Jacobian, or gamma beyond 20 %,
// refactors; a SUNMatrix of the caller's (CVODE) is always factored.
TEST(EigenDenseSolver, KeepsTheFactorisationForTheSameJacobianAndACloseGamma) {
  const sundials::Context ctx;
  const int n = 4;
  SUNMatrix a = SUNDenseMatrix(n, n, ctx.get());
  SUNLinearSolver solver = sundials::eigenDenseSolver(n, ctx, /*reuse_factorization=*/true);
  const Eigen::MatrixXd jacobian = Eigen::MatrixXd::Random(n, n) - 4.0 * Eigen::MatrixXd::Identity(n, n);
  const auto newtonMatrix = [&](const Eigen::MatrixXd& j, double gamma) -> Eigen::MatrixXd {
    return Eigen::MatrixXd::Identity(n, n) - gamma * j;
  };
  const auto solve = [&](const Eigen::VectorXd& rhs) {
    sundials::Vector x(n, ctx), b(n, ctx);
    sundials::view(b.get()) = rhs;
    EXPECT_EQ(SUNLinSolSolve(solver, a, x.get(), b.get(), 0.0), SUNLS_SUCCESS);
    return Eigen::VectorXd(sundials::view(x.get()));
  };
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  sundials::setNewtonMatrix(solver, jacobian, /*version=*/1, 0.1);
  ASSERT_EQ(SUNLinSolSetup(solver, a), SUNLS_SUCCESS);  // `a` is never read: left uninitialised
  EXPECT_TRUE(sundials::takeMatrixChanged(solver));
  EXPECT_FALSE(sundials::takeMatrixChanged(solver));  // the flag is cleared by reading it
  EXPECT_LT((newtonMatrix(jacobian, 0.1) * solve(b) - b).norm(), 1e-12);

  sundials::setNewtonMatrix(solver, jacobian, 1, 0.1);  // the same matrix again: nothing changes
  ASSERT_EQ(SUNLinSolSetup(solver, a), SUNLS_SUCCESS);
  EXPECT_FALSE(sundials::takeMatrixChanged(solver));
  sundials::setNewtonMatrix(solver, jacobian, 1, 0.11);  // gamma 10 % larger: kept, the scaling changed
  ASSERT_EQ(SUNLinSolSetup(solver, a), SUNLS_SUCCESS);
  EXPECT_TRUE(sundials::takeMatrixChanged(solver));
  EXPECT_EQ(sundials::factorizations(solver), 1);
  const Eigen::VectorXd stale = newtonMatrix(jacobian, 0.1).partialPivLu().solve(b) * (2.0 / (1.0 + 1.1));
  EXPECT_LT((solve(b) - stale).norm(), 1e-12 * stale.norm());

  sundials::setNewtonMatrix(solver, jacobian, 1, 0.13);  // 30 % from the factored gamma: refactored
  ASSERT_EQ(SUNLinSolSetup(solver, a), SUNLS_SUCCESS);
  EXPECT_TRUE(sundials::takeMatrixChanged(solver));
  EXPECT_EQ(sundials::factorizations(solver), 2);
  const Eigen::MatrixXd other = jacobian + 1e-3 * Eigen::MatrixXd::Ones(n, n);
  sundials::setNewtonMatrix(solver, other, 2, 0.13);  // another Jacobian, same gamma: refactored
  ASSERT_EQ(SUNLinSolSetup(solver, a), SUNLS_SUCCESS);
  EXPECT_TRUE(sundials::takeMatrixChanged(solver));
  EXPECT_EQ(sundials::factorizations(solver), 3);
  EXPECT_LT((newtonMatrix(other, 0.13) * solve(b) - b).norm(), 1e-12);

  // A matrix of the caller's, twice the same: factored each time, and the named one forgotten.
  const Eigen::MatrixXd own = newtonMatrix(other, 0.13);
  for (int c = 0; c < n; ++c) Eigen::Map<Eigen::VectorXd>(SUNDenseMatrix_Column(a, c), n) = own.col(c);
  ASSERT_EQ(SUNLinSolSetup(solver, a), SUNLS_SUCCESS);
  ASSERT_EQ(SUNLinSolSetup(solver, a), SUNLS_SUCCESS);
  EXPECT_EQ(sundials::factorizations(solver), 5);
  sundials::setNewtonMatrix(solver, other, 2, 0.13);  // its version no longer matches what is factored
  ASSERT_EQ(SUNLinSolSetup(solver, a), SUNLS_SUCCESS);
  EXPECT_EQ(sundials::factorizations(solver), 6);
  SUNLinSolFree(solver);
  SUNMatDestroy(a);
}

TEST(GroundContact, JacobianMatchesFiniteDifferencesInStickSlipAndOnASlope) {
  ContactParameters p;
  GroundProfile flat, slope;
  slope.slope_rad = 0.2;
  const double r = 0.02;
  struct Case {
    const GroundProfile* ground;
    Eigen::Vector3d pos, vel;
  };
  const std::vector<Case> cases = {
      {&flat, {0.1, 0.0, r - 0.003}, {0.0004, 0.0, -0.01}},  // sticking: |v_t| below v_reg
      {&flat, {0.1, 0.0, r - 0.003}, {0.3, 0.1, -0.02}},     // sliding
      {&slope, {0.4, 0.0, std::tan(0.2) * 0.4 + r - 0.004}, {0.002, 0.0, 0.001}},
  };
  for (const Case& c : cases) {
    ASSERT_TRUE(groundContactForce(*c.ground, p, r, c.pos, c.vel).in_contact());
    const ContactJacobian j = groundContactJacobian(*c.ground, p, r, c.pos, c.vel);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-9;
      Eigen::Vector3d dp = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
      dp(k) = h;
      dv(k) = h;
      const Eigen::Vector3d fp = (groundContactForce(*c.ground, p, r, c.pos + dp, c.vel).force_n -
                                  groundContactForce(*c.ground, p, r, c.pos - dp, c.vel).force_n) / (2 * h);
      const Eigen::Vector3d fv = (groundContactForce(*c.ground, p, r, c.pos, c.vel + dv).force_n -
                                  groundContactForce(*c.ground, p, r, c.pos, c.vel - dv).force_n) / (2 * h);
      EXPECT_LT((j.d_position.col(k) - fp).norm(), 1e-5 * (1.0 + fp.norm())) << "d/dp column " << k;
      EXPECT_LT((j.d_velocity.col(k) - fv).norm(), 1e-5 * (1.0 + fv.norm())) << "d/dv column " << k;
    }
  }
  EXPECT_TRUE(groundContactJacobian(flat, p, r, {0.0, 0.0, r + 0.01}, {0.0, 0.0, 0.0}).d_velocity.isZero());
}

/// The plant's Jacobian by central differences of the sampled right-hand side (the friction's
/// slope changes over v_reg = 1 mm/s: forward differences would be off by 1e-4 of it).
Eigen::MatrixXd centralDifferences(RobotSystem& sys, const Eigen::VectorXd& y, const Command& held) {
  const int n = sys.stateSize();
  Eigen::MatrixXd jac(n, n);
  Eigen::VectorXd fp(n), fm(n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd yp = y, ym = y;
    const double h = 1e-7 * std::max(1.0, std::abs(y(j)));
    yp(j) += h;
    ym(j) -= h;
    EXPECT_TRUE(sys.derivatives(0.0, yp, &held, fp, nullptr));
    EXPECT_TRUE(sys.derivatives(0.0, ym, &held, fm, nullptr));
    jac.col(j) = (fp - fm) / (2.0 * h);
  }
  return jac;
}

TEST(RobotSystem, StiffJacobianMatchesDifferenceQuotientsWhereTheStiffnessIs) {
  // Knee bends on SEAs: both feet pressing, the SEA states in the loop. Every block the
  // closed form covers (velocity columns: friction and contact damping; actuator columns; the
  // energy integrals' rows) against forward differences of the right-hand side.
  const Scenario& scenario = findScenario("knee-bends");
  ScenarioSetup setup = scenario.build(scenario.parameters());
  for (auto& a : setup.robot.actuators) a.kind = ActuatorKind::kSea;
  RobotSystem sys(setup.robot, *setup.controller);
  const Eigen::VectorXd y = sys.initialState(setup.qpos0, setup.qvel0, Eigen::VectorXd());
  ASSERT_EQ(sys.contactMode(0.0, y), 3);
  const Command held = setup.controller->evaluate(sys.sensors(0.0, y));
  const int n = sys.stateSize();
  Eigen::MatrixXd analytic(n, n);
  sys.stiffJacobian(0.0, y, held, analytic);
  const Eigen::MatrixXd dq = centralDifferences(sys, y, held);
  const int nv = setup.robot.model->nv();
  const Eigen::MatrixXd velocity_and_actuators = dq.rightCols(n - nv);
  const double scale = velocity_and_actuators.cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 1e4);  // the friction's slope: stiff indeed
  EXPECT_LT((analytic.rightCols(n - nv) - velocity_and_actuators).cwiseAbs().maxCoeff(), 1e-5 * scale);
  EXPECT_LT((analytic.leftCols(nv) - dq.leftCols(nv)).cwiseAbs().maxCoeff(), 1e-3 * dq.leftCols(nv).cwiseAbs().maxCoeff());
  // The W-method's closed form: the same velocity and actuator columns, and configuration columns
  // from the contact springs and the series springs alone, which is most of them here (what it
  // leaves out, gravity's and the rigid body's own dependence on the configuration, is slow).
  Eigen::MatrixXd closed(n, n);
  sys.stiffJacobian(0.0, y, held, closed, RobotSystem::ConfigurationColumns::kClosedForm);
  EXPECT_LT((closed.rightCols(n - nv) - analytic.rightCols(n - nv)).cwiseAbs().maxCoeff(), 1e-9 * scale);
  const Eigen::MatrixXd acceleration_rows = dq.block(nv, 0, n - nv, nv);
  const double configuration_scale = acceleration_rows.cwiseAbs().maxCoeff();
  EXPECT_GT(configuration_scale, 1e3);
  const double left_out = (closed.block(nv, 0, n - nv, nv) - acceleration_rows).cwiseAbs().maxCoeff();
  EXPECT_LT(left_out, 1e-2 * configuration_scale) << left_out / configuration_scale;  // 0.19 % when written
}

SimulationOptions stupidWalking(ScenarioSetup& setup) {
  const Scenario& scenario = findScenario("stupid-walking");
  setup = scenario.build(scenario.parameters());
  return setup.options;
}

TEST(Simulator, WholeRunStepBudgetEndsTheRunAsAnIntegratorFailureWithTheTraceKept) {
  ScenarioSetup setup;
  SimulationOptions o = stupidWalking(setup);
  o.integrator.max_total_steps = 300;
  RobotSystem sys(setup.robot, *setup.controller);
  const SimulationResult r = simulate(sys, setup.qpos0, setup.qvel0, o);
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.failure.find("integrator failed at t = "), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("budget of 300 integrator steps"), std::string::npos) << r.failure;
  EXPECT_LE(r.stats.steps, 300);
  EXPECT_GT(r.t_reached_s, 0.0);
  EXPECT_LT(r.t_reached_s, o.t_end_s);
  EXPECT_FALSE(r.trace.rows.empty());
}

TEST(Simulator, DefaultStepBudgetScalesWithTheSimulatedTime) {
  EXPECT_EQ(defaultStepBudget(0.01), defaultStepBudget(0.0));  // a floor for short runs
  EXPECT_EQ(defaultStepBudget(70.0), 70 * defaultStepBudget(1.0));
}

TEST(Simulator, WallClockBudgetEndsTheRunAsAnIntegratorFailure) {
  ScenarioSetup setup;
  SimulationOptions o = stupidWalking(setup);
  o.max_wall_s = 1e-3;
  RobotSystem sys(setup.robot, *setup.controller);
  const SimulationResult r = simulate(sys, setup.qpos0, setup.qvel0, o);
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.failure.find("wall-clock budget of 0.001 s is used up"), std::string::npos) << r.failure;
  EXPECT_FALSE(r.trace.rows.empty());
}

TEST(Simulator, AServoGainThatMustOverflowDoublePrecisionIsRejectedNamingTheParameter) {
  const Scenario& foot_ik = findScenario("foot-ik");
  ScenarioRunOptions o;
  o.t_end_s = 0.2;
  o.overrides = {{"kd_ankle_n_m_s_per_rad", 1e12}};
  try {
    runScenario(foot_ik, o);
    FAIL() << "a 1e12 N m s/rad damper at 1 kHz was simulated";
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("kd_ankle_n_m_s_per_rad: ", 0), 0u) << what;
    EXPECT_NE(what.find("joint 'ankle'"), std::string::npos) << what;
    EXPECT_NE(what.find("overflows after 33 ticks"), std::string::npos) << what;
  }
  // The shipped gains are far inside the bound; so is continuous control of the same gain.
  o.overrides.clear();
  EXPECT_NO_THROW(runScenario(foot_ik, o));
  o.overrides = {{"kd_ankle_n_m_s_per_rad", 1e12}};
  o.control = ControlMode::kContinuous;
  o.max_total_steps = 2000;
  EXPECT_NO_THROW(runScenario(foot_ik, o));
}

TEST(Simulator, AGroundStepTallerThanTheRobotIsRejected) {
  const Scenario& foot = findScenario("foot-vmc");
  ScenarioRunOptions o;
  o.t_end_s = 0.05;
  GroundProfile ground;
  ground.steps = {{0.05, 5.0}};
  o.ground = ground;
  try {
    runScenario(foot, o);
    FAIL() << "a 5 m step under a 0.3 m foot was simulated";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("--ground-step '0.05:5'"), std::string::npos) << e.what();
  }
  ground.steps = {{0.5, 0.02}};
  o.ground = ground;
  EXPECT_NO_THROW(runScenario(foot, o));
}

TEST(Simulator, ScenariosDoNotDependOnTheIntegrator) {
  // Knee bends on every family: CVODE's BDF, an ESDIRK, an SDIRK, the Rosenbrock-W method (the
  // sampled default is in the scenario tests). Same pass, same metrics to a fraction of their criteria's margins.
  const Scenario& scenario = findScenario("knee-bends");
  ScenarioRunOptions o;
  o.t_end_s = 4.0;
  const ScenarioRun reference = runScenario(scenario, o);
  ASSERT_TRUE(reference.pass) << test::describe(reference);
  for (const std::string method : {"cvode-bdf", "dirk-esdirk43", "dirk-sdirk21", "rosw-ros34pw2"}) {
    o.integrator = method;
    const ScenarioRun run = runScenario(scenario, o);
    EXPECT_EQ(run.sim.integrator, method);
    EXPECT_TRUE(run.pass) << method << test::describe(run);
    EXPECT_NEAR(test::metric(run, "height_swing_ratio"), test::metric(reference, "height_swing_ratio"), 1e-3) << method;
    EXPECT_NEAR(test::metric(run, "x_dev_max"), test::metric(reference, "x_dev_max"), 1e-4) << method;
  }
}

TEST(Engines, SampledDefaultIsTheOneStepMethodAndContinuousKeepsBdf) {
  EXPECT_EQ(defaultIntegrator(ControlMode::kContinuous), "cvode-bdf");
  const std::string sampled = defaultIntegrator(ControlMode::kSampled);
  bool known = false;
  for (const auto& info : integratorNames()) known = known || info.name == sampled;
  EXPECT_TRUE(known) << sampled;
}

TEST(MujocoStepper, ItsTimestepDividesTheControlPeriodAndTheControllerStillRunsAtTheTicks) {
  ScenarioSetup setup;
  SimulationOptions o = stupidWalking(setup);
  o.t_end_s = 0.2;
  o.mujoco_timestep_s = 0.00025;
  const SimulationResult r = simulateMujoco(setup.robot, *setup.controller, setup.qpos0, setup.qvel0, o);
  ASSERT_TRUE(r.complete) << r.failure;
  EXPECT_EQ(r.stats.steps, 800);  // 4 MuJoCo steps per 1 ms tick
  EXPECT_EQ(r.integrator, "mujoco-euler");
  EXPECT_EQ(r.trace.rows.size(), 41u);  // still one row per 5 ms
  o.mujoco_timestep_s = 0.0003;
  EXPECT_THROW(simulateMujoco(setup.robot, *setup.controller, setup.qpos0, setup.qvel0, o), ParameterError);
}

TEST(RobotModel, SharedModelIsLoadedOncePerFileAndLoadGivesAPrivateCopy) {
  const auto a = RobotModel::shared("spring_turkey");
  const auto b = RobotModel::shared(modelsDirectory() + "/spring_turkey.xml");
  EXPECT_EQ(a.get(), b.get());
  EXPECT_NE(RobotModel::shared("spring_turkey", /*mujoco_contacts=*/true).get(), a.get());
  EXPECT_NE(RobotModel::load("spring_turkey").get(), a.get());
  // Two scenario builds share it: sweeps do not reload the XML per point.
  const Scenario& scenario = findScenario("stupid-walking");
  EXPECT_EQ(scenario.build(scenario.parameters()).robot.model.get(), scenario.build(scenario.parameters()).robot.model.get());
}

}  // namespace
}  // namespace vmc
