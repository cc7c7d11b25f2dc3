#include "simulation/engine/sundials_support.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace vmc::sundials {

Context::Context() {
#if SUNDIALS_VERSION_MAJOR >= 7
  check(SUNContext_Create(SUN_COMM_NULL, &ctx_), "SUNContext_Create");
#else
  check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
#endif
}

Context::~Context() { SUNContext_Free(&ctx_); }

Vector::Vector(int n, const Context& ctx) : v_(N_VNew_Serial(n, ctx.get())) {
  if (!v_) throw std::runtime_error("SUNDIALS: out of memory for a vector of " + std::to_string(n));
}

Vector::~Vector() { N_VDestroy(v_); }

namespace {
struct EigenLu {
  EigenLu(int n, bool reuse) : lu(n), rhs(n), newton(n, n), reuse_across_setups(reuse) {}
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd rhs;
  Eigen::MatrixXd newton;  ///< I - gamma J from setNewtonMatrix, before its factorisation
  sunindextype last_flag = 0;
  bool reuse_across_setups;
  // The Newton matrix named by setNewtonMatrix for the next setup (jacobian null: none).
  const Eigen::MatrixXd* jacobian = nullptr;
  long jacobian_version = -1;
  double gamma = 0.0;
  // The factored one.
  bool factored = false;  ///< lu holds a valid factorisation
  long factored_version = -1;
  double factored_gamma = 0.0;
  double scale = 1.0;    ///< 2 / (1 + gamma / gamma_factored): SUNDIALS' correction for a stale gamma
  bool changed = false;  ///< the effective matrix changed since takeMatrixChanged() last read it
  long factorizations = 0;
};

EigenLu& content(SUNLinearSolver s) { return *static_cast<EigenLu*>(s->content); }

SUNLinearSolver_Type directType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID customId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

/// The same Jacobian and a gamma within SUNDIALS' own tolerance for a stale Newton matrix
/// (dgmax = 0.2): the factorisation is kept, as the integrator would between its own setups.
bool keepFactorisation(EigenLu& c) {
  if (!c.reuse_across_setups || !c.factored || c.jacobian_version != c.factored_version) return false;
  const double r = c.gamma / c.factored_gamma;
  if (!(std::abs(r - 1.0) <= 0.2)) return false;
  const double scale = 2.0 / (1.0 + r);
  // A new gamma changes the iteration's convergence rate as a refactorisation would.
  if (std::abs(scale - c.scale) > 1e-12) c.changed = true;
  c.scale = scale;
  return true;
}

int factor(EigenLu& c, const Eigen::Ref<const Eigen::MatrixXd>& matrix) {
  c.lu.compute(matrix);
  ++c.factorizations;
  c.changed = true;
  c.scale = 1.0;
  // As SUNDIALS' own dense solver: an exactly zero pivot is a recoverable failure (the
  // integrator retries with a smaller step), reported with its 1-based column.
  const Eigen::MatrixXd& lu = c.lu.matrixLU();
  c.last_flag = 0;
  c.factored = false;
  for (Eigen::Index k = 0; k < lu.rows(); ++k)
    if (lu(k, k) == 0.0) {
      c.last_flag = k + 1;
      return SUNLS_LUFACT_FAIL;
    }
  c.factored = true;
  return SUNLS_SUCCESS;
}

int luSetup(SUNLinearSolver s, SUNMatrix a) {
  EigenLu& c = content(s);
  if (!c.jacobian) {
    const sunindextype n = SUNDenseMatrix_Rows(a);
    c.factored_version = -1;  // a matrix of the caller's: never kept
    return factor(c, Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(a), n, n));
  }
  const Eigen::MatrixXd& j = *c.jacobian;
  c.jacobian = nullptr;  // named for this setup only
  if (keepFactorisation(c)) return SUNLS_SUCCESS;
  // The operations and their order of SUNMatScaleAddI(-gamma, J): the same matrix to the bit.
  c.newton = -c.gamma * j;
  c.newton.diagonal().array() += 1.0;
  c.factored_version = c.jacobian_version;
  c.factored_gamma = c.gamma;
  return factor(c, c.newton);
}

int luSolve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  EigenLu& c = content(s);
  c.rhs = view(b);  // x and b may be the same vector
  view(x) = c.lu.solve(c.rhs);
  if (c.scale != 1.0) view(x) *= c.scale;
  return SUNLS_SUCCESS;
}

sunindextype luLastFlag(SUNLinearSolver s) { return content(s).last_flag; }

int luFree(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<EigenLu*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}
}  // namespace

SUNLinearSolver eigenDenseSolver(int n, const Context& ctx, bool reuse_factorization) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx.get());
  if (!s) throw std::runtime_error("SUNDIALS: out of memory for a linear solver");
  s->ops->gettype = directType;
  s->ops->getid = customId;
  s->ops->setup = luSetup;
  s->ops->solve = luSolve;
  s->ops->lastflag = luLastFlag;
  s->ops->free = luFree;
  s->content = new EigenLu(n, reuse_factorization);
  return s;
}

void setNewtonMatrix(SUNLinearSolver s, const Eigen::MatrixXd& jacobian, long jacobian_version, double gamma) {
  EigenLu& c = content(s);
  c.jacobian = &jacobian;
  c.jacobian_version = jacobian_version;
  c.gamma = gamma;
}

bool takeMatrixChanged(SUNLinearSolver s) {
  EigenLu& c = content(s);
  const bool changed = c.changed;
  c.changed = false;
  return changed;
}

long factorizations(SUNLinearSolver s) { return content(s).factorizations; }

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("SUNDIALS setup failed in ") + what + " (flag " + std::to_string(flag) + ")");
}

int SundialsIntegrator::rhsCallback(double t, N_Vector y, N_Vector ydot, void* self_ptr) {
  auto* self = static_cast<SundialsIntegrator*>(self_ptr);
  Eigen::Map<Eigen::VectorXd> out = view(ydot);
  if (self->rhs_(t, view(y), out) != 0) return -1;  // unrecoverable: the caller explains why
  if (!out.allFinite()) {
    self->rhs_failure_ = "non-finite derivative (NaN or inf) at t = " + std::to_string(t) + " s";
    return -1;
  }
  return 0;
}

int SundialsIntegrator::rootCallback(double t, N_Vector y, double* g, void* self_ptr) {
  auto* self = static_cast<SundialsIntegrator*>(self_ptr);
  Eigen::Map<Eigen::VectorXd> gg(g, self->n_roots_);
  self->roots_(t, view(y), gg);
  return 0;
}

int SundialsIntegrator::jacobianCallback(double t, N_Vector y, N_Vector fy, SUNMatrix jac, void* self_ptr, N_Vector, N_Vector,
                                         N_Vector) {
  auto* self = static_cast<SundialsIntegrator*>(self_ptr);
  self->errorWeights(self->weights_.get());
  if (self->jacobian_.update(t, view(y), view(fy), view(self->weights_.get()), self->rhs_) != 0) return -1;
  for (int j = 0; j < self->n_; ++j)
    Eigen::Map<Eigen::VectorXd>(SUNDenseMatrix_Column(jac, j), self->n_) = self->jacobian_.matrix().col(j);
  return 0;
}

void SundialsIntegrator::errorCallback(int, const char* module, const char* function, char* msg, void* self_ptr) {
  static_cast<SundialsIntegrator*>(self_ptr)->last_error_ = std::string(module) + " " + function + ": " + msg;
}

std::string SundialsIntegrator::failureText(char* flag_name, bool too_much_work, long max_steps) const {
  std::string cause = rhs_failure_.empty() ? std::string(flag_name) : rhs_failure_;
  free(flag_name);  // allocated by the library
  if (too_much_work)
    cause = "too much work: " + std::to_string(max_steps) + " steps without reaching the next output time (--max-steps)";
  return cause + (last_error_.empty() ? "" : " [" + last_error_ + "]");
}

}  // namespace vmc::sundials
