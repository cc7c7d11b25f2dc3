#include "sweeps/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <numeric>
#include <random>
#include <set>

#include <toml++/toml.h>

#include "analysis/lti/frequency_response.hpp"
#include "models/linear/toml_file.hpp"
#include "models/parameter_error.hpp"
#include "sweeps/analyze_job.hpp"

namespace vmc {

namespace {

SweepParameter readParameter(const toml::table& t, size_t index, const EvaluationJob& job) {
  const std::string where = "parameter[" + std::to_string(index + 1) + "]";
  SweepParameter p;
  const std::optional<std::string> name = t["name"].value<std::string>();
  if (!name || !job.hasParameter(*name))
    throw ParameterError(where + ".name", "must name a parameter of " + job.description() + " (e.g. wv, wn, ks for vmc analyze), got '" +
                                              name.value_or("") + "'");
  p.name = *name;
  const std::string grid = t["grid"].value<std::string>().value_or("linear");
  if (grid == "list") {
    p.kind = GridKind::List;
    const toml::array* values = t["values"].as_array();
    if (!values || values->empty()) throw ParameterError(where + ".values", "a list grid needs a non-empty array");
    for (const auto& v : *values) {
      const std::optional<double> x = v.value<double>();
      if (!x) throw ParameterError(where + ".values", "every value must be a number");
      p.values.push_back(*x);
    }
    return p;
  }
  if (grid == "linear") p.kind = GridKind::Linear;
  else if (grid == "log") p.kind = GridKind::Log;
  else if (grid == "lhs") p.kind = GridKind::LatinHypercube;
  else throw ParameterError(where + ".grid", "unknown grid '" + grid + "' (linear, log, list, lhs)");
  p.from = tomlNumber(t, "from", where);
  p.to = tomlNumber(t, "to", where);
  if (!(p.to > p.from)) throw ParameterError(where + ".to", p.to, "must be > from = " + std::to_string(p.from));
  if (p.kind == GridKind::Log && !(p.from > 0.0)) throw ParameterError(where + ".from", p.from, "a log grid needs from > 0");
  if (p.kind != GridKind::LatinHypercube) {
    const std::optional<int64_t> count = t["count"].value<int64_t>();
    if (!count || *count < 2) throw ParameterError(where + ".count", "needs an integer count >= 2");
    p.count = static_cast<int>(*count);
  }
  for (const auto& [key, node] : t) {
    static const std::set<std::string> known = {"name", "grid", "from", "to", "count", "values"};
    if (!known.count(std::string(key.str()))) throw ParameterError(where + "." + std::string(key.str()), "unknown key");
  }
  return p;
}

std::vector<double> gridValues(const SweepParameter& p) {
  if (p.kind == GridKind::List) return p.values;
  if (p.kind == GridKind::Log) return logspace(p.from, p.to, p.count);
  std::vector<double> v(p.count);
  for (int i = 0; i < p.count; ++i) v[i] = p.from + (p.to - p.from) * i / (p.count - 1);
  return v;
}

}  // namespace

SweepSpec SweepSpec::load(const std::string& path) {
  const toml::table root = parseTomlFile(path, "sweep spec");
  SweepSpec spec;
  spec.job = loadEvaluationJob(root, path);
  for (const auto& [raw_key, node] : root) {
    const std::string key(raw_key.str());
    if (key == "outputs") {
      const toml::array* list = node.as_array();
      if (!list) throw ParameterError("outputs", "must be an array of output names");
      for (const auto& item : *list) {
        const std::optional<std::string> name = item.value<std::string>();
        if (!name || !spec.job->hasOutput(*name))
          throw ParameterError("outputs", "unknown output '" + name.value_or("?") + "' of " + spec.job->description());
        spec.outputs.push_back(*name);
      }
    } else if (key == "samples") {
      spec.samples = static_cast<int>(node.value<int64_t>().value_or(-1));
      if (spec.samples < 1) throw ParameterError("samples", "must be an integer >= 1");
    } else if (key == "seed") {
      spec.seed = static_cast<unsigned>(node.value<int64_t>().value_or(1));
    } else if (key != "parameter" && !isEvaluationJobKey(key)) {
      throw ParameterError(key, "unknown key in sweep spec " + path);
    }
  }
  const toml::array* params = root["parameter"].as_array();
  if (!params || params->empty()) throw ParameterError("parameter", "a sweep needs at least one [[parameter]]");
  for (size_t i = 0; i < params->size(); ++i) {
    const toml::table* t = (*params)[i].as_table();
    if (!t) throw ParameterError("parameter", "every [[parameter]] must be a table");
    spec.parameters.push_back(readParameter(*t, i, *spec.job));
  }
  if (spec.outputs.empty()) spec.outputs = spec.job->outputNames();
  const auto lhs = std::count_if(spec.parameters.begin(), spec.parameters.end(),
                                 [](const SweepParameter& p) { return p.kind == GridKind::LatinHypercube; });
  if (lhs != 0 && lhs != static_cast<long>(spec.parameters.size()))
    throw ParameterError("parameter", "Latin-hypercube parameters cannot be mixed with grids and lists");
  if (lhs != 0 && spec.samples < 1) throw ParameterError("samples", "Latin-hypercube parameters need samples >= 1");
  return spec;
}

std::vector<std::vector<double>> SweepSpec::points() const {
  std::vector<std::vector<double>> pts;
  if (!parameters.empty() && parameters.front().kind == GridKind::LatinHypercube) {
    // One sample in each of `samples` equal strata per dimension, strata permuted independently.
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    pts.assign(samples, std::vector<double>(parameters.size()));
    for (size_t d = 0; d < parameters.size(); ++d) {
      std::vector<int> strata(samples);
      std::iota(strata.begin(), strata.end(), 0);
      std::shuffle(strata.begin(), strata.end(), rng);
      for (int k = 0; k < samples; ++k) {
        const double fraction = (strata[k] + u(rng)) / samples;
        pts[k][d] = parameters[d].from + fraction * (parameters[d].to - parameters[d].from);
      }
    }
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
