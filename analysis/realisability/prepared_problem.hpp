#pragma once
// A linear VMC problem prepared once for every chapter-7 test (Pinocchio's Model/Data split: what
// does not depend on the frequency is computed here, once per `vmc analyze` or sweep point, and
// shared by small gain, passivity, spreads and the pole report).
//
// One joint: every response of Figure 6-2 is a ratio of a few polynomials in s, so the SISO path
// is plain complex arithmetic (Horner) with no matrices at all. With the signs of
// linear_vmc_system.hpp and G = g/a, Z = z/a over the actuator's shared denominator a:
//   1/R  = r     = m s^2 + d s + k                      (8.2 generalised)
//   VM   = v     = k_v + b_v s                          (8.1)
//   CL   = 1/(r + v)                                    (7.5)
//   CL'  = a / (r a + g v - z)                          (7.6; the corrected 8.9 is its denominator)
//   E    = (1 - G) + Z/VM = ((a - g) v + z) / (a v)     (7.1)
//   T    = -VM R (1 + VM R)^-1 = -v / (r + v)           (7.2)
//   T E  = -((a - g) v + z) / (a (r + v))               (VM cancels: no pole where VM(s) = 0)
// Several joints: the state-space realisations of CL and CL' (closed_loop.hpp), their poles and
// zeros, are formed once here; the responses are evaluated pointwise by linear_vmc_system.hpp.

#include <mutex>
#include <optional>
#include <vector>

#include "lti/on_axis_polynomials.hpp"
#include "lti/state_space.hpp"
#include "analysis/realisability/frequency_search.hpp"
#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

/// The polynomials above for one joint (ascending powers of s).
struct SisoPolynomials {
  Polynomial actuator_den;  ///< a
  Polynomial g_num, z_num;  ///< g, z
  Polynomial defect_num;    ///< a - g: 1 - G = (a - g)/a, exact where G -> 1
  Polynomial robot;         ///< r = 1/R
  Polynomial vm;            ///< v
  Polynomial desired;       ///< r + v, characteristic polynomial of CL
  Polynomial actual;        ///< r a + g v - z, characteristic polynomial of CL'
  Polynomial error_num;     ///< (a - g) v + z

  /// The same on the imaginary axis in real arithmetic (on_axis_polynomials.hpp), for the grids.
  AxisPolynomial axis_den, axis_g, axis_z, axis_vm, axis_desired, axis_actual;
  AxisPolynomial axis_vm_actual_num;   ///< g v - z: VM' = (g v - z) / a
  Polynomial admittance_real_num;      ///< Re[jw a(jw) conj(P(jw))] in x = w^2: Re Y = this / |P|^2

  explicit SisoPolynomials(const LinearVmcProblem& p);
};

/// |VM|, |VM'|, |CL| and |CL'| at s = jw, in real arithmetic (the spreads' integrands).
struct SisoMagnitudes {
  double vm, vm_actual, cl, cl_actual;
};
SisoMagnitudes sisoMagnitudes(const SisoPolynomials& poly, double w_rad_s);
/// Y(jw) = jw CL'(jw) = jw a / (r a + g v - z), in real arithmetic.
Complex sisoPortAdmittance(const SisoPolynomials& poly, double w_rad_s);
/// Re Y / |Y| at jw (the cosine of the phase of Y; lambda_min(H) / (2 sigma_max(Y)) for one joint).
double sisoNormalizedHermitianPart(const SisoPolynomials& poly, double w_rad_s);

/// Every SISO response at one complex frequency s.
struct SisoResponses {
  Complex G, Z, VM, R, VM_actual, CL, CL_actual, T, E;
};
SisoResponses evaluateSiso(const SisoPolynomials& poly, Complex s);

class PreparedProblem {
 public:
  /// Validates the problem; throws ParameterError naming the first bad field.
  explicit PreparedProblem(const LinearVmcProblem& p);

  const LinearVmcProblem& problem() const { return problem_; }
  bool isSiso() const { return siso_.has_value(); }
  /// Only when isSiso().
  const SisoPolynomials& siso() const { return *siso_; }

  /// Poles of CL (desired) and CL' (actual), accurate to ~1e-15 relative (eigenvalues.hpp).
  const std::vector<Complex>& desiredPoles() const { return desired_poles_; }
  const std::vector<Complex>& actualPoles() const { return actual_poles_; }
  /// Invariant zeros of CL and CL'.
  const std::vector<Complex>& desiredZeros() const { return desired_zeros_; }
  const std::vector<Complex>& actualZeros() const { return actual_zeros_; }

  /// The roots that shape the responses (frequency_search.hpp): the seeds of every search grid.
  const std::vector<Complex>& characteristicRoots() const { return roots_; }
  /// defaultSearchRange(characteristicRoots()) and the pole-seeded grid over it. The grid is built
  /// at the first call (thread-safe): one joint's exact tests need none, and building it was 13 %
  /// of a sweep point that asks only for them.
  const FrequencyRange& searchRange() const { return range_; }
  const std::vector<double>& searchGrid() const;
  /// A geometric mean of the characteristic frequencies (rad/s): the scale for x = (w / w_c)^2.
  double characteristicFrequency() const { return w_c_; }

 private:
  LinearVmcProblem problem_;
  std::optional<SisoPolynomials> siso_;
  std::vector<Complex> desired_poles_, actual_poles_, desired_zeros_, actual_zeros_, roots_;
  FrequencyRange range_{};
  mutable std::once_flag grid_once_;
  mutable std::vector<double> grid_;
  double w_c_ = 1.0;
};

/// The largest real part of the poles of CL' (rad/s), -inf without poles.
double maxRealPart(const std::vector<Complex>& poles);
/// -max Re(p) / max |p| over the poles: > 0 iff stable, dimensionless, in [-1, 1], and continuous in
/// the parameters through the loss of stability, whether a complex pair or a real pole crosses
/// (the least damping ratio -Re(p)/|p| would jump from +1 to -1 as a real pole crosses s = 0).
/// +1 without poles, 0 when every pole is at 0.
double stabilityMargin(const std::vector<Complex>& poles);

}  // namespace vmc
