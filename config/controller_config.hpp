#pragma once
// Reads a controller file (`vmc sim --model robot.xml --controller controller.toml`) into the plain
// structs of simulation/controllers/controller_description.hpp. Strict as every reader here
// (config/toml_reader.hpp): unknown keys, wrong types and out-of-range numbers are errors naming the
// key as written, prefixed by its table and the line toml++ gives for it:
//   [[component]] 'height' (line 14): stiffness = -5 is invalid: must be a number in [0, 1e+09]
// Names (joints, bodies, sites, states) are checked against the robot where the model is known
// (DescribedController, DescribedScenario), with the same prefixes.
//
// The file's tables (README "Your own robot in simulation" has a full example):
//   [simulation]   duration (s), keyframe | initial_qpos, initial_qvel, rtol, atol, trace_points
//   [contact]      stiffness (N/m), restitution, reference_mass (kg), friction, slip_velocity (m/s)
//   [sensors]      encoders, pitch_joint, imu_body, contact_sites, contact_threshold (N)
//   [[actuator]]   joint, type (ideal | sea | bandlimited), torque_limit, velocity_limit, ks, wn, zn, mm, bw
//   [[component]]  name, type (spring_damper | polynomial | constant_force | virtual_mass), from, to, axes, frame,
//                  stiffness, damping, set_point, damper_follows_set_point, spring, damper, force, mass,
//                  free_axes, equal_torques
//   [[state]]      name, components, zero_torque, hold_torque
//   [[transition]] from, to, contact, no_contact, after, quantity, above, below
//   [[criterion]]  name, column, statistic (max | min | mean | max_abs | rms | final | range), from, to, min, max

#include <string>

#include <toml++/toml.h>

#include "simulation/controllers/controller_description.hpp"

namespace vmc {

/// Throws ParameterError (exit 2 at the command line) naming the key and its table's line.
SimulationDescription readControllerFile(const std::string& path);
SimulationDescription readControllerTable(const toml::table& table);

}  // namespace vmc
