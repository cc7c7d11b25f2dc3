// Acceptance runs of the quadruped trot (issue 11): Zhang et al. 2016's three experiments at the
// scenarios' defaults, judged by their own criteria, and the searches beyond the paper (`vmc sim
// ... --search`, the same search specs the command line runs). Slow - minutes of simulation on
// one core - so they live in their own executable with a long ctest TIMEOUT; the README's quadruped
// numbers are the values these tests print.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "simulation/scenarios/scenario_runner.hpp"
#include "simulation/scenarios/scenario_search.hpp"

namespace vmc {
namespace {

std::string describe(const ScenarioRun& run) {
  std::string s = run.sim.failure + run.sim.stop_reason;
  for (const auto& c : run.evaluation.criteria)
    s += "\n  " + c.name + " = " + std::to_string(c.value) + " (" + c.limit + ")" + (c.pass ? "" : "  FAILED");
  return s;
}

void print(const ScenarioRun& run) {
  std::cout << run.scenario << " (" << run.sim.t_reached_s << " s simulated in " << run.sim.wall_s << " s):";
  for (const auto& [name, value] : run.evaluation.metrics) std::cout << " " << name << "=" << value;
  std::cout << "\n";
  for (const SegmentSummary& g : run.evaluation.segments)
    std::cout << "  " << g.name << ": mean (" << g.mean.transpose() << ") for (" << g.command.transpose() << "), rms error ("
              << g.rms_error.transpose() << ")\n";
  for (const auto& c : run.evaluation.criteria) std::cout << "  " << (c.pass ? "PASS " : "FAIL ") << c.name << " = " << c.value << " (" << c.limit << ")\n";
}

double metric(const ScenarioRun& run, const std::string& name) {
  for (const auto& [n, v] : run.evaluation.metrics)
    if (n == name) return v;
  throw std::out_of_range("no metric " + name);
}

SearchResult search(const std::string& scenario, SimulationEngine engine = SimulationEngine::kCvode) {
  const Scenario& s = findScenario(scenario);
  ScenarioRunOptions o;
  o.engine = engine;
  const SearchResult r = runSearch(s, o, *s.search(), [&](const SearchEvaluation& e) {
    std::cout << "  " << scenario << " " << s.search()->parameter << " = " << e.value << ": " << (e.pass ? "PASS" : "FAIL " + e.why) << "\n";
  });
  std::cout << scenario << " --search: " << r.search.result << " = " << r.boundary << " (fails at " << r.failing << ", "
            << r.evaluations.size() << " runs)" << (r.bracketed ? "" : " NOT BRACKETED: " + r.note) << "\n";
  return r;
}

TEST(QuadrupedAcceptance, TrotOmniFollowsEveryCommandSegment) {
  const ScenarioRun run = runScenario(findScenario("trot-omni"), {});
  print(run);
  ASSERT_TRUE(run.pass) << describe(run);
  ASSERT_EQ(run.evaluation.segments.size(), 8u);
  EXPECT_LT(metric(run, "roll_max"), 0.1);
  EXPECT_LT(metric(run, "height_dev_max"), 0.05);
}

TEST(QuadrupedAcceptance, TrotTerrainCrossesTheStepAndTheSlope) {
  const ScenarioRun run = runScenario(findScenario("trot-terrain"), {});
  print(run);
  ASSERT_TRUE(run.pass) << describe(run);
}

TEST(QuadrupedAcceptance, TrotImpactRecoversFromThePapersImpulse) {
  const ScenarioRun run = runScenario(findScenario("trot-impact"), {});
  print(run);
  ASSERT_TRUE(run.pass) << describe(run);
  EXPECT_DOUBLE_EQ(metric(run, "impulse"), 88.0);
  EXPECT_GT(metric(run, "v_y_peak"), 0.5);  // the push really moves it: ~88 / 140 kg at least
}

TEST(QuadrupedAcceptance, ImpactSearchBracketsTheLargestSurvivableImpulse) {
  const SearchResult r = search("trot-impact");
  ASSERT_TRUE(r.bracketed) << r.note;
  EXPECT_GE(r.boundary, 88.0);
  EXPECT_LE(r.failing - r.boundary, r.search.tolerance);
}

TEST(QuadrupedAcceptance, TopSpeedSearchBracketsTheFastestForwardTrot) {
  const SearchResult r = search("trot-speed");
  ASSERT_TRUE(r.bracketed) << r.note;
  EXPECT_GE(r.boundary, 0.5);
}

TEST(QuadrupedAcceptance, BandwidthSearchFindsTheSlowestBandLimitedActuatorForTrotOmni) {
  // On MuJoCo's engine: eight 80 s runs with actuator states take ~10x longer on the default one
  // (scripts/main.sh runs that search).
  const SearchResult r = search("trot-omni", SimulationEngine::kMujoco);
  ASSERT_TRUE(r.bracketed) << r.note;
  EXPECT_LT(r.boundary, 100.0);
  EXPECT_GT(r.boundary, 1.0);
}

}  // namespace
}  // namespace vmc
