#pragma once
// Static virtual actuator saturation (thesis section 6.1): with joint torque limits |tau_i| <= tau_max_i
// and a configuration's force-to-torque map tau = T F (after natural and design constraints), the
// realisable virtual forces form the polytope {F : |T F| <= tau_max}.

#include <vector>

#include <Eigen/Dense>

namespace vmc {

/// The largest alpha >= 0 with |T (alpha u)| <= tau_max componentwise: alpha = min_i tau_max_i / |(T u)_i|.
/// +inf when no joint is loaded by u (T u = 0): near a singularity the limit grows without bound.
double largestForceAlong(const Eigen::MatrixXd& torque_map, const Eigen::VectorXd& tau_max,
                         const Eigen::VectorXd& direction);

/// Vertices of the polytope for an invertible square T: T^-1 applied to the 2^m sign patterns of tau_max.
std::vector<Eigen::VectorXd> forcePolytopeVertices(const Eigen::MatrixXd& torque_map, const Eigen::VectorXd& tau_max);

}  // namespace vmc
