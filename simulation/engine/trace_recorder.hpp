#pragma once
// Builds a simulation trace's columns once and appends one row per recorded instant; shared by
// the CVODE engine (simulator.hpp) and MuJoCo's native stepping (mujoco_stepper.hpp) so both
// write the same trace contract (simulation/trace.hpp).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "simulation/engine/robot_system.hpp"
#include "simulation/trace.hpp"

namespace vmc {

class TraceRecorder {
 public:
  /// points: bodies or sites whose world x, y, z are recorded (throws ParameterError for an unknown name).
  TraceRecorder(const RobotSetup& setup, const Controller& controller, const std::vector<std::string>& points,
                const std::vector<std::string>& extra_columns);
  /// energies: V, dV/dt (NaN if not computed); integrals: dissipated energy, actuator work, contact work.
  void record(double t, int discrete_state, const PlantSnapshot& p, double v_j, double dvdt_w,
              const std::array<double, 3>& integrals, const std::vector<double>& extra);
  TraceTable take() { return std::move(trace_); }

 private:
  const RobotSetup& setup_;
  TraceTable trace_;
  std::vector<std::pair<bool, int>> point_ids_;
  std::unique_ptr<RobotData> scratch_;
};

}  // namespace vmc
