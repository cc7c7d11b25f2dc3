#pragma once
// The quantities of `vmc analyze` a sweep can keep, evaluated at one point.

#include <string>
#include <vector>

#include "config/problem_config.hpp"

namespace vmc {

/// small_gain_margin, small_gain_pass (1/0), passivity_pass, passivity_min_eig,
/// passivity_fail_lo (lowest frequency where passivity fails, rad/s; empty if passive),
/// d_vm, d_cl, cl_max_re (largest real part of the poles of CL', rad/s: < 0 stable), stable,
/// passivity_margin (continuous, >= 0 iff CL' is passive: the frequency margin combined with the least
/// damping ratio of CL', so it stays continuous through the loss of stability; any number of joints),
/// passivity_index (continuous, >= 0 iff passive in frequency; any number of joints; passivity.hpp).
const std::vector<std::string>& analyzeOutputNames();

/// The requested outputs at this problem; throws ParameterError for an invalid point.
std::vector<double> evaluateAnalyzeOutputs(const ProblemConfig& config, const std::vector<std::string>& outputs);

}  // namespace vmc
