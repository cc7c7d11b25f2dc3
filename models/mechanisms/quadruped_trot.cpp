#include "models/mechanisms/quadruped_trot.hpp"

#include <cctype>
#include <cmath>

#include "models/parameter_error.hpp"

namespace vmc {

namespace {

void requireFinite(const std::string& field, double value) {
  if (!std::isfinite(value)) throw ParameterError(field, value, "must be a finite number");
}

template <typename Vec>
void requireFiniteVector(const std::string& field, const Vec& v) {
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v(i)))
      throw ParameterError(field, "value " + std::to_string(i + 1) + " of " + std::to_string(v.size()) +
                                      " is not a finite number");
}

bool isFront(Leg leg) { return leg == Leg::FL || leg == Leg::FR; }

/// Relative tolerance below which a factor of det Q counts as zero.
constexpr double kSingularTol = 1e-9;

}  // namespace

void validate(const QuadrupedGeometry& g) {
  requirePositive("a1", g.a1, "m");
  requirePositive("a2", g.a2, "m");
  requireNonNegative("a0", g.a0, "m");
  requireNonNegative("l", g.l, "m");
  requireNonNegative("w", g.w, "m");
  requireNonNegative("h", g.h, "m");
}

std::string legName(Leg leg) {
  switch (leg) {
    case Leg::FL: return "FL";
    case Leg::FR: return "FR";
    case Leg::HL: return "HL";
    case Leg::HR: return "HR";
  }
  return "?";
}

Leg parseLeg(const std::string& text, const std::string& field) {
  std::string t;
  for (char c : text) t += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (t == "FL") return Leg::FL;
  if (t == "FR") return Leg::FR;
  if (t == "HL") return Leg::HL;
  if (t == "HR") return Leg::HR;
  throw ParameterError(field, "unknown leg '" + text + "' (expected FL, FR, HL or HR)");
}

// Eq (2).
int legDelta(Leg leg) { return isFront(leg) ? 1 : -1; }
// Eq (3).
int legLambda(Leg leg) { return (leg == Leg::FL || leg == Leg::HL) ? 1 : -1; }

// Eq (1), as printed. With r = a0 + a1 c1 + a2 c12 (the leg's reach below the roll axis, measured
// in the leg plane) it is the roll rotation R_x(theta0) of the in-plane point
// (-(a1 s1 + a2 s12), 0, -r), shifted by the roll joint's position (delta l, lambda w, -h).
Eigen::Vector3d footPosition(const QuadrupedGeometry& g, Leg leg, const Eigen::Vector3d& q) {
  const double s0 = std::sin(q(0)), c0 = std::cos(q(0));
  const double s1 = std::sin(q(1)), c1 = std::cos(q(1));
  const double s12 = std::sin(q(1) + q(2)), c12 = std::cos(q(1) + q(2));
  const double r = g.a0 + g.a1 * c1 + g.a2 * c12;
  return {-g.a1 * s1 - g.a2 * s12 + legDelta(leg) * g.l,  //
          s0 * r + legLambda(leg) * g.w,                  //
          -c0 * r - g.h};
}

// Derivative of eq (1). Eq (4) as printed has -a0 c1 in entry (1,2): the derivative of
// x = -a1 s1 - a2 s12 with respect to theta1 is -a1 c1 - a2 c12.
Eigen::Matrix3d legJacobian(const QuadrupedGeometry& g, Leg /*leg*/, const Eigen::Vector3d& q) {
  const double s0 = std::sin(q(0)), c0 = std::cos(q(0));
  const double s1 = std::sin(q(1)), c1 = std::cos(q(1));
  const double s12 = std::sin(q(1) + q(2)), c12 = std::cos(q(1) + q(2));
  const double r = g.a0 + g.a1 * c1 + g.a2 * c12;  // y = s0 r + lambda w, z = -c0 r - h
  const double u = g.a1 * s1 + g.a2 * s12;         // u = -dr/dtheta1, x = -u + delta l
  Eigen::Matrix3d J;
  J << 0.0, -g.a1 * c1 - g.a2 * c12, -g.a2 * c12,  //
      c0 * r, -s0 * u, -g.a2 * s0 * s12,            //
      s0 * r, c0 * u, g.a2 * c0 * s12;
  return J;
}

Eigen::Vector3d legGravityTorques(const QuadrupedGeometry& g, const QuadrupedLegMasses& m, Leg leg, const Eigen::Vector3d& q,
                                  const Eigen::Vector3d& gravity_body) {
  // Eq 1 is linear in the link lengths: the centre of link i is the "foot" of the chain whose links
  // are cut at its middle (the hip offsets delta l, lambda w, -h are constant and drop out of J).
  QuadrupedGeometry hip = g, thigh = g, shank = g;
  hip.a0 = 0.5 * g.a0, hip.a1 = 0.0, hip.a2 = 0.0;
  thigh.a1 = 0.5 * g.a1, thigh.a2 = 0.0;
  shank.a2 = 0.5 * g.a2;
  return -(legJacobian(hip, leg, q).transpose() * (m.m0 * gravity_body) +
           legJacobian(thigh, leg, q).transpose() * (m.m1 * gravity_body) +
           legJacobian(shank, leg, q).transpose() * (m.m2 * gravity_body));
}

SerialChain legChain(const QuadrupedGeometry& g, Leg leg, const Eigen::Vector3d& joints) {
  SerialChain chain;
  chain.X = footPosition(g, leg, joints);
  chain.J = legJacobian(g, leg, joints);
  chain.R_OA = Eigen::Matrix3d::Identity();
  return chain;
}

// Eq (17). Rows: x force (6), z force (8), moments about x, y, z of the body origin (9)-(11)
// (T = r_F x f_F + r_H x f_H), constraint (16).
Eigen::Matrix<double, 6, 6> supportMatrix(const Eigen::Vector3d& pf, const Eigen::Vector3d& ph) {
  const double xF = pf(0), yF = pf(1), zF = pf(2), xH = ph(0), yH = ph(1), zH = ph(2);
  Eigen::Matrix<double, 6, 6> Q;
  Q << 1, 0, 0, 1, 0, 0,          //
      0, 0, 1, 0, 0, 1,           //
      0, -zF, yF, 0, -zH, yH,     //
      zF, 0, -xF, zH, 0, -xH,     //
      -yF, xF, 0, -yH, xH, 0,     //
      0, 1, 0, 0, -1, 0;
  return Q;
}

double supportDeterminant(const Eigen::Vector3d& pf, const Eigen::Vector3d& ph) {
  return 2.0 * (pf(1) - ph(1)) * (ph(0) * pf(2) - pf(0) * ph(2));
}

// Right-hand side of eq (17); gravity signs from (6), (8), (12), (14), see the header.
Eigen::Matrix<double, 6, 1> supportRhs(const Eigen::Matrix<double, 5, 1>& wrench, double pitch, double mass,
                                       double g) {
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << wrench(0) - mass * g * std::sin(pitch), wrench(1) + mass * g * std::cos(pitch), wrench(2), wrench(3),
      wrench(4), 0.0;
  return rhs;
}

double pseudoPitch(const Eigen::Vector3d& pf, const Eigen::Vector3d& ph) {
  const double dx = pf(0) - ph(0), dz = pf(2) - ph(2);
  const double s = dx < 0.0 ? -1.0 : 1.0;
  return std::atan2(s * dz, s * dx);  // = atan(dz / dx) for dx != 0
}

TrotSupportResult trotSupport(const QuadrupedGeometry& g, Leg front, Leg hind, const Eigen::Vector3d& joints_front,
                              const Eigen::Vector3d& joints_hind, const Eigen::Matrix<double, 5, 1>& wrench,
                              double pitch, double mass, double gravity) {
  validate(g);
  const bool diagonal = (front == Leg::FL && hind == Leg::HR) || (front == Leg::FR && hind == Leg::HL);
  if (!diagonal)
    throw ParameterError("legs", "support legs " + legName(front) + "," + legName(hind) +
                                     " are not a diagonal pair front,hind (expected FL,HR or FR,HL)");
  requireFiniteVector("joints", joints_front);
  requireFiniteVector("joints", joints_hind);
  requireFiniteVector("wrench", wrench);
  requireFinite("pitch", pitch);
  requireNonNegative("mass", mass, "kg");
  requireNonNegative("g", gravity, "m/s^2");

  TrotSupportResult res;
  res.front = front;
  res.hind = hind;
  res.foot_front = footPosition(g, front, joints_front);
  res.foot_hind = footPosition(g, hind, joints_hind);
  res.q = supportMatrix(res.foot_front, res.foot_hind);
  res.det_q = supportDeterminant(res.foot_front, res.foot_hind);
  res.rhs = supportRhs(wrench, pitch, mass, gravity);
  res.pseudo_pitch = pseudoPitch(res.foot_front, res.foot_hind);
  res.height = -(res.foot_front(2) + res.foot_hind(2)) / 2.0;  // eq (21)

  // det Q = 2 (y_F - y_H)(x_H z_F - x_F z_H): test each factor against its own scale, so that the
  // message names the cause. Reported ratio: sigma_min / sigma_max of Q itself.
  const Eigen::Vector3d& pf = res.foot_front;
  const Eigen::Vector3d& ph = res.foot_hind;
  const double lateral = std::abs(pf(1) - ph(1));
  const double lateral_scale = std::max(pf.norm(), ph.norm());
  const double sagittal = std::abs(ph(0) * pf(2) - pf(0) * ph(2));
  const double sagittal_scale = std::hypot(pf(0), pf(2)) * std::hypot(ph(0), ph(2));
  const auto sigma_ratio = [&res] {
    const Conditioning c = conditioning(res.q, 0.0);
    return c.sigma_max > 0.0 ? c.sigma_min / c.sigma_max : 0.0;
  };
  if (lateral <= kSingularTol * lateral_scale)
    throw SingularConfiguration("support feet at equal lateral position (y_F = y_H): the torso moment about x_b "
                                "and the split f_F,y = f_H,y cannot both be met",
                                sigma_ratio());
  if (sagittal <= kSingularTol * sagittal_scale)
    throw SingularConfiguration("support feet collinear with the body origin in the x_b-z_b plane "
                                "(x_H z_F = x_F z_H)",
                                sigma_ratio());

  res.ground_forces = res.q.partialPivLu().solve(res.rhs);  // eq (18)
  // Eq (19): the feet push on the ground with -f (reaction), tau = J^T (-f) per leg (eq (5)).
  res.torques.head<3>() = -legJacobian(g, front, joints_front).transpose() * res.ground_forces.head<3>();
  res.torques.tail<3>() = -legJacobian(g, hind, joints_hind).transpose() * res.ground_forces.tail<3>();
  return res;
}

}  // namespace vmc
