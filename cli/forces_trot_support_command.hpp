#pragma once
// `vmc forces trot-support`: ground forces and joint torques of the two diagonal support legs of a
// trotting quadruped for a given torso wrench (Zhang et al. 2016, eqs (1), (4), (16)-(21)).

#include <string>
#include <vector>

#include "cli/command.hpp"
#include "models/mechanisms/quadruped_trot.hpp"

namespace vmc::cli {

class TrotSupportCommand : public Command {
 public:
  /// forces: the parent `forces` subcommand; adds "trot-support" to it.
  explicit TrotSupportCommand(CLI::App& forces);
  int run() override;

  /// The inputs after validation (throws ParameterError naming the field); exposed for tests.
  struct Inputs {
    QuadrupedGeometry geometry;
    Leg front = Leg::FL, hind = Leg::HR;
    Eigen::Vector3d joints_front, joints_hind;
    Eigen::Matrix<double, 5, 1> wrench;
    double pitch = 0.0, mass = kZhangTorsoMassKg, g = 9.81;
  };
  Inputs inputs() const;

 private:
  std::vector<std::string> legs_{"FL", "HR"};
  std::vector<double> joints_{0.0, -0.5, 1.0, 0.0, -0.5, 1.0};
  std::vector<double> wrench_{0.0, 0.0, 0.0, 0.0, 0.0};
  double pitch_ = 0.0;
  double mass_ = kZhangTorsoMassKg;
  double g_ = 9.81;
  QuadrupedGeometry geometry_;
  bool json_ = false;
};

}  // namespace vmc::cli
