#pragma once
// SUNDIALS ARKODE one-step Runge-Kutta methods behind the Integrator interface: ERKStep's
// explicit embedded pairs and ARKStep's diagonally implicit (DIRK) pairs.
//
// Why one-step methods for a sampled controller: the zero-order hold makes the right-hand side
// jump every tick. A one-step method carries nothing across a step but the step size, so a
// restart at a tick (ERKStepReset / ARKStepReset: no reallocation, counters kept) costs only the
// first step's size, which is taken from the step the controller proposed before the jump
// (GetCurrentStep), so no step-size search follows each restart. FSAL pairs (Bogacki-Shampine,
// Dormand-Prince) re-evaluate f at the restart: the held input changed there.
//
// The implicit pairs solve each stage by modified Newton with a dense direct solver and the
// cached difference-quotient Jacobian of sundials_support.hpp (reused across restarts within one
// contact mode); they are for stiffness an explicit method's stability region cannot take
// (contact springs, regularized friction, SEA force loops with a small step's error budget).

#include <memory>

#include "simulation/engine/integrator.hpp"

namespace vmc {

/// A Butcher table of ARKODE 6.4 by its enum value (ARKODE_ERKTableID or ARKODE_DIRKTableID).
struct ArkodeMethod {
  bool implicit = false;
  int table = 0;
  std::string name;
};

std::unique_ptr<Integrator> makeArkode(const ArkodeMethod& method, int n, int n_roots, Integrator::Rhs rhs,
                                       Integrator::Roots roots, const IntegratorOptions& options, Integrator::Jacobian jacobian);

}  // namespace vmc
