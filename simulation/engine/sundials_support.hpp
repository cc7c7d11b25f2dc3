#pragma once
// SUNDIALS plumbing shared by the CVODE and ARKODE integrators: the context, views of N_Vectors
// as Eigen maps (no copies), flag checks, and the callbacks.

#include <string>

#include <Eigen/Dense>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "simulation/engine/integrator.hpp"
#include "simulation/engine/jacobian_cache.hpp"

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
