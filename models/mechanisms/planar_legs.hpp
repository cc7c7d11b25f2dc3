#pragma once
// The planar worked examples of thesis chapter 3, written in the virtual model language:
// single leg with a limp ankle (3.1-3.7), dual leg (3.8-3.17) and foot (3.18-3.24).
//
// Conventions of section 3.1: generalized coordinates (x, z, theta) of the body frame {B} from the
// foot frame {A}, x forward, z up, angles in rad; joints ankle, knee, hip in that order. Links:
// tibia L1 (ankle to knee), femur L2 (knee to hip), in m.

#include <string>

#include <Eigen/Dense>

#include "virtual_models/parallel_distribution.hpp"
#include "virtual_models/serial_chain.hpp"

namespace vmc {

struct PlanarLegGeometry {
  double tibia_m = 0.3;  ///< L1
  double femur_m = 0.3;  ///< L2
};

/// Eqs 3.1-3.2: X = (x, z, theta) of {B} from {A}; J = dX/d(theta_a, theta_k, theta_h). Foot flat: R_OA = I.
SerialChain singleLegChain(const PlanarLegGeometry& g, const Eigen::Vector3d& ankle_knee_hip);

/// Eq 3.7: with the ankle limp (tau_a = 0), [tau_k; tau_h] = T [f_z; f_theta], f_x following from
/// eq 3.6. Throws SingularConfiguration where f_x cannot be resolved (z = 0: hip level with the foot).
struct LimpAnkleMap {
  Eigen::Matrix2d torque_map;        ///< T of eq 3.7
  Eigen::RowVector2d fx_from_fz_ftheta;  ///< eq 3.6: f_x = row * [f_z; f_theta]
  Conditioning conditioning;         ///< of T; singular at theta_k = 0 (knee fully extended)
  std::string singularity;           ///< the singular configuration's name, empty if none
};
LimpAnkleMap limpAnkleMap(const PlanarLegGeometry& g, const Eigen::Vector3d& ankle_knee_hip);

/// The ankle angle that puts the hip straight above the foot (x = 0) for a knee angle.
double ankleForHipAboveFoot(const PlanarLegGeometry& g, double knee_rad);

/// Torque limits of a limp-ankle leg, as Spring Turkey's (section 9.1): 18 N m knee, 12 N m hip.
struct LegTorqueLimits {
  double knee_n_m = 18.0;
  double hip_n_m = 12.0;
};

/// Section 6.1 for the single leg: the largest force along direction (f_z, f_theta) that the
/// knee and hip can hold at this configuration (+inf where no joint is loaded, e.g. a straight knee
/// for a vertical force).
double singleLegLargestForce(const PlanarLegGeometry& g, const Eigen::Vector3d& ankle_knee_hip,
                             const LegTorqueLimits& limits, const Eigen::Vector2d& direction);

/// Dual leg, eqs 3.8-3.17: one body wrench (f_x, f_z, f_theta) split between two legs with limp
/// ankles (3.11-3.12) and equal hip torques (3.13).
struct DualLegResult {
  Eigen::Matrix<double, 6, 1> leg_forces;  ///< (f_xl, f_zl, f_thetal, f_xr, f_zr, f_thetar) (N, N m)
  Eigen::Vector4d torques;                 ///< (tau_lk, tau_lh, tau_rk, tau_rh) (N m)
  Eigen::Matrix<double, 4, 3> torque_map;  ///< eq 3.17
  Conditioning conditioning;               ///< of the torque map (rank 3 when regular)
  std::string singularity;                 ///< e.g. "left knee fully extended", empty if none
};
/// joints: (la, lk, lh, ra, rk, rh). Throws SingularConfiguration when the split itself is
/// impossible (feet and hip collinear: E = CB - AD = 0 of eq 3.16).
DualLegResult dualLegForces(const PlanarLegGeometry& g, const Eigen::Matrix<double, 6, 1>& joints,
                            const Eigen::Vector3d& wrench);
/// The section 2.6 problem behind it (n = 3, p = 2, l = 1, r = 1), for the generic solvers.
ParallelProblem dualLegProblem(const PlanarLegGeometry& g, const Eigen::Matrix<double, 6, 1>& joints);

/// Foot, eqs 3.18-3.24: position (x, z) of the body frame {B} from the toe frame {A}; joints
/// (theta_t, theta_a); {A} rotated by theta_f from {O} with the R_OA of eq 3.20.
struct FootGeometry {
  double toe_to_ankle_m = 0.1;   ///< L1
  double ankle_to_body_m = 0.3;  ///< L2
};
SerialChain footChain(const FootGeometry& g, const Eigen::Vector2d& toe_ankle, double foot_angle_rad);

}  // namespace vmc
