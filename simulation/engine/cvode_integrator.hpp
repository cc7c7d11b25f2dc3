#pragma once
// SUNDIALS CVODE (BDF, dense direct linear solver, Newton iteration) behind a small interface:
// advance to a time, stop at roots, restart after a discontinuity, accumulate statistics.
//
// Why dense: a floating base makes d(qacc)/dq dense, band storage gains nothing (FIELD-NOTES).
// Why our own difference-quotient Jacobian: after a restart (a sampled controller's torque jump
// every tick) CVODE asks for a fresh Jacobian; the dynamics barely change over a tick, so the
// first request after a restart is answered from a cache younger than `jacobian_max_age_s`
// computed in the same discrete mode. Any further request (a convergence failure, or CVODE's own
// refresh schedule) gets a freshly computed one.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace vmc {

struct IntegratorOptions {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  long max_steps_per_call = 100000;   ///< CVODE's mxstep (default 500 is too few for long runs)
  double max_step_s = 0.0;            ///< 0: no limit
  double jacobian_max_age_s = 0.02;   ///< cache reuse window after restarts (0: never reuse)
  bool reuse_step_size = false;       ///< first step after a restart = the last accepted one
};

void validate(const IntegratorOptions& o);

struct IntegratorStats {
  long steps = 0, rhs_evals = 0, jacobian_evals = 0, jacobian_reuses = 0, error_test_failures = 0,
       nonlinear_failures = 0, root_evals = 0, restarts = 0;
  void add(const IntegratorStats& s);
};

class CvodeIntegrator {
 public:
  /// f(t, y, ydot) returns 0, or nonzero with `failure` describing why (NaN, invalid state).
  using Rhs = std::function<int(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot)>;
  using Roots = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& g)>;

  CvodeIntegrator(int n, int n_roots, Rhs rhs, Roots roots, const IntegratorOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// (Re)starts at (t, y) as after a discontinuity: order 1, statistics kept. `mode` names the
  /// discrete mode (contact set, controller state): a cached Jacobian is only reused within one.
  void restart(double t, const Eigen::VectorXd& y, long mode = 0);

  enum class Status { kReached, kRoot, kFailed };
  struct Result {
    Status status = Status::kReached;
    double t = 0.0;
    std::vector<int> roots;  ///< per root function: +1 rising, -1 falling, 0 none (kRoot)
    std::string failure;     ///< kFailed: CVODE's message and the cause
  };
  /// Integrates toward t_out. stop_exactly: never evaluate beyond t_out (a held input ends
  /// there); otherwise CVODE may step past it and interpolate.
  Result advance(double t_out, bool stop_exactly);

  const Eigen::VectorXd& state() const { return y_; }
  double time() const { return t_; }
  /// Statistics over every restart so far (CVodeReInit resets CVODE's own counters).
  IntegratorStats stats() const;
  /// Set by the right-hand side to explain a nonzero return.
  void setFailure(const std::string& why) { rhs_failure_ = why; }

 private:
  static int rhsCallback(double t, void* y, void* ydot, void* self);
  static int rootCallback(double t, void* y, double* g, void* self);
  static int jacobianCallback(double t, void* y, void* fy, void* jac, void* self, void*, void*, void*);
  static void errorCallback(int code, const char* module, const char* function, char* msg, void* self);
  void computeJacobian(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& fy, Eigen::MatrixXd& out);
  IntegratorStats cvodeCounters() const;

  int n_, n_roots_;
  Rhs rhs_;
  Roots roots_;
  IntegratorOptions options_;
  void* context_ = nullptr;  // SUNContext
  void* cvode_ = nullptr;
  void* y_vec_ = nullptr;    // N_Vector
  void* matrix_ = nullptr;   // SUNMatrix
  void* solver_ = nullptr;   // SUNLinearSolver
  void* weights_ = nullptr;  // N_Vector for error weights
  Eigen::VectorXd y_;
  double t_ = 0.0;
  bool started_ = false;
  IntegratorStats finished_;  // counters of runs before the latest restart
  long jac_evals_ = 0, jac_reuses_ = 0, restarts_ = 0;
  // Jacobian cache.
  Eigen::MatrixXd cached_jacobian_;
  double cached_time_ = -std::numeric_limits<double>::infinity();
  long cached_mode_ = -1, mode_ = 0;
  bool fresh_restart_ = false;
  std::string last_error_, rhs_failure_;
};

}  // namespace vmc
