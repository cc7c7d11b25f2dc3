#include "virtual_models/components.hpp"

#include <cmath>
#include <stdexcept>

namespace vmc {

using Eigen::VectorXd;

SetPoint SetPoint::constant(const VectorXd& x_d) {
  return {[x_d](double) { return x_d; }, [x_d](double) { return VectorXd::Zero(x_d.size()); }};
}

SpringDamper::SpringDamper(Eigen::MatrixXd stiffness, Eigen::MatrixXd damping, SetPoint set_point)
    : k_(std::move(stiffness)), b_(std::move(damping)), set_point_(std::move(set_point)) {
  if (k_.rows() != k_.cols() || b_.rows() != b_.cols() || k_.rows() != b_.rows())
    throw std::invalid_argument("SpringDamper: stiffness and damping must be square and of one size");
}

VectorXd SpringDamper::force(const VectorXd& X, const VectorXd& X_dot, double t) const {
  return k_ * (set_point_.position(t) - X) + b_ * (set_point_.velocity(t) - X_dot);
}

double SpringDamper::storedEnergy(const VectorXd& X, double t) const {
  const VectorXd e = X - set_point_.position(t);
  return 0.5 * e.dot(k_ * e);
}

double SpringDamper::dissipatedPower(const VectorXd&, const VectorXd& X_dot, double t) const {
  const VectorXd v = X_dot - set_point_.velocity(t);
  return v.dot(b_ * v);
}

PolynomialSpringDamper::PolynomialSpringDamper(int dimension, std::vector<double> spring, std::vector<double> damping,
                                               VectorXd x_d)
    : dimension_(dimension), spring_(std::move(spring)), damping_(std::move(damping)), x_d_(std::move(x_d)) {
  for (size_t k = 1; k < spring_.size(); k += 2)
    if (spring_[k] != 0.0) throw std::invalid_argument("PolynomialSpringDamper: even powers must be zero (odd force law)");
  for (size_t k = 1; k < damping_.size(); k += 2)
    if (damping_[k] != 0.0) throw std::invalid_argument("PolynomialSpringDamper: even powers must be zero (odd force law)");
  if (x_d_.size() != dimension_) throw std::invalid_argument("PolynomialSpringDamper: set point size");
}

namespace {
double polynomial(const std::vector<double>& c, double x, int extra_power) {
  double sum = 0.0;
  for (size_t k = 0; k < c.size(); ++k) sum += c[k] * std::pow(x, static_cast<double>(k + 1 + extra_power)) / (extra_power ? k + 2.0 : 1.0);
  return sum;
}
}  // namespace

VectorXd PolynomialSpringDamper::force(const VectorXd& X, const VectorXd& X_dot, double) const {
  VectorXd f(dimension_);
  for (int j = 0; j < dimension_; ++j) f(j) = -polynomial(spring_, X(j) - x_d_(j), 0) - polynomial(damping_, X_dot(j), 0);
  return f;
}

double PolynomialSpringDamper::storedEnergy(const VectorXd& X, double) const {
  double e = 0.0;  // integral of sum c_k x^k dx = sum c_k x^(k+1)/(k+1)
  for (int j = 0; j < dimension_; ++j) e += polynomial(spring_, X(j) - x_d_(j), 1);
  return e;
}

double PolynomialSpringDamper::dissipatedPower(const VectorXd&, const VectorXd& X_dot, double) const {
  double p = 0.0;
  for (int j = 0; j < dimension_; ++j) p += X_dot(j) * polynomial(damping_, X_dot(j), 0);
  return p;
}

VirtualMass::VirtualMass(double m, double k, double b, VectorXd p0, VectorXd v0)
    : m_(m), k_(k), b_(b), p_(std::move(p0)), v_(std::move(v0)) {
  if (!(m_ > 0.0)) throw std::invalid_argument("VirtualMass: mass must be > 0");
}

VectorXd VirtualMass::force(const VectorXd& X, const VectorXd& X_dot, double) const {
  return k_ * (p_ - X) + b_ * (v_ - X_dot);
}

double VirtualMass::storedEnergy(const VectorXd& X, double) const {
  return 0.5 * m_ * v_.squaredNorm() + 0.5 * k_ * (p_ - X).squaredNorm();
}

double VirtualMass::dissipatedPower(const VectorXd&, const VectorXd& X_dot, double) const {
  return b_ * (v_ - X_dot).squaredNorm();
}

void VirtualMass::advance(const VectorXd& X, const VectorXd& X_dot, double dt) {
  const VectorXd f_on_mass = -force(X, X_dot, 0.0);
  v_ += dt * f_on_mass / m_;
  p_ += dt * v_;
}

ComponentSum::ComponentSum(std::vector<std::shared_ptr<VirtualComponent>> parts) : parts_(std::move(parts)) {
  for (const auto& part : parts_)
    if (part->dimension() != dimension()) throw std::invalid_argument("ComponentSum: components of different dimension");
}

VectorXd ComponentSum::force(const VectorXd& X, const VectorXd& X_dot, double t) const {
  VectorXd f = VectorXd::Zero(dimension());
  for (const auto& part : parts_) f += part->force(X, X_dot, t);
  return f;
}

double ComponentSum::storedEnergy(const VectorXd& X, double t) const {
  double e = 0.0;
  for (const auto& part : parts_) e += part->storedEnergy(X, t);
  return e;
}

double ComponentSum::dissipatedPower(const VectorXd& X, const VectorXd& X_dot, double t) const {
  double p = 0.0;
  for (const auto& part : parts_) p += part->dissipatedPower(X, X_dot, t);
  return p;
}

void ComponentSum::advance(const VectorXd& X, const VectorXd& X_dot, double dt) {
  for (const auto& part : parts_) part->advance(X, X_dot, dt);
}

}  // namespace vmc
