#include "simulation/controllers/controller_description.hpp"

#include <algorithm>
#include <cmath>

namespace vmc {

namespace {
/// Index of the segment [t_i, t_i+1] holding t (times ascending, at least two).
size_t segment(const std::vector<double>& times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const size_t i = static_cast<size_t>(it - times.begin());
  return std::clamp<size_t>(i, 1, times.size() - 1) - 1;
}
}  // namespace

double TimeFunction::at(double t) const {
  switch (kind) {
    case Kind::kConstant: return value;
    case Kind::kRamp:
      if (t <= t0_s) return from;
      if (t >= t1_s) return to;
      return from + (to - from) * (t - t0_s) / (t1_s - t0_s);
    case Kind::kSinusoid: return mean + amplitude * std::sin(2.0 * M_PI * t / period_s + phase_rad);
    case Kind::kPiecewiseLinear: {
      if (times_s.size() == 1 || t <= times_s.front()) return values.front();
      if (t >= times_s.back()) return values.back();
      const size_t i = segment(times_s, t);
      return values[i] + (values[i + 1] - values[i]) * (t - times_s[i]) / (times_s[i + 1] - times_s[i]);
    }
  }
  return value;
}

double TimeFunction::rate(double t) const {
  switch (kind) {
    case Kind::kConstant: return 0.0;
    case Kind::kRamp: return t > t0_s && t < t1_s ? (to - from) / (t1_s - t0_s) : 0.0;
    case Kind::kSinusoid: return amplitude * 2.0 * M_PI / period_s * std::cos(2.0 * M_PI * t / period_s + phase_rad);
    case Kind::kPiecewiseLinear: {
      if (times_s.size() == 1 || t <= times_s.front() || t >= times_s.back()) return 0.0;
      const size_t i = segment(times_s, t);
      return (values[i + 1] - values[i]) / (times_s[i + 1] - times_s[i]);
    }
  }
  return 0.0;
}

bool isRotational(VirtualAxis a) { return a == VirtualAxis::kRoll || a == VirtualAxis::kPitch || a == VirtualAxis::kYaw; }

std::string axisName(VirtualAxis a) {
  switch (a) {
    case VirtualAxis::kX: return "x";
    case VirtualAxis::kY: return "y";
    case VirtualAxis::kZ: return "z";
    case VirtualAxis::kRoll: return "roll";
    case VirtualAxis::kPitch: return "pitch";
    case VirtualAxis::kYaw: return "yaw";
  }
  return "?";
}

}  // namespace vmc
