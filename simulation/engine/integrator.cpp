#include "simulation/engine/integrator.hpp"

#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>

#include "models/parameter_error.hpp"
#include "simulation/engine/arkode_integrator.hpp"
#include "simulation/engine/cvode_integrator.hpp"
#include "simulation/engine/rosenbrock_integrator.hpp"

namespace vmc {

namespace {

enum class Family { kCvode, kArkode, kRosenbrock };

struct MethodEntry {
  IntegratorInfo info;
  Family family;
  int arkode_table;  ///< kArkode: ARKODE's table id
};

const std::vector<MethodEntry>& methods() {
  static const std::vector<MethodEntry> m = {
      {{"cvode-bdf", "CVODE BDF, orders 1-5, Newton with a dense direct solver (multistep: restarts at order 1)", true}, Family::kCvode, -1},
      {{"erk-bs32", "ARKODE explicit Bogacki-Shampine 3(2), FSAL, 4 stages", false}, Family::kArkode, ARKODE_BOGACKI_SHAMPINE_4_2_3},
      {{"erk-dp54", "ARKODE explicit Dormand-Prince 5(4), FSAL, 7 stages", false}, Family::kArkode, ARKODE_DORMAND_PRINCE_7_4_5},
      {{"erk-verner65", "ARKODE explicit Verner 6(5), 8 stages", false}, Family::kArkode, ARKODE_VERNER_8_5_6},
      {{"dirk-sdirk21", "ARKODE implicit SDIRK 2(1), L-stable, 2 stages", true}, Family::kArkode, ARKODE_SDIRK_2_1_2},
      {{"dirk-ark32", "ARKODE implicit ESDIRK 3(2) of ARK3(2)4L[2]SA, L-stable, 4 stages", true}, Family::kArkode, ARKODE_ARK324L2SA_DIRK_4_2_3},
      {{"dirk-ark43", "ARKODE implicit ESDIRK 4(3) of ARK4(3)6L[2]SA, L-stable, 6 stages", true}, Family::kArkode, ARKODE_ARK436L2SA_DIRK_6_3_4},
      {{"dirk-kvaerno32", "ARKODE implicit ESDIRK 3(2) of Kvaerno, L-stable, stiffly accurate, 4 stages", true}, Family::kArkode, ARKODE_KVAERNO_4_2_3},
      {{"dirk-esdirk32", "ARKODE implicit ESDIRK 3(2) 4L[2]SA of Kennedy-Carpenter 2016, 4 stages", true}, Family::kArkode, ARKODE_ESDIRK324L2SA_4_2_3},
      {{"dirk-esdirk32i", "ARKODE implicit ESDIRK 3(2) I5L[2]SA of Kennedy-Carpenter 2016, 5 stages", true}, Family::kArkode, ARKODE_ESDIRK32I5L2SA_5_2_3},
      {{"dirk-esdirk43", "ARKODE implicit ESDIRK 4(3) 6L[2]SA of Kennedy-Carpenter 2016, 6 stages", true}, Family::kArkode, ARKODE_ESDIRK436L2SA_6_3_4},
      {{"rosw-ros34pw2", "Rosenbrock-W ROS34PW2 of Rang-Angermann 2005, order 3(2), L-stable, 4 stages, one linear solve a stage (no Newton iteration)", true, true}, Family::kRosenbrock, -1},
  };
  return m;
}

const MethodEntry* findMethod(const std::string& name) {
  for (const auto& m : methods())
    if (m.info.name == name) return &m;
  return nullptr;
}

}  // namespace

const std::vector<IntegratorInfo>& integratorNames() {
  static const std::vector<IntegratorInfo> names = [] {
    std::vector<IntegratorInfo> out;
    for (const auto& m : methods()) out.push_back(m.info);
    return out;
  }();
  return names;
}

const IntegratorInfo& integratorInfo(const std::string& name) {
  const MethodEntry* m = findMethod(name);
  if (!m) throw ParameterError("integrator '" + name + "'", "is not known (known: " + integratorNameList() + ")");
  return m->info;
}

std::string integratorNameList() {
  std::string s;
  for (const auto& m : methods()) s += (s.empty() ? "" : " | ") + m.info.name;
  return s;
}

void validate(const IntegratorOptions& o) {
  if (!o.method.empty()) integratorInfo(o.method);  // throws for an unknown name
  requirePositive("rtol", o.relative_tolerance, "relative tolerance");
  requirePositive("atol", o.absolute_tolerance, "absolute tolerance");
  requireNonNegative("max_step", o.max_step_s, "s");
  if (o.max_steps_per_call < 1) throw ParameterError("max_steps", static_cast<double>(o.max_steps_per_call), "must be >= 1");
  if (o.max_total_steps < 0)
    throw ParameterError("max_total_steps", static_cast<double>(o.max_total_steps), "must be >= 1 (0: no budget)");
}

void IntegratorStats::add(const IntegratorStats& s) {
  steps += s.steps;
  rhs_evals += s.rhs_evals;
  jacobian_evals += s.jacobian_evals;
  jacobian_reuses += s.jacobian_reuses;
  error_test_failures += s.error_test_failures;
  nonlinear_failures += s.nonlinear_failures;
  root_evals += s.root_evals;
  restarts += s.restarts;
}

std::unique_ptr<Integrator> makeIntegrator(int n, int n_roots, Integrator::Rhs rhs, Integrator::Roots roots,
                                           const IntegratorOptions& options, Integrator::Jacobian jacobian) {
  validate(options);
  const MethodEntry* m = findMethod(options.method);
  if (!m) throw ParameterError("integrator", "is not set (known: " + integratorNameList() + ")");
  if (m->family == Family::kRosenbrock)
    return makeRosenbrock(ros34pw2(), m->info.name, n, n_roots, std::move(rhs), std::move(roots), options, std::move(jacobian));
  if (m->family == Family::kCvode) return makeCvodeBdf(n, n_roots, std::move(rhs), std::move(roots), options, std::move(jacobian));
  return makeArkode({m->info.implicit, m->arkode_table, m->info.name}, n, n_roots, std::move(rhs), std::move(roots), options,
                    std::move(jacobian));
}

}  // namespace vmc
