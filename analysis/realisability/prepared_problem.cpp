#include "analysis/realisability/prepared_problem.hpp"

#include <algorithm>
#include <cmath>

#include "lti/eigenvalues.hpp"

#include "analysis/realisability/closed_loop.hpp"

namespace vmc {

namespace {
void append(std::vector<Complex>& to, const std::vector<Complex>& from) { to.insert(to.end(), from.begin(), from.end()); }

std::vector<Complex> virtualModelZeros(const LinearVmcProblem& p) {
  // det(K_v + B_v s) = 0: generalised eigenvalues of (K_v, -B_v); infinite ones are dropped.
  const GeneralizedEigenvalues pencil = generalizedEigenvalues(p.virtual_model.stiffness, -p.virtual_model.damping);
  std::vector<Complex> zeros;
  const Eigen::VectorXcd& alphas = pencil.alphas;
  const Eigen::VectorXd& betas = pencil.betas;
  for (int i = 0; i < alphas.size(); ++i)
    if (std::abs(betas[i]) > 1e-12 * std::max(1.0, std::abs(alphas[i]))) zeros.push_back(alphas[i] / betas[i]);
  return zeros;
}

std::vector<Complex> robotPoles(const LinearVmcProblem& p) {
  const int n = p.joints();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  const Eigen::MatrixXd minv = p.robot.mass.inverse();
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -minv * p.robot.stiffness;
  a.bottomRightCorner(n, n) = -minv * p.robot.damping;
  return StateSpace{a, Eigen::MatrixXd::Zero(2 * n, 0), Eigen::MatrixXd::Zero(0, 2 * n), Eigen::MatrixXd(0, 0)}.poles();
}

void appendActuatorRoots(std::vector<Complex>& roots, const ActuatorModel& a) {
  append(roots, a.G.den().roots());
  append(roots, a.G.num().roots());
  if (!a.Z.den().approxEqual(a.G.den(), 1e-14)) append(roots, a.Z.den().roots());
  append(roots, a.Z.num().roots());
}
}  // namespace

SisoPolynomials::SisoPolynomials(const LinearVmcProblem& p) {
  const auto common = p.actuators[0].commonDenominator();
  actuator_den = common.den;
  g_num = common.g_num;
  z_num = common.z_num;
  defect_num = actuator_den - g_num;
  robot = Polynomial{p.robot.stiffness(0, 0), p.robot.damping(0, 0), p.robot.mass(0, 0)};
  vm = Polynomial{p.virtual_model.stiffness(0, 0), p.virtual_model.damping(0, 0)};
  desired = robot + vm;
  actual = robot * actuator_den + g_num * vm - z_num;
  error_num = defect_num * vm + z_num;
  axis_den = AxisPolynomial(actuator_den);
  axis_g = AxisPolynomial(g_num);
  axis_z = AxisPolynomial(z_num);
  axis_vm = AxisPolynomial(vm);
  axis_desired = AxisPolynomial(desired);
  axis_actual = AxisPolynomial(actual);
  axis_vm_actual_num = AxisPolynomial(g_num * vm - z_num);
  admittance_real_num = realPartOfProductOnAxis(Polynomial::s() * actuator_den, actual);
}

SisoMagnitudes sisoMagnitudes(const SisoPolynomials& poly, double w) {
  const double a2 = poly.axis_den.squaredMagnitude(w);
  return {std::sqrt(poly.axis_vm.squaredMagnitude(w)), std::sqrt(poly.axis_vm_actual_num.squaredMagnitude(w) / a2),
          1.0 / std::sqrt(poly.axis_desired.squaredMagnitude(w)), std::sqrt(a2 / poly.axis_actual.squaredMagnitude(w))};
}

double sisoNormalizedHermitianPart(const SisoPolynomials& poly, double w) {
  // Re Y = N(w^2) / |P|^2 and |Y| = w |a| / |P|, so Re Y / |Y| = N / (w |a| |P|).
  const double size = w * std::sqrt(poly.axis_den.squaredMagnitude(w) * poly.axis_actual.squaredMagnitude(w));
  return size > 0.0 ? poly.admittance_real_num(w * w) / size : 0.0;
}

Complex sisoPortAdmittance(const SisoPolynomials& poly, double w) {
  const Complex num = Complex(0.0, w) * poly.axis_den.at(w), den = poly.axis_actual.at(w);
  return num * std::conj(den) / std::norm(den);
}

SisoResponses evaluateSiso(const SisoPolynomials& poly, Complex s) {
  const Complex a = poly.actuator_den(s), g = poly.g_num(s), z = poly.z_num(s);
  const Complex r = poly.robot(s), v = poly.vm(s);
  SisoResponses out;
  out.G = g / a;
  out.Z = z / a;
  out.VM = v;
  out.R = 1.0 / r;
  out.VM_actual = (g * v - z) / a;
  out.CL = 1.0 / (r + v);
  out.CL_actual = a / (r * a + g * v - z);
  out.T = -v / (r + v);
  out.E = (poly.defect_num(s) * v + z) / (a * v);
  return out;
}

PreparedProblem::PreparedProblem(const LinearVmcProblem& p) : problem_(p) {
  problem_.validate();
  if (problem_.joints() == 1) {
    siso_.emplace(problem_);
    // CL = 1/(r + v) has no zeros; CL' = a / (r a + g v - z) has the actuator's poles as zeros.
    desired_poles_ = siso_->desired.roots();
    actual_poles_ = siso_->actual.roots();
    actual_zeros_ = siso_->actuator_den.roots();
  } else {
    const StateSpace desired = desiredClosedLoopSystem(problem_), actual = actualClosedLoopSystem(problem_);
    desired_poles_ = desired.poles();
    actual_poles_ = actual.poles();
    desired_zeros_ = desired.zeros();
    actual_zeros_ = actual.zeros();
  }
  append(roots_, actual_poles_);
  append(roots_, desired_poles_);
  for (const ActuatorModel& a : problem_.actuators) appendActuatorRoots(roots_, a);
  if (siso_) {  // the same roots without matrices
    append(roots_, siso_->robot.roots());
    append(roots_, siso_->vm.roots());
  } else {
    append(roots_, robotPoles(problem_));
    append(roots_, virtualModelZeros(problem_));
  }
  range_ = defaultSearchRange(roots_);
  double lo = HUGE_VAL, hi = 0.0;
  for (const Complex& r : roots_)
    if (std::abs(r) > 1e-12) lo = std::min(lo, std::abs(r)), hi = std::max(hi, std::abs(r));
  w_c_ = hi > 0.0 ? std::sqrt(lo * hi) : 1.0;
}

const std::vector<double>& PreparedProblem::searchGrid() const {
  std::call_once(grid_once_, [this] { grid_ = vmc::searchGrid(range_, roots_); });
  return grid_;
}

double maxRealPart(const std::vector<Complex>& poles) {
  double m = -HUGE_VAL;
  for (const Complex& p : poles) m = std::max(m, p.real());
  return m;
}

double stabilityMargin(const std::vector<Complex>& poles) {
  if (poles.empty()) return 1.0;
  double radius = 0.0;
  for (const Complex& p : poles) radius = std::max(radius, std::abs(p));
  return radius > 0.0 ? -maxRealPart(poles) / radius : 0.0;
}

}  // namespace vmc
