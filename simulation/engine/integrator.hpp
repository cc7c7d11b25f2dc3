#pragma once
// One interface for the ODE integrators that advance a RobotSystem's state (Drake's
// IntegratorBase as the model: chosen by name, each reporting its statistics).
//
// What the simulator needs from an integrator, and why each piece is there:
//  - restart(t, y): the right-hand side jumps (a sampled controller's zero-order hold changes the
//    torques every tick; a state machine switches; the anchor of the configuration offset moves).
//    A multistep method (CVODE BDF) must forget its history and begin again at order 1; a
//    one-step method (ARKODE) keeps nothing but its step size, so its restart costs nothing.
//  - advance(t_out, stop_exactly): stop at a control tick without evaluating the held input beyond
//    it (SetStopTime), or step past and interpolate (continuous control).
//  - roots: contact touchdown and lift-off are located as sign changes of g(t, y).
//  - stats: every counter accumulated over every restart.
//
// The right-hand side and root functions see the integrator's own storage through Eigen::Ref:
// no copy of the state is made on the right-hand-side path.

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace vmc {

struct IntegratorOptions {
  /// Which integrator (integratorNames()); "" = the simulator's default for the control mode.
  std::string method;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  long max_steps_per_call = 100000;   ///< steps allowed toward one output time (CVODE's mxstep)
  double max_step_s = 0.0;            ///< 0: no limit
  double jacobian_max_age_s = 0.02;   ///< implicit methods: cached Jacobian reused after restarts (0: never)
  bool reuse_step_size = false;       ///< CVODE: first step after a restart = the last accepted one
  /// ARKODE's implicit methods: keep the factored Newton matrix, and the Newton iteration's
  /// convergence-rate estimate with it, across a restart while the (cached) Jacobian and the step
  /// are unchanged (false: refactor and forget at every restart, as ARKODE's Reset does).
  bool keep_newton_matrix = true;
  /// Whole-run budget (issue 9): a run that takes more integrator steps than this in total ends
  /// as an integrator failure ("too much work"). 0: no budget.
  long max_total_steps = 0;
};

/// Throws ParameterError naming the option for an invalid value or an unknown method.
void validate(const IntegratorOptions& o);

struct IntegratorStats {
  long steps = 0, rhs_evals = 0, jacobian_evals = 0, jacobian_reuses = 0, error_test_failures = 0,
       nonlinear_failures = 0, root_evals = 0, restarts = 0;
  void add(const IntegratorStats& s);
};

/// A method `--integrator NAME` can choose.
struct IntegratorInfo {
  std::string name;
  std::string description;  ///< one line: family, order of the pair, explicit or implicit
  bool implicit = false;
  /// A W-method: its order holds with any approximation of the Jacobian, so a cheaper one will do.
  bool any_jacobian = false;
};
/// Every method, in --help order.
const std::vector<IntegratorInfo>& integratorNames();
/// The method named `name` (integratorNames()); throws ParameterError for an unknown name.
const IntegratorInfo& integratorInfo(const std::string& name);
/// "name1 | name2 | ..." for help texts and error messages.
std::string integratorNameList();

class Integrator {
 public:
  using ConstState = Eigen::Ref<const Eigen::VectorXd>;
  using StateRate = Eigen::Ref<Eigen::VectorXd>;
  /// f(t, y, ydot) returns 0, or nonzero with setFailure() called to say why (NaN, invalid state).
  using Rhs = std::function<int(double t, ConstState y, StateRate ydot)>;
  using Roots = std::function<void(double t, ConstState y, StateRate g)>;
  /// d(ydot)/dy (n x n, column-major) for implicit methods, exact or an approximation good enough
  /// for modified Newton; returns 0, or nonzero when it cannot be formed. Empty: difference quotients.
  using Jacobian = std::function<int(double t, ConstState y, Eigen::Ref<Eigen::MatrixXd> jacobian)>;

  virtual ~Integrator() = default;
  virtual std::string name() const = 0;

  /// (Re)starts at (t, y) as after a discontinuity, statistics kept. `mode` names the discrete mode
  /// (contact set, controller state): an implicit method reuses a cached Jacobian only within one.
  virtual void restart(double t, const Eigen::VectorXd& y, long mode) = 0;

  enum class Status { kReached, kRoot, kFailed };
  struct Result {
    Status status = Status::kReached;
    double t = 0.0;
    std::vector<int> roots;  ///< per root function: +1 rising, -1 falling, 0 none (kRoot)
    std::string failure;     ///< kFailed: the library's message and the cause
  };
  /// Integrates toward t_out in at most max_steps steps ("too much work" beyond). stop_exactly:
  /// never evaluate beyond t_out (a held input ends there); otherwise the method may step past it
  /// and interpolate.
  virtual Result advance(double t_out, bool stop_exactly, long max_steps) = 0;

  virtual const Eigen::VectorXd& state() const = 0;
  virtual double time() const = 0;
  /// Counters over every restart so far.
  virtual IntegratorStats stats() const = 0;
  /// Set by the right-hand side to explain a nonzero return.
  void setFailure(const std::string& why) { rhs_failure_ = why; }

 protected:
  std::string rhs_failure_;
};

/// The integrator named options.method (which must be set) for a state of size n with n_roots
/// root functions. Throws ParameterError("integrator", ...) for an unknown name.
std::unique_ptr<Integrator> makeIntegrator(int n, int n_roots, Integrator::Rhs rhs, Integrator::Roots roots,
                                           const IntegratorOptions& options, Integrator::Jacobian jacobian = {});

}  // namespace vmc
