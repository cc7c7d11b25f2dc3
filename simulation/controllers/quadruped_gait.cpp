#include "simulation/controllers/quadruped_gait.hpp"

#include "models/parameter_error.hpp"

namespace vmc {

std::string trotPhaseName(TrotPhase p) {
  switch (p) {
    case TrotPhase::kStand: return "STAND";
    case TrotPhase::kSwingA: return "SWING_A";
    case TrotPhase::kTouchdownA: return "TOUCHDOWN_A";
    case TrotPhase::kSwingB: return "SWING_B";
    case TrotPhase::kTouchdownB: return "TOUCHDOWN_B";
  }
  return "?";
}

TrotGait::TrotGait(double swing_time_s, double stand_time_s) : swing_time_s_(swing_time_s), stand_time_s_(stand_time_s) {
  requirePositive("swing_time", swing_time_s, "s");
  requireNonNegative("stand_time", stand_time_s, "s");
}

std::array<Leg, 2> TrotGait::swingPair() const { return phase_ == TrotPhase::kSwingB || phase_ == TrotPhase::kTouchdownB ? pairB() : pairA(); }
std::array<Leg, 2> TrotGait::supportPair() const { return phase_ == TrotPhase::kSwingB || phase_ == TrotPhase::kTouchdownB ? pairA() : pairB(); }

LegRole TrotGait::role(Leg leg) const {
  if (phase_ == TrotPhase::kStand) return LegRole::kSupport;
  for (Leg l : swingPair())
    if (l == leg) return landed_[static_cast<int>(leg)] ? LegRole::kLanded : LegRole::kSwing;
  return LegRole::kSupport;
}

void TrotGait::beginSwing(double t_s, bool pair_a) {
  phase_ = pair_a ? TrotPhase::kSwingA : TrotPhase::kSwingB;
  swing_start_s_ = t_s;
  landed_ = {false, false, false, false};
}

bool TrotGait::update(double t_s, const std::array<bool, 4>& contact) {
  const TrotPhase before = phase_;
  if (phase_ == TrotPhase::kStand) {
    if (t_s >= stand_time_s_) beginSwing(t_s, true);
    return phase_ != before;
  }
  // Figure 6: touchdowns count only once the feet descend vertically (t > 3/4 T_f).
  if (swingTime(t_s) <= 0.75 * swing_time_s_) return false;
  int down = 0;
  for (Leg l : swingPair()) {
    bool& landed = landed_[static_cast<int>(l)];
    landed = landed || contact[static_cast<int>(l)];
    down += landed;
  }
  if (down == 2) {
    ++steps_;
    beginSwing(t_s, !swingingA());
  } else if (down == 1) {
    phase_ = swingingA() ? TrotPhase::kTouchdownA : TrotPhase::kTouchdownB;
  }
  return phase_ != before;
}

}  // namespace vmc
