#include "analysis/realisability/linear_vmc_system.hpp"

#include <stdexcept>

namespace vmc {

using Eigen::MatrixXcd;

namespace {
MatrixXcd identity(const LinearVmcProblem& p) { return MatrixXcd::Identity(p.joints(), p.joints()); }

MatrixXcd solveOrThrow(const MatrixXcd& a, const MatrixXcd& b, const char* what) {
  const auto lu = a.fullPivLu();
  if (!lu.isInvertible()) throw std::domain_error(what);
  return lu.solve(b);
}
}  // namespace

MatrixXcd robotAdmittance(const LinearVmcProblem& p, Complex s) {
  const MatrixXcd impedance = s * s * p.robot.mass.cast<Complex>() + s * p.robot.damping.cast<Complex>() +
                              p.robot.stiffness.cast<Complex>();
  return solveOrThrow(impedance, identity(p), "R(s): M s^2 + D s + K is singular at this frequency");
}

MatrixXcd virtualModel(const LinearVmcProblem& p, Complex s) {
  return p.virtual_model.stiffness.cast<Complex>() + s * p.virtual_model.damping.cast<Complex>();
}

MatrixXcd actuatorGain(const LinearVmcProblem& p, Complex s) {
  MatrixXcd g = MatrixXcd::Zero(p.joints(), p.joints());
  for (int i = 0; i < p.joints(); ++i) g(i, i) = p.actuators[i].G(s);
  return g;
}

MatrixXcd actuatorImpedance(const LinearVmcProblem& p, Complex s) {
  MatrixXcd z = MatrixXcd::Zero(p.joints(), p.joints());
  for (int i = 0; i < p.joints(); ++i) z(i, i) = p.actuators[i].Z(s);
  return z;
}

MatrixXcd actualVirtualModel(const LinearVmcProblem& p, Complex s) {
  return actuatorGain(p, s) * virtualModel(p, s) - actuatorImpedance(p, s);
}

MatrixXcd multiplicativeError(const LinearVmcProblem& p, Complex s) {
  // Z VM^-1 = (VM^-T Z^T)^T, solved rather than inverted.
  const MatrixXcd vm = virtualModel(p, s);
  const MatrixXcd z_vm_inv =
      solveOrThrow(vm.transpose(), actuatorImpedance(p, s).transpose(), "E(s): VM(s) is singular").transpose();
  MatrixXcd defect = MatrixXcd::Zero(p.joints(), p.joints());
  for (int i = 0; i < p.joints(); ++i) defect(i, i) = p.actuators[i].gainDefect()(s);
  return defect + z_vm_inv;
}

MatrixXcd loopTransfer(const LinearVmcProblem& p, Complex s) {
  const MatrixXcd vm_r = virtualModel(p, s) * robotAdmittance(p, s);
  // X (I + VM R) = VM R  <=>  (I + VM R)^T X^T = (VM R)^T
  const MatrixXcd x = solveOrThrow((identity(p) + vm_r).transpose(), vm_r.transpose(), "T(s): I + VM R is singular");
  return -x.transpose();
}

namespace {
/// theta = R (tau_env - V theta)  =>  theta = (I + R V)^-1 R tau_env.  (The printed 7.5-7.6 put
/// R first, R (I + R V)^-1, which equals this only when R and V commute, e.g. SISO.)  Solving
/// with R rather than inverting R^-1 + V keeps a robot resonance on the evaluation point harmless.
MatrixXcd closeLoop(const LinearVmcProblem& p, Complex s, const MatrixXcd& impedance) {
  const MatrixXcd r = robotAdmittance(p, s);
  return solveOrThrow(identity(p) + r * impedance, r, "closed loop: I + R VM is singular");
}
}  // namespace

MatrixXcd desiredClosedLoop(const LinearVmcProblem& p, Complex s) { return closeLoop(p, s, virtualModel(p, s)); }

MatrixXcd actualClosedLoop(const LinearVmcProblem& p, Complex s) {
  return closeLoop(p, s, actualVirtualModel(p, s));
}

MatrixXcd portAdmittance(const LinearVmcProblem& p, Complex s) { return s * actualClosedLoop(p, s); }

ChapterSevenResponses evaluateAll(const LinearVmcProblem& p, Complex s) {
  ChapterSevenResponses r;
  r.G = actuatorGain(p, s);
  r.Z = actuatorImpedance(p, s);
  r.VM = virtualModel(p, s);
  r.R = robotAdmittance(p, s);
  r.VM_actual = r.G * r.VM - r.Z;
  r.CL = closeLoop(p, s, r.VM);
  r.CL_actual = closeLoop(p, s, r.VM_actual);
  return r;
}

}  // namespace vmc
