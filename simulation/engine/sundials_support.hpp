#pragma once
// SUNDIALS plumbing shared by the CVODE and ARKODE integrators: the context, views of N_Vectors
// as Eigen maps (no copies), flag checks, and the cached difference-quotient Jacobian.

#include <limits>
#include <string>

#include <Eigen/Dense>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "simulation/engine/integrator.hpp"

namespace vmc::sundials {

/// Owns a SUNContext (6.x and 7.x signatures).
class Context {
 public:
  Context();
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  SUNContext get() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

/// Owns a serial N_Vector of length n.
class Vector {
 public:
  Vector(int n, const Context& ctx);
  ~Vector();
  Vector(const Vector&) = delete;
  Vector& operator=(const Vector&) = delete;
  N_Vector get() const { return v_; }

 private:
  N_Vector v_ = nullptr;
};

inline Eigen::Map<Eigen::VectorXd> view(N_Vector v) { return {N_VGetArrayPointer(v), N_VGetLength(v)}; }

/// A direct linear solver for the dense Newton matrices of CVODE and ARKODE: Eigen's blocked,
/// vectorised LU with partial pivoting, in place of SUNDIALS' own dense GETRF/GETRS (plain
/// column loops). Measured on the 18-DOF trot (39 states): the factorisations and back-solves were
/// a quarter of the run in `perf` with SUNDIALS' solver (README, "Simulation work-precision").
/// Nothing is allocated after construction. Owned by the caller: free with SUNLinSolFree.
///
/// A setup factors the SUNMatrix it is given (CVODE: its own I - gamma J), unless the caller
/// named the Newton matrix with setNewtonMatrix() since the last setup (ARKODE).
///
/// reuse_factorization: a setup of the same Jacobian (setNewtonMatrix's version) with a gamma
/// within 20 % of the factored one keeps the factorisation and scales each solution by
/// 2 / (1 + gamma / gamma_factored), as SUNDIALS does between its own setups. For ARKODE under a
/// sampled controller: its Reset at every tick forces a setup (its `firststage`), though the
/// cached Jacobian and the step, hence the matrix, have not changed.
SUNLinearSolver eigenDenseSolver(int n, const Context& ctx, bool reuse_factorization = false);
/// The next setup of `s` (from eigenDenseSolver) factors I - gamma J, J = `jacobian`, which must
/// stay alive until then; the SUNMatrix passed to that setup is ignored. `jacobian_version`
/// identifies J: equal versions promise an equal matrix (how a kept factorisation is recognised
/// without comparing n^2 entries).
void setNewtonMatrix(SUNLinearSolver s, const Eigen::MatrixXd& jacobian, long jacobian_version, double gamma);
/// Whether the matrix the solves apply changed since the last call (a factorisation, or a kept one
/// with another gamma scaling), and clears the flag: a Newton convergence-rate estimate is about
/// one such matrix.
bool takeMatrixChanged(SUNLinearSolver s);
/// Factorisations so far.
long factorizations(SUNLinearSolver s);

/// Throws std::runtime_error naming the SUNDIALS call for a negative flag (a setup error).
void check(int flag, const char* what);

/// A forward-difference Jacobian of the right-hand side, as CVODE's and ARKODE's own dense DQ
/// (column j perturbed by sqrt(u) max(|y_j|, 1/w_j), w the error weights), cached so that the
/// first request after a restart can be answered without n evaluations.
///
/// Why: a sampled controller restarts the integrator every tick; the dynamics barely change over a
/// tick, so the first request after a restart is answered from a cache younger than max_age_s
/// computed in the same discrete mode (contact set, controller state). Any other request (a
/// convergence failure, the library's own refresh schedule) gets a freshly computed one.
class JacobianCache {
 public:
  /// jacobian: the right-hand side's own (Integrator::Jacobian); empty: difference quotients.
  JacobianCache(int n, double max_age_s, Integrator::Jacobian jacobian)
      : n_(n), max_age_s_(max_age_s), jacobian_(std::move(jacobian)), yp_(n), fp_(n) {}
  /// The integrator restarted in `mode`: the next request may reuse the cache.
  void restarted(long mode) {
    mode_ = mode;
    fresh_restart_ = true;
  }
  /// Writes the Jacobian into `jac` (dense n x n). Returns 0, or -1 when it is not finite or the
  /// right-hand side failed on a perturbed state.
  int fill(double t, N_Vector y, N_Vector fy, N_Vector error_weights, SUNMatrix jac, const Integrator::Rhs& rhs);
  /// As fill(), leaving the Jacobian in matrix() (no copy).
  int update(double t, N_Vector y, N_Vector fy, N_Vector error_weights, const Integrator::Rhs& rhs);
  /// The Jacobian of the last fill() or update().
  const Eigen::MatrixXd& matrix() const { return cached_; }
  /// Changes whenever matrix() does (each evaluation; a reuse keeps it).
  long version() const { return evals_; }
  long evaluations() const { return evals_; }
  /// Evaluations by difference quotients (n right-hand sides each).
  long differenceQuotientEvaluations() const { return jacobian_ ? 0 : evals_; }
  long reuses() const { return reuses_; }

 private:
  /// A fresh Jacobian into cached_ (sized n x n): 0, or the failure of a right-hand side.
  int evaluate(double t, N_Vector y, N_Vector fy, N_Vector error_weights, const Integrator::Rhs& rhs);

  int n_;
  double max_age_s_;
  Integrator::Jacobian jacobian_;
  Eigen::VectorXd yp_, fp_;
  Eigen::MatrixXd cached_;
  double cached_time_ = -std::numeric_limits<double>::infinity();
  long cached_mode_ = -1, mode_ = 0, evals_ = 0, reuses_ = 0;
  bool fresh_restart_ = false;
};

/// What the CVODE and ARKODE integrators share: the user's functions and options, the state, the
/// callbacks SUNDIALS calls (user data = this object) and the failure text.
class SundialsIntegrator : public Integrator {
 public:
  const Eigen::VectorXd& state() const override { return y_; }
  double time() const override { return t_; }

 protected:
  SundialsIntegrator(int n, int n_roots, Rhs rhs, Roots roots, const IntegratorOptions& options, Jacobian jacobian)
      : n_(n), n_roots_(n_roots), rhs_(std::move(rhs)), roots_(std::move(roots)), options_(options), y_vec_(n, ctx_),
        weights_(n, ctx_), jacobian_(n, options.jacobian_max_age_s, std::move(jacobian)), y_(Eigen::VectorXd::Zero(n)) {}

  static int rhsCallback(double t, N_Vector y, N_Vector ydot, void* self);
  static int rootCallback(double t, N_Vector y, double* g, void* self);
  static int jacobianCallback(double t, N_Vector y, N_Vector fy, SUNMatrix jac, void* self, N_Vector, N_Vector, N_Vector);
  static void errorCallback(int code, const char* module, const char* function, char* msg, void* self);
  /// The library's error weights into w (for the difference-quotient increments).
  virtual void errorWeights(N_Vector w) = 0;
  /// Sets (t, y) from the library's vector after a call.
  void reached(double t) {
    y_ = view(y_vec_.get());
    t_ = t;
  }
  /// Why a call failed: the right-hand side's own reason, else the library's flag name (freed
  /// here); "too much work" says the step limit; the library's last message appended.
  std::string failureText(char* flag_name, bool too_much_work, long max_steps) const;

  int n_, n_roots_;
  Rhs rhs_;
  Roots roots_;
  IntegratorOptions options_;
  Context ctx_;
  Vector y_vec_, weights_;
  JacobianCache jacobian_;
  Eigen::VectorXd y_;
  double t_ = 0.0;
  long restarts_ = 0;
  std::string last_error_;
};

}  // namespace vmc::sundials
