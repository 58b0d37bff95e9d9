// SAPPO localization core: the motion filter inside the Localizer (RangeFilter::kMotion).
//
// motion.hpp's filters know nothing of fixes, beacons or statuses; this decides what they
// see and what a fix may say from them: when they (re)start, which ranges go in and with how
// much trust (a steady bounce is left out, a new range track counts for less), when a reading
// the range gate rejected as early is taken after all or widens them, and when the filters'
// own doubt makes a fix kTentative or kUncertain.
#pragma once

#include "sappo/core/deployment.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/motion.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/readings.hpp"

namespace sappo::core {

template <class T, class L>
class MotionFollower {
 public:
  void configure(const LocalizerOptions<T>& o) {
    models_.set_noise(o.motion_accel_psd, o.motion_agile_accel_psd, o.motion_start_speed_mps, o.motion_to_agile_hz,
                      o.motion_to_smooth_hz);
    models_.set_late(o.motion_late_share, o.late_cycle_m, o.late_cycles);
  }

  void reset() { models_.reset(); }
  // Beacon b's range track starts afresh: its run of long readings with it.
  void forget_beacon(int b) { long_in_row_[b] = 0; }

  // Whether the filters run and have had a fix within filter_reset_s of t_s.
  bool active(T t_s, const FilterOptions<T>& o) const {
    return models_.started() && t_s - fix_t_ <= o.filter_reset_s;
  }
  Vec2<T> position() const { return models_.position(); }
  void predict(T t_s) { models_.predict(t_s); }

  // The cycle's fix (its own, from unfiltered ranges) into the filters, and their position
  // into the fix: kTentative right after a (re)start, kUncertain when their 1σ (or their
  // prediction's) is beyond its limit. room_hint: the last fix's room. settle: the fixes a
  // settled one needs behind it.
  void follow(T t_s, const Observations<T, L>& observations, int room_hint, int settle, const Deployment<T, L>& deployment,
              const LocalizerOptions<T>& o, Fix<T, L>* fix) {
    bool restart = !models_.started() || t_s - fix_t_ > o.filter_reset_s;
    fix_t_ = t_s;
    T prior_trace = T(0);  // the filter's, predicted to this cycle
    if (!restart) {
      models_.predict(t_s);
      prior_trace = models_.position_covariance().trace();
      const T k = o.motion_restart_sigmas;
      const T d2 = models_.distance2(fix->position, fix->covariance);
      far_ = d2 <= k * k ? 0 : far_ + 1;
      restart = far_ >= o.motion_restart_after;
    }
    if (restart) {
      // One fix may hold a bounce or a late detection its covariance knows nothing of.
      const T k = o.motion_start_variance_scale;
      models_.start(fix->position, {k * fix->covariance.xx, k * fix->covariance.xy, k * fix->covariance.yy}, t_s);
      far_ = 0;
      fixes_ = 0;
    } else {
      update(observations, observations.count, o);
    }
    fix->position = models_.position();
    fix->room = deployment.room_at(fix->position, room_hint);
    if (fixes_ < settle || fixes_ < o.motion_confirm_fixes) ++fixes_;
    fix->settled = fixes_ >= settle;
    if (fixes_ < o.motion_confirm_fixes) fix->status = FixStatus::kTentative;
    const T most = o.motion_max_sigma_m;
    const T prior_most = o.motion_max_prior_sigma_m;
    if (fix->usable() && ((most > T(0) && !(models_.position_covariance().trace() <= most * most)) ||
                          (prior_most > T(0) && !(prior_trace <= prior_most * prior_most)))) {
      fix->status = FixStatus::kUncertain;
    }
  }

  // The first m observations into the filters (predicted to the cycle already).
  void update(const Observations<T, L>& observations, int m, const LocalizerOptions<T>& o) {
    const RangeObservation<T>* obs = observations.obs;
    // New tracks count for less only beside settled ones: when every track is new (a start)
    // there is nothing to trust more, and the start's own rules apply.
    bool settled_track = false;
    for (int j = 0; j < m; ++j) settled_track = settled_track || !observations.new_track[j];
    for (int j = 0; j < m; ++j) {
      const T variance = T(1) / obs[j].weight;
      const T trust = settled_track && observations.new_track[j] ? o.motion_new_track_variance_scale : T(1);
      if (o.motion_bounce_after > 0) {
        // A steady bounce: longer than both filters expect, reading after reading.
        int& run = long_in_row_[observations.index[j]];
        const T k = o.motion_bounce_sigmas;
        const bool longer = models_.smooth().normalized_innovation(obs[j].beacon, obs[j].range_m, variance) > k &&
                            models_.agile().normalized_innovation(obs[j].beacon, obs[j].range_m, variance) > k;
        run = longer ? run + 1 : 0;
        if (run >= o.motion_bounce_after) continue;
      }
      models_.update_range(obs[j].beacon, obs[j].range_m, trust * variance, o.motion_gate_sigmas, o.motion_late_clip_sigmas);
    }
    models_.finish();
  }

  // Whether a reading the range tracker rejected as early (`predicted`: the tracker's
  // prediction) is near enough the agile filter's prediction to use all the same: the tracker
  // lags behind a turn, and echoes of an earlier burst, the early readings it is there for,
  // lie anywhere. One a little farther short of it contradicts the filters, and widens them.
  // range_m: the reading's range centre to centre, of `variance`.
  bool rescued_early(Vec2<T> beacon, T horizontal, T predicted, T range_m, T variance, T t_s,
                     const LocalizerOptions<T>& o) {
    const T rescue = o.motion_early_sigmas, doubt = o.motion_doubt_sigmas;
    if (o.filter != RangeFilter::kMotion || !(rescue > T(0) || doubt > T(0))) return false;
    if (!models_.started() || t_s - fix_t_ > o.filter_reset_s) return false;
    if (!(horizontal < predicted)) return false;
    models_.predict(t_s);
    const T z = models_.agile().normalized_innovation(beacon, range_m, variance);
    if (rescue > T(0) && !(z < -rescue)) return true;
    if (doubt > T(0) && !(z < -doubt)) models_.widen_to(beacon, range_m, variance, o.motion_widen_sigmas);
    return false;
  }

 private:
  MotionModels<T> models_;
  int far_ = 0;      // fixes in a row far from the filters' prediction
  int fixes_ = 0;    // fixes since they (re)started, counted up to what matters
  T fix_t_ = T(0);   // time of their last fix
  int long_in_row_[L::kMaxBeacons] = {};  // readings in a row far longer than both predict
};

}  // namespace sappo::core
