#include "simulation/engine/cvode_integrator.hpp"

#include <cstdlib>

#include <cvode/cvode.h>

#include "simulation/engine/sundials_support.hpp"

namespace vmc {

namespace {

using sundials::check;
using sundials::view;

class CvodeBdf : public sundials::SundialsIntegrator {
 public:
  CvodeBdf(int n, int n_roots, Rhs rhs, Roots roots, const IntegratorOptions& options, Jacobian jacobian)
      : SundialsIntegrator(n, n_roots, std::move(rhs), std::move(roots), options, std::move(jacobian)) {
    cvode_ = CVodeCreate(CV_BDF, ctx_.get());
    matrix_ = SUNDenseMatrix(n_, n_, ctx_.get());
    solver_ = sundials::eigenDenseSolver(n_, ctx_);
    if (!cvode_ || !matrix_ || !solver_) throw std::runtime_error("CVODE: out of memory");
  }
  ~CvodeBdf() override {
    CVodeFree(&cvode_);
    SUNLinSolFree(solver_);
    SUNMatDestroy(matrix_);
  }

  std::string name() const override { return "cvode-bdf"; }
  void restart(double t, const Eigen::VectorXd& y, long mode) override;
  Result advance(double t_out, bool stop_exactly, long max_steps) override;
  IntegratorStats stats() const override;

 private:
  void errorWeights(N_Vector w) override { CVodeGetErrWeights(cvode_, w); }
  IntegratorStats cvodeCounters() const;

  void* cvode_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  bool started_ = false;
  IntegratorStats finished_;  // counters of runs before the latest restart (CVodeReInit resets CVODE's)
};

IntegratorStats CvodeBdf::cvodeCounters() const {
  IntegratorStats s;
  if (!started_) return s;
  CVodeGetNumSteps(cvode_, &s.steps);
  CVodeGetNumRhsEvals(cvode_, &s.rhs_evals);
  CVodeGetNumErrTestFails(cvode_, &s.error_test_failures);
  CVodeGetNumNonlinSolvConvFails(cvode_, &s.nonlinear_failures);
  CVodeGetNumGEvals(cvode_, &s.root_evals);
  return s;
}

IntegratorStats CvodeBdf::stats() const {
  IntegratorStats s = finished_;
  s.add(cvodeCounters());
  s.rhs_evals += jacobian_.differenceQuotientEvaluations() * n_;
  s.jacobian_evals = jacobian_.evaluations();
  s.jacobian_reuses = jacobian_.reuses();
  s.restarts = restarts_;
  return s;
}

void CvodeBdf::restart(double t, const Eigen::VectorXd& y, long mode) {
  y_ = y;
  t_ = t;
  view(y_vec_.get()) = y;
  if (!started_) {
    check(CVodeInit(cvode_, &rhsCallback, t, y_vec_.get()), "CVodeInit");
    check(CVodeSetUserData(cvode_, static_cast<SundialsIntegrator*>(this)), "CVodeSetUserData");
    check(CVodeSStolerances(cvode_, options_.relative_tolerance, options_.absolute_tolerance), "CVodeSStolerances");
    check(CVodeSetLinearSolver(cvode_, solver_, matrix_), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(cvode_, &jacobianCallback), "CVodeSetJacFn");
    check(CVodeSetMaxNumSteps(cvode_, options_.max_steps_per_call), "CVodeSetMaxNumSteps");
    if (options_.max_step_s > 0.0) check(CVodeSetMaxStep(cvode_, options_.max_step_s), "CVodeSetMaxStep");
    check(CVodeSetErrHandlerFn(cvode_, &errorCallback, static_cast<SundialsIntegrator*>(this)), "CVodeSetErrHandlerFn");
    if (n_roots_ > 0) {
      check(CVodeRootInit(cvode_, n_roots_, &rootCallback), "CVodeRootInit");
      CVodeSetNoInactiveRootWarn(cvode_);
    }
    started_ = true;
  } else {
    finished_.add(cvodeCounters());
    // A restart forgets the step size; the last accepted step is a good first guess (the dynamics
    // did not change, only the held input jumped); CVODE still shrinks it if the error test fails.
    double h_last = 0.0;
    CVodeGetLastStep(cvode_, &h_last);
    check(CVodeReInit(cvode_, t, y_vec_.get()), "CVodeReInit");
    if (options_.reuse_step_size && h_last > 0.0) CVodeSetInitStep(cvode_, h_last);
    ++restarts_;
  }
  jacobian_.restarted(mode);
}

Integrator::Result CvodeBdf::advance(double t_out, bool stop_exactly, long max_steps) {
  Result r;
  CVodeSetMaxNumSteps(cvode_, max_steps);
  if (stop_exactly) CVodeSetStopTime(cvode_, t_out);
  double t_reached = t_;
  const int flag = CVode(cvode_, t_out, y_vec_.get(), &t_reached, CV_NORMAL);
  reached(t_reached);
  r.t = t_reached;
  if (flag == CV_ROOT_RETURN) {
    r.status = Status::kRoot;
    r.roots.assign(n_roots_, 0);
    CVodeGetRootInfo(cvode_, r.roots.data());
  } else if (flag < 0) {
    r.status = Status::kFailed;
    r.failure = failureText(CVodeGetReturnFlagName(flag), flag == CV_TOO_MUCH_WORK, max_steps);
  }
  return r;
}

}  // namespace

std::unique_ptr<Integrator> makeCvodeBdf(int n, int n_roots, Integrator::Rhs rhs, Integrator::Roots roots,
                                         const IntegratorOptions& options, Integrator::Jacobian jacobian) {
  return std::make_unique<CvodeBdf>(n, n_roots, std::move(rhs), std::move(roots), options, std::move(jacobian));
}

}  // namespace vmc
