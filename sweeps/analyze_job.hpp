#pragma once
// The quantities of `vmc analyze` a sweep can keep, evaluated at one point.

#include <optional>
#include <string>
#include <vector>

#include "analysis/realisability/actuator_demand.hpp"
#include "config/problem_config.hpp"

namespace vmc {

/// small_gain_margin, small_gain_pass (1/0), passivity_pass, passivity_min_eig,
/// passivity_fail_lo (lowest frequency where passivity fails, rad/s; empty if passive),
/// d_vm, d_cl, cl_max_re (largest real part of the poles of CL', rad/s: < 0 stable), stable,
/// passivity_margin (continuous, >= 0 iff CL' is passive: the frequency margin combined with the least
/// damping ratio of CL', so it stays continuous through the loss of stability; any number of joints),
/// passivity_index (continuous, >= 0 iff passive in frequency; any number of joints; passivity.hpp).
const std::vector<std::string>& analyzeOutputNames();

/// The large-force bandwidth's operating point (large_force_bandwidth.hpp).
struct LargeForceSettings {
  double force_amplitude = 0.0;    ///< F (N, or N m for a rotary joint)
  double motor_force_limit = 0.0;  ///< F_sat of the motor (N, or N m), on the spring side of any gearing
};

/// What the actuator-demand outputs need beyond the problem (a spec's [reference] and [large_force]).
struct AnalyzeOutputSettings {
  std::optional<SetPointReference> reference;  ///< enables the peak_* outputs
  std::optional<LargeForceSettings> large_force;  ///< enables large_force_bandwidth
  /// The implemented virtual model is the desired one with K_v and B_v scaled by these (section
  /// 6.3's conjecture, implementation_spread.hpp): every output is of the implemented system, and
  /// d_cl_desired compares its CL' with the desired CL. Tunable as variables vm_k_scale, vm_b_scale.
  double vm_k_scale = 1.0, vm_b_scale = 1.0;
};

/// Variables of an analyze job that are not problem keys: vm_k_scale, vm_b_scale.
const std::vector<std::string>& implementationParameterNames();
/// An output asked for by name only (not in the default list): d_cl_desired (m/N).
const std::vector<std::string>& implementationOutputNames();

/// With a reference (one joint; actuator_demand.hpp): peak_actuator_torque (N or N m),
/// peak_spring_deflection (m or rad; 0 for a rigid actuator), peak_motor_speed (m/s or rad/s).
const std::vector<std::string>& referenceOutputNames();
/// With large-force settings (actuator = "sea-physical"): large_force_bandwidth (rad/s).
const std::vector<std::string>& largeForceOutputNames();
/// Every output available with these settings.
std::vector<std::string> analyzeOutputNames(const AnalyzeOutputSettings& settings);

/// The requested outputs at this problem; throws ParameterError for an invalid point (or an output
/// the problem cannot give, such as a peak torque of several joints).
std::vector<double> evaluateAnalyzeOutputs(const ProblemConfig& config, const std::vector<std::string>& outputs,
                                           const AnalyzeOutputSettings& settings = {});

}  // namespace vmc
