#pragma once
// Small-gain stability certificate of eq 7.3: the loop of Figure 7-1 b) is stable if T is stable and
//   sigma_max[T(jw)] sigma_max[E(jw)] < 1  for all w.
// Sufficient, not necessary. The margin is 1 / sup_w sigma_max[T(jw)] sigma_max[E(jw)], computed
// without a frequency grid:
//   one joint:  |T E|^2 is a rational function of x = w^2 (prepared_problem.hpp: T E =
//               -((a - g) v + z) / (a (r + v))); its supremum is at x = 0, x -> infinity or a
//               positive real root of one polynomial (on_axis_polynomials.hpp), each evaluated
//               pointwise. A pole of T E on the imaginary axis makes the supremum infinite.
//   several:    sigma_max(T) sigma_max(E) = sigma_max(T (x) E) (the singular values of a Kronecker
//               product are the products of the factors'), and T(jw) (x) E(jw) is the frequency
//               response of the LTI system (T (x) I)(I (x) E). So the supremum of the product at
//               the same frequency is exactly the H-infinity (L-infinity) norm of that system,
//               computed by the Boyd-Balakrishnan / Bruinsma-Steinbuch Hamiltonian iteration
//               (hinf_norm.hpp; the algorithm of SLICOT AB13DD and MATLAB norm(sys, inf)). This is
//               tighter than the product of the two norms ||T|| ||E||, which may peak at different
//               frequencies. Where E has no realisation of that form (B_v singular) or the system
//               would be too large, the pole-seeded grid of frequency_search.hpp is used instead,
//               and `method` says so.

#include <string>

#include "analysis/realisability/frequency_search.hpp"

namespace vmc {

class PreparedProblem;

struct SmallGainResult {
  bool pass = false;
  bool t_stable = false;      ///< T (equivalently CL) has all poles in the open left half plane
  bool applicable = false;    ///< the certificate needs T stable: false when it is not (t_stable)
  double margin = 0.0;        ///< 1 / sup_w (sigma_max[T] sigma_max[E]); +inf when E = 0, 0 on a pole on the axis
  double worst_w_rad_s = 0.0; ///< where that supremum is attained (+inf: approached as w -> infinity)
  std::string method;         ///< "rational" (one joint), "hamiltonian" (several) or "grid" (fallback)
};

SmallGainResult smallGainTest(const PreparedProblem& p);
SmallGainResult smallGainTest(const LinearVmcProblem& p);

/// sigma_max[T(jw)] and 1 / sigma_max[E(jw)], the two curves of the small-gain plot.
double loopGain(const LinearVmcProblem& p, double w_rad_s);
double inverseErrorGain(const LinearVmcProblem& p, double w_rad_s);

}  // namespace vmc
