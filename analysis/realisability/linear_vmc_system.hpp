#pragma once
// The transfer matrices of thesis chapter 7 evaluated pointwise at a complex frequency s.
//
// Every quantity is formed by complex matrix algebra at s itself, never by multiplying out
// polynomials: no pole/zero pair can fail to cancel, improper factors (VM = K_v + B_v s) are
// harmless, and the identities hold to round-off.
//
// Sign conventions (derived from Figure 6-2, not copied from eqs 8.6-8.9, which use +Z in 8.6
// and 8.9 but -Z in 8.7):
//   robot        theta = R tau_R,           R  = (M s^2 + D s + K)^-1            (8.2 generalised)
//   controller   tau_d = -VM theta,         VM = K_v + B_v s                     (8.1 generalised)
//   actuators    tau   = G tau_d + Z theta  (G, Z diagonal, Z -> -k_s for an SEA)
//   so           tau   = -VM' theta         VM' = G VM - Z                       (7.4)
//   environment  tau_R = tau + tau_env,     CL  = (I + R VM)^-1 R                (7.5)
//                                           CL' = (I + R VM')^-1 R               (7.6)
//   (7.5-7.6 print R (I + R VM)^-1: the same for SISO, but in MIMO the loop theta = R(tau_env -
//   VM theta) gives (I + R VM)^-1 R = R (I + VM R)^-1, which is what is implemented.)
//   error        VM' = (I - E) VM           E   = (I - G) + Z VM^-1              (7.1)
//   loop seen by E (w = E z, z = VM theta)  T   = -VM R (I + VM R)^-1            (7.2)
// The sign of T does not enter the small-gain test (7.3), which uses singular values only.

#include <Eigen/Dense>

#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

struct ChapterSevenResponses {
  Eigen::MatrixXcd G, Z, VM, R;
  Eigen::MatrixXcd VM_actual;  ///< VM'
  Eigen::MatrixXcd CL, CL_actual;
};

/// Pointwise evaluation of the robot, the virtual model and the actuators.
Eigen::MatrixXcd robotAdmittance(const LinearVmcProblem& p, Complex s);   ///< R(s)
Eigen::MatrixXcd virtualModel(const LinearVmcProblem& p, Complex s);      ///< VM(s)
Eigen::MatrixXcd actuatorGain(const LinearVmcProblem& p, Complex s);      ///< G(s), diagonal
Eigen::MatrixXcd actuatorImpedance(const LinearVmcProblem& p, Complex s); ///< Z(s), diagonal

/// VM' = G VM - Z (7.4).
Eigen::MatrixXcd actualVirtualModel(const LinearVmcProblem& p, Complex s);
/// E = (I - G) + Z VM^-1 (7.1); throws std::domain_error where VM(s) is singular.
Eigen::MatrixXcd multiplicativeError(const LinearVmcProblem& p, Complex s);
/// T = -VM R (I + VM R)^-1 (7.2).
Eigen::MatrixXcd loopTransfer(const LinearVmcProblem& p, Complex s);
/// CL = (I + R VM)^-1 R (7.5, order corrected for MIMO).
Eigen::MatrixXcd desiredClosedLoop(const LinearVmcProblem& p, Complex s);
/// CL' = (I + R VM')^-1 R (7.6, order corrected for MIMO).
Eigen::MatrixXcd actualClosedLoop(const LinearVmcProblem& p, Complex s);
/// The admittance the environment sees at the joints, torque -> velocity: Y = s CL'.
Eigen::MatrixXcd portAdmittance(const LinearVmcProblem& p, Complex s);

ChapterSevenResponses evaluateAll(const LinearVmcProblem& p, Complex s);

}  // namespace vmc
