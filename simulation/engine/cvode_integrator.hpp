#pragma once
// SUNDIALS CVODE (BDF, dense direct linear solver, Newton iteration) behind the Integrator
// interface: the default for the continuous controller, whose right-hand side is smooth between
// contact events, so BDF's history is worth keeping.
//
// Why dense: a floating base makes d(qacc)/dq dense, band storage gains nothing (FIELD-NOTES).
// Why our own difference-quotient Jacobian: sundials_support.hpp (cached across restarts).
// A restart (CVodeReInit) throws BDF's history away: it begins again at order 1 with a small step.

#include <memory>

#include "simulation/engine/integrator.hpp"

namespace vmc {

std::unique_ptr<Integrator> makeCvodeBdf(int n, int n_roots, Integrator::Rhs rhs, Integrator::Roots roots,
                                         const IntegratorOptions& options, Integrator::Jacobian jacobian);

}  // namespace vmc
