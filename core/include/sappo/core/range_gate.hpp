// SAPPO localization core: the range gate, one per beacon (not in the seed).
//
// Each beacon's horizontal range is tracked on range and rate (filters.hpp's RangeTracker):
// a reading much later than the track predicts is a late detection or an echo, one much
// earlier cannot be (nothing beats the direct path) unless the track is what is wrong. The
// gate judges each reading against its track (TrackOptions), restarts the track when the
// readings agree with each other and not with it, and starts it only from readings that agree.
#pragma once

#include "sappo/core/filters.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/readings.hpp"
#include "sappo/core/scalar.hpp"

namespace sappo::core {

template <class T>
class RangeGate {
 public:
  void set_gains(T alpha, T beta) { tracker_.set_gains(alpha, beta); }
  const RangeTracker<T>& tracker() const { return tracker_; }

  // Forgets the track and the readings behind it.
  void reset() {
    raw_count_ = 0;
    raw_next_ = 0;
    gated_in_row_ = 0;
    tracker_.reset();
  }

  // Every reading that reaches the gate, before it is judged: the last three are what a
  // track (re)starts from. A reading more than max_gap_s after the one before starts a new
  // run: a median across the gap would take a range of a robot that has moved since (after a
  // second of gated echoes, 0.3 m stale: a fix 0.4 m off).
  void remember(T horizontal, T t_s, T max_gap_s) {
    if (raw_count_ > 0 && t_s - raw_t_[(raw_next_ + 2) % 3] > max_gap_s) {
      raw_count_ = 0;
      raw_next_ = 0;
    }
    raw_[raw_next_] = horizontal;
    raw_t_[raw_next_] = t_s;
    raw_next_ = (raw_next_ + 1) % 3;
    if (raw_count_ < 3) ++raw_count_;
  }

  // Judges *reading (remembered first) at t_s: kUsed, kOffTrack (rejected) or kUntracked
  // (held until the track can start); `frequent`: the cycles come often enough to hold
  // readings. A (re)start may replace *reading by what the track passes on to the fix
  // (start_reading()), and sets *restarted when the range filter behind the gate must start
  // again too.
  ReadingStatus judge(T* reading, T t_s, bool frequent, const LocalizerOptions<T>& o, bool* restarted) {
    const T horizontal = *reading;
    const bool gating = o.gate_late_sigmas > T(0) || o.gate_early_sigmas > T(0);
    if (tracker_.count() == 0) {
      if (!gating || !o.hold_until_tracked || !frequent) {
        tracker_.start(horizontal, t_s);
        new_readings_ = o.motion_new_track_readings;
        return ReadingStatus::kUsed;
      }
      // One reading alone cannot be judged (one in ten is late): while cycles come often,
      // start from the median of the first three, and hold them until then.
      if (raw_count_ < 3 || !raw_agree(o)) return ReadingStatus::kUntracked;
      const T median = median3(raw_);
      tracker_.start(median, t_s, 3);
      *reading = start_reading(median, horizontal, t_s, o);
      new_readings_ = o.motion_new_track_readings;
      return ReadingStatus::kUsed;
    }
    const bool gate = gating && tracker_.count() >= o.gate_after;
    if (gate) {
      const T innovation = horizontal - tracker_.predict(t_s);
      const bool late = o.gate_late_sigmas > T(0) && innovation > o.gate_late_sigmas * o.sigma_range_m;
      const bool early = o.gate_early_sigmas > T(0) && -innovation > o.gate_early_sigmas * o.sigma_range_m;
      if (late || early) {
        // A run of rejections on one side (positive: late, negative: early).
        gated_in_row_ = late ? (gated_in_row_ > 0 ? gated_in_row_ + 1 : 1) : (gated_in_row_ < 0 ? gated_in_row_ - 1 : -1);
        if ((late ? gated_in_row_ < o.gate_restart_after_late : -gated_in_row_ < o.gate_restart_after) ||
            (raw_count_ >= 3 && !raw_agree(o))) {
          return ReadingStatus::kOffTrack;
        }
        // The readings agree with each other and not with the tracker: it is the tracker
        // that is wrong (the robot turned, or it started on a bad reading). Start again from
        // the median of the last three.
        const T median = raw_count_ >= 3 ? median3(raw_) : horizontal;
        *restarted = true;
        tracker_.start(median, t_s, o.hold_until_tracked && frequent ? 3 : 1);
        gated_in_row_ = 0;
        // Nothing arrives early: a track restarted on early readings is as good as ever.
        new_readings_ = late ? o.motion_new_track_readings : 0;
        *reading = start_reading(median, horizontal, t_s, o);
        return ReadingStatus::kUsed;
      }
    }
    // An early run goes on through readings that pass but are early too: nothing arrives
    // early, so they say the same as the rejected ones (the tracker is too long).
    if (!(gate && gated_in_row_ < 0 && horizontal < tracker_.predict(t_s))) gated_in_row_ = 0;
    T z = horizontal;
    if (gate && o.track_late_clip_sigmas > T(0)) {
      const T most = tracker_.predict(t_s) + o.track_late_clip_sigmas * o.sigma_range_m;
      if (z > most) z = most;
    }
    tracker_.update(z, t_s);
    return ReadingStatus::kUsed;
  }

  // Whether the reading just used belongs to a new track (kMotion trusts it less): true for
  // the first motion_new_track_readings readings after a (re)start.
  bool take_new_track() {
    const bool fresh = new_readings_ > 0;
    if (new_readings_ > 0) --new_readings_;
    return fresh;
  }

 private:
  // start_reading(): how near the line of its two readings before a track's (re)start the
  // cycle's own reading must lie to count as exact. Exact flights lie on it to a millimetre
  // (a range's curve over three bursts at 1 m/s, 0.93 m from its beacon, the nearest it
  // hears); noisy ones scatter 2.4σ (1σ) about it, and one in twelve lies that near.
  static constexpr double kStartOnLineSigmas = 0.25;

  // Whether the last three readings agree: within the gate's width of each other and what the
  // robot can have moved between the first and the last. Echoes of an earlier burst lie
  // anywhere, and a track started or restarted on them would follow them.
  bool raw_agree(const LocalizerOptions<T>& o) const {
    if (!(o.track_agree_sigmas > T(0))) return true;
    T lo = raw_[0], hi = raw_[0], t0 = raw_t_[0], t1 = raw_t_[0];
    for (int k = 1; k < 3; ++k) {
      lo = raw_[k] < lo ? raw_[k] : lo;
      hi = raw_[k] > hi ? raw_[k] : hi;
      t0 = raw_t_[k] < t0 ? raw_t_[k] : t0;
      t1 = raw_t_[k] > t1 ? raw_t_[k] : t1;
    }
    return hi - lo <= o.track_agree_sigmas * o.sigma_range_m + o.top_speed() * (t1 - t0);
  }

  // What a track's (re)start passes on to the cycle's fix. The median of the last three is
  // where the track starts (one reading in ten is late, and one alone cannot be judged), but
  // it is a cycle old: behind a moving robot by what it drove since. The cycle's own reading
  // goes into the fix instead when it is no late detection: on the line of the two readings
  // before it (their range and rate) within kStartOnLineSigmas, as exact flights are at any
  // speed; or within the gate of that line and no later than the gate allows against the
  // median itself (the line of two noisy readings alone would let late ones through). Else
  // the median stands.
  T start_reading(T median, T horizontal, T t_s, const LocalizerOptions<T>& o) const {
    if (raw_count_ < 3) return median;
    const int oldest = raw_next_, middle = (raw_next_ + 1) % 3;  // the newest is this reading
    const T span = raw_t_[middle] - raw_t_[oldest];
    if (!(span > T(0))) return median;
    const T sigma = o.sigma_range_m;
    const T rate = (raw_[middle] - raw_[oldest]) / span;
    const T off_line = horizontal - (raw_[middle] + rate * (t_s - raw_t_[middle]));
    const T on_line = T(kStartOnLineSigmas) * sigma;
    if (off_line <= on_line && -off_line <= on_line) return horizontal;
    const T late = o.gate_late_sigmas * sigma, early = o.gate_early_sigmas * sigma;
    const bool too_late = late > T(0) && (off_line > late || horizontal - median > late);
    const bool too_early = early > T(0) && -off_line > early;
    return too_late || too_early ? median : horizontal;
  }

  static T median3(const T v[3]) {
    T a = v[0], b = v[1], c = v[2];
    if (a > b) { const T t = a; a = b; b = t; }
    if (b > c) { const T t = b; b = c; c = t; }
    if (a > b) { const T t = a; a = b; b = t; }
    return b;
  }

  T raw_[3] = {};    // the last three readings before filtering, for (re)starts
  T raw_t_[3] = {};  // and their cycles' times
  int raw_count_ = 0;
  int raw_next_ = 0;
  RangeTracker<T> tracker_;
  int gated_in_row_ = 0;  // readings rejected in a row: > 0 late, < 0 early
  int new_readings_ = 0;  // readings before a new track counts in full (kMotion)
};

}  // namespace sappo::core
