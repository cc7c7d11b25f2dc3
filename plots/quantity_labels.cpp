#include "plots/quantity_labels.hpp"

#include <map>
#include <set>

namespace vmc {

namespace {

const std::map<std::string, QuantityLabel>& labels() {
  static const std::map<std::string, QuantityLabel> table = {
      // vmc analyze parameters (models/linear/problem_config.cpp), thesis chapter 8 symbols.
      {"ks", {"k_s", "N/m", "SEA spring stiffness"}},
      {"wn", {"ω_n", "rad/s", "SEA force bandwidth"}},
      {"zn", {"ζ_n", "", "SEA damping ratio"}},
      {"mm", {"M_m", "kg", "SEA motor mass"}},
      {"bs", {"B_s", "N s/m", "SEA spring damping"}},
      {"kp", {"K_p", "", "SEA force compensator gain"}},
      {"kd", {"K_d", "s", "SEA force compensator derivative gain"}},
      {"bw", {"ω_bw", "rad/s", "band-limited actuator bandwidth"}},
      {"mr", {"M_r", "kg", "robot point mass"}},
      {"zv", {"ζ_v", "", "desired damping ratio"}},
      {"wv", {"ω_v", "rad/s", "desired natural frequency"}},
      {"wb", {"ω_b", "rad/s", "break frequency of the spreads"}},
      {"wenv", {"ω_env", "rad/s", "environment roll-off (passivity checked below it)"}},
      // Sweep and tuning outputs of the analyze job (sweeps/analyze_job.hpp).
      {"small_gain_margin", {"small-gain margin min 1/(σ_max[T] σ_max[E])", "", "≥ 1: stable by the small-gain theorem (7.3)"}},
      {"small_gain_pass", {"small-gain test passed", "", "1: σ_max[T] < 1/σ_max[E] at every ω"}},
      {"passivity_pass", {"passive", "", "1: CL′ stable and its port admittance passive (7.7)"}},
      {"passivity_min_eig", {"λ_min(Y + Yᴴ)", "m/(N s)", "smallest eigenvalue of the Hermitian part of Y = s CL′"}},
      {"passivity_fail_lo", {"lowest frequency where passivity fails", "rad/s", "lower edge of the first fail band"}},
      {"passivity_margin", {"passivity margin", "", "≥ 0 exactly when CL′ is passive; continuous through the loss of stability"}},
      {"passivity_index", {"passivity index", "", "≥ 0 exactly when the port admittance is passive in frequency (any number of joints)"}},
      {"d_vm", {"spread δ_VM", "N/m", "largest |VM′ − VM| below ω_b"}},
      {"d_cl", {"spread δ_CL", "m/N", "largest |CL′ − CL| below ω_b"}},
      {"cl_max_re", {"largest Re(pole of CL′)", "rad/s", "< 0: CL′ stable"}},
      {"stable", {"CL′ stable", "", "1: every pole of CL′ in the left half plane"}},
      // Simulation sweep outputs (sweeps/evaluation_job.hpp) and common scenario metrics.
      {"pass", {"every criterion met", "", "1: the run completed and passed"}},
      {"fell", {"fell", "", "1: the run stopped on a fall"}},
      {"complete", {"run complete", "", "1: the integrator reached the end"}},
      {"steps", {"steps", "count", "support transitions (section 9.3)"}},
      {"mean_speed", {"mean speed", "m/s", "distance over time"}},
      {"steady_speed", {"steady speed", "m/s", "speed after the first steps"}},
      {"speed_error", {"speed error", "m/s", "steady speed − commanded speed"}},
      {"height_dev_max", {"largest height deviation", "m", "from the nominal height"}},
      {"pitch_max", {"largest |pitch|", "rad", "body pitch magnitude"}},
      {"saturated_fraction", {"fraction of time saturated", "", "any joint at its torque limit"}},
      {"knee_saturated_fraction", {"fraction of time a knee saturated", "", "a knee at its torque limit"}},
      {"distance", {"distance", "m", "walked"}},
      {"sim_s", {"simulated time", "s", ""}},
      {"wall_s", {"wall time", "s", ""}},
  };
  return table;
}

}  // namespace

QuantityLabel quantityLabel(const std::string& name) {
  const auto it = labels().find(name);
  return it == labels().end() ? QuantityLabel{name, "", ""} : it->second;
}

std::string axisLabel(const QuantityLabel& q) {
  if (q.unit.empty() || q.unit == "-") return q.symbol;
  return q.symbol + " (" + q.unit + ")";
}

std::string axisLabel(const std::string& name) { return axisLabel(quantityLabel(name)); }

std::optional<PassLevel> passLevel(const std::string& output) {
  if (output == "small_gain_margin") return PassLevel{1.0, true};
  if (output == "passivity_min_eig" || output == "passivity_margin" || output == "passivity_index") return PassLevel{0.0, true};
  if (output == "cl_max_re") return PassLevel{0.0, false};
  if (output == "steps") return PassLevel{7.5, true};  // section 9.3's success: at least 8 steps
  if (output == "fell") return PassLevel{0.5, false};
  if (isFlagOutput(output)) return PassLevel{0.5, true};
  return std::nullopt;
}

bool isFlagOutput(const std::string& output) {
  static const std::set<std::string> flags = {"small_gain_pass", "passivity_pass", "stable", "pass", "fell", "complete"};
  return flags.count(output) > 0;
}

}  // namespace vmc
