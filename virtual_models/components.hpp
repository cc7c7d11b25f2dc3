#pragma once
// Virtual components: generalized force functions F(X, X_dot, v, s) (thesis eq 2.8) between a
// reaction and an action frame, all quantities in the reference frame {O}. Each reports the energy
// it stores and the power it dissipates, the two terms of the chapter-5 Lyapunov audit
//   V = 1/2 q_dot^T H q_dot + sum(stored energy),   V_dot = -sum(dissipated power)
// for passive components on a passive robot with ideal actuators.

#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Dense>

namespace vmc {

class VirtualComponent {
 public:
  virtual ~VirtualComponent() = default;
  virtual int dimension() const = 0;
  /// Generalized force on {B} from {A} (N, N m) at displacement X and velocity X_dot, time t (s).
  virtual Eigen::VectorXd force(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double t) const = 0;
  /// Potential energy stored in the component (J).
  virtual double storedEnergy(const Eigen::VectorXd& /*X*/, double /*t*/) const { return 0.0; }
  /// Power the component dissipates, X_dot^T b(X_dot) for a damper (W); >= 0 when passive.
  virtual double dissipatedPower(const Eigen::VectorXd& /*X*/, const Eigen::VectorXd& /*X_dot*/, double /*t*/) const {
    return 0.0;
  }
  /// Components with internal state (a virtual mass) integrate it over dt here; others ignore it.
  virtual void advance(const Eigen::VectorXd& /*X*/, const Eigen::VectorXd& /*X_dot*/, double /*dt_s*/) {}
};

/// A set point X_d(t) with its rate, for springs that follow a trajectory.
struct SetPoint {
  std::function<Eigen::VectorXd(double t)> position;
  std::function<Eigen::VectorXd(double t)> velocity;
  static SetPoint constant(const Eigen::VectorXd& x_d);
};

/// Linear spring-damper, eq 2.9: F = K (X_d - X) + B (X_d_dot - X_dot). Translational and
/// torsional axes alike; K, B symmetric positive semidefinite for a passive component.
class SpringDamper : public VirtualComponent {
 public:
  SpringDamper(Eigen::MatrixXd stiffness, Eigen::MatrixXd damping, SetPoint set_point);
  int dimension() const override { return static_cast<int>(k_.rows()); }
  Eigen::VectorXd force(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double t) const override;
  /// 1/2 e^T K e with e = X - X_d (the stored energy of a moving set point is measured from it).
  double storedEnergy(const Eigen::VectorXd& X, double t) const override;
  double dissipatedPower(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double t) const override;

 private:
  Eigen::MatrixXd k_, b_;
  SetPoint set_point_;
};

/// Per-axis odd polynomial spring and damper: F_j = -sum_k c_k e_j^k - sum_k d_k v_j^k (odd k),
/// e = X - X_d, v = X_dot. A hardening spring is k1 e + k3 e^3. Energy and dissipation in closed form.
class PolynomialSpringDamper : public VirtualComponent {
 public:
  /// spring[k] is the coefficient of e^(k+1) (N/m^(k+1)); damping[k] that of v^(k+1). Even powers must be 0.
  PolynomialSpringDamper(int dimension, std::vector<double> spring, std::vector<double> damping, Eigen::VectorXd x_d);
  int dimension() const override { return dimension_; }
  Eigen::VectorXd force(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double t) const override;
  double storedEnergy(const Eigen::VectorXd& X, double t) const override;
  double dissipatedPower(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double t) const override;

 private:
  int dimension_;
  std::vector<double> spring_, damping_;
  Eigen::VectorXd x_d_;
};

/// A constant generalized force (a gravity-compensating force, a push). Its potential is -F^T X,
/// so that V counts the work it does.
class ConstantForce : public VirtualComponent {
 public:
  explicit ConstantForce(Eigen::VectorXd f) : f_(std::move(f)) {}
  int dimension() const override { return static_cast<int>(f_.size()); }
  Eigen::VectorXd force(const Eigen::VectorXd&, const Eigen::VectorXd&, double) const override { return f_; }
  double storedEnergy(const Eigen::VectorXd& X, double) const override { return -f_.dot(X); }

 private:
  Eigen::VectorXd f_;
};

/// A virtual mass m (kg) with state (p, v), tied to {B} by a spring-damper (k, b): the robot feels
/// F = k (p - X) + b (v - X_dot) and the mass feels -F: m v_dot = -F. Stored energy counts the
/// mass's kinetic and the spring's potential energy.
class VirtualMass : public VirtualComponent {
 public:
  VirtualMass(double mass_kg, double stiffness, double damping, Eigen::VectorXd p0, Eigen::VectorXd v0);
  int dimension() const override { return static_cast<int>(p_.size()); }
  Eigen::VectorXd force(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double t) const override;
  double storedEnergy(const Eigen::VectorXd& X, double t) const override;
  double dissipatedPower(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double t) const override;
  /// Semi-implicit Euler step of the mass (exact for the momentum exchange with X fixed over dt).
  void advance(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double dt_s) override;
  const Eigen::VectorXd& position() const { return p_; }
  const Eigen::VectorXd& velocity() const { return v_; }

 private:
  double m_, k_, b_;
  Eigen::VectorXd p_, v_;
};

/// Components superpose: forces, energies and dissipation add.
class ComponentSum : public VirtualComponent {
 public:
  explicit ComponentSum(std::vector<std::shared_ptr<VirtualComponent>> parts);
  int dimension() const override { return parts_.empty() ? 0 : parts_.front()->dimension(); }
  Eigen::VectorXd force(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double t) const override;
  double storedEnergy(const Eigen::VectorXd& X, double t) const override;
  double dissipatedPower(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double t) const override;
  void advance(const Eigen::VectorXd& X, const Eigen::VectorXd& X_dot, double dt_s) override;

 private:
  std::vector<std::shared_ptr<VirtualComponent>> parts_;
};

}  // namespace vmc
