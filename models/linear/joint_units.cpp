#include "models/linear/joint_units.hpp"

namespace vmc {

JointUnits jointUnits(JointKind kind) {
  if (kind == JointKind::rotary)
    return {"rad", "N m", "N m/rad", "N m s/rad", "kg m^2", "rad/(N m)", "rad/(N m s)", "rad_per_Nm"};
  return {"m", "N", "N/m", "N s/m", "kg", "m/N", "m/(N s)", "m_per_N"};
}

JointUnits jointUnits(const std::vector<JointKind>& kinds) {
  bool linear = kinds.empty(), rotary = false;
  for (JointKind k : kinds) (k == JointKind::rotary ? rotary : linear) = true;
  if (!rotary) return jointUnits(JointKind::linear);
  if (!linear) return jointUnits(JointKind::rotary);
  const JointUnits a = jointUnits(JointKind::linear), b = jointUnits(JointKind::rotary);
  const auto both = [](const std::string& x, const std::string& y) { return x + " | " + y; };
  return {both(a.position, b.position), both(a.effort, b.effort), both(a.stiffness, b.stiffness),
          both(a.damping, b.damping),   both(a.inertia, b.inertia), both(a.compliance, b.compliance),
          both(a.impulse_response, b.impulse_response), "mixed"};
}

std::string jointKindName(JointKind kind) { return kind == JointKind::rotary ? "rotary" : "linear"; }

}  // namespace vmc
