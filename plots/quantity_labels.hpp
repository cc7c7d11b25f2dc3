#pragma once
// How figures and reports name the quantities of `vmc analyze`, sweeps and tuning: the thesis's
// symbols (ω_v, ζ_n, σ_max) and SI units, so that no axis reads "wv" or "smax".

#include <optional>
#include <string>

namespace vmc {

struct QuantityLabel {
  std::string symbol;  ///< "ω_v", "small-gain margin"
  std::string unit;    ///< "rad/s"; empty for a dimensionless ratio or a flag
  std::string meaning; ///< one line, for report tables
};

/// A `vmc analyze` parameter key (wv, ks, ...) or a sweep / tuning output (small_gain_margin, ...).
/// Unknown names (a scenario's parameters and metrics) come back as themselves with no unit.
QuantityLabel quantityLabel(const std::string& name);

/// "ω_v (rad/s)", or just the symbol when the quantity has no unit.
std::string axisLabel(const QuantityLabel& q);
std::string axisLabel(const std::string& name);

/// The level where an output changes from pass to fail, with the passing side: small-gain margin 1
/// (pass above), passivity 0 (above), largest real pole 0 (below), flags 0.5, steps 7.5 (section 9.3).
/// Empty for outputs without one (spreads, speeds, wall time).
struct PassLevel {
  double level = 0.0;
  bool pass_above = true;
};
std::optional<PassLevel> passLevel(const std::string& output);

/// Outputs that are 0/1 flags (drawn with a two-colour scale).
bool isFlagOutput(const std::string& output);

}  // namespace vmc
