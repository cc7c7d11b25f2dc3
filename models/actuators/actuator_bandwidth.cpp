#include "models/actuators/actuator_bandwidth.hpp"

#include <cmath>

#include "lti/on_axis_polynomials.hpp"

namespace vmc {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double forceBandwidthRadS(const TransferFunction& G) {
  const Polynomial num2 = squaredMagnitudeOnAxis(G.num()), den2 = squaredMagnitudeOnAxis(G.den());
  const Polynomial excess = num2 - 0.5 * den2;  // > 0 where |G| > 1/sqrt(2)
  if (!(std::abs(G.dcGain()) > std::sqrt(0.5))) return 0.0;
  const std::vector<double> x = positiveRealRoots(excess);
  if (x.empty()) return HUGE_VAL;
  return std::sqrt(x.back());
}

SeaEquivalent seaEquivalent(const ActuatorModel& a) {
  SeaEquivalent e;
  e.force_bandwidth_rad_s = forceBandwidthRadS(a.G);
  e.force_bandwidth_hz = e.force_bandwidth_rad_s / (2.0 * kPi);
  const ActuatorModel::CommonDenominator c = a.commonDenominator();
  if (c.den.degree() == 2 && c.den[0] > 0.0 && c.den[2] > 0.0) {
    e.second_order = true;
    e.wn_rad_s = std::sqrt(c.den[0] / c.den[2]);
    e.zn = c.den[1] / (2.0 * e.wn_rad_s * c.den[2]);
  }
  if (a.Z.relativeDegree() == 0 && a.Z.num().degree() >= 0)
    e.ks_n_per_m = -a.Z.num()[a.Z.num().degree()] / a.Z.den()[a.Z.den().degree()];
  return e;
}

}  // namespace vmc
