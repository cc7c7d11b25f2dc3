#include "simulation/engine/cvode_integrator.hpp"

#include <cstdlib>

#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>

#include "simulation/engine/sundials_support.hpp"

namespace vmc {

namespace {

using sundials::check;
using sundials::view;

class CvodeBdf : public Integrator {
 public:
  CvodeBdf(int n, int n_roots, Rhs rhs, Roots roots, const IntegratorOptions& options, Jacobian jacobian)
      : n_(n), n_roots_(n_roots), rhs_(std::move(rhs)), roots_(std::move(roots)), options_(options), y_vec_(n, ctx_),
        weights_(n, ctx_), jacobian_(n, options.jacobian_max_age_s, std::move(jacobian)), y_(Eigen::VectorXd::Zero(n)) {
    cvode_ = CVodeCreate(CV_BDF, ctx_.get());
    matrix_ = SUNDenseMatrix(n_, n_, ctx_.get());
    solver_ = SUNLinSol_Dense(y_vec_.get(), matrix_, ctx_.get());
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
  const Eigen::VectorXd& state() const override { return y_; }
  double time() const override { return t_; }
  IntegratorStats stats() const override;

 private:
  static int rhsCallback(double t, N_Vector y, N_Vector ydot, void* self);
  static int rootCallback(double t, N_Vector y, double* g, void* self);
  static int jacobianCallback(double t, N_Vector y, N_Vector fy, SUNMatrix jac, void* self, N_Vector, N_Vector, N_Vector);
  static void errorCallback(int code, const char* module, const char* function, char* msg, void* self);
  IntegratorStats cvodeCounters() const;

  int n_, n_roots_;
  Rhs rhs_;
  Roots roots_;
  IntegratorOptions options_;
  sundials::Context ctx_;
  sundials::Vector y_vec_, weights_;
  void* cvode_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  sundials::JacobianCache jacobian_;
  Eigen::VectorXd y_;
  double t_ = 0.0;
  bool started_ = false;
  IntegratorStats finished_;  // counters of runs before the latest restart (CVodeReInit resets CVODE's)
  long restarts_ = 0;
  std::string last_error_;
};

int CvodeBdf::rhsCallback(double t, N_Vector y, N_Vector ydot, void* self_ptr) {
  auto* self = static_cast<CvodeBdf*>(self_ptr);
  Eigen::Map<Eigen::VectorXd> out = view(ydot);
  if (self->rhs_(t, view(y), out) != 0) return -1;  // unrecoverable: the caller explains why
  if (!out.allFinite()) {
    self->rhs_failure_ = "non-finite derivative (NaN or inf) at t = " + std::to_string(t) + " s";
    return -1;
  }
  return 0;
}

int CvodeBdf::rootCallback(double t, N_Vector y, double* g, void* self_ptr) {
  auto* self = static_cast<CvodeBdf*>(self_ptr);
  Eigen::Map<Eigen::VectorXd> gg(g, self->n_roots_);
  self->roots_(t, view(y), gg);
  return 0;
}

int CvodeBdf::jacobianCallback(double t, N_Vector y, N_Vector fy, SUNMatrix jac, void* self_ptr, N_Vector, N_Vector, N_Vector) {
  auto* self = static_cast<CvodeBdf*>(self_ptr);
  CVodeGetErrWeights(self->cvode_, self->weights_.get());
  return self->jacobian_.fill(t, y, fy, self->weights_.get(), jac, self->rhs_);
}

void CvodeBdf::errorCallback(int, const char* module, const char* function, char* msg, void* self_ptr) {
  static_cast<CvodeBdf*>(self_ptr)->last_error_ = std::string(module) + " " + function + ": " + msg;
}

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
    check(CVodeSetUserData(cvode_, this), "CVodeSetUserData");
    check(CVodeSStolerances(cvode_, options_.relative_tolerance, options_.absolute_tolerance), "CVodeSStolerances");
    check(CVodeSetLinearSolver(cvode_, solver_, matrix_), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(cvode_, &jacobianCallback), "CVodeSetJacFn");
    check(CVodeSetMaxNumSteps(cvode_, options_.max_steps_per_call), "CVodeSetMaxNumSteps");
    if (options_.max_step_s > 0.0) check(CVodeSetMaxStep(cvode_, options_.max_step_s), "CVodeSetMaxStep");
    check(CVodeSetErrHandlerFn(cvode_, &errorCallback, this), "CVodeSetErrHandlerFn");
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
  y_ = view(y_vec_.get());
  t_ = t_reached;
  r.t = t_reached;
  if (flag == CV_ROOT_RETURN) {
    r.status = Status::kRoot;
    r.roots.assign(n_roots_, 0);
    CVodeGetRootInfo(cvode_, r.roots.data());
  } else if (flag < 0) {
    r.status = Status::kFailed;
    char* name = CVodeGetReturnFlagName(flag);  // allocated by CVODE
    std::string cause = rhs_failure_.empty() ? std::string(name) : rhs_failure_;
    free(name);
    if (flag == CV_TOO_MUCH_WORK)
      cause = "too much work: " + std::to_string(max_steps) + " steps without reaching the next output time (--max-steps)";
    r.failure = cause + (last_error_.empty() ? "" : " [" + last_error_ + "]");
  }
  return r;
}

}  // namespace

std::unique_ptr<Integrator> makeCvodeBdf(int n, int n_roots, Integrator::Rhs rhs, Integrator::Roots roots,
                                         const IntegratorOptions& options, Integrator::Jacobian jacobian) {
  return std::make_unique<CvodeBdf>(n, n_roots, std::move(rhs), std::move(roots), options, std::move(jacobian));
}

}  // namespace vmc
