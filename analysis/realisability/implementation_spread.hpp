#pragma once
// Section 6.3's conjecture: with G and Z fixed, no change to the implemented virtual model can
// bring the realised closed loop closer to the desired one. To test it the implemented model VM_i
// (what the controller runs) is separated from the desired VM_d (what the user wants), and the
// spread of section 7.2 is taken between the desired closed loop on ideal actuators and the
// realised one with the implemented model:
//   CL_d  = (I + R VM_d)^-1 R                           (7.5)
//   CL'_i = (I + R VM_i')^-1 R,  VM_i' = G VM_i - Z     (7.4, 7.6)
//   d_cl_desired = max_{w <= w_b} max(|smax CL_d - smax CL'_i|, |smin CL_d - smin CL'_i|)
// With VM_i = VM_d it is the d_cl of spreads.hpp.

#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

/// VM_i = K_v k_scale + B_v b_scale s: the desired gains scaled (k_scale > 0, b_scale >= 0).
LinearVirtualModel scaledVirtualModel(const LinearVirtualModel& desired, double k_scale, double b_scale);

/// d_cl_desired above (units of CL, m/N), searched on a pole-seeded grid below w_b with
/// golden-section polishing (frequency_search.hpp); +inf where CL_d has a pole on the axis.
double desiredClosedLoopSpread(const LinearVmcProblem& desired, const LinearVirtualModel& implemented, double wb_rad_s);

}  // namespace vmc
