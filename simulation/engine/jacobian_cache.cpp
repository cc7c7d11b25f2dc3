#include "simulation/engine/jacobian_cache.hpp"

#include <cmath>

namespace vmc {

int JacobianCache::update(double t, ConstState y, ConstState fy, ConstState error_weights, const Integrator::Rhs& rhs) {
  const bool reuse = fresh_restart_ && cached_mode_ == mode_ && t - cached_time_ < max_age_s_ && cached_.size() > 0;
  fresh_restart_ = false;
  if (reuse) {
    ++reuses_;
    return 0;
  }
  cached_.resize(n_, n_);
  if (evaluate(t, y, fy, error_weights, rhs) != 0 || !cached_.allFinite()) {
    cached_.resize(0, 0);  // never reused
    return -1;
  }
  ++evals_;
  cached_time_ = t;
  cached_mode_ = mode_;
  return 0;
}

int JacobianCache::evaluate(double t, ConstState y, ConstState f0, ConstState w, const Integrator::Rhs& rhs) {
  if (jacobian_) return jacobian_(t, y, cached_);
  const double srur = std::sqrt(std::numeric_limits<double>::epsilon());
  yp_ = y;
  for (int j = 0; j < n_; ++j) {
    const double inc = srur * std::max(std::abs(y(j)), 1.0 / w(j));
    yp_(j) = y(j) + inc;
    if (rhs(t, yp_, fp_) != 0) return -1;
    cached_.col(j) = (fp_ - f0) / inc;
    yp_(j) = y(j);
  }
  return 0;
}

}  // namespace vmc
