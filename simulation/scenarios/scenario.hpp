#pragma once
// A named experiment `vmc sim SCENARIO` runs: a robot, a controller, an initial state, and the
// criteria that say whether it did what the thesis (or our extension) claims.
//
// A Scenario is immutable; build() makes a fresh ScenarioSetup (owning its controller) for one
// run, so sweeps can run many in parallel. Numeric parameters (walking parameters, gains) are
// named, documented with units and overridable, which is what sweeps and tuning vary.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "simulation/controllers/controller.hpp"
#include "simulation/engine/robot_system.hpp"
#include "simulation/engine/simulator.hpp"
#include "simulation/figure_specs.hpp"

namespace vmc {

struct Criterion {
  std::string name;
  double value = 0.0;
  std::string limit;  ///< human-readable, e.g. ">= 8", "<= 0.04 m", "in [0.5, 0.7] m/s"
  bool pass = false;
};

/// Helpers that state a limit and judge it in one place.
Criterion atLeast(const std::string& name, double value, double min, const std::string& unit = "");
Criterion atMost(const std::string& name, double value, double max, const std::string& unit = "");
Criterion within(const std::string& name, double value, double lo, double hi, const std::string& unit = "");

/// How well one stretch of a run followed a constant command (e.g. a trot-omni segment).
struct SegmentSummary {
  std::string name;
  double t0_s = 0.0, t1_s = 0.0;  ///< the window judged (after the segment's settling time)
  Eigen::Vector3d command = Eigen::Vector3d::Zero();    ///< what was asked (scenario units, e.g. v_x, v_y, w_z)
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();       ///< measured mean over the window
  Eigen::Vector3d rms_error = Eigen::Vector3d::Zero();  ///< RMS of measured - command over the window
};

struct ScenarioEvaluation {
  std::vector<Criterion> criteria;
  std::vector<std::pair<std::string, double>> metrics;  ///< in report order
  std::vector<std::pair<std::string, bool>> flags;      ///< yes/no metrics ("fell"), reported as booleans
  std::vector<SegmentSummary> segments;                 ///< per-segment tracking, when the scenario has segments
};

struct ScenarioParameter {
  double value = 0.0;
  std::string unit, doc;
  double min = -1e300, max = 1e300;  ///< accepted values, checked (and named) by withOverrides
};
using ScenarioParameters = std::map<std::string, ScenarioParameter>;

struct ScenarioSetup {
  RobotSetup robot;
  std::unique_ptr<Controller> controller;
  Eigen::VectorXd qpos0, qvel0;
  SimulationOptions options;           ///< t_end, control mode, trace points, stop condition ...
  std::string default_actuator = "ideal";
  std::function<ScenarioEvaluation(const SimulationResult&)> evaluate;
  std::vector<TraceFigureSpec> figures;
  std::vector<StickFigureSpec> sticks;
};

/// The boundary `vmc sim SCENARIO --search` bisects for (scenario_search.hpp).
struct ScenarioSearch {
  std::string parameter;  ///< the scenario parameter varied
  double passing = 0.0;   ///< a value where the scenario is expected to pass
  double failing = 0.0;   ///< and one where it is expected to fail (either side of `passing`)
  double tolerance = 0.0; ///< stop when |failing - passing| <= tolerance (the parameter's unit)
  std::string result;     ///< the boundary's metric name, e.g. "max_impulse_survived"
  std::string actuator;   ///< the actuator every joint gets during the search ("": the run's own)
  std::string doc;        ///< one line: what the boundary means
};

class Scenario {
 public:
  virtual ~Scenario() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;  ///< one line for --help
  virtual ScenarioParameters parameters() const = 0;  ///< defaults
  /// Throws ParameterError naming the parameter for an invalid value.
  virtual ScenarioSetup build(const ScenarioParameters& params) const = 0;
  /// The boundary its --search bisects for, if it has one.
  virtual std::optional<ScenarioSearch> search() const { return std::nullopt; }
};

/// Every scenario `vmc sim` knows, in --help order.
const std::vector<std::unique_ptr<Scenario>>& scenarioRegistry();
/// Throws ParameterError("scenario", ...) listing the known names.
const Scenario& findScenario(const std::string& name);

/// Merges overrides into the defaults; an unknown name, or a value outside [min, max], throws
/// ParameterError naming the parameter as the user wrote it (--set NAME=VALUE, [base] NAME).
ScenarioParameters withOverrides(const ScenarioParameters& defaults, const std::map<std::string, double>& overrides);

}  // namespace vmc
