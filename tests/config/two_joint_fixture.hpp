#pragma once
// A two-joint [mimo] table (decoupled point masses of 2 and 1 under their own spring-dampers),
// shared by the config unit tests and the CLI tests of per-joint actuators and kinds.

namespace vmc_test {

inline constexpr const char* kTwoJointMimo = R"(
[mimo]
robot_mass = [[2.0, 0.0], [0.0, 1.0]]
robot_damping = [[0.0, 0.0], [0.0, 0.0]]
robot_stiffness = [[0.0, 0.0], [0.0, 0.0]]
vm_stiffness = [[50.0, 0.0], [0.0, 20.0]]
vm_damping = [[10.0, 0.0], [0.0, 5.0]]
)";

}  // namespace vmc_test
