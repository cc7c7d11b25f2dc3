#include "sweeps/tuning.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include <nlopt.hpp>
#include <toml++/toml.h>

#include "config/toml_reader.hpp"
#include "models/parameter_error.hpp"
#include "sweeps/analyze_job.hpp"
#include "sweeps/parallel_executor.hpp"

namespace vmc {

namespace {

nlopt::algorithm algorithmOf(const std::string& name) {
  if (name == "cobyla") return nlopt::LN_COBYLA;
  if (name == "isres") return nlopt::GN_ISRES;
  if (name == "auglag") return nlopt::AUGLAG;
  throw ParameterError("algorithm", "unknown algorithm '" + name + "' (cobyla, isres, auglag)");
}

}  // namespace

namespace {

const NumberRange kFinite{-1e300, 1e300, false, false, false, ""};

TuneVariable readVariable(const toml::table& table, size_t index, const EvaluationJob& job) {
  const TomlTableReader t(table, "[[variable]] " + std::to_string(index + 1) + ": ");
  t.allowOnly({"name", "from", "to", "start"});
  TuneVariable v;
  v.name = t.string("name");
  if (!job.hasParameter(v.name))
    throw ParameterError(t.field("name"), "'" + v.name + "' is not a parameter of " + job.description());
  v.from = t.number("from", kFinite);
  v.to = t.number("to", kFinite);
  if (!(v.to > v.from)) throw ParameterError(t.field("to"), formatNumber(v.to), "must be > from = " + formatNumber(v.from));
  v.start = t.optionalNumber("start", {v.from, v.to, false, false, false, "(within [from, to])"}).value_or(0.5 * (v.from + v.to));
  return v;
}

TuneConstraint readConstraint(const toml::table& table, size_t index, const EvaluationJob& job) {
  const TomlTableReader t(table, "[[constraint]] " + std::to_string(index + 1) + ": ");
  t.allowOnly({"output", "min", "max"});
  TuneConstraint c;
  c.output = t.string("output");
  if (!job.hasOutput(c.output))
    throw ParameterError(t.field("output"), "unknown output '" + c.output + "' of " + job.description());
  if (t.has("min") == t.has("max")) throw ParameterError(t.field("min"), "give exactly one of min or max");
  c.is_minimum = t.has("min");
  c.bound = t.number(c.is_minimum ? "min" : "max", kFinite);  // a NaN or infinite bound constrains nothing
  return c;
}

}  // namespace

TuneSpec TuneSpec::load(const std::string& path) {
  const toml::table root = parseTomlFile(path, "tune spec");
  const TomlTableReader t(root, "");
  t.allowOnly({"job", "sim", "base", "algorithm", "maximize", "minimize", "starts", "seed", "max_evaluations", "xtol_rel",
               "variable", "constraint"});
  TuneSpec s;
  s.job = loadEvaluationJob(root, path);
  s.algorithm = t.optionalString("algorithm", {"cobyla", "isres", "auglag"}).value_or("cobyla");
  s.maximize_variable = t.optionalString("maximize").value_or("");
  s.minimize_output = t.optionalString("minimize").value_or("");
  s.starts = static_cast<int>(t.optionalInteger("starts", 1, kMaxTuneStarts).value_or(1));
  s.seed = static_cast<unsigned>(t.optionalInteger("seed", 0, 4294967295).value_or(1));
  s.max_evaluations = static_cast<int>(t.optionalInteger("max_evaluations", 1, kMaxTuneEvaluations).value_or(300));
  if (static_cast<int64_t>(s.starts) * s.max_evaluations > kMaxTuneEvaluations)
    throw ParameterError("starts", std::to_string(s.starts),
                         "starts x max_evaluations = " + std::to_string(static_cast<int64_t>(s.starts) * s.max_evaluations) +
                             " exceeds the limit of " + std::to_string(kMaxTuneEvaluations) + " evaluations");
  s.xtol_rel = t.optionalNumber("xtol_rel", {0.0, 1.0, true, false, false, ""}).value_or(1e-9);
  const std::vector<const toml::table*> variables = t.tableArray("variable");
  for (size_t i = 0; i < variables.size(); ++i) {
    TuneVariable v = readVariable(*variables[i], i, *s.job);
    for (size_t k = 0; k < s.variables.size(); ++k)
      if (s.variables[k].name == v.name)
        throw ParameterError("[[variable]] " + std::to_string(i + 1) + ": name",
                             "'" + v.name + "' is already [[variable]] " + std::to_string(k + 1));
    s.variables.push_back(v);
  }
  if (s.variables.empty()) throw ParameterError("variable", "a tune spec needs at least one [[variable]]");
  const std::vector<const toml::table*> constraints = t.tableArray("constraint");
  for (size_t i = 0; i < constraints.size(); ++i) {
    TuneConstraint c = readConstraint(*constraints[i], i, *s.job);
    for (size_t k = 0; k < s.constraints.size(); ++k)
      if (s.constraints[k].output == c.output && s.constraints[k].is_minimum == c.is_minimum)
        throw ParameterError("[[constraint]] " + std::to_string(i + 1) + ": output",
                             "'" + c.output + "' already has a " + (c.is_minimum ? "min" : "max") + " in [[constraint]] " +
                                 std::to_string(k + 1));
    s.constraints.push_back(c);
  }
  const bool maximizes = !s.maximize_variable.empty(), minimizes = !s.minimize_output.empty();
  if (maximizes == minimizes) throw ParameterError("maximize", "give exactly one of maximize (a variable) or minimize (an output)");
  if (maximizes && std::none_of(s.variables.begin(), s.variables.end(),
                                [&](const TuneVariable& v) { return v.name == s.maximize_variable; }))
    throw ParameterError("maximize", "'" + s.maximize_variable + "' is not one of the variables");
  if (minimizes && !s.job->hasOutput(s.minimize_output))
    throw ParameterError("minimize", "unknown output '" + s.minimize_output + "' of " + s.job->description());
  return s;
}

namespace {

class Evaluator {
 public:
  explicit Evaluator(const TuneSpec& spec) : spec_(spec) {
    for (const TuneConstraint& c : spec.constraints) outputs_.push_back(c.output);
    if (!spec.minimize_output.empty()) outputs_.push_back(spec.minimize_output);
  }

  TunePoint evaluate(const std::vector<double>& x) const {
    TunePoint p;
    p.params = x;
    std::vector<std::string> names;
    for (const TuneVariable& v : spec_.variables) names.push_back(v.name);
    std::vector<double> out;
    try {
      out = spec_.job->evaluate(names, x, outputs_);
    } catch (const std::exception&) {  // an invalid point counts as infeasible, far from the bounds
      out.assign(outputs_.size(), NAN);
    }
    p.constraint_values.assign(out.begin(), out.begin() + static_cast<long>(spec_.constraints.size()));
    p.feasible = std::all_of(out.begin(), out.end(), [](double v) { return !std::isnan(v); });
    for (size_t i = 0; i < spec_.constraints.size() && p.feasible; ++i) p.feasible = violation(i, out[i]) <= 0.0;
    if (!spec_.minimize_output.empty()) p.objective = out.back();
    else
      for (size_t i = 0; i < x.size(); ++i)
        if (spec_.variables[i].name == spec_.maximize_variable) p.objective = x[i];
    return p;
  }

  /// <= 0 when constraint i holds; continuous in the output.
  double violation(size_t i, double value) const {
    if (std::isnan(value)) return 1e6;
    if (std::isinf(value)) return value > 0 ? (spec_.constraints[i].is_minimum ? -1e6 : 1e6) : (spec_.constraints[i].is_minimum ? 1e6 : -1e6);
    const TuneConstraint& c = spec_.constraints[i];
    return c.is_minimum ? c.bound - value : value - c.bound;
  }

  /// NLopt minimises: the negated objective when maximising.
  double toMinimise(const TunePoint& p) const {
    if (std::isnan(p.objective)) return 1e30;
    return spec_.minimize_output.empty() ? -p.objective : p.objective;
  }

 private:
  const TuneSpec& spec_;
  std::vector<std::string> outputs_;
};

struct SharedLog {
  std::mutex lock;
  int evaluations = 0;
  bool have_best = false;
  TunePoint best;
  std::vector<std::pair<int, double>> history;
};

struct RunContext {
  const TuneSpec* spec;
  const Evaluator* evaluator;
  SharedLog* log;
  // The last point NLopt asked for, so the constraint callbacks reuse one evaluation.
  std::vector<double> cached_x;
  TunePoint cached;
};

const TunePoint& evaluateCached(RunContext& ctx, const std::vector<double>& x) {
  if (ctx.cached_x != x) {
    // COBYLA may step slightly outside the bounds: clamp before evaluating.
    std::vector<double> clamped = x;
    for (size_t i = 0; i < x.size(); ++i)
      clamped[i] = std::clamp(x[i], ctx.spec->variables[i].from, ctx.spec->variables[i].to);
    ctx.cached = ctx.evaluator->evaluate(clamped);
    ctx.cached_x = x;
    std::lock_guard<std::mutex> guard(ctx.log->lock);
    const int n = ++ctx.log->evaluations;
    const bool better = ctx.cached.feasible &&
                        (!ctx.log->have_best || ctx.evaluator->toMinimise(ctx.cached) < ctx.evaluator->toMinimise(ctx.log->best));
    if (better) ctx.log->best = ctx.cached, ctx.log->have_best = true;
    ctx.log->history.emplace_back(n, ctx.log->have_best ? ctx.log->best.objective : NAN);
  }
  return ctx.cached;
}

double objectiveCallback(const std::vector<double>& x, std::vector<double>&, void* data) {
  RunContext& ctx = *static_cast<RunContext*>(data);
  return ctx.evaluator->toMinimise(evaluateCached(ctx, x));
}

struct ConstraintData {
  RunContext* ctx;
  size_t index;
};

double constraintCallback(const std::vector<double>& x, std::vector<double>&, void* data) {
  const ConstraintData& c = *static_cast<ConstraintData*>(data);
  const TunePoint& p = evaluateCached(*c.ctx, x);
  return c.ctx->evaluator->violation(c.index, p.constraint_values.empty() ? NAN : p.constraint_values[c.index]);
}

std::string stopReason(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol_rel reached";
    case nlopt::XTOL_REACHED: return "xtol_rel reached";
    case nlopt::MAXEVAL_REACHED: return "max_evaluations reached";
    case nlopt::MAXTIME_REACHED: return "max time reached";
    default: return "stopped (" + std::to_string(static_cast<int>(r)) + ")";
  }
}

std::string runStart(const TuneSpec& spec, const Evaluator& evaluator, SharedLog& log, std::vector<double> x0, unsigned seed) {
  nlopt::srand(seed);  // NLopt's generator is thread-local
  const unsigned n = static_cast<unsigned>(spec.variables.size());
  nlopt::opt opt(algorithmOf(spec.algorithm), n);
  std::vector<double> lo, hi;
  for (const TuneVariable& v : spec.variables) lo.push_back(v.from), hi.push_back(v.to);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  if (spec.algorithm == "auglag") {
    nlopt::opt local(nlopt::LN_SBPLX, n);
    local.set_xtol_rel(spec.xtol_rel);
    opt.set_local_optimizer(local);
  }
  RunContext ctx{&spec, &evaluator, &log, {}, {}};
  std::vector<ConstraintData> constraint_data;
  for (size_t i = 0; i < spec.constraints.size(); ++i) constraint_data.push_back({&ctx, i});
  opt.set_min_objective(objectiveCallback, &ctx);
  for (ConstraintData& c : constraint_data) opt.add_inequality_constraint(constraintCallback, &c, 0.0);
  opt.set_xtol_rel(spec.xtol_rel);
  opt.set_maxeval(spec.max_evaluations);
  double f = 0.0;
  try {
    return stopReason(opt.optimize(x0, f));
  } catch (const nlopt::roundoff_limited&) {  // the best point found so far is kept by the log
    return "roundoff limited";
  } catch (const nlopt::forced_stop&) {
    return "forced stop";
  }
}

}  // namespace

TuneResult tune(const TuneSpec& spec, int threads) {
  const Evaluator evaluator(spec);
  SharedLog log;
  std::vector<std::vector<double>> starts;
  std::vector<double> given;
  for (const TuneVariable& v : spec.variables) given.push_back(v.start);
  starts.push_back(given);
  std::mt19937 rng(spec.seed);
  for (int k = 1; k < spec.starts; ++k) {
    std::vector<double> x;
    for (const TuneVariable& v : spec.variables) x.push_back(std::uniform_real_distribution<double>(v.from, v.to)(rng));
    starts.push_back(x);
  }
  // The starts go through the sweeps' executor; each thread seeds NLopt's thread-local generator.
  std::vector<std::string> reasons(starts.size());
  runParallel(starts.size(), threads, [&](size_t k) { reasons[k] = runStart(spec, evaluator, log, starts[k], spec.seed + 7919u * k); });
  TuneResult r;
  r.stop_reasons = reasons;
  r.evaluations = log.evaluations;
  r.start = evaluator.evaluate(given);
  r.history = log.history;
  if (!log.have_best) throw std::runtime_error("tune: no feasible point found in " + std::to_string(log.evaluations) + " evaluations");
  r.best = log.best;
  return r;
}

}  // namespace vmc
