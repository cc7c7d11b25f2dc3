#include "simulation/engine/cvode_integrator.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "models/parameter_error.hpp"

namespace vmc {

void validate(const IntegratorOptions& o) {
  requirePositive("rtol", o.relative_tolerance, "relative tolerance");
  requirePositive("atol", o.absolute_tolerance, "absolute tolerance");
  requireNonNegative("max_step", o.max_step_s, "s");
  if (o.max_steps_per_call < 1) throw ParameterError("max_steps", static_cast<double>(o.max_steps_per_call), "must be >= 1");
}

void IntegratorStats::add(const IntegratorStats& s) {
  steps += s.steps;
  rhs_evals += s.rhs_evals;
  jacobian_evals += s.jacobian_evals;
  jacobian_reuses += s.jacobian_reuses;
  error_test_failures += s.error_test_failures;
  nonlinear_failures += s.nonlinear_failures;
  root_evals += s.root_evals;
  restarts += s.restarts;
}

namespace {
N_Vector vec(void* p) { return static_cast<N_Vector>(p); }
Eigen::Map<Eigen::VectorXd> view(N_Vector v) { return {N_VGetArrayPointer(v), N_VGetLength(v)}; }
void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE setup failed in ") + what + " (flag " + std::to_string(flag) + ")");
}
}  // namespace

CvodeIntegrator::CvodeIntegrator(int n, int n_roots, Rhs rhs, Roots roots, const IntegratorOptions& options)
    : n_(n), n_roots_(n_roots), rhs_(std::move(rhs)), roots_(std::move(roots)), options_(options), y_(Eigen::VectorXd::Zero(n)) {
  validate(options_);
  SUNContext ctx = nullptr;
#if SUNDIALS_VERSION_MAJOR >= 7
  check(SUNContext_Create(SUN_COMM_NULL, &ctx), "SUNContext_Create");
#else
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
#endif
  context_ = ctx;
  y_vec_ = N_VNew_Serial(n_, ctx);
  weights_ = N_VNew_Serial(n_, ctx);
  cvode_ = CVodeCreate(CV_BDF, ctx);
  if (!y_vec_ || !weights_ || !cvode_) throw std::runtime_error("CVODE: out of memory");
  matrix_ = SUNDenseMatrix(n_, n_, ctx);
  solver_ = SUNLinSol_Dense(vec(y_vec_), static_cast<SUNMatrix>(matrix_), ctx);
}

CvodeIntegrator::~CvodeIntegrator() {
  CVodeFree(&cvode_);
  SUNLinSolFree(static_cast<SUNLinearSolver>(solver_));
  SUNMatDestroy(static_cast<SUNMatrix>(matrix_));
  N_VDestroy(vec(y_vec_));
  N_VDestroy(vec(weights_));
  SUNContext ctx = static_cast<SUNContext>(context_);
  SUNContext_Free(&ctx);
}

int CvodeIntegrator::rhsCallback(double t, void* y, void* ydot, void* self_ptr) {
  auto* self = static_cast<CvodeIntegrator*>(self_ptr);
  Eigen::VectorXd yy = view(vec(y)), out(self->n_);
  const int flag = self->rhs_(t, yy, out);
  if (flag != 0) return -1;  // unrecoverable: the caller explains why through setFailure
  if (!out.allFinite()) {
    self->rhs_failure_ = "non-finite derivative (NaN or inf) at t = " + std::to_string(t) + " s";
    return -1;
  }
  view(vec(ydot)) = out;
  return 0;
}

int CvodeIntegrator::rootCallback(double t, void* y, double* g, void* self_ptr) {
  auto* self = static_cast<CvodeIntegrator*>(self_ptr);
  Eigen::VectorXd yy = view(vec(y)), gg(self->n_roots_);
  self->roots_(t, yy, gg);
  Eigen::Map<Eigen::VectorXd>(g, self->n_roots_) = gg;
  return 0;
}

void CvodeIntegrator::computeJacobian(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& fy, Eigen::MatrixXd& out) {
  // Forward differences as CVODE's own dense DQ: increment sqrt(u) max(|y_j|, 1/w_j).
  CVodeGetErrWeights(cvode_, vec(weights_));
  const Eigen::VectorXd w = view(vec(weights_));
  const double srur = std::sqrt(std::numeric_limits<double>::epsilon());
  Eigen::VectorXd yp = y, fp(n_);
  out.resize(n_, n_);
  for (int j = 0; j < n_; ++j) {
    const double inc = srur * std::max(std::abs(y(j)), 1.0 / w(j));
    yp(j) = y(j) + inc;
    rhs_(t, yp, fp);
    out.col(j) = (fp - fy) / inc;
    yp(j) = y(j);
  }
  ++jac_evals_;
}

int CvodeIntegrator::jacobianCallback(double t, void* y, void* fy, void* jac, void* self_ptr, void*, void*, void*) {
  auto* self = static_cast<CvodeIntegrator*>(self_ptr);
  const bool reuse = self->fresh_restart_ && self->cached_mode_ == self->mode_ &&
                     t - self->cached_time_ < self->options_.jacobian_max_age_s && self->cached_jacobian_.size() > 0;
  self->fresh_restart_ = false;
  if (reuse) {
    ++self->jac_reuses_;
  } else {
    self->computeJacobian(t, view(vec(y)), view(vec(fy)), self->cached_jacobian_);
    self->cached_time_ = t;
    self->cached_mode_ = self->mode_;
  }
  SUNMatrix m = static_cast<SUNMatrix>(jac);
  for (int j = 0; j < self->n_; ++j)
    Eigen::Map<Eigen::VectorXd>(SUNDenseMatrix_Column(m, j), self->n_) = self->cached_jacobian_.col(j);
  return self->cached_jacobian_.allFinite() ? 0 : -1;
}

void CvodeIntegrator::errorCallback(int, const char* module, const char* function, char* msg, void* self_ptr) {
  static_cast<CvodeIntegrator*>(self_ptr)->last_error_ = std::string(module) + " " + function + ": " + msg;
}

IntegratorStats CvodeIntegrator::cvodeCounters() const {
  IntegratorStats s;
  if (!started_) return s;
  CVodeGetNumSteps(cvode_, &s.steps);
  CVodeGetNumRhsEvals(cvode_, &s.rhs_evals);
  CVodeGetNumErrTestFails(cvode_, &s.error_test_failures);
  CVodeGetNumNonlinSolvConvFails(cvode_, &s.nonlinear_failures);
  CVodeGetNumGEvals(cvode_, &s.root_evals);
  return s;
}

IntegratorStats CvodeIntegrator::stats() const {
  IntegratorStats s = finished_;
  s.add(cvodeCounters());
  s.rhs_evals += jac_evals_ * n_;  // the difference quotients' evaluations
  s.jacobian_evals = jac_evals_;
  s.jacobian_reuses = jac_reuses_;
  s.restarts = restarts_;
  return s;
}

void CvodeIntegrator::restart(double t, const Eigen::VectorXd& y, long mode) {
  y_ = y;
  t_ = t;
  mode_ = mode;
  view(vec(y_vec_)) = y;
  if (!started_) {
    check(CVodeInit(cvode_, reinterpret_cast<CVRhsFn>(&rhsCallback), t, vec(y_vec_)), "CVodeInit");
    check(CVodeSetUserData(cvode_, this), "CVodeSetUserData");
    check(CVodeSStolerances(cvode_, options_.relative_tolerance, options_.absolute_tolerance), "CVodeSStolerances");
    check(CVodeSetLinearSolver(cvode_, static_cast<SUNLinearSolver>(solver_), static_cast<SUNMatrix>(matrix_)),
          "CVodeSetLinearSolver");
    check(CVodeSetJacFn(cvode_, reinterpret_cast<CVLsJacFn>(&jacobianCallback)), "CVodeSetJacFn");
    check(CVodeSetMaxNumSteps(cvode_, options_.max_steps_per_call), "CVodeSetMaxNumSteps");
    if (options_.max_step_s > 0.0) check(CVodeSetMaxStep(cvode_, options_.max_step_s), "CVodeSetMaxStep");
    check(CVodeSetErrHandlerFn(cvode_, reinterpret_cast<CVErrHandlerFn>(&errorCallback), this), "CVodeSetErrHandlerFn");
    if (n_roots_ > 0) {
      check(CVodeRootInit(cvode_, n_roots_, reinterpret_cast<CVRootFn>(&rootCallback)), "CVodeRootInit");
      CVodeSetNoInactiveRootWarn(cvode_);
    }
    started_ = true;
  } else {
    finished_.add(cvodeCounters());
    // A restart forgets the step size; starting again from CVODE's tiny estimate costs several
    // steps per control tick. The last accepted step is a good first guess (the dynamics did not
    // change, only the held input jumped); CVODE still shrinks it if the error test fails.
    double h_last = 0.0;
    CVodeGetLastStep(cvode_, &h_last);
    check(CVodeReInit(cvode_, t, vec(y_vec_)), "CVodeReInit");
    if (options_.reuse_step_size && h_last > 0.0) CVodeSetInitStep(cvode_, h_last);
    ++restarts_;
  }
  fresh_restart_ = true;
}

CvodeIntegrator::Result CvodeIntegrator::advance(double t_out, bool stop_exactly) {
  Result r;
  if (stop_exactly) CVodeSetStopTime(cvode_, t_out);
  double t_reached = t_;
  const int flag = CVode(cvode_, t_out, vec(y_vec_), &t_reached, CV_NORMAL);
  y_ = view(vec(y_vec_));
  t_ = t_reached;
  r.t = t_reached;
  if (flag == CV_ROOT_RETURN) {
    r.status = Status::kRoot;
    std::vector<int> found(n_roots_, 0);
    CVodeGetRootInfo(cvode_, found.data());
    r.roots = found;
  } else if (flag < 0) {
    r.status = Status::kFailed;
    char* name = CVodeGetReturnFlagName(flag);  // allocated by CVODE
    std::string cause = rhs_failure_.empty() ? std::string(name) : rhs_failure_;
    free(name);
    if (flag == CV_TOO_MUCH_WORK) cause = "too much work: " + std::to_string(options_.max_steps_per_call) + " steps without reaching the next output time";
    r.failure = cause + (last_error_.empty() ? "" : " [" + last_error_ + "]");
  }
  return r;
}

}  // namespace vmc
