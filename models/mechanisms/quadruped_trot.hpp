#pragma once
// Support-phase virtual model of a trotting quadruped: Zhang, Rong, Li, Chai, Li, "Control of the
// quadrupedal trotting based on virtual model", Robot (机器人) 38(1), 2016, sections 2 and 3.
//
// Body frame {O_b} at the torso's geometric centre (= its centre of mass): x_b forward, z_b up,
// perpendicular to the torso plane, y_b = z_b x x_b (to the left). SI units, angles in rad.
//
// Each leg has a roll (abduction) hip joint theta0 about x_b, a pitch hip joint theta1 and a pitch
// knee joint theta2 (both about the rotated y axis). All legs use the same joint convention; they
// differ only in the hip offsets (delta l, lambda w, -h) of eqs (1)-(3).
//
// During trot the two diagonal support feet F (front) and H (hind) carry the torso. Eq (17)
// relates the ground reaction forces on the feet to the virtual wrench on the torso, closed by the
// extra constraint (16) f_F,y = f_H,y; eq (19) maps them to joint torques.
//
// Deviations from the printed paper (each derived and checked in tests/mechanisms/quadruped_trot_test.cpp):
//  * eq (4), entry (1,2): printed dx/dtheta1 = -a0 c1 - a2 c12; differentiating eq (1) gives
//    -a1 c1 - a2 c12 (a0 is a typo for a1). The other entries agree with eq (1) (row 2 of the print
//    has lost a column separator: its entries are c0 (a0 + a1 c1 + a2 c12), -s0 (a1 s1 + a2 s12),
//    -a2 s0 s12).
//  * eq (9): printed "... - f_F,y z_F - f_F,y z_H"; the moment about x_b of the hind force is
//    -f_H,y z_H (T = r_F x f_F + r_H x f_H). Row 3 of eq (17), which is what is implemented, is right.
//  * eq (15), row 4: printed "0, -z_F y_F, 0, -z_H y_H, 0, 0" has lost two separators; it reads
//    (0, -z_F, y_F, 0, -z_H, y_H) as in eq (17). (Eq (15) is only used to argue rank deficiency.)
//  * appendix eq (38) calls the matrix P^-1; it is Q^-1. Its entries (39)-(68) were checked
//    symbolically against the inverse of eq (17) and are correct; the code solves Q f = rhs with an
//    LU factorisation instead of the closed form, and the tests compare it with the closed form.
//  * gravity, eqs (12)-(14): consistent with the frame. With pitch phi_y a right-handed rotation
//    about y_b (phi_y > 0: nose down), gravity in {O_b} is R_y(phi_y)^T (0, 0, -M g) =
//    (M g sin phi_y, 0, -M g cos phi_y), which is (12)-(14). Eqs (6), (8) give
//    f_F,x + f_H,x = F_x - G_x = F_x - M g sin phi_y and f_F,z + f_H,z = F_z + M g cos phi_y:
//    the printed right-hand side of (17) is used unchanged. Gravity acts at the origin, so it adds
//    no moment. F and T are the net wrench on the torso (ground forces + gravity).

#include <string>

#include <Eigen/Dense>

#include "virtual_models/serial_chain.hpp"

namespace vmc {

/// Table 1 of the paper (SCalf hydraulic quadruped). Every value may be overridden.
struct QuadrupedGeometry {
  double l = 0.45;   ///< half the distance between front and hind roll hip joints (m)
  double w = 0.175;  ///< half the distance between left and right roll hip joints (m)
  double h = 0.1;    ///< vertical distance from the torso centre of mass down to the roll hip joints (m)
  double a0 = 0.05;  ///< hip link, roll joint to pitch hip joint (m)
  double a1 = 0.3;   ///< thigh link (m)
  double a2 = 0.3;   ///< shank link (m)
};

/// Table 1: torso mass M (kg). Link masses (m0 = 2, m1 = 4, m2 = 4 kg) are neglected by the
/// support model of section 3.1 and therefore not used here.
constexpr double kZhangTorsoMassKg = 100.0;

/// Throws ParameterError unless a1, a2 > 0 and a0, l, w, h >= 0 (all finite).
void validate(const QuadrupedGeometry& g);

enum class Leg { FL, FR, HL, HR };

/// "FL", "FR", "HL", "HR".
std::string legName(Leg leg);
/// Parses "FL"/"FR"/"HL"/"HR" (case-insensitive); throws ParameterError(field) otherwise.
Leg parseLeg(const std::string& text, const std::string& field = "legs");

/// Eq (2): delta = +1 for front legs, -1 for hind legs.
int legDelta(Leg leg);
/// Eq (3): lambda = +1 for left legs, -1 for right legs.
int legLambda(Leg leg);

/// Eq (1): foot position (x, y, z) in {O_b}; joints = (theta0, theta1, theta2) in rad.
Eigen::Vector3d footPosition(const QuadrupedGeometry& g, Leg leg, const Eigen::Vector3d& joints);

/// d footPosition / d joints, derived from eq (1) (eq (4) with the (1,2) entry corrected, see above).
/// Does not depend on the leg (the offsets are constant), the argument is kept for symmetry.
Eigen::Matrix3d legJacobian(const QuadrupedGeometry& g, Leg leg, const Eigen::Vector3d& joints);

/// Table 1's leg link masses (kg), each centre of mass at its link's middle (section 2).
struct QuadrupedLegMasses {
  double m0 = 2.0;  ///< hip link
  double m1 = 4.0;  ///< thigh
  double m2 = 4.0;  ///< shank
};

/// Joint torques that hold one leg's links against gravity with the torso fixed (the leg masses the
/// support model of section 3.1 neglects): tau = -sum_i J_i^T m_i g_B, g_B gravity in {O_b} (m/s^2),
/// J_i the Jacobian of link i's centre of mass - eq 1 and its derivative with the chain cut at the
/// link's middle (a0/2; a0 + a1/2; a0 + a1 + a2/2).
Eigen::Vector3d legGravityTorques(const QuadrupedGeometry& g, const QuadrupedLegMasses& m, Leg leg, const Eigen::Vector3d& joints,
                                  const Eigen::Vector3d& gravity_body_m_s2);

/// The leg as a serial chain from the torso {A} = {O_b} to the foot {B}: X = foot position,
/// J = legJacobian, R_OA = I. jointTorques(chain, f_foot) = J^T f_foot is eq (5), with f_foot the
/// force the foot exerts on the ground (= minus the ground reaction).
SerialChain legChain(const QuadrupedGeometry& g, Leg leg, const Eigen::Vector3d& joints);

/// Eq (17): the 6x6 matrix Q acting on (f_F,x, f_F,y, f_F,z, f_H,x, f_H,y, f_H,z).
Eigen::Matrix<double, 6, 6> supportMatrix(const Eigen::Vector3d& foot_front, const Eigen::Vector3d& foot_hind);
/// det Q = 2 (y_F - y_H)(x_H z_F - x_F z_H) (closed form, printed after eq (17)).
double supportDeterminant(const Eigen::Vector3d& foot_front, const Eigen::Vector3d& foot_hind);

/// Eq (17) right-hand side: (F_x - M g sin phi_y, F_z + M g cos phi_y, T_x, T_y, T_z, 0).
/// wrench = (F_x, F_z, T_x, T_y, T_z) in N and N m.
Eigen::Matrix<double, 6, 1> supportRhs(const Eigen::Matrix<double, 5, 1>& wrench, double pitch_rad, double mass_kg,
                                       double g = 9.81);

struct TrotSupportResult {
  Leg front = Leg::FL, hind = Leg::HR;
  Eigen::Vector3d foot_front, foot_hind;      ///< eq (1), in {O_b} (m)
  Eigen::Matrix<double, 6, 6> q;              ///< eq (17)
  double det_q = 0.0;                         ///< 2 (y_F - y_H)(x_H z_F - x_F z_H)
  Eigen::Matrix<double, 6, 1> rhs;            ///< eq (17) right-hand side
  Eigen::Matrix<double, 6, 1> ground_forces;  ///< eq (18): ground on feet (f_F; f_H) in {O_b} (N)
  Eigen::Matrix<double, 6, 1> torques;        ///< eq (19): (tau_F0..2, tau_H0..2) (N m)
  double pseudo_pitch = 0.0;                  ///< eq (20), psi_y (rad)
  double height = 0.0;                        ///< eq (21), h = -(z_F + z_H) / 2 (m)
};

/// Eqs (1), (4), (16)-(21) for one diagonal support pair (FL+HR or FR+HL; else ParameterError
/// "legs"). Throws ParameterError for a negative mass or g, non-finite inputs or bad geometry, and
/// SingularConfiguration where det Q ~ 0: y_F = y_H, or both feet on one line through the body
/// origin in the x_b-z_b plane (x_H z_F = x_F z_H).
TrotSupportResult trotSupport(const QuadrupedGeometry& g, Leg front, Leg hind, const Eigen::Vector3d& joints_front,
                              const Eigen::Vector3d& joints_hind, const Eigen::Matrix<double, 5, 1>& wrench,
                              double pitch_rad, double mass_kg, double gravity = 9.81);

/// Eq (20): psi_y = atan((z_F - z_H) / (x_F - x_H)), exactly as printed (range (-pi/2, pi/2)),
/// evaluated as atan2(s dz, s dx) with s = sign(dx) so that x_F = x_H gives +-pi/2 (or 0 when the
/// feet coincide) instead of a NaN from 0/0.
double pseudoPitch(const Eigen::Vector3d& foot_front, const Eigen::Vector3d& foot_hind);

}  // namespace vmc
