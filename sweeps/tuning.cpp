#include "sweeps/tuning.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iomanip>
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
#include "sweeps/latin_hypercube.hpp"
#include "sweeps/parallel_executor.hpp"
#include "sweeps/tune_polish.hpp"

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
  const auto among = [&c](const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), c.output) != names.end();
  };
  if (!job.hasOutput(c.output) && among(referenceOutputNames()))
    throw ParameterError(t.field("output"), "'" + c.output + "' needs a [reference] table (signal, amplitude)");
  if (!job.hasOutput(c.output) && among(largeForceOutputNames()))
    throw ParameterError(t.field("output"), "'" + c.output + "' needs a [large_force] table (force_amplitude, motor_force_limit)");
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
  t.allowOnly({"job", "sim", "base", "reference", "large_force", "algorithm", "maximize", "minimize", "starts", "seed",
               "max_evaluations", "xtol_rel", "polish", "polish_evaluations", "variable", "constraint"});
  TuneSpec s;
  s.job = loadEvaluationJob(root, path);
  s.algorithm = t.optionalString("algorithm", {"cobyla", "isres", "auglag"}).value_or("cobyla");
  s.maximize_variable = t.optionalString("maximize").value_or("");
  s.minimize_output = t.optionalString("minimize").value_or("");
  s.starts = static_cast<int>(t.optionalInteger("starts", 1, kMaxTuneStarts).value_or(8));
  s.seed = static_cast<unsigned>(t.optionalInteger("seed", 0, 4294967295).value_or(1));
  s.max_evaluations = static_cast<int>(t.optionalInteger("max_evaluations", 1, kMaxTuneEvaluations).value_or(300));
  if (static_cast<int64_t>(s.starts) * s.max_evaluations > kMaxTuneEvaluations)
    throw ParameterError("starts", std::to_string(s.starts),
                         "starts x max_evaluations = " + std::to_string(static_cast<int64_t>(s.starts) * s.max_evaluations) +
                             " exceeds the limit of " + std::to_string(kMaxTuneEvaluations) + " evaluations");
  s.xtol_rel = t.optionalNumber("xtol_rel", {0.0, 1.0, true, false, false, ""}).value_or(1e-9);
  // Each polish probe of a simulation job is a whole run: off unless asked for.
  const bool simulates = t.optionalString("job").value_or("analyze") == "sim";
  s.polish = t.optionalBool("polish").value_or(!simulates);
  s.polish_evaluations = static_cast<int>(t.optionalInteger("polish_evaluations", 1, kMaxTuneEvaluations).value_or(5000));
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
    for (const TuneVariable& v : spec_.variables) names_.push_back(v.name);
  }

  /// The outputs at x; an invalid point counts as infeasible (NaN outputs), unless rethrow.
  TunePoint evaluate(const std::vector<double>& x, bool rethrow_parameter_errors = false) const {
    TunePoint p;
    p.params = x;
    std::vector<double> out;
    try {
      out = spec_.job->evaluate(names_, x, outputs_);
    } catch (const ParameterError&) {
      if (rethrow_parameter_errors) throw;
      out.assign(outputs_.size(), NAN);
    } catch (const std::exception&) {  // a failed run counts as infeasible, far from the bounds
      out.assign(outputs_.size(), NAN);
    }
    p.constraint_values.assign(out.begin(), out.begin() + static_cast<long>(spec_.constraints.size()));
    for (size_t i = 0; i < spec_.constraints.size(); ++i) p.constraint_violations.push_back(violation(i, out[i]));
    p.feasible = std::all_of(out.begin(), out.end(), [](double v) { return !std::isnan(v); });
    for (double g : p.constraint_violations) p.feasible = p.feasible && g <= 0.0;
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

  bool better(const TunePoint& a, const TunePoint& b) const { return a.feasible && (!b.feasible || toMinimise(a) < toMinimise(b)); }

 private:
  const TuneSpec& spec_;
  std::vector<std::string> outputs_, names_;
};

/// Every evaluation of every start, in the order they finish (the starts run on threads).
struct SharedLog {
  std::mutex lock;
  std::vector<TuneEvaluation> evaluations;

  void record(int start, const TunePoint& p) {
    std::lock_guard<std::mutex> guard(lock);
    evaluations.push_back({start, p});
  }
};

struct RunContext {
  const TuneSpec* spec;
  const Evaluator* evaluator;
  SharedLog* log;
  TuneStart* start;
  int start_index;  ///< 1-based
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
    TuneStart& s = *ctx.start;
    ++s.evaluations;
    if (ctx.evaluator->better(ctx.cached, s.found ? s.best : TunePoint{})) s.best = ctx.cached, s.found = true;
    s.best_so_far.push_back(s.found ? s.best.objective : NAN);
    ctx.log->record(ctx.start_index, ctx.cached);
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
  return evaluateCached(*c.ctx, x).constraint_violations[c.index];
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

std::string runStart(const TuneSpec& spec, RunContext& ctx, std::vector<double> x0, unsigned seed) {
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
  std::vector<ConstraintData> constraint_data;
  for (size_t i = 0; i < spec.constraints.size(); ++i) constraint_data.push_back({&ctx, i});
  opt.set_min_objective(objectiveCallback, &ctx);
  for (ConstraintData& c : constraint_data) opt.add_inequality_constraint(constraintCallback, &c, 0.0);
  opt.set_xtol_rel(spec.xtol_rel);
  opt.set_maxeval(spec.max_evaluations);
  double f = 0.0;
  try {
    return stopReason(opt.optimize(x0, f));
  } catch (const nlopt::roundoff_limited&) {  // the best point found so far is kept by the start
    return "roundoff limited";
  } catch (const nlopt::forced_stop&) {
    return "forced stop";
  }
}

/// The given start, then a seeded Latin hypercube over the bounds for the others.
std::vector<std::vector<double>> startPoints(const TuneSpec& spec) {
  std::vector<double> given, lo, hi;
  for (const TuneVariable& v : spec.variables) given.push_back(v.start), lo.push_back(v.from), hi.push_back(v.to);
  std::vector<std::vector<double>> starts = {given};
  if (spec.starts > 1) {
    const std::vector<std::vector<double>> lhs = latinHypercube(spec.starts - 1, lo, hi, spec.seed);
    starts.insert(starts.end(), lhs.begin(), lhs.end());
  }
  return starts;
}

std::string numberText(double x) {
  std::ostringstream s;
  s << std::setprecision(10) << x;
  return s.str();
}

std::string constraintText(const TuneConstraint& c) { return c.output + (c.is_minimum ? " >= " : " <= ") + numberText(c.bound); }

/// Active at p: bounds a variable sits on (to 1e-9 of its range), constraints the polish found
/// blocking, and constraints whose margin is within 1e-6 of their bound (relative, at least 1e-6).
std::vector<TuneActive> activeSet(const TuneSpec& spec, const TunePoint& p, const std::vector<int>& blocking) {
  std::vector<TuneActive> active;
  for (size_t j = 0; j < spec.variables.size(); ++j) {
    const TuneVariable& v = spec.variables[j];
    const double tol = 1e-9 * (v.to - v.from);
    if (p.params[j] <= v.from + tol) active.push_back({v.name + " >= " + numberText(v.from) + " (lower bound)", "bound"});
    if (p.params[j] >= v.to - tol) active.push_back({v.name + " <= " + numberText(v.to) + " (upper bound)", "bound"});
  }
  for (size_t i = 0; i < spec.constraints.size(); ++i) {
    const bool blocks = std::find(blocking.begin(), blocking.end(), static_cast<int>(i)) != blocking.end();
    const bool tight = std::abs(p.constraint_violations[i]) <= 1e-6 * std::max(1.0, std::abs(spec.constraints[i].bound));
    if (blocks || tight) active.push_back({constraintText(spec.constraints[i]), "constraint"});
  }
  return active;
}

std::string activeList(const std::vector<TuneActive>& active) {
  std::string s;
  for (const TuneActive& a : active) s += (s.empty() ? "" : ", ") + a.name;
  return s.empty() ? "nothing" : s;
}

TuneVerification verifyAndPolish(const TuneSpec& spec, const Evaluator& evaluator, SharedLog& log, TuneResult& r) {
  TuneVerification v;
  v.objective_before = r.best.objective;
  if (!spec.polish) {
    v.summary = "not verified: polish = false";
    return v;
  }
  PolishProblem problem;
  for (size_t j = 0; j < spec.variables.size(); ++j) {
    problem.lo.push_back(spec.variables[j].from), problem.hi.push_back(spec.variables[j].to);
    if (spec.variables[j].name == spec.maximize_variable) problem.objective_variable = static_cast<int>(j);
  }
  problem.max_evaluations = spec.polish_evaluations;
  problem.evaluate = [&](const std::vector<double>& x) {
    TunePoint p = evaluator.evaluate(x);
    log.record(0, p);
    return p;
  };
  const PolishResult p = polish(problem, r.best);
  v.performed = true;
  v.verified = p.verified;
  v.budget_exhausted = p.budget_exhausted;
  v.evaluations = p.evaluations;
  r.best = p.best;
  r.active = activeSet(spec, r.best, p.blocking);
  std::ostringstream s;
  s << std::setprecision(10);
  if (problem.objective_variable >= 0)
    s << "moved " << spec.maximize_variable << " along the objective" << (p.best.objective > v.objective_before ? "" : " (no further)")
      << " from " << v.objective_before << " to " << r.best.objective << " where " << activeList(r.active)
      << (r.active.size() == 1 ? " is" : " are") << " active (bisection to 1e-9 relative); ";
  if (p.probes.empty()) s << "no other variable to probe";
  else {
    s << (p.verified ? "no feasible improving direction: " : "NOT verified (polish_evaluations exhausted): ");
    for (size_t k = 0; k < p.probes.size(); ++k) {
      const VariableProbe& q = p.probes[k];
      s << (k ? "; " : "") << spec.variables[q.variable].name << " (" << q.position << ") probed "
        << (q.position == "interior" ? "both ways" : "inwards") << " down to a step of " << q.final_step;
      if (problem.objective_variable >= 0) s << ", each followed by a climb of " << spec.maximize_variable;
    }
  }
  v.summary = s.str();
  return v;
}

void summariseStarts(TuneResult& r, const Evaluator& evaluator) {
  bool any = false;
  for (size_t k = 0; k < r.starts.size(); ++k) {
    const TuneStart& s = r.starts[k];
    if (!s.found) continue;
    if (!any || evaluator.better(s.best, r.best)) r.best = s.best, r.best_start = static_cast<int>(k) + 1;
    r.spread_min = any ? std::min(r.spread_min, s.best.objective) : s.best.objective;
    r.spread_max = any ? std::max(r.spread_max, s.best.objective) : s.best.objective;
    any = true;
  }
  if (!any) return;
  for (const TuneStart& s : r.starts)
    if (s.found && std::abs(s.best.objective - r.best.objective) <= 1e-6 * std::max(std::abs(r.best.objective), 1e-300))
      ++r.starts_at_best;
}

}  // namespace

TuneResult tune(const TuneSpec& spec, int threads) {
  const Evaluator evaluator(spec);
  SharedLog log;
  const std::vector<std::vector<double>> starts = startPoints(spec);
  TuneResult r;
  r.start = evaluator.evaluate(starts[0], true);  // a spec the job cannot evaluate fails here, naming the key
  r.starts.resize(starts.size());
  // The starts go through the sweeps' executor; each thread seeds NLopt's thread-local generator.
  runParallel(starts.size(), threads, [&](size_t k) {
    RunContext ctx{&spec, &evaluator, &log, &r.starts[k], static_cast<int>(k) + 1, {}, {}};
    r.starts[k].x0 = starts[k];
    r.starts[k].stop_reason = runStart(spec, ctx, starts[k], spec.seed + 7919u * k);
  });
  for (const TuneStart& s : r.starts) r.stop_reasons.push_back(s.stop_reason), r.evaluations += s.evaluations;
  summariseStarts(r, evaluator);
  if (r.best_start == 0) throw std::runtime_error("tune: no feasible point found in " + std::to_string(r.evaluations) + " evaluations");
  r.active = activeSet(spec, r.best, {});
  r.verification = verifyAndPolish(spec, evaluator, log, r);
  r.stop_reason = "start " + std::to_string(r.best_start) + ": " + r.starts[r.best_start - 1].stop_reason + "; " +
                  (!r.verification.performed ? "not polished"
                   : r.verification.verified ? "polished and verified"
                                             : "polished, not verified (polish_evaluations exhausted)");
  // The running best over the optimiser's evaluations in the order they finished (then the polish's).
  bool have = false;
  TunePoint best;
  for (size_t k = 0; k < log.evaluations.size(); ++k) {
    if (evaluator.better(log.evaluations[k].point, have ? best : TunePoint{})) best = log.evaluations[k].point, have = true;
    r.history.emplace_back(static_cast<int>(k) + 1, have ? best.objective : NAN);
  }
  r.evaluations_log = std::move(log.evaluations);
  return r;
}

}  // namespace vmc
