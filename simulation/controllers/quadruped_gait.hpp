#pragma once
// The trot state machine of Zhang et al. 2016, section 5 and Figure 6, on the foot switches alone.
//
// Diagonal pairs: A = (FL, HR), B = (FR, HL). The robot starts standing on four legs (STAND); after
// stand_time the pair A lifts and swings while B supports, the swing clock t starting at 0. Touchdowns
// are not looked at until t > 3/4 T_f (the feet have reached their landing x, y and descend
// vertically, eqs 29-30). After that a swing foot whose switch closes has landed: it stops and holds
// where it is (the brief three-leg support, TOUCHDOWN_A), the other pair still supporting. When both
// swing feet have landed, t is reset and the pairs exchange roles: A supports, B swings (SWING_B, and
// TOUCHDOWN_B), and so on. Both feet landing in the same sample goes straight to the next swing.
// Nothing here depends on time beyond t: a late touchdown (Figure 4's D3) simply waits.

#include <array>
#include <string>

#include "models/mechanisms/quadruped_trot.hpp"

namespace vmc {

enum class TrotPhase : int { kStand = 0, kSwingA = 1, kTouchdownA = 2, kSwingB = 3, kTouchdownB = 4 };
std::string trotPhaseName(TrotPhase p);

enum class LegRole { kSupport, kSwing, kLanded };

class TrotGait {
 public:
  /// swing_time: T_f (s); stand_time: the initial four-leg stand (s, >= 0).
  TrotGait(double swing_time_s, double stand_time_s);

  /// Advances at a sample time with the four foot switches (FL, FR, HL, HR). Returns true when the
  /// phase changed (a touchdown or a pair switch).
  bool update(double t_s, const std::array<bool, 4>& contact);

  TrotPhase phase() const { return phase_; }
  /// The swing clock t of eqs 29-30 at time t_s (0 at the latest pair switch).
  double swingTime(double t_s) const { return t_s - swing_start_s_; }
  bool standing() const { return phase_ == TrotPhase::kStand; }
  /// The pair that swings now (A before the first swing); the other one supports.
  std::array<Leg, 2> swingPair() const;
  std::array<Leg, 2> supportPair() const;
  LegRole role(Leg leg) const;
  /// True in the sample where the pairs switched (or the first swing began): new swings start.
  bool switchedAt(double t_s) const { return t_s == swing_start_s_ && phase_ != TrotPhase::kStand; }
  /// Pair switches so far (each one a trot step).
  int steps() const { return steps_; }

  static std::array<Leg, 2> pairA() { return {Leg::FL, Leg::HR}; }
  static std::array<Leg, 2> pairB() { return {Leg::FR, Leg::HL}; }

 private:
  bool swingingA() const { return phase_ == TrotPhase::kSwingA || phase_ == TrotPhase::kTouchdownA; }
  void beginSwing(double t_s, bool pair_a);

  double swing_time_s_, stand_time_s_;
  TrotPhase phase_ = TrotPhase::kStand;
  double swing_start_s_ = 0.0;
  std::array<bool, 4> landed_{false, false, false, false};
  int steps_ = 0;
};

}  // namespace vmc
