#include "simulation/engine/rosenbrock_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "simulation/engine/jacobian_cache.hpp"

namespace vmc {

const RosenbrockTable& ros34pw2() {
  static const RosenbrockTable t = [] {
    RosenbrockTable r;
    r.gamma = 4.3586652150845900e-01;
    r.alpha[1][0] = 8.7173304301691801e-01;
    r.alpha[2][0] = 8.4457060015369423e-01;
    r.alpha[2][1] = -1.1299064236484185e-01;
    r.alpha[3][2] = 1.0;
    r.gamma_below[1][0] = -8.7173304301691801e-01;
    r.gamma_below[2][0] = -9.0338057013044082e-01;
    r.gamma_below[2][1] = 5.4180672388095326e-02;
    r.gamma_below[3][0] = 2.4212380706095346e-01;
    r.gamma_below[3][1] = -1.2232505839045147e+00;
    r.gamma_below[3][2] = 5.4526025533510214e-01;
    const double b[] = {2.4212380706095346e-01, -1.2232505839045147e+00, 1.5452602553351020e+00, 4.3586652150845900e-01};
    const double b_hat[] = {3.7810903145819369e-01, -9.6042292212423178e-02, 5.0e-01, 2.1793326075422950e-01};
    std::copy(b, b + 4, r.b);
    std::copy(b_hat, b_hat + 4, r.b_hat);
    r.embedded_order = 2;
    return r;
  }();
  return t;
}

namespace {

constexpr int kS = RosenbrockTable::kStages;

/// The table in the variables u_i = sum_{j<=i} gamma_ij k_j (Hairer and Wanner IV.7 (7.25)), in
/// which a stage needs no product with W:
///   (I - h gamma W) u_i = h gamma (f(t + alpha_i h, y + sum_{j<i} a_ij u_j) + sum_{j<i} (c_ij / h) u_j),
///   y_next = y + sum m_i u_i, error estimate sum (m_i - m_hat_i) u_i,
/// with A = alpha Gamma^-1, C = diag(1/gamma) - Gamma^-1, m = b Gamma^-1 (Gamma lower triangular,
/// gamma on its diagonal).
struct TransformedTable {
  double a[kS][kS] = {}, c[kS][kS] = {}, m[kS] = {}, e[kS] = {}, stage_time[kS] = {};
  double gamma = 0.0, error_exponent = 0.0;
};

TransformedTable transform(const RosenbrockTable& r) {
  Eigen::Matrix<double, kS, kS> gamma_matrix = Eigen::Matrix<double, kS, kS>::Zero(), alpha = gamma_matrix;
  for (int i = 0; i < kS; ++i) {
    gamma_matrix(i, i) = r.gamma;
    for (int j = 0; j < i; ++j) {
      gamma_matrix(i, j) = r.gamma_below[i][j];
      alpha(i, j) = r.alpha[i][j];
    }
  }
  const Eigen::Matrix<double, kS, kS> inverse = gamma_matrix.triangularView<Eigen::Lower>().solve(
      Eigen::Matrix<double, kS, kS>::Identity());
  const Eigen::Matrix<double, kS, kS> a = alpha * inverse;
  const Eigen::Matrix<double, 1, kS> m = Eigen::Map<const Eigen::Matrix<double, 1, kS>>(r.b) * inverse;
  const Eigen::Matrix<double, 1, kS> m_hat = Eigen::Map<const Eigen::Matrix<double, 1, kS>>(r.b_hat) * inverse;
  TransformedTable t;
  t.gamma = r.gamma;
  t.error_exponent = 1.0 / (r.embedded_order + 1);
  for (int i = 0; i < kS; ++i) {
    for (int j = 0; j < i; ++j) {
      t.a[i][j] = a(i, j);
      t.c[i][j] = -inverse(i, j);
    }
    t.m[i] = m(i);
    t.e[i] = m(i) - m_hat(i);
    t.stage_time[i] = alpha.row(i).sum();
  }
  return t;
}

class RosenbrockW : public Integrator {
 public:
  RosenbrockW(const RosenbrockTable& table, std::string name, int n, int n_roots, Rhs rhs, Roots roots,
              const IntegratorOptions& options, Jacobian jacobian)
      : table_(transform(table)), name_(std::move(name)), n_(n), n_roots_(n_roots), rhs_(std::move(rhs)),
        roots_(std::move(roots)), options_(options), jacobian_(n, options.jacobian_max_age_s, std::move(jacobian)),
        y_(Eigen::VectorXd::Zero(n)), f0_(n), f1_(n), stage_y_(n), stage_rhs_(n), y_new_(n), error_(n), weights_(n),
        u_(n, kS), matrix_(n, n), lu_(n), g_(n_roots), g_new_(n_roots), g_lo_(n_roots), g_hi_(n_roots), g_mid_(n_roots), y_interp_(n) {}

  std::string name() const override { return name_; }
  void restart(double t, const Eigen::VectorXd& y, long mode) override;
  Result advance(double t_out, bool stop_exactly, long max_steps) override;
  const Eigen::VectorXd& state() const override { return y_; }
  double time() const override { return t_; }
  IntegratorStats stats() const override;

 private:
  enum class Step { kAccepted, kRejected, kFailed };
  /// One attempt of a step of size h from (t_, y_): y_new_ and the error norm, or a failure.
  Step attempt(double h, double* error_norm);
  bool evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot);
  void updateWeights(const Eigen::VectorXd& other);
  double initialStep(double t_out);
  /// I - h gamma W factored, W the Jacobian cache's matrix; false if singular.
  bool factor(double h);
  /// Sign changes of g over the accepted step [t_, t_ + h] to y_new_: located, the state moved
  /// there; the result's roots filled. False: none.
  bool locateRoots(double h, Result& r);
  void interpolate(double t0, double h, double t, Eigen::VectorXd& out) const;
  Result failed(const std::string& why) const;

  TransformedTable table_;
  std::string name_;
  int n_, n_roots_;
  Rhs rhs_;
  Roots roots_;
  IntegratorOptions options_;
  JacobianCache jacobian_;
  Eigen::VectorXd y_, f0_, f1_, stage_y_, stage_rhs_, y_new_, error_, weights_;
  Eigen::MatrixXd u_;  ///< the stages u_i, one column each
  Eigen::MatrixXd matrix_;  ///< I - h gamma W before its factorisation
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd g_, g_new_, g_lo_, g_hi_, g_mid_, y_interp_;
  double t_ = 0.0;
  double h_next_ = 0.0;  ///< the step the error controller proposes (0: none yet)
  double factored_h_ = 0.0;
  long factored_version_ = -1;
  bool started_ = false, f0_current_ = false, need_jacobian_ = true, jacobian_fresh_ = false;
  IntegratorStats stats_;
};

bool RosenbrockW::evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
  ++stats_.rhs_evals;
  if (rhs_(t, y, ydot) != 0) return false;
  if (!ydot.allFinite()) {
    rhs_failure_ = "non-finite derivative (NaN or inf) at t = " + std::to_string(t) + " s";
    return false;
  }
  return true;
}

void RosenbrockW::restart(double t, const Eigen::VectorXd& y, long mode) {
  y_ = y;
  t_ = t;
  f0_current_ = false;
  need_jacobian_ = true;  // answered from the cache when it may be reused
  jacobian_.restarted(mode);
  if (started_) ++stats_.restarts;
  started_ = true;
  if (n_roots_ > 0) {
    roots_(t, y_, g_);
    ++stats_.root_evals;
  }
}

void RosenbrockW::updateWeights(const Eigen::VectorXd& other) {
  weights_ = (options_.relative_tolerance * y_.cwiseAbs().cwiseMax(other.cwiseAbs()).array() + options_.absolute_tolerance)
                 .inverse()
                 .matrix();
}

double RosenbrockW::initialStep(double t_out) {
  // Hairer, Norsett and Wanner's first guess: 1 % of |y| / |f| in the error norm.
  updateWeights(y_);
  const double d0 = std::sqrt((y_.cwiseProduct(weights_)).squaredNorm() / n_);
  const double d1 = std::sqrt((f0_.cwiseProduct(weights_)).squaredNorm() / n_);
  const double h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  return std::min(h, t_out - t_);
}

bool RosenbrockW::factor(double h) {
  if (factored_version_ == jacobian_.version() && factored_h_ == h) return true;
  matrix_ = -(h * table_.gamma) * jacobian_.matrix();
  matrix_.diagonal().array() += 1.0;
  lu_.compute(matrix_);
  factored_version_ = jacobian_.version();
  factored_h_ = h;
  const Eigen::MatrixXd& lu = lu_.matrixLU();
  for (Eigen::Index k = 0; k < lu.rows(); ++k)
    if (lu(k, k) == 0.0) return false;
  return true;
}

RosenbrockW::Step RosenbrockW::attempt(double h, double* error_norm) {
  if (!factor(h)) return Step::kRejected;
  const double hg = h * table_.gamma;
  for (int i = 0; i < kS; ++i) {
    const Eigen::VectorXd* f = &f0_;
    if (i > 0) {
      stage_y_ = y_;
      for (int j = 0; j < i; ++j)
        if (table_.a[i][j] != 0.0) stage_y_.noalias() += table_.a[i][j] * u_.col(j);
      if (!evaluate(t_ + table_.stage_time[i] * h, stage_y_, stage_rhs_)) return Step::kFailed;
      f = &stage_rhs_;
    }
    stage_rhs_ = hg * *f;
    for (int j = 0; j < i; ++j) stage_rhs_.noalias() += (hg * table_.c[i][j] / h) * u_.col(j);
    u_.col(i) = lu_.solve(stage_rhs_);
  }
  y_new_ = y_;
  error_.setZero();
  for (int i = 0; i < kS; ++i) {
    y_new_.noalias() += table_.m[i] * u_.col(i);
    error_.noalias() += table_.e[i] * u_.col(i);
  }
  updateWeights(y_new_);
  *error_norm = std::sqrt(error_.cwiseProduct(weights_).squaredNorm() / n_);
  return std::isfinite(*error_norm) && *error_norm <= 1.0 ? Step::kAccepted : Step::kRejected;
}

void RosenbrockW::interpolate(double t0, double h, double t, Eigen::VectorXd& out) const {
  // Cubic Hermite through (y, f) at both ends of the step: third order, as the method.
  const double s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
  out = (2 * s3 - 3 * s2 + 1) * y_ + ((s3 - 2 * s2 + s) * h) * f0_ + (-2 * s3 + 3 * s2) * y_new_ + ((s3 - s2) * h) * f1_;
}

bool RosenbrockW::locateRoots(double h, Result& r) {
  auto crossed = [](double lo, double hi) { return lo != 0.0 && (hi == 0.0 || (lo > 0.0) != (hi > 0.0)); };
  bool any = false;
  for (int i = 0; i < n_roots_; ++i) any = any || crossed(g_(i), g_new_(i));
  if (!any) return false;
  if (!evaluate(t_ + h, y_new_, f1_)) return false;  // a failure here: the step's end stands, no root
  // The earliest crossing: secant steps on the component that crosses first, every other step a
  // bisection (the bracket at least halves every two evaluations); the tolerance is CVODE's.
  const double t0 = t_, tol = 100.0 * std::numeric_limits<double>::epsilon() * (std::abs(t_) + h);
  double lo = t0, hi = t0 + h;
  g_lo_ = g_;
  g_hi_ = g_new_;
  for (int iteration = 0; iteration < 200 && hi - lo > tol; ++iteration) {
    double fraction = 0.5;  // bisection
    if (iteration % 2 == 0) {  // secant: the earliest of the crossings the bracket holds (one at least)
      fraction = 1.0;
      for (int i = 0; i < n_roots_; ++i)
        if (crossed(g_lo_(i), g_hi_(i))) fraction = std::min(fraction, g_lo_(i) / (g_lo_(i) - g_hi_(i)));
    }
    const double mid = std::clamp(lo + fraction * (hi - lo), lo + 0.5 * tol, hi - 0.5 * tol);
    interpolate(t0, h, mid, y_interp_);
    roots_(mid, y_interp_, g_mid_);
    ++stats_.root_evals;
    bool before_mid = false;
    for (int i = 0; i < n_roots_; ++i) before_mid = before_mid || crossed(g_lo_(i), g_mid_(i));
    if (before_mid) {
      hi = mid;
      g_hi_ = g_mid_;
    } else {
      lo = mid;
      g_lo_ = g_mid_;
    }
  }
  r.status = Status::kRoot;
  r.roots.assign(n_roots_, 0);
  for (int i = 0; i < n_roots_; ++i)
    if (crossed(g_lo_(i), g_hi_(i))) r.roots[i] = g_hi_(i) > g_lo_(i) ? 1 : -1;
  interpolate(t0, h, hi, y_interp_);
  y_ = y_interp_;
  t_ = hi;
  g_ = g_hi_;
  r.t = hi;
  return true;
}

Integrator::Result RosenbrockW::failed(const std::string& why) const {
  Result r;
  r.status = Status::kFailed;
  r.t = t_;
  r.failure = rhs_failure_.empty() ? why : rhs_failure_;
  return r;
}

Integrator::Result RosenbrockW::advance(double t_out, bool, long max_steps) {
  // Every output time is reached exactly (stop_exactly or not): a one-step method loses nothing
  // by ending a step there.
  long steps = 0;
  while (t_ < t_out) {
    if (steps >= max_steps)
      return failed("too much work: " + std::to_string(max_steps) + " steps without reaching the next output time (--max-steps)");
    if (!f0_current_) {
      if (!evaluate(t_, y_, f0_)) return failed("the right-hand side failed");
      f0_current_ = true;
    }
    if (need_jacobian_) {
      updateWeights(y_);
      const long before = jacobian_.evaluations();
      if (jacobian_.update(t_, y_, f0_, weights_, rhs_) != 0) return failed("the Jacobian could not be formed");
      jacobian_fresh_ = jacobian_.evaluations() != before;
      need_jacobian_ = false;
    }
    double h = h_next_ > 0.0 ? h_next_ : initialStep(t_out);
    if (options_.max_step_s > 0.0) h = std::min(h, options_.max_step_s);
    const bool last = t_out - t_ - h < 1e-3 * h;  // no sliver of a step left before t_out
    if (last) h = t_out - t_;
    double err = 0.0;
    const Step outcome = attempt(h, &err);
    if (outcome == Step::kFailed) return failed("the right-hand side failed");
    const double factor = std::isfinite(err) && err > 0.0 ? 0.9 * std::pow(err, -table_.error_exponent) : 5.0;
    if (outcome == Step::kRejected) {
      ++stats_.error_test_failures;
      ++steps;
      h_next_ = h * std::clamp(factor, 0.1, 0.9);
      // A lagged W may be what failed: the retry takes the Jacobian at this state.
      if (!jacobian_fresh_) need_jacobian_ = true;
      if (h_next_ < 1e-14 * std::max(1.0, std::abs(t_)))
        return failed("the step size fell below 1e-14 s at t = " + std::to_string(t_) + " s");
      continue;
    }
    ++stats_.steps;
    ++steps;
    // The proposal for the next step is the controller's, not the one a stop time cut short.
    if (!last || h_next_ <= 0.0 || factor < 1.0) h_next_ = h * std::clamp(factor, 0.2, 5.0);
    if (n_roots_ > 0) {
      roots_(t_ + h, y_new_, g_new_);
      ++stats_.root_evals;
      Result r;
      if (locateRoots(h, r)) {
        f0_current_ = false;
        jacobian_fresh_ = false;
        return r;
      }
    }
    // A step the error test cut short of the output time: the next one takes the Jacobian at its
    // own state. A lagged W keeps the order but not the accuracy of the stiff components (the
    // friction's slope changes by orders of magnitude across stick and slip), and an accepted
    // step never refreshes it otherwise. Measured (work-precision benchmark, Stupid Walking at rtol
    // 1e-4): 1 312 steps per simulated second this way, 10 913 with W refreshed only after
    // rejections.
    if (!last) need_jacobian_ = true;
    t_ = last ? t_out : t_ + h;
    y_.swap(y_new_);
    if (n_roots_ > 0) g_.swap(g_new_);
    f0_current_ = false;
    jacobian_fresh_ = false;
  }
  Result r;
  r.t = t_;
  return r;
}

IntegratorStats RosenbrockW::stats() const {
  IntegratorStats s = stats_;
  s.rhs_evals += jacobian_.differenceQuotientEvaluations() * n_;
  s.jacobian_evals = jacobian_.evaluations();
  s.jacobian_reuses = jacobian_.reuses();
  return s;
}

}  // namespace

std::unique_ptr<Integrator> makeRosenbrock(const RosenbrockTable& table, const std::string& name, int n, int n_roots,
                                           Integrator::Rhs rhs, Integrator::Roots roots, const IntegratorOptions& options,
                                           Integrator::Jacobian jacobian) {
  return std::make_unique<RosenbrockW>(table, name, n, n_roots, std::move(rhs), std::move(roots), options, std::move(jacobian));
}

}  // namespace vmc
