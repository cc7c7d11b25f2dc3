#pragma once
// Spring Turkey (thesis section 9.1) as the controller sees it: closed-form kinematics of one leg
// in the simulator's joint coordinates, and the map to the thesis single-leg chain (eqs 3.1-3.2).
// Pure Eigen on purpose: the controller's model must not depend on the simulator
// (models/robots/spring_turkey.xml is checked against it in tests/simulation/mjcf_models_test.cpp).
//
// Joint coordinates (those of the MJCF model, all hinges about +y):
//   pitch  torso angle, hip  thigh from torso, knee  shin from thigh (rad). A positive angle turns
//   +z toward +x: clockwise seen with x forward (right) and z up. The thigh's absolute angle is
//   pitch + hip, the shin's pitch + hip + knee; all zero is the leg hanging straight down.
//   Knee bent forward (knee in front of the hip-foot line, walking toward +x) is knee > 0.
// Positions are world x (forward), z (up) in m. "Foot" is the shin tip (the centre of the point
// foot's sphere); the ground contact point is foot_radius_m below it.
//
// Map to the thesis (derived in spring_turkey.cpp, verified against MuJoCo in the tests):
//   theta_a = -(pitch + hip + knee),  theta_k = knee,  theta_h = hip,  and theta (eq 3.1) = pitch.
// The thesis joints are counter-clockwise while its body angle theta = -(a + k + h) is clockwise,
// which is why the two hinges keep their sign and the ankle flips.

#include <Eigen/Dense>

#include "models/mechanisms/planar_legs.hpp"
#include "virtual_models/serial_chain.hpp"

namespace vmc {

struct SpringTurkeyGeometry {
  double thigh_m = 0.30;          ///< hip to knee (femur, L2 of eq 3.1)
  double shin_m = 0.30;           ///< knee to foot point (tibia, L1 of eq 3.1)
  double foot_radius_m = 0.01;    ///< point foot's contact sphere
  double total_mass_kg = 10.0;    ///< section 9.1: "approximately 22 lbs (10 kg)"
  double torso_mass_kg = 8.0;     ///< motors live in the upper body (section 9.1)
  double torso_com_above_hip_m = 0.05;  ///< so the torso is an inverted pendulum on the hips
  double thigh_mass_kg = 0.5;     ///< centre of mass at mid-length
  double shin_mass_kg = 0.5;      ///< centre of mass at mid-length

  /// Hip height with straight vertical legs and the feet touching flat ground (m).
  double straightLegHipHeight_m() const { return thigh_m + shin_m + foot_radius_m; }
  /// The leg as the thesis's single-leg example sees it (tibia = shin, femur = thigh).
  PlanarLegGeometry planarLeg() const { return PlanarLegGeometry{shin_m, thigh_m}; }
};

/// One leg's configuration in the simulator's (MuJoCo's) joint coordinates (rad).
struct SpringTurkeyLegJoints {
  double pitch_rad = 0.0;
  double hip_rad = 0.0;
  double knee_rad = 0.0;
};

/// (theta_a, theta_k, theta_h) of eq 3.1 from the joint coordinates: the thesis's point-foot
/// substitution theta_a = -theta - theta_h - theta_k (end of section 3.1) with theta = pitch.
Eigen::Vector3d thesisLegAngles(const SpringTurkeyLegJoints& q);

/// d(theta_a, theta_k, theta_h) / d(pitch, hip, knee): constant, the map above being linear.
Eigen::Matrix3d thesisLegAnglesJacobian();

/// Eqs 3.1-3.2 for this leg: X = (x, z, theta) of the hip frame {B} from the foot frame {A}
/// ({A} parallel to the world, so X(0:1) = hip - foot in world x, z), J = dX/d(theta_a, theta_k, theta_h).
SerialChain springTurkeyLegChain(const SpringTurkeyGeometry& g, double pitch_rad, double hip_rad, double knee_rad);

/// Foot point minus hip point, world (x, z) in m (eq 3.1 negated).
Eigen::Vector2d springTurkeyFootFromHip(const SpringTurkeyGeometry& g, const SpringTurkeyLegJoints& q);

/// d(foot - hip) / d(pitch, hip, knee) (m/rad): eq 3.2 by the chain rule through thesisLegAngles.
Eigen::Matrix<double, 2, 3> springTurkeyFootJacobian(const SpringTurkeyGeometry& g, const SpringTurkeyLegJoints& q);

struct SpringTurkeyHipKnee {
  double hip_rad = 0.0;   ///< in (-pi, pi]
  double knee_rad = 0.0;  ///< in [0, pi]: the knee-forward branch
};

/// Two-link inverse kinematics: the hip and knee angles that put the foot point at foot_from_hip_m
/// (world x, z, relative to the hip) with the torso at pitch_rad, knee bent forward (knee >= 0).
/// Throws SingularConfiguration named "foot out of reach" beyond thigh + shin, "foot too close to
/// the hip" inside |thigh - shin|, and "foot at the hip" where the hip angle is undefined.
SpringTurkeyHipKnee springTurkeyLegInverseKinematics(const SpringTurkeyGeometry& g, double pitch_rad,
                                                     const Eigen::Vector2d& foot_from_hip_m);

}  // namespace vmc
