#pragma once
// The second opinion (`vmc sim --engine mujoco`): the same MJCF model and the same controller,
// stepped by MuJoCo's own integrator with its own contact solver (the model's floor and foot
// geoms) at its own timestep (default: the control period), the controller sampled every control
// period (zero-order hold over the steps), the actuator states advanced alongside. Writes the same trace contract as the CVODE engine.

#include "simulation/engine/robot_system.hpp"
#include "simulation/engine/simulator.hpp"

namespace vmc {

/// setup.model may have been loaded with contacts off: the model is reloaded from its path with
/// MuJoCo's contacts on (in-memory edits of setup.model are not carried over), integrator Euler.
/// MuJoCo's timestep is options.mujoco_timestep_s (0: the control period), which must divide the
/// control period. The ground profile and contact parameters of setup are not used (MuJoCo's floor geom and solref apply, the floor taken at z = 0 for the
/// gaps) except the contact switch threshold. Every contact site needs a colliding geom on its
/// body; each such geom reports to the nearest contact site of its body. Control is always
/// sampled once per period (options.control, naive_sampling and integrator are ignored). dV/dt is
/// reported as NaN (no continuous state to differentiate). stats: steps = rhs_evals = MuJoCo steps.
/// A NaN, inf or |x| > 1e10 in qpos, qvel or qacc ends the run incomplete, the trace so far kept.
SimulationResult simulateMujoco(const RobotSetup& setup, Controller& controller, const Eigen::VectorXd& qpos0,
                                const Eigen::VectorXd& qvel0, const SimulationOptions& options);

}  // namespace vmc
