#pragma once
// A user's own linear model in a config file: a transfer function as coefficient arrays or a state
// space as matrices, read strictly and validated, with every message naming the key as written.
//
//   G = { num = [42.4, 900.0], den = [1.0, 42.4, 900.0] }      # descending powers of s, as MATLAB's tf
//   G = { A = [[0.0, 1.0], [-900.0, -42.4]], B = [[0.0], [1.0]], C = [[900.0, 42.4]], D = [[0.0]] }
//
// A robot is a mechanical system, R(s) = (M s^2 + D s + K)^-1 (models/linear): given as one
// transfer function (one joint) it must be num0 / (a2 s^2 + a1 s + a0); given as a state space of n
// joints it must have the states [q; q_dot]: A = [0 I; -M^-1 K  -M^-1 D], B = [0; M^-1], C = [I 0], D = 0.

#include <string>

#include <toml++/toml.h>

#include "lti/transfer_function.hpp"
#include "models/linear/linear_vmc_problem.hpp"

namespace vmc {

/// How improper a model may be: G must be proper (kMaxExcess 0); an output impedance Z may have one
/// more zero than poles (a damper to ground at high frequency, as the physical SEA with B_s > 0).
struct Properness {
  int max_excess_zeros = 0;  ///< deg(num) - deg(den) allowed
};

/// A SISO model from the table at node (num/den or A/B/C/D), named field ("[[actuator]] 2: G").
TransferFunction readSisoModel(const toml::node& node, const std::string& field, Properness properness);

/// The robot of a [robot] table (num/den for one joint, A/B/C/D for n joints), named prefix + key.
LinearRobot readRobotModel(const toml::table& table, const std::string& prefix);

}  // namespace vmc
