#include "simulation/scenarios/scenario.hpp"

#include <cmath>
#include <sstream>

#include "models/parameter_error.hpp"
#include "simulation/scenarios/scenario_factories.hpp"

namespace vmc {

namespace {
std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
std::string withUnit(const std::string& unit) { return unit.empty() ? "" : " " + unit; }
}  // namespace

Criterion atLeast(const std::string& name, double value, double min, const std::string& unit) {
  return {name, value, ">= " + number(min) + withUnit(unit), value >= min};
}
Criterion atMost(const std::string& name, double value, double max, const std::string& unit) {
  return {name, value, "<= " + number(max) + withUnit(unit), value <= max};
}
Criterion within(const std::string& name, double value, double lo, double hi, const std::string& unit) {
  return {name, value, "in [" + number(lo) + ", " + number(hi) + "]" + withUnit(unit), value >= lo && value <= hi};
}

const std::vector<std::unique_ptr<Scenario>>& scenarioRegistry() {
  static const std::vector<std::unique_ptr<Scenario>> registry = [] {
    std::vector<std::unique_ptr<Scenario>> r;
    for (auto& s : footScenarios()) r.push_back(std::move(s));
    for (auto& s : springTurkeyScenarios()) r.push_back(std::move(s));
    for (auto& s : quadrupedScenarios()) r.push_back(std::move(s));
    return r;
  }();
  return registry;
}

const Scenario& findScenario(const std::string& name) {
  std::string known;
  for (const auto& s : scenarioRegistry()) {
    if (s->name() == name) return *s;
    known += (known.empty() ? "" : ", ") + s->name();
  }
  throw ParameterError("scenario '" + name + "'", "is not known (known: " + known + ")");
}

ScenarioParameters withOverrides(const ScenarioParameters& defaults, const std::map<std::string, double>& overrides) {
  ScenarioParameters p = defaults;
  for (const auto& [name, value] : overrides) {
    auto it = p.find(name);
    if (it == p.end()) {
      std::string known;
      for (const auto& [n, _] : defaults) known += (known.empty() ? "" : ", ") + n;
      throw ParameterError(name, value, "is not a parameter of this scenario (known: " + known + ")");
    }
    if (!std::isfinite(value)) throw ParameterError(name, value, "must be a finite number (" + it->second.unit + ")");
    if (value < it->second.min || value > it->second.max) {
      std::ostringstream range;
      range << "must be in [" << it->second.min << ", " << it->second.max << "] " << it->second.unit;
      throw ParameterError(name, value, range.str());
    }
    it->second.value = value;
  }
  return p;
}

}  // namespace vmc
