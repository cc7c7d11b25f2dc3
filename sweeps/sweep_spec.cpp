#include "sweeps/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <numeric>
#include <random>
#include <set>

#include <toml++/toml.h>

#include "lti/frequency_response.hpp"
#include "config/toml_reader.hpp"
#include "models/parameter_error.hpp"
#include "sweeps/analyze_job.hpp"
#include "sweeps/latin_hypercube.hpp"

namespace vmc {

namespace {

/// A value a grid may take: any finite number (the job's own ranges judge each point; a point
/// outside them is a row with its message in the error column).
const NumberRange kGridValue{-1e300, 1e300, false, false, false, ""};

SweepParameter readParameter(const toml::table& table, size_t index, const EvaluationJob& job) {
  const TomlTableReader t(table, "[[parameter]] " + std::to_string(index + 1) + ": ");
  SweepParameter p;
  p.name = t.string("name");
  if (!job.hasParameter(p.name))
    throw ParameterError(t.field("name"), "'" + p.name + "' is not a parameter of " + job.description() +
                                              " (e.g. wv, wn, ks for vmc analyze)");
  const std::string grid = t.optionalString("grid", {"linear", "log", "list", "lhs"}).value_or("linear");
  if (grid == "list") {
    t.allowOnly({"name", "grid", "values"});
    p.kind = GridKind::List;
    const toml::array* values = t.optionalArray("values");
    if (!values || values->empty()) throw ParameterError(t.field("values"), "a list grid needs a non-empty array of numbers");
    if (values->size() > kMaxSweepPoints)
      throw ParameterError(t.field("values"), "has " + std::to_string(values->size()) + " values, more than " +
                                                  std::to_string(kMaxSweepPoints));
    for (size_t i = 0; i < values->size(); ++i) {
      const double x = tomlNodeNumber((*values)[i], t.field("values") + " [" + std::to_string(i + 1) + "]", kGridValue);
      if (std::find(p.values.begin(), p.values.end(), x) != p.values.end())
        throw ParameterError(t.field("values"), "lists " + formatNumber(x) + " twice");
      p.values.push_back(x);
    }
    return p;
  }
  p.kind = grid == "log" ? GridKind::Log : grid == "lhs" ? GridKind::LatinHypercube : GridKind::Linear;
  if (p.kind == GridKind::LatinHypercube) t.allowOnly({"name", "grid", "from", "to"});
  else t.allowOnly({"name", "grid", "from", "to", "count"});
  p.from = t.number("from", kGridValue);
  p.to = t.number("to", kGridValue);
  if (!(p.to > p.from)) throw ParameterError(t.field("to"), formatNumber(p.to), "must be > from = " + formatNumber(p.from));
  if (p.kind == GridKind::Log && !(p.from > 0.0))
    throw ParameterError(t.field("from"), formatNumber(p.from), "a log grid needs from > 0");
  if (p.kind != GridKind::LatinHypercube) p.count = static_cast<int>(t.integer("count", 2, kMaxSweepPoints));
  return p;
}

std::vector<double> gridValues(const SweepParameter& p) {
  if (p.kind == GridKind::List) return p.values;
  if (p.kind == GridKind::Log) return logspace(p.from, p.to, p.count);
  std::vector<double> v(p.count);
  for (int i = 0; i < p.count; ++i) v[i] = p.from + (p.to - p.from) * i / (p.count - 1);
  return v;
}

std::vector<std::string> readOutputs(const toml::array& list, const EvaluationJob& job) {
  std::vector<std::string> outputs;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string name = tomlNodeString(list[i], "outputs [" + std::to_string(i + 1) + "]");
    if (!job.hasOutput(name)) throw ParameterError("outputs", "unknown output '" + name + "' of " + job.description());
    if (std::find(outputs.begin(), outputs.end(), name) != outputs.end())
      throw ParameterError("outputs", "lists '" + name + "' twice");
    outputs.push_back(name);
  }
  if (outputs.empty()) throw ParameterError("outputs", "is empty (leave it out to keep every output)");
  return outputs;
}

/// 160000000000, not 1.6e+11: a count reads as an integer while it is one.
std::string pointCountText(double n) {
  if (n < 1e18) return std::to_string(static_cast<long long>(n));
  return formatNumber(n);
}

}  // namespace

double SweepSpec::pointCount() const {
  if (!parameters.empty() && parameters.front().kind == GridKind::LatinHypercube) return samples;
  double n = 1.0;  // a double: a product of counts that overflows an integer still compares right
  for (const SweepParameter& p : parameters) n *= static_cast<double>(p.valueCount());
  return n;
}

SweepSpec SweepSpec::load(const std::string& path, bool allow_large) {
  const toml::table root = parseTomlFile(path, "sweep spec");
  const TomlTableReader t(root, "");
  t.allowOnly({"job", "sim", "base", "outputs", "samples", "seed", "parameter"});
  SweepSpec spec;
  spec.job = loadEvaluationJob(root, path);
  if (const toml::array* outputs = t.optionalArray("outputs")) spec.outputs = readOutputs(*outputs, *spec.job);
  const int64_t max_points = allow_large ? kMaxSweepPointsAllowLarge : kMaxSweepPoints;
  spec.samples = static_cast<int>(t.optionalInteger("samples", 1, max_points).value_or(0));
  spec.seed = static_cast<unsigned>(t.optionalInteger("seed", 0, 4294967295).value_or(1));
  const std::vector<const toml::table*> params = t.tableArray("parameter");
  if (params.empty()) throw ParameterError("parameter", "a sweep needs at least one [[parameter]] table");
  for (size_t i = 0; i < params.size(); ++i) {
    SweepParameter p = readParameter(*params[i], i, *spec.job);
    for (size_t k = 0; k < spec.parameters.size(); ++k)
      if (spec.parameters[k].name == p.name)
        throw ParameterError("[[parameter]] " + std::to_string(i + 1) + ": name",
                             "'" + p.name + "' is already swept by [[parameter]] " + std::to_string(k + 1));
    spec.parameters.push_back(std::move(p));
  }
  if (spec.outputs.empty()) spec.outputs = spec.job->outputNames();
  const auto lhs = std::count_if(spec.parameters.begin(), spec.parameters.end(),
                                 [](const SweepParameter& p) { return p.kind == GridKind::LatinHypercube; });
  if (lhs != 0 && lhs != static_cast<long>(spec.parameters.size()))
    throw ParameterError("parameter", "Latin-hypercube parameters cannot be mixed with grids and lists");
  if (lhs != 0 && spec.samples < 1) throw ParameterError("samples", "Latin-hypercube parameters need samples (an integer >= 1)");
  if (lhs == 0 && t.has("samples")) throw ParameterError("samples", "is only for Latin-hypercube (grid = \"lhs\") parameters");
  if (spec.pointCount() > static_cast<double>(max_points))
    throw ParameterError("parameter", "the sweep has " + pointCountText(spec.pointCount()) + " points, more than the limit of " +
                                          std::to_string(max_points) +
                                          (allow_large ? "" : " (vmc sweep --allow-large raises it to " +
                                                                  std::to_string(kMaxSweepPointsAllowLarge) + ")"));
  return spec;
}

std::vector<std::vector<double>> SweepSpec::points() const {
  std::vector<std::vector<double>> pts;
  if (!parameters.empty() && parameters.front().kind == GridKind::LatinHypercube) {
    std::vector<double> lo, hi;
    for (const SweepParameter& p : parameters) lo.push_back(p.from), hi.push_back(p.to);
    pts = latinHypercube(samples, lo, hi, seed);
    return pts;
  }
  pts.push_back({});
  for (const SweepParameter& p : parameters) {
    std::vector<std::vector<double>> next;
    for (const auto& prefix : pts)
      for (double v : gridValues(p)) {
        std::vector<double> point = prefix;
        point.push_back(v);
        next.push_back(std::move(point));
      }
    pts = std::move(next);
  }
  return pts;
}

std::vector<std::string> SweepSpec::parameterNames() const {
  std::vector<std::string> names;
  for (const SweepParameter& p : parameters) names.push_back(p.name);
  return names;
}

std::vector<double> SweepSpec::evaluate(const std::vector<double>& point) const {
  return job->evaluate(parameterNames(), point, outputs);
}

}  // namespace vmc
