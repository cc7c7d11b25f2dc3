#include "simulation/engine/arkode_integrator.hpp"

#include <algorithm>
#include <cstdlib>

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include "simulation/engine/sundials_support.hpp"

namespace vmc {

namespace {

using sundials::check;
using sundials::view;

/// The calls ERKStep and ARKStep share, with the same signatures: one integrator class serves both.
struct StepperApi {
  int (*sstolerances)(void*, realtype, realtype);
  int (*set_user_data)(void*, void*);
  int (*set_max_num_steps)(void*, long);
  int (*set_max_step)(void*, realtype);
  int (*set_stop_time)(void*, realtype);
  int (*set_init_step)(void*, realtype);
  int (*set_err_handler)(void*, ARKErrHandlerFn, void*);
  int (*root_init)(void*, int, ARKRootFn);
  int (*set_no_inactive_root_warn)(void*);
  int (*evolve)(void*, realtype, N_Vector, realtype*, int);
  int (*get_root_info)(void*, int*);
  int (*reset)(void*, realtype, N_Vector);
  int (*get_current_step)(void*, realtype*);
  int (*get_num_steps)(void*, long*);
  int (*get_num_err_test_fails)(void*, long*);
  int (*get_num_g_evals)(void*, long*);
  int (*get_err_weights)(void*, N_Vector);
  char* (*get_return_flag_name)(long);
  void (*free)(void**);
};

const StepperApi kErk{ERKStepSStolerances,   ERKStepSetUserData,         ERKStepSetMaxNumSteps, ERKStepSetMaxStep,
                      ERKStepSetStopTime,    ERKStepSetInitStep,         ERKStepSetErrHandlerFn, ERKStepRootInit,
                      ERKStepSetNoInactiveRootWarn, ERKStepEvolve,       ERKStepGetRootInfo,    ERKStepReset,
                      ERKStepGetCurrentStep, ERKStepGetNumSteps,         ERKStepGetNumErrTestFails,
                      ERKStepGetNumGEvals,   ERKStepGetErrWeights,       ERKStepGetReturnFlagName, ERKStepFree};
const StepperApi kArk{ARKStepSStolerances,   ARKStepSetUserData,         ARKStepSetMaxNumSteps, ARKStepSetMaxStep,
                      ARKStepSetStopTime,    ARKStepSetInitStep,         ARKStepSetErrHandlerFn, ARKStepRootInit,
                      ARKStepSetNoInactiveRootWarn, ARKStepEvolve,       ARKStepGetRootInfo,    ARKStepReset,
                      ARKStepGetCurrentStep, ARKStepGetNumSteps,         ARKStepGetNumErrTestFails,
                      ARKStepGetNumGEvals,   ARKStepGetErrWeights,       ARKStepGetReturnFlagName, ARKStepFree};

class ArkodeRk : public sundials::SundialsIntegrator {
 public:
  ArkodeRk(ArkodeMethod method, int n, int n_roots, Rhs rhs, Roots roots, const IntegratorOptions& options, Jacobian jacobian)
      : SundialsIntegrator(n, n_roots, std::move(rhs), std::move(roots), options, std::move(jacobian)),
        method_(std::move(method)), api_(method_.implicit ? kArk : kErk) {}
  ~ArkodeRk() override {
    if (mem_) api_.free(&mem_);
    if (solver_) SUNLinSolFree(solver_);
    if (newton_) SUNNonlinSolFree(newton_);
    if (matrix_) SUNMatDestroy(matrix_);
  }

  std::string name() const override { return method_.name; }
  void restart(double t, const Eigen::VectorXd& y, long mode) override;
  Result advance(double t_out, bool stop_exactly, long max_steps) override;
  IntegratorStats stats() const override;

 private:
  void create(double t);
  void errorWeights(N_Vector w) override { api_.get_err_weights(mem_, w); }
  static int convergenceTest(SUNNonlinearSolver nls, N_Vector, N_Vector del, realtype tol, N_Vector ewt, void* self_ptr);
  static int linearSystem(realtype t, N_Vector y, N_Vector fy, SUNMatrix, SUNMatrix, booleantype jacobian_ok,
                          booleantype* jacobian_current, realtype gamma, void* self_ptr, N_Vector, N_Vector, N_Vector);

  ArkodeMethod method_;
  const StepperApi& api_;
  void* mem_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  SUNNonlinearSolver newton_ = nullptr;
  double convergence_rate_ = 1.0, previous_correction_ = 0.0;  ///< of the Newton iteration, as ARKODE's crate, delp
};

/// ARKODE's Newton convergence test (arkStep_NlsConvTest: linear convergence at rate c estimated
/// from successive corrections, converged when min(c, 1) |del| <= tol in the weighted RMS norm,
/// diverged when a correction grows by 2.3), with one difference: the rate estimate belongs to the
/// Newton matrix the solves apply and is forgotten only when that changes (refactored, or kept with
/// another gamma). ARKODE forgets it at every setup, and its Reset at every control tick forces
/// one, though the cached Jacobian and the step are those of the tick before: each tick's first stage then
/// needed two Newton iterations where, with the matrix and its rate kept (eigenDenseSolver), one
/// often passes the same test.
int ArkodeRk::convergenceTest(SUNNonlinearSolver nls, N_Vector, N_Vector del, realtype tol, N_Vector ewt, void* self_ptr) {
  constexpr double kRateDecay = 0.3, kDivergence = 2.3;  // ARKODE's crdown and rdiv
  auto* self = static_cast<ArkodeRk*>(self_ptr);
  int m = 0;
  SUNNonlinSolGetCurIter(nls, &m);
  if (sundials::takeMatrixChanged(self->solver_)) self->convergence_rate_ = 1.0;
  const double correction = N_VWrmsNorm(del, ewt);
  if (m > 0) self->convergence_rate_ = std::max(kRateDecay * self->convergence_rate_, correction / self->previous_correction_);
  if (std::min(self->convergence_rate_, 1.0) * correction <= tol) return SUN_NLS_SUCCESS;
  if (m >= 1 && correction > kDivergence * self->previous_correction_) return SUN_NLS_CONV_RECVR;
  self->previous_correction_ = correction;
  return SUN_NLS_CONTINUE;
}

/// ARKODE's linear system function (its arkLsLinSys with our cached Jacobian): a new Jacobian
/// when ARKODE asks for one, and the Newton matrix I - gamma J named to the solver, which forms and
/// factors it only when it differs from the factored one. ARKODE's own copied the Jacobian into the
/// SUNMatrix (and, when new, out to its saved copy), scaled it and added I at every setup, one a
/// tick under a sampled controller, before the solver compared it with the factored one: 3 to 5
/// passes over n^2 entries where nothing had changed. Measured (whole runs, interleaved): 10 % of
/// the CPU of trot-omni and stupid-walking, 7 % of knee-bends.
int ArkodeRk::linearSystem(realtype t, N_Vector y, N_Vector fy, SUNMatrix, SUNMatrix, booleantype jacobian_ok,
                           booleantype* jacobian_current, realtype gamma, void* self_ptr, N_Vector, N_Vector, N_Vector) {
  auto* self = static_cast<ArkodeRk*>(static_cast<SundialsIntegrator*>(self_ptr));
  *jacobian_current = !jacobian_ok;
  if (!jacobian_ok) {
    self->errorWeights(self->weights_.get());
    if (self->jacobian_.update(t, view(y), view(fy), view(self->weights_.get()), self->rhs_) != 0) return -1;
  }
  sundials::setNewtonMatrix(self->solver_, self->jacobian_.matrix(), self->jacobian_.version(), gamma);
  return 0;
}

void ArkodeRk::create(double t) {
  if (method_.implicit) {
    mem_ = ARKStepCreate(nullptr, &rhsCallback, t, y_vec_.get(), ctx_.get());
    if (!mem_) throw std::runtime_error("ARKStep: out of memory");
    check(ARKStepSetTableNum(mem_, static_cast<ARKODE_DIRKTableID>(method_.table), ARKODE_ERK_NONE), "ARKStepSetTableNum");
    matrix_ = SUNDenseMatrix(n_, n_, ctx_.get());  // never written (linearSystem): it selects ARKODE's matrix-based path
    // keep_newton_matrix: the Newton matrix is kept across the Reset of every control tick while
    // the cached Jacobian and the step are unchanged, and with it the Newton iteration's
    // convergence-rate estimate (convergenceTest). Measured (README, "Simulation work-precision"):
    // right-hand sides per simulated second at rtol 1e-4, trot-omni 13 579 -> 9 856, knee-bends
    // 12 432 -> 7 802, stupid-walking 15 622 -> 14 656 (its error 6.8e-5 -> 1.1e-4 m: the solves
    // stop where ARKODE's test allows); LU factorisations on stupid-walking 1 209 -> 267.
    solver_ = sundials::eigenDenseSolver(n_, ctx_, options_.keep_newton_matrix);
    newton_ = SUNNonlinSol_Newton(y_vec_.get(), ctx_.get());
    if (!matrix_ || !solver_ || !newton_) throw std::runtime_error("ARKStep: out of memory");
    check(ARKStepSetNonlinearSolver(mem_, newton_), "ARKStepSetNonlinearSolver");
    if (options_.keep_newton_matrix)
      check(SUNNonlinSolSetConvTestFn(newton_, &convergenceTest, this), "SUNNonlinSolSetConvTestFn");
    check(ARKStepSetLinearSolver(mem_, solver_, matrix_), "ARKStepSetLinearSolver");
    check(ARKStepSetLinSysFn(mem_, &linearSystem), "ARKStepSetLinSysFn");
    // Each stage's f from its Newton solution, f_i = (z_i - zhat_i) / (h gamma), instead of one more
    // evaluation per stage; and up to 5 Newton iterations before a convergence failure (ARKODE's
    // default 3 fails often on the friction's stick-slip, and each failure costs a smaller step
    // and a new Jacobian). Measured on stupid-walking, 1 s at rtol 1e-4: 38 900 -> 12 400 evaluations.
    check(ARKStepSetDeduceImplicitRhs(mem_, SUNTRUE), "ARKStepSetDeduceImplicitRhs");
    check(ARKStepSetMaxNonlinIters(mem_, 5), "ARKStepSetMaxNonlinIters");
  } else {
    mem_ = ERKStepCreate(&rhsCallback, t, y_vec_.get(), ctx_.get());
    if (!mem_) throw std::runtime_error("ERKStep: out of memory");
    check(ERKStepSetTableNum(mem_, static_cast<ARKODE_ERKTableID>(method_.table)), "ERKStepSetTableNum");
  }
  check(api_.set_user_data(mem_, static_cast<SundialsIntegrator*>(this)), "SetUserData");
  check(api_.sstolerances(mem_, options_.relative_tolerance, options_.absolute_tolerance), "SStolerances");
  check(api_.set_max_num_steps(mem_, options_.max_steps_per_call), "SetMaxNumSteps");
  if (options_.max_step_s > 0.0) check(api_.set_max_step(mem_, options_.max_step_s), "SetMaxStep");
  check(api_.set_err_handler(mem_, &errorCallback, static_cast<SundialsIntegrator*>(this)), "SetErrHandlerFn");
  if (n_roots_ > 0) {
    check(api_.root_init(mem_, n_roots_, &rootCallback), "RootInit");
    api_.set_no_inactive_root_warn(mem_);
  }
}

void ArkodeRk::restart(double t, const Eigen::VectorXd& y, long mode) {
  y_ = y;
  t_ = t;
  view(y_vec_.get()) = y;
  if (!mem_) {
    create(t);
  } else {
    // The step the error controller proposed before the jump is the first step after it: the
    // dynamics did not change, only the held input did (the method shrinks it if the error test
    // fails). Without it every tick would begin with ARKODE's initial-step estimate.
    double h_next = 0.0;
    api_.get_current_step(mem_, &h_next);
    check(api_.reset(mem_, t, y_vec_.get()), "Reset");
    if (h_next > 0.0) api_.set_init_step(mem_, h_next);
    ++restarts_;
  }
  jacobian_.restarted(mode);
}

Integrator::Result ArkodeRk::advance(double t_out, bool stop_exactly, long max_steps) {
  Result r;
  api_.set_max_num_steps(mem_, max_steps);
  if (stop_exactly) api_.set_stop_time(mem_, t_out);
  double t_reached = t_;
  const int flag = api_.evolve(mem_, t_out, y_vec_.get(), &t_reached, ARK_NORMAL);
  reached(t_reached);
  r.t = t_reached;
  if (flag == ARK_ROOT_RETURN) {
    r.status = Status::kRoot;
    r.roots.assign(n_roots_, 0);
    api_.get_root_info(mem_, r.roots.data());
  } else if (flag < 0) {
    r.status = Status::kFailed;
    r.failure = failureText(api_.get_return_flag_name(flag), flag == ARK_TOO_MUCH_WORK, max_steps);
  }
  return r;
}

IntegratorStats ArkodeRk::stats() const {
  IntegratorStats s;
  s.restarts = restarts_;
  if (!mem_) return s;
  api_.get_num_steps(mem_, &s.steps);  // Reset keeps ARKODE's counters
  api_.get_num_err_test_fails(mem_, &s.error_test_failures);
  api_.get_num_g_evals(mem_, &s.root_evals);
  if (method_.implicit) {
    long explicit_evals = 0, implicit_evals = 0;
    ARKStepGetNumRhsEvals(mem_, &explicit_evals, &implicit_evals);
    s.rhs_evals = explicit_evals + implicit_evals + jacobian_.differenceQuotientEvaluations() * n_;
    ARKStepGetNumNonlinSolvConvFails(mem_, &s.nonlinear_failures);
  } else {
    ERKStepGetNumRhsEvals(mem_, &s.rhs_evals);
  }
  s.jacobian_evals = jacobian_.evaluations();
  s.jacobian_reuses = jacobian_.reuses();
  return s;
}

}  // namespace

std::unique_ptr<Integrator> makeArkode(const ArkodeMethod& method, int n, int n_roots, Integrator::Rhs rhs,
                                       Integrator::Roots roots, const IntegratorOptions& options, Integrator::Jacobian jacobian) {
  return std::make_unique<ArkodeRk>(method, n, n_roots, std::move(rhs), std::move(roots), options, std::move(jacobian));
}

}  // namespace vmc
