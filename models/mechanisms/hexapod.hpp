#pragma once
// The 3D hexapod standing on a tripod (thesis section 3.4, eqs 3.25-3.43).
//
// Frame conventions (derived here; the thesis gives none explicitly):
//  * Body frame {B}: origin at the action point of the generalized force, x forward, y to the
//    left, z up.  Every vector below (positions, forces, moments) is expressed in {B}; the
//    reference frame {O} of section 2.6 is taken parallel to {B} at the current instant, which is
//    what the thesis means by "^B(^{A*}F)".
//  * Leg i is attached at its hip H_i = (P_x, P_y, 0) (m, in {B}).  From the body outwards the
//    joints are
//      theta_h2: hip yaw,        axis z_B through H_i;
//      theta_h1: hip roll,       axis u = R_z(theta_h2) x_B through H_i;
//      theta_k:  knee,           axis u (parallel to the h1 axis) through the knee K_i;
//    each angle is the right-handed rotation of the distal link relative to the proximal one about
//    its axis.  Upper link (hip->knee) and lower link (knee->foot) both have length L (m).  With
//    all three angles zero the leg points straight down: K = H - L z, foot = H - 2 L z.
//      K    = H + R_z(h2) R_x(h1) (0, 0, -L)
//      foot = H + R_z(h2) R_x(h1) [(0, 0, -L) + R_x(k) (0, 0, -L)]
//           = (P_x - L s_h2 (s_h1 + s_h1k),  P_y + L c_h2 (s_h1 + s_h1k),  -L (c_h1 + c_h1k))
//    with s_h1k = sin(theta_h1 + theta_k) etc.
//  * The reaction frame {A_i} is fixed to the lower link at the (point) foot; its orientation is
//    the lower link's, R_BA = R_z(h2) R_x(h1 + k).  (Section 3.4 notes that the foot angles are
//    arbitrary: nothing below depends on {A_i}'s orientation once forces are expressed in {B}.)
//  * Generalized force on the body from leg i: F_i = [f; n] (N, N m), f the force and n the moment
//    about the origin of {B}, both in {B}.  Generalized velocity: [v; w], v the velocity of {B}'s
//    origin relative to the foot, w the angular velocity of {B} relative to {A_i}, both in {B}, so
//    that F . [v; w] is power.  The leg Jacobian J (6 x 3, columns ordered k, h1, h2 as in eq 3.25)
//    maps joint rates to that velocity with the foot held still; joint torques are tau = J^T F
//    (eqs 2.7, 3.25).  Column j is [u_j x q_j; -u_j] for joint axis u_j through point q_j: turning a
//    joint by +d theta with the foot fixed turns the body by -d theta about that axis.
//
// Natural constraints (point foot): the foot is a passive ball joint, so the leg can only transmit
// a pure force through the foot point r_i; its moment about {B}'s origin is then r_i x f, i.e.
//      N_i F_i = 0,   N_i = [ -[r_i]_x , I_3 ]       (3 rows per leg, l = 3)
// with the moments (n_x, n_y, n_z) as the Constrained Force Set (N^b = I, so -(N^b)^-1 N^a = [r_i]_x,
// which is what the thesis's eq 3.39 / 3.43 print).
//
// Design constraints (eqs 3.31-3.33), over the stacked f^a = [f_x1 f_y1 f_z1 f_x2 ... f_z3]:
//      f_x3 = f_x2,  f_y3 = f_y2,  f_y1 = 2 f_y2     (RFS = {f_x3, f_y3, f_y1};
//      MFS = {f_x1, f_z1, f_x2, f_y2, f_z2, f_z3}; CFS = the nine moments).

#include <array>
#include <string>

#include <Eigen/Dense>

#include "virtual_models/parallel_distribution.hpp"
#include "virtual_models/serial_chain.hpp"

namespace vmc {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix63d = Eigen::Matrix<double, 6, 3>;

/// Joint angles of one leg (rad), in the order of eq 3.25.
struct HexapodLegAngles {
  double knee = 0.0;  ///< theta_k
  double hip1 = 0.0;  ///< theta_h1 (roll about the yawed x axis)
  double hip2 = 0.0;  ///< theta_h2 (yaw about z_B)
  Eigen::Vector3d asVector() const { return {knee, hip1, hip2}; }
};

struct HexapodGeometry {
  double L = 0.15;  ///< length of each of the two links of a leg (m)
  /// Hip positions (P_x, P_y) of the three support legs in {B} (m); z = 0.  Leg 1 in the middle of
  /// one side, legs 2 and 3 at the front and back of the other side (Figure 3-4).
  std::array<Eigen::Vector2d, 3> hip = {Eigen::Vector2d(0.0, -0.12), Eigen::Vector2d(0.2, 0.12),
                                        Eigen::Vector2d(-0.2, 0.12)};
};

/// Tripod stance: the three support legs' joint angles.
using TripodAngles = std::array<HexapodLegAngles, 3>;

struct HexapodLegKinematics {
  Eigen::Vector3d hip, knee, foot;  ///< points in {B} (m)
  Eigen::Matrix3d R_BA;             ///< orientation of the foot frame {A} in {B}
  Eigen::Vector3d X_position;       ///< ^A_B X position part: {B}'s origin seen from the foot, in {A} (m)
};

/// Closed-form forward kinematics of one leg (see the header comment).
HexapodLegKinematics hexapodLegKinematics(double L, const Eigen::Vector2d& hip, const HexapodLegAngles& q);

/// The 6 x 3 Jacobian of {B} relative to the foot, expressed in {B} (columns k, h1, h2); tau = J^T F.
Matrix63d hexapodLegJacobian(double L, const Eigen::Vector2d& hip, const HexapodLegAngles& q);

/// The same leg as a SerialChain: X = [position of {B} from the foot; rotation vector of ^A_B R], both
/// in {A}; J in {A} (geometric: angular rows are angular velocity, not rotation-vector rates);
/// R_OA = diag(R_BA, R_BA) so that jointTorques(chain, F in {B}) = J_B^T F.
SerialChain hexapodLegChain(double L, const Eigen::Vector2d& hip, const HexapodLegAngles& q);

/// Natural constraints of a point foot at r (in {B}): N = [-[r]_x, I_3] (3 x 6); N F = 0 <=> n = r x f.
Eigen::Matrix<double, 3, 6> pointFootConstraints(const Eigen::Vector3d& foot);

/// The 3 x 3 map from the force f a leg transmits through its foot to its joint torques,
/// tau = J^T [f; r x f]; singular when the knee is straight or the foot lies on the hip yaw axis.
Eigen::Matrix3d hexapodFootForceToTorque(double L, const Eigen::Vector2d& hip, const HexapodLegAngles& q);

/// The ParallelProblem of section 3.4: n = 6, p = 3, l = 3 (moments in the CFS), design constraints
/// 3.31-3.33 (c = 0).  With include_eq_3_33 = false only 3.31-3.32 are set (s = 2 < r = 3: use
/// distributePseudoInverse).  Throws SingularConfiguration if a leg cannot transmit an arbitrary foot
/// force (knee straight, or foot on the hip yaw axis).
ParallelProblem hexapodTripodProblem(const HexapodGeometry& geometry, const TripodAngles& angles,
                                     bool include_eq_3_33 = true);

enum class DistributionMethod { Square, Partitioned, PseudoInverse };

struct TripodForces {
  std::array<Vector6d, 3> force;          ///< F_i = [f; n] each leg applies to the body, in {B}
  std::array<Eigen::Vector3d, 3> torque;  ///< (tau_k, tau_h1, tau_h2) of each leg (N m), J_i^T F_i
};

/// Distributes the wrench F (6-vector [f; n] in {B}: N, N m) among the three support legs and maps
/// each leg's share to joint torques.
TripodForces hexapodTripodForces(const HexapodGeometry& geometry, const TripodAngles& angles, const Vector6d& F,
                                 DistributionMethod method = DistributionMethod::Partitioned,
                                 bool include_eq_3_33 = true);

}  // namespace vmc
