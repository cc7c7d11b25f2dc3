#include "cli/validate_command.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/set_option.hpp"
#include "io/checked_write.hpp"
#include "config/toml_reader.hpp"
#include "io/csv.hpp"
#include "models/parameter_error.hpp"
#include "plots/validation_plots.hpp"
#include "reports/run_metadata.hpp"
#include "analysis/loci/parameter_locus.hpp"
#include "analysis/realisability/parameter_limits.hpp"
#include "simulation/validation/knee_bends_certificate.hpp"

namespace vmc::cli {

namespace {

struct CaseResult {
  std::string name, description;
  double ground_stiffness_n_per_m = 0.0;
  std::vector<GrowthMeasurement> runs;  ///< sweep and bisection, sorted by the parameter
  double simulated_limit = NAN;
  std::string note;
};

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

struct Sweep {
  std::map<std::string, double> overrides;
  std::string param;
  std::vector<double> points;
  int bisections = 6;
  double max_factor = 8.0;  ///< how far beyond the sweep's end to look for the limit
  GrowthOptions growth;
};

/// The sweep's runs, then bisection between the last stable and the first unstable point.
CaseResult runCase(const std::string& name, const std::string& description, const Sweep& s) {
  CaseResult c;
  c.name = name;
  c.description = description;
  c.ground_stiffness_n_per_m = s.overrides.at("ground_stiffness");
  const auto measure = [&](double v) {
    const GrowthMeasurement g = measureGrowth(s.overrides, s.param, v, s.growth);
    std::cerr << "vmc validate: " << name << ": " << s.param << " = " << v << ": growth rate " << g.growth_rate_1_s << " 1/s"
              << (g.fell ? " (fell)" : "") << (g.complete ? "" : " (integrator: " + g.failure + ")") << "\n";
    c.runs.push_back(g);
    return g;
  };
  // Every sweep point runs (the plot shows the whole curve); the limit is bracketed by the first
  // unstable point and the stable one before it.
  int first_unstable = -1;
  for (size_t i = 0; i < s.points.size(); ++i)
    if (measure(s.points[i]).unstable() && first_unstable < 0) first_unstable = static_cast<int>(i);
  // Stable over the sweep (a softer ground raises the limit): go on in the sweep's direction, in
  // steps of at least 1.5, up to max_factor beyond its end.
  const bool upward = s.points.size() < 2 || s.points[1] > s.points[0];
  const double ratio = s.points.size() > 1 ? std::max(s.points[1] / s.points[0], s.points[0] / s.points[1]) : 1.0;
  const double step = upward ? std::max(ratio, 1.5) : 1.0 / std::max(ratio, 1.5);
  const auto within = [&](double v) { return upward ? v <= s.max_factor * s.points.back() : v >= s.points.back() / s.max_factor; };
  std::vector<double> points = s.points;
  while (first_unstable < 0 && within(points.back() * step)) {
    points.push_back(points.back() * step);
    if (measure(points.back()).unstable()) first_unstable = static_cast<int>(points.size()) - 1;
  }
  if (first_unstable < 0) {
    c.note = "stable over the whole sweep (to " + formatNumber(points.back()) + ")";
  } else if (first_unstable == 0) {
    c.note = "unstable already at the sweep's first point (" + formatNumber(s.points.front()) + ")";
  } else {
    double lo = points[first_unstable - 1], hi = points[first_unstable];
    for (int k = 0; k < s.bisections; ++k) {
      const double mid = std::sqrt(lo * hi);
      (measure(mid).unstable() ? hi : lo) = mid;
    }
    c.simulated_limit = std::sqrt(lo * hi);
  }
  std::sort(c.runs.begin(), c.runs.end(), [](const GrowthMeasurement& a, const GrowthMeasurement& b) { return a.parameter < b.parameter; });
  return c;
}

nlohmann::json caseJson(const CaseResult& c, double predicted, const ProblemFamily& family) {
  nlohmann::json runs = nlohmann::json::array();
  for (const GrowthMeasurement& g : c.runs)
    runs.push_back({{"value", g.parameter}, {"growth_rate_1_s", number(g.growth_rate_1_s)},
                    {"linear_growth_rate_1_s", largestPoleRealPart(family(g.parameter))}, {"peak_deviation_m", g.peak_deviation_m},
                    {"fell", g.fell}, {"complete", g.complete}, {"saturated_at_s", number(g.saturated_at_s >= 0 ? g.saturated_at_s : NAN)}, {"windows_fitted", g.windows_fitted}});
  nlohmann::json j = {{"ground", c.description},
                      {"ground_stiffness_n_per_m", c.ground_stiffness_n_per_m},
                      {"simulated_limit", number(c.simulated_limit)},
                      {"ratio", number(c.simulated_limit / predicted)},
                      {"runs", runs}};
  if (!c.note.empty()) j["note"] = c.note;
  return j;
}

}  // namespace

ValidateCommand::ValidateCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "validate",
      "The linear certificate against the nonlinear robot (issue 12 part 3). knee-bends: Spring Turkey standing in "
      "double support on its SEAs; the chapter-7 problem along the vertical virtual component (MuJoCo linearisation, "
      "feet pinned) predicts where CL' crosses into the right half plane, the small-gain bound and the passivity "
      "limit; the full simulation, kicked, is swept across them and bisected for where its height oscillation "
      "starts to grow: first on a rigid ground (the actuator's effect isolated), then on the scenario's compliant "
      "ground. Exit status 0 when the isolated case agrees within 15 % (0.85 <= ratio <= 1.15), 1 otherwise.");
  app_->add_option("case", case_, "what to validate: knee-bends")->required()->check(CLI::IsMember({"knee-bends"}));
  app_->add_option("--param", param_, "the parameter swept: k_z (N/m) or b_z (N s/m)")
      ->capture_default_str()
      ->check(CLI::IsMember({"k_z", "b_z"}));
  app_->add_option("--set", sets_, "knee-bends parameter NAME=VALUE (repeatable; see vmc sim --list), e.g. b_z=100");
  app_->add_option("--t-end", t_end_, "simulated time of each run, s")->capture_default_str()->check(CLI::Range(0.3, 30.0));
  app_->add_option("--points", points_, "sweep points across the predicted crossing")->capture_default_str()->check(CLI::Range(2, 200));
  app_->add_option("--bisections", bisections_, "bisection runs between the last stable and the first unstable point")
      ->capture_default_str()
      ->check(CLI::Range(0, 30));
  app_->add_option("--span", span_, "the sweep covers the predicted crossing times [1 - span, 1 + span]")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 0.95));
  app_->add_option("--rigid-ground-stiffness", pinned_stiffness_, "contact stiffness standing in for pinned feet, N/m")
      ->capture_default_str()
      ->check(CLI::Range(1e5, 1e9));
  app_->add_option("--kick", kick_, "initial vertical body velocity that starts the oscillation, m/s")
      ->capture_default_str()
      ->check(CLI::Range(1e-5, 0.5));
  app_->add_option("--control", control_, "sampled (1 kHz zero-order hold, the robot's) or continuous")
      ->capture_default_str()
      ->check(CLI::IsMember({"sampled", "continuous"}));
  app_->add_flag("--isolated-only", skip_compliant_, "skip the compliant-ground case");
  app_->add_flag("--json", json_, "print one JSON object");
  app_->add_option("--out", out_dir_, "write validation.json, growth.csv and the plot (PNG, SVG) to this folder");
}

int ValidateCommand::run() {
  std::map<std::string, double> overrides;
  for (const std::string& s : sets_) overrides.insert(parseSet(s));
  if (overrides.count(param_)) throw ParameterError("--set " + param_, "is the swept parameter (--param); leave it out");
  if (overrides.count("amplitude")) throw ParameterError("--set amplitude", "is held at 0: the robot stands still");
  std::optional<OutputDirectory> out = openOutput(out_dir_);

  std::map<std::string, double> rigid = overrides;
  const double compliant_stiffness = overrides.count("ground_stiffness") ? overrides.at("ground_stiffness") : 2.0e4;
  rigid["ground_stiffness"] = pinned_stiffness_;
  overrides["ground_stiffness"] = compliant_stiffness;
  const KneeBendsLinearModel linear = kneeBendsLinearModel(rigid);
  const bool stiffness = param_ == "k_z";
  const ProblemFamily family = [&](double v) {
    return stiffness ? linear.problem(v, linear.b_z_n_s_per_m) : linear.problem(linear.k_z_n_per_m, v);
  };
  const double scan_from = stiffness ? 10.0 : 0.1, scan_to = stiffness ? 1e6 : 1e5;  // N/m or N s/m
  // An upper limit (too stiff) unless CL' is unstable at the scan's low end: then a lower one (too
  // little damping, say), unstable below it.
  const bool lower = largestPoleRealPart(family(scan_from)) >= 0.0;
  const ParameterLimits predicted =
      parameterLimits(family, scan_from, scan_to, 120, lower ? LimitSense::kLower : LimitSense::kUpper);
  if (!std::isfinite(predicted.rhp_crossing))
    throw ParameterError("--param " + param_, "the linear model stays stable for " + param_ + " in [" + formatNumber(scan_from) + ", " +
                                              formatNumber(scan_to) + "]: no stability limit to validate");
  if (predicted.rhp_crossing >= scan_to)
    throw ParameterError("--param " + param_, "the linear model is unstable for every " + param_ + " in [" + formatNumber(scan_from) +
                                              ", " + formatNumber(scan_to) + "]: nothing to validate");
  Sweep sweep;
  sweep.param = param_;
  sweep.bisections = bisections_;
  sweep.growth.t_end_s = t_end_;
  sweep.growth.kick_m_s = kick_;
  sweep.growth.control = control_ == "continuous" ? ControlMode::kContinuous : ControlMode::kSampled;
  // A window holds about two periods of the crossing mode.
  sweep.growth.window_s = std::clamp(2.0 * 2.0 * M_PI / std::max(predicted.crossing_w_rad_s, 1.0), 0.02, 0.25);
  const double lo = predicted.rhp_crossing * (1.0 - span_), hi = predicted.rhp_crossing * (1.0 + span_);
  for (int i = 0; i < points_; ++i) sweep.points.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / (points_ - 1)));
  if (lower) std::reverse(sweep.points.begin(), sweep.points.end());  // swept towards the instability

  std::vector<CaseResult> cases;
  sweep.overrides = rigid;
  cases.push_back(runCase("rigid", "feet on a rigid ground (ground_stiffness " + formatNumber(pinned_stiffness_) + " N/m)", sweep));
  if (!skip_compliant_) {
    sweep.overrides = overrides;
    cases.push_back(runCase("compliant", "the scenario's compliant ground (ground_stiffness " + formatNumber(compliant_stiffness) + " N/m)", sweep));
  }
  const double ratio = cases[0].simulated_limit / predicted.rhp_crossing;
  // The whole simulation model linearised (continuous control), per case: where its max Re(pole)
  // crosses zero, bisected on the same scale as the sweep.
  std::vector<double> full_crossings;
  for (const auto& c : {rigid, overrides}) {
    if (full_crossings.size() == cases.size()) break;
    const SettledState settled = settledState(c, param_, predicted.rhp_crossing * (lower ? 1.0 + span_ : 1.0 - span_), 1.5);
    const auto growth = [&](double v) { return fullModelGrowthRate(c, param_, v, settled); };
    double a = sweep.points.front(), b = sweep.points.front();
    double crossing = NAN;
    for (int k = 0; k < 40 && std::isnan(crossing) && growth(a) < 0.0; ++k) {
      b = lower ? a / 1.25 : a * 1.25;
      if (growth(b) >= 0.0) crossing = bisectSignChange(growth, a, b);
      a = b;
    }
    full_crossings.push_back(crossing);
  }

  const std::string unit = stiffness ? "N/m" : "N s/m";
  nlohmann::json j;
  j["scenario"] = "knee-bends";
  j["param"] = param_;
  j["unit"] = unit;
  j["predicted"] = {{"rhp_crossing", number(predicted.rhp_crossing)},
                    {"small_gain_limit", number(predicted.small_gain_limit)},
                    {"passivity_limit", number(predicted.passivity_limit)},
                    {"crossing_w_rad_s", number(predicted.crossing_w_rad_s)}};
  j["limit"] = lower ? "lower: unstable below it" : "upper: unstable above it";
  j["simulated_limit"] = number(cases[0].simulated_limit);
  j["ratio"] = number(ratio);
  j["agrees"] = ratio >= 0.85 && ratio <= 1.15;
  j["control"] = control_;
  j["t_end_s"] = t_end_;
  j["linear_model"] = {{"coordinate", linear.linearization.coordinates[0]},
                       {"mass_kg", linear.linearization.mass(0, 0)},
                       {"damping_n_s_per_m", linear.linearization.damping(0, 0)},
                       {"stiffness_n_per_m", linear.linearization.stiffness(0, 0)},
                       {"reflection_rad2_per_m2", linear.reflection_rad2_per_m2},
                       {"joint_sea_stiffness_n_m_per_rad", linear.joint_sea_stiffness_n_m_per_rad},
                       {"task_sea_stiffness_n_per_m", linear.reflection_rad2_per_m2 * linear.joint_sea_stiffness_n_m_per_rad},
                       {"k_z_n_per_m", linear.k_z_n_per_m},
                       {"b_z_n_s_per_m", linear.b_z_n_s_per_m}};
  j["isolated"] = caseJson(cases[0], predicted.rhp_crossing, family);
  j["isolated"]["whole_model_crossing"] = number(full_crossings[0]);
  if (cases.size() > 1) {
    j["compliant_ground"] = caseJson(cases[1], predicted.rhp_crossing, family);
    j["compliant_ground"]["whole_model_crossing"] = number(full_crossings[1]);
  }

  std::ostringstream text;
  if (json_) {
    text << j.dump() << "\n";
  } else {
    text << "Linear certificate against the nonlinear robot: knee-bends, " << param_ << " (" << unit << ")\n"
         << "  linear model along z, feet pinned: Lambda = " << linear.linearization.mass(0, 0) << " kg, K = "
         << linear.linearization.stiffness(0, 0) << " N/m, SEA reflected S k_s = "
         << linear.reflection_rad2_per_m2 * linear.joint_sea_stiffness_n_m_per_rad << " N/m\n"
         << "  predicted: RHP crossing of CL' " << predicted.rhp_crossing << " (at " << predicted.crossing_w_rad_s
         << " rad/s), small-gain limit " << predicted.small_gain_limit << ", passivity limit " << predicted.passivity_limit << "\n";
    for (size_t k = 0; k < cases.size(); ++k) {
      const CaseResult& c = cases[k];
      text << "  simulated, " << c.description << ": " << (std::isfinite(c.simulated_limit) ? formatNumber(c.simulated_limit) : c.note)
           << "  ratio " << c.simulated_limit / predicted.rhp_crossing << "\n"
           << "    the whole simulation model linearised (continuous control) crosses at " << formatNumber(full_crossings[k]) << "\n";
    }
    text << "  " << (j["agrees"].get<bool>() ? "AGREES" : "DIFFERS") << " (isolated ratio " << ratio << ", accepted 0.85 to 1.15)\n";
  }
  writeStdout(text.str());
  if (out) {
    nlohmann::json recorded = j;
    recorded["run"] = runJson(command_line_);
    out->writeFile("validation.json", recorded.dump(1) + "\n");
    std::vector<CertificateCurve> curves;
    std::vector<Row> rows;
    for (size_t k = 0; k < cases.size(); ++k) {
      CertificateCurve curve{"simulated, " + cases[k].name + " ground (" + formatNumber(cases[k].ground_stiffness_n_per_m) + " N/m)", {}};
      for (const GrowthMeasurement& g : cases[k].runs) {
        rows.push_back({static_cast<double>(k), g.parameter, g.growth_rate_1_s, g.peak_deviation_m, g.fell ? 1.0 : 0.0});
        curve.points.push_back({g.parameter, g.growth_rate_1_s});
      }
      curves.push_back(curve);
    }
    // The linear model's own growth rate, max Re of the poles of CL', over the same values.
    CertificateCurve linear_curve{"linear model: max Re(pole of CL')", {}, "lines lw 2 dt 3 lc rgb '#404040'"};
    std::vector<double> values;
    for (const CaseResult& c : cases)
      for (const GrowthMeasurement& g : c.runs) values.push_back(g.parameter);
    std::sort(values.begin(), values.end());
    for (double v : values) linear_curve.points.push_back({v, largestPoleRealPart(family(v))});
    curves.push_back(linear_curve);
    writeCsv(*out, "growth.csv", {"case", param_, "growth_rate_1_s", "peak_deviation_m", "fell"}, rows);
    writeCertificatePlot(*out, param_, unit, curves,
                         {{"RHP crossing of CL'", predicted.rhp_crossing},
                          {"small-gain limit", predicted.small_gain_limit},
                          {"passivity limit", predicted.passivity_limit}});
    out->commit();
    std::cerr << "vmc validate: wrote results and the plot to " << out->target().string() << "\n";
  }
  return j["agrees"].get<bool>() ? 0 : 1;
}

}  // namespace vmc::cli
