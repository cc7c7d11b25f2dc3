#pragma once
// The scenario families, one per robot (each in its own source file).

#include <memory>
#include <vector>

#include "simulation/scenarios/scenario.hpp"

namespace vmc {

/// foot-vmc, foot-ik (thesis chapter 4): foot_scenarios.cpp.
std::vector<std::unique_ptr<Scenario>> footScenarios();
/// knee-bends, stupid-walking, walking (thesis chapter 9 and beyond): spring_turkey_scenarios.cpp.
std::vector<std::unique_ptr<Scenario>> springTurkeyScenarios();
/// trot-omni, trot-terrain, trot-impact, trot-speed (Zhang et al. 2016 and beyond): quadruped_scenarios.cpp.
std::vector<std::unique_ptr<Scenario>> quadrupedScenarios();

}  // namespace vmc
