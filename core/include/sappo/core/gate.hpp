// SAPPO localization core: the last fix, and the gate it sets (seed §11.1.2).
//
// A robot cannot have moved farther than its top speed allows since its last fix: a reading
// whose range disagrees with that by more is gated, and of two roots the last fix may pick
// the one the robot can have reached. A last fix can be wrong too (locked onto an echo's
// solution): cycle after cycle of readings that outvote it, or of readings shorter than it
// allows (nothing arrives before the direct path), and it is forgotten.
#pragma once

#include "sappo/core/geometry.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/trilateration.hpp"

namespace sappo::core {

// How a reading's range sits against the last fix's gate.
enum class GateVerdict : uint8_t {
  kPass,   // within reach (or no recent last fix to judge it by)
  kShort,  // shorter than the robot can be from its beacon: evidence against the last fix
  kLong,   // longer: an echo or a late detection, most likely
};

template <class T>
class LastFix {
 public:
  bool has() const { return has_; }
  Vec2<T> position() const { return position_; }
  T t_s() const { return t_s_; }
  int room() const { return room_; }
  T uncertainty_m() const { return uncertainty_m_; }  // 3σ of the last fix

  // The gate: whether a centre-to-centre `range_m` of the beacon at `beacon` is within the
  // robot's reach of the last fix at t_s (its speed, the margin and the fix's own 3σ).
  GateVerdict judge(T range_m, Vec2<T> beacon, T t_s, const GateOptions<T>& o) const {
    if (!(has_ && o.max_speed_mps >= T(0) && t_s - t_s_ <= o.fix_expiry_s)) return GateVerdict::kPass;
    // |range − |last − beacon|| > allowed, on squares (no square root per reading).
    const T predicted2 = squared_norm(position_ - beacon);
    const T dt = t_s > t_s_ ? t_s - t_s_ : T(0);
    const T allowed = allowance(dt, o);
    const T hi = range_m + allowed;
    const T lo = range_m - allowed;
    if (predicted2 > hi * hi) return GateVerdict::kShort;
    if (lo > T(0) && predicted2 < lo * lo) return GateVerdict::kLong;
    return GateVerdict::kPass;
  }

  // How far the robot may be from the last fix `dt` after it: its speed, the margin, and the
  // last fix's own 3σ.
  T allowance(T dt, const GateOptions<T>& o) const { return o.max_speed_mps * dt + o.gate_margin_m + uncertainty_m_; }

  // Whether the last fix is recent enough to say where the robot is at `now_s` (gating on).
  bool recent(T now_s, const GateOptions<T>& o) const {
    if (!has_) return false;
    const T dt = now_s > t_s_ ? now_s - t_s_ : T(0);
    return o.max_speed_mps >= T(0) && dt <= o.fix_expiry_s && o.max_speed_mps * dt <= T(0.5);
  }

  T distance2(Vec2<T> p) const { return squared_norm(p - position_); }

  // Which of two positions the last fix picks: the nearer one, when the other is farther than
  // the robot can have moved since (with gating off, always the nearer). -1: it cannot tell.
  int picks(Vec2<T> p0, Vec2<T> p1, T now_s, const GateOptions<T>& o) const {
    if (!has_) return -1;
    const T d0 = distance2(p0), d1 = distance2(p1);
    const int nearer = d1 < d0 ? 1 : 0;
    if (o.max_speed_mps < T(0)) return nearer;
    if (!recent(now_s, o)) return -1;
    const T dt = now_s > t_s_ ? now_s - t_s_ : T(0);
    const T allowed = o.max_speed_mps * dt + o.gate_margin_m;
    return (nearer ? d0 : d1) > allowed * allowed ? nearer : -1;
  }

  // Whether p is where the robot can be at `now_s`, given a recent last fix and its top speed.
  bool within_reach(Vec2<T> p, T now_s, const GateOptions<T>& o) const {
    if (!recent(now_s, o)) return true;
    const T dt = now_s > t_s_ ? now_s - t_s_ : T(0);
    const T allowed = o.max_speed_mps * dt + o.gate_margin_m;
    return distance2(p) <= allowed * allowed;
  }

  // A usable fix at t_s becomes the last fix.
  void remember(Vec2<T> p, const Sym2<T>& covariance, int room, T t_s) {
    has_ = true;
    position_ = p;
    uncertainty_m_ = covariance.three_sigma();
    t_s_ = t_s;
    room_ = room;
    rejected_cycles_ = 0;
  }

  void forget() {
    has_ = false;
    room_ = -1;
    rejected_cycles_ = 0;
    outvoted_cycles_ = 0;
  }

  // After each cycle with `gated` readings gated (`short_gated` of them short) and `used`
  // used: whether such cycles have now outvoted the last fix reset_after_outvoted_cycles
  // times in a row, so that it must be forgotten.
  bool outvoted(int gated, int used, int short_gated, const GateOptions<T>& o) {
    if ((gated >= 2 && gated > used) || short_gated > 0) return ++outvoted_cycles_ >= o.reset_after_outvoted_cycles;
    outvoted_cycles_ = 0;
    return false;
  }

  // After a cycle without a usable fix: whether it gated enough to count against the last fix
  // and has now done so reset_after_rejected_cycles times since the last usable fix.
  bool rejected(int gated, int short_gated, const GateOptions<T>& o) {
    return (gated >= 2 || short_gated > 0) && ++rejected_cycles_ >= o.reset_after_rejected_cycles;
  }

 private:
  bool has_ = false;
  Vec2<T> position_;
  T t_s_ = T(0);
  T uncertainty_m_ = T(0);
  int room_ = -1;
  int rejected_cycles_ = 0;
  int outvoted_cycles_ = 0;
};

}  // namespace sappo::core
