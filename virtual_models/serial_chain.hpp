#pragma once
// One serial path between a reaction frame {A} and an action frame {B}, seen from a reference
// frame {O} (thesis sections 2.1-2.4), and what a designer asks of it: torques, admissibility,
// singularity.
//
// A mechanism model (models/mechanisms) evaluates its closed-form kinematics into a SerialChain;
// everything here is generic linear algebra on that snapshot.

#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace vmc {

struct SerialChain {
  Eigen::VectorXd X;     ///< ^A_B X: generalized displacement of {B} from {A}, in {A} (m, rad)
  Eigen::MatrixXd J;     ///< ^A_B J = d X / d Theta (2.2), rows = generalized coordinates
  Eigen::MatrixXd R_OA;  ///< rotation {A} -> {O} acting on generalized vectors (identity: {A} parallel to {O})

  /// ^O(^A_B J) = ^O_A R ^A_B J, so that tau = ^O(J)^T ^O F (2.7, with ^A_O R = (^O_A R)^T).
  Eigen::MatrixXd jacobianInO() const { return R_OA * J; }
};

/// tau = ^A_B J^T ^A_O R ^O F  (eq 2.7).  force_in_O is the generalized force on {B} from {A}.
Eigen::VectorXd jointTorques(const SerialChain& chain, const Eigen::VectorXd& force_in_O);

/// Section 2.4: a generalized force is admissible when it lies in the row space of ^O(J)^T, i.e.
/// the column space of ^O(J); the part in the null space of ^O(J)^T produces no torque and is lost.
struct Admissibility {
  bool admissible = false;
  Eigen::VectorXd realised;   ///< projection of F on the column space of ^O J
  Eigen::VectorXd lost;       ///< F - realised: no joint torque results from it
  double lost_fraction = 0.0; ///< |lost| / |F| (0 for F = 0)
};
Admissibility admissibility(const Eigen::MatrixXd& jacobian_in_o, const Eigen::VectorXd& force_in_O,
                            double rel_tol = 1e-9);

/// Singular values of a force-to-torque (or velocity) map and whether it has lost rank.
struct Conditioning {
  double sigma_min = 0.0, sigma_max = 0.0;
  int rank = 0;
  bool singular = false;  ///< sigma_min <= rel_tol * sigma_max (or a zero map)
};
Conditioning conditioning(const Eigen::MatrixXd& map, double rel_tol = 1e-9);

/// Thrown where a configuration makes a requested map singular; the message names the
/// configuration in the mechanism's terms ("left knee fully extended"), never a bare NaN.
class SingularConfiguration : public std::domain_error {
 public:
  /// sigma_ratio < 0: not reported (the singularity was detected in closed form).
  explicit SingularConfiguration(const std::string& name, double sigma_ratio = -1.0)
      : std::domain_error("singular configuration: " + name +
                          (sigma_ratio >= 0.0 ? " (sigma_min/sigma_max = " + std::to_string(sigma_ratio) + ")" : "")),
        name_(name) {}
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

}  // namespace vmc
