#pragma once
// The units of a joint: a linear joint moves in m under forces in N, a rotary one turns in rad
// under torques in N m, so a stiffness is N/m or N m/rad and an inertia kg or kg m^2. Reports, CSV
// headers and plot labels take their units from here.

#include <string>
#include <vector>

namespace vmc {

enum class JointKind { linear, rotary };

struct JointUnits {
  std::string position, effort, stiffness, damping, inertia;  ///< "m", "N", "N/m", "N s/m", "kg"
  std::string compliance;      ///< CL's unit: position per effort, "m/N"
  std::string impulse_response;  ///< CL's impulse response: "m/(N s)"
  std::string csv_suffix;      ///< for CSV column names: "m_per_N", "rad_per_Nm"
};

JointUnits jointUnits(JointKind kind);
/// The units shared by every joint, or "N/m | N m/rad"-style alternatives where the kinds are mixed.
JointUnits jointUnits(const std::vector<JointKind>& kinds);
/// "linear" or "rotary".
std::string jointKindName(JointKind kind);

}  // namespace vmc
