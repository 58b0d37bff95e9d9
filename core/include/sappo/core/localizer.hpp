// SAPPO localization core: the Localizer, one cycle of readings in, one fix out.
//
//   Deployment<float, L> deployment;                 // filled once (sappo_deployment::load)
//   Localizer<float, L> localizer(deployment, LocalizerOptions<float>());
//   Reading<float> readings[] = {{beacon_index, tof_us, temperature_c}, ...};
//   Fix<float, L> fix;
//   localizer.update(Cycle<float>{t_s, readings, count}, &fix);
//   if (fix.usable()) use(fix.position, fix.covariance);
//
// Each reading goes through: latency and speed of sound (ranging.hpp), height projection
// (eq. 14), gating by the robot's top speed against the last fix, the beacon's range filter
// (filters.hpp), the apothem correction (apothem.hpp: each apothem projected on the line
// between the beacon and where the robot was last, or from the cycle's first solution, which
// is then solved again). Then two ranges are intersected
// (trilateration.hpp) and the root is chosen by the room polygons, the beacons' arcs and the
// last fix; three or more go to least squares from the closed-form start. The Localizer keeps
// the last fix, the filters and the gating state between cycles; it allocates nothing and
// never fails loudly: every outcome is a status.
#pragma once


#include "sappo/core/apothem.hpp"
#include "sappo/core/deployment.hpp"
#include "sappo/core/filters.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/motion.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/ranging.hpp"
#include "sappo/core/readings.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/trilateration.hpp"

namespace sappo::core {

template <class T, class L = DefaultLimits>
class Localizer {
 public:
  // The deployment must outlive the Localizer and stay unchanged.
  Localizer(const Deployment<T, L>& deployment, const LocalizerOptions<T>& options)
      : deployment_(&deployment), options_(options) {
    valid_ = deployment.IsValid(nullptr) && options.IsValid(nullptr);
    settle_ = options.settle_length(L::kMaxWindow);
    motion_.set_noise(options.motion_accel_psd, options.motion_agile_accel_psd, options.motion_start_speed_mps,
                      options.motion_to_agile_hz, options.motion_to_smooth_hz);
    motion_.set_late(options.motion_late_share, options.late_cycle_m, options.late_cycles);
    receiver_apothem_ = deployment.receivers.apothem();
    ring_projected_apothem_ = deployment.ring.mean_projected_apothem();
    inverse_sigma_ = T(1) / options.sigma_range_m;
    inverse_variance_ = inverse_sigma_ * inverse_sigma_;
    for (int r = 0; r < deployment.room_count() && r < L::kMaxRooms; ++r) room_open_[r] = deployment.room_is_open(r);
    for (int i = 0; i < deployment.beacon_count() && i < L::kMaxBeacons; ++i) {
      const BeaconSite<T>& b = deployment.beacon(i);
      BeaconState& s = beacons_[i];
      s.dh_m = b.z_m - deployment.emitter_z_m;
      s.normals = ReceiverNormals<T>(b.yaw_rad, b.arc_rad, b.transducers, options.arc_margin_rad);
      s.arc = ArcTest<T>(b.yaw_rad, b.arc_rad + T(2) * options.arc_margin_rad);
      // The hearing model's limits, widened (kept readings) and narrowed (echoes) by the slack.
      for (int v = 0; v < 2; ++v) {
        const T slack = v == 0 ? options.hearing_slack : -options.hearing_slack;
        HearingLimits& h = s.hearing[v];
        h.arc = ArcTest<T>(b.yaw_rad, b.arc_rad + T(2) * slack);
        const T range = b.range_m + slack;
        h.range2 = range * range;
        T lo = b.tilt_rad - b.cone_rad / T(2) - slack, hi = b.tilt_rad + b.cone_rad / T(2) + slack;
        const T rlo = deployment.emitter_tilt_rad - deployment.emitter_cone_rad / T(2) - slack;
        const T rhi = deployment.emitter_tilt_rad + deployment.emitter_cone_rad / T(2) + slack;
        if (rlo > lo) lo = rlo;
        if (rhi < hi) hi = rhi;
        elevation_distances(s.dh_m, lo, hi, &h.d_lo, &h.d_hi);
      }
      s.tracker.set_gains(options.track_alpha, options.track_beta);
      s.smoother.configure(options.window, options.ema_alpha, options.kalman_q_m2,
                           options.sigma_range_m * options.sigma_range_m);
    }
  }

  // Forgets the last fix, the gating history and every filter: the next cycle is taken as
  // the first (its readings count at once).
  void reset() {
    forget();
    has_cycle_ = false;
    has_previous_cycle_ = false;
    has_contradicted_ = false;
    for (int i = 0; i < L::kMaxBeacons; ++i) beacons_[i].silent = 0;
  }

  // The seed's confirmation cycle (§11.1.2) without its echoes. Called after update(): how
  // long after that cycle's burst the next may go, when every reply was in `ready_s` after
  // it. The first moment from `ready_s` on at which no wall bounce (Deployment::
  // for_each_bounce) of that burst or of the one before, from the last fix, reaches a beacon
  // that hears the last fix between the next burst's sync and its direct path (give or take
  // the gate's margin, the fix's uncertainty and the robot's motion meanwhile); `latest_s`
  // (the echoes' die-out, SAPPO_MIN_CYCLE_MS) if that is sooner, or with no recent fix.
  T quiet_delay_s(T ready_s, T latest_s, T temperature_c) {
    if (!(ready_s < latest_s)) return ready_s;
    if (!has_last_ || !has_cycle_ || !(cycle_t_ - last_t_ <= options_.fix_expiry_s)) return latest_s;
    const T c = speed_of_sound_at(temperature_c);
    const T margin = options_.gate_margin_m + last_uncertainty_m_ + top_speed() * (cycle_t_ - last_t_ + latest_s);
    const T before = has_previous_cycle_ ? cycle_t_ - previous_cycle_t_ : T(-1);
    bool hears[L::kMaxBeacons] = {};
    T direct[L::kMaxBeacons] = {};  // slant flight, s
    for (int b = 0; b < deployment_->beacon_count(); ++b) {
      hears[b] = deployment_->hears(b, last_position_, options_.hearing_slack);
      direct[b] = slant_from_centres(b, norm(last_position_ - deployment_->beacon(b).position_m)) / c;
    }
    // A bounce of flight f of a burst `since` before the last one reaches beacon b between
    // the next sync and its direct path when the next burst goes in [f − since − direct − m,
    // f − since + m]: move past every such span until none holds the delay.
    T t = ready_s;
    for (int pass = 0; pass < 32; ++pass) {
      bool moved = false;
      for (int b = 0; b < deployment_->beacon_count(); ++b) {
        if (!hears[b]) continue;
        deployment_->for_each_bounce(b, last_position_, [&](T unfolded) {
          const T flight = slant_from_centres(b, unfolded) / c;
          for (int k = 0; k < 2; ++k) {
            const T since = k == 0 ? T(0) : before;
            if (since < T(0)) continue;
            const T lo = flight - since - direct[b] - margin / c, hi = flight - since + margin / c;
            if (lo <= t && t < hi) {
              t = hi;
              moved = true;
            }
          }
        });
      }
      if (!moved || !(t < latest_s)) return t < latest_s ? t : latest_s;
    }
    return latest_s;
  }

  bool has_fix() const { return has_last_; }
  Vec2<T> last_position() const { return last_position_; }
  int current_room() const { return last_room_; }
  const LocalizerOptions<T>& options() const { return options_; }

  void update(const Cycle<T>& cycle, Fix<T, L>* fix) {
    fix->status = FixStatus::kTooFewReadings;
    fix->t_s = cycle.t_s;
    fix->has_alternative = false;
    fix->covariance = {};
    fix->hdop = T(0);
    fix->used = 0;
    fix->settled = false;
    fix->iterations = 0;
    fix->initial_cost = fix->final_cost = T(0);
    fix->position = has_last_ ? last_position_ : Vec2<T>{};
    fix->alternative = fix->position;
    fix->room = -1;
    const int n = cycle.count < L::kMaxReadings ? (cycle.count > 0 ? cycle.count : 0) : L::kMaxReadings;
    fix->reading_count = n;
    fix->readings_dropped = cycle.count > n ? cycle.count - n : 0;
    if (!valid_) {
      fix->status = FixStatus::kInvalidSetup;
      return;
    }
    ++cycle_number_;
    // Three cycles within filter_reset_s: a tracker can start from readings that are held.
    cycles_frequent_ = has_cycle_ && T(2) * (cycle.t_s - cycle_t_) <= options_.filter_reset_s;
    has_previous_cycle_ = has_cycle_;
    previous_cycle_t_ = cycle_t_;
    has_cycle_ = true;
    cycle_t_ = cycle.t_s;
    int gated_count = 0;
    short_gated_ = 0;
    unused_count_ = 0;
    int m = 0;  // usable readings, in obs_/horizontal_/index_
    // Where the apothems are projected towards: the motion filter's position (it averages),
    // else the last fix.
    has_reference_ = false;
    if (motion_.started() && cycle.t_s - motion_fix_t_ <= options_.filter_reset_s) {
      reference_ = motion_.position();
      has_reference_ = true;
    } else if (has_last_ && cycle.t_s - last_t_ <= options_.fix_expiry_s) {
      reference_ = last_position_;
      has_reference_ = true;
    }
    for (int i = 0; i < n; ++i) {
      fix->range_m[i] = T(0);
      const ReadingStatus status = prepare(cycle.readings[i], cycle.t_s, m);
      fix->reading_status[i] = status;
      if (status == ReadingStatus::kUsed) {
        reading_of_[m] = i;
        fix->range_m[i] = obs_[m++].range_m;
      }
      gated_count += status == ReadingStatus::kGated;
    }
    fix->used = m;
    if (m >= 2) {
      solve(m, fix);
      if (m >= 3 && options_.consistency_sigmas > T(0)) m = keep_consistent(m, n, fix);
      fix->used = m;
      // Projected from afar (no recent fix, or the robot has been moved) the apothems may be
      // off by millimetres: from the cycle's own solution they are not, after a pass or two.
      const bool heading = cycle.has_heading && deployment_->ring.sides >= 3;
      if (fix->usable() || fix->status == FixStatus::kAmbiguous) {
        const T off2 = has_reference_ ? squared_norm(fix->position - reference_) : math::limits<T>::max();
        if (heading || off2 > T(kFarReference_m * kFarReference_m)) {
          // Each pass takes the projections' error down a hundredfold; a micrometre is enough.
          for (int pass = 0; pass < kMaxRefinePasses; ++pass) {
            const Vec2<T> before = fix->position;
            refine_apothems(cycle, heading, m, fix);
            if (!(squared_norm(fix->position - before) > T(1e-12))) break;
          }
        }
      }
      // Report the ranges actually used (the refinement may have changed them).
      for (int i = 0, j = 0; i < n && j < m; ++i) {
        if (fix->reading_status[i] == ReadingStatus::kUsed) fix->range_m[i] = obs_[j++].range_m;
      }
    }
    fix->settled = m >= 2;
    if (options_.filter != RangeFilter::kNone && options_.filter != RangeFilter::kMotion) {
      for (int j = 0; j < m; ++j) fix->settled = fix->settled && beacons_[index_[j]].smoother.filtered() >= settle_;
    }
    if (fix->usable() || fix->status == FixStatus::kAmbiguous) {
      fix->room = deployment_->room_at(fix->position, last_room_);
      if (fix->usable()) {
        const T trace = fix->covariance.trace();
        fix->hdop = trace >= T(0) ? math::sqrt(trace) * inverse_sigma_ : math::limits<T>::max();
        if (!(fix->hdop <= options_.max_hdop)) fix->status = FixStatus::kPoorGeometry;
      }
    }
    // Nothing arrives before the direct path: a reading left out of the fix (gated, off its
    // track, held) that is shorter than the fix allows says the fix is wrong, however well
    // the used readings agree with it.
    // (Unless bursts come sooner than their echoes die out and it is where a wall bounce of
    // the previous burst, from the fix, arrives: previous_burst_echoes.)
    for (int k = 0; k < unused_count_ && fix->usable(); ++k) {
      const Unused& u = unused_[k];
      if (u.range_m + options_.gate_margin_m < norm(fix->position - deployment_->beacon(u.beacon).position_m)) {
        const T within = top_speed() * (cycle_t_ - previous_cycle_t_) + options_.gate_margin_m +
                         T(3) * math::sqrt(fix->covariance.trace() > T(0) ? fix->covariance.trace() : T(0));
        if (!previous_echo(u.beacon, u.slant_m, u.speed_mps, fix->position, within)) {
          fix->status = FixStatus::kContradicted;
        }
      }
    }
    if (fix->usable() && silenced(fix->position, fix->room)) fix->status = FixStatus::kContradicted;
    // A contradicted two-reading solution stays so for fix_expiry_s: the same two beacons
    // putting the robot where a shorter reading said it is not are not believed because that
    // reading was lost this time.
    if (m == 2) {
      const int lo = index_[0] < index_[1] ? index_[0] : index_[1], hi = index_[0] ^ index_[1] ^ lo;
      if (fix->status == FixStatus::kContradicted) {
        has_contradicted_ = true;
        contradicted_ = fix->position;
        contradicted_t_ = cycle.t_s;
        contradicted_pair_[0] = lo;
        contradicted_pair_[1] = hi;
      } else if (fix->usable() && has_contradicted_ && lo == contradicted_pair_[0] && hi == contradicted_pair_[1] &&
                 cycle.t_s - contradicted_t_ <= options_.fix_expiry_s) {
        const T reach = options_.max_speed_mps * (cycle.t_s - contradicted_t_) + options_.gate_margin_m;
        if (squared_norm(fix->position - contradicted_) <= reach * reach) fix->status = FixStatus::kContradicted;
      }
    }
    // Gated readings outvote the used ones, or one is shorter than the last fix allows, cycle
    // after cycle: the last fix is wrong (it locked onto a bad solution, such as an echo's).
    if ((gated_count >= 2 && gated_count > fix->used) || short_gated_ > 0) {
      if (++outvoted_cycles_ >= options_.reset_after_outvoted_cycles) {
        forget();
        return;
      }
    } else {
      outvoted_cycles_ = 0;
    }
    if (fix->usable()) {
      const Vec2<T> snapshot = fix->position;
      if (options_.filter == RangeFilter::kMotion) follow_motion(cycle.t_s, m, fix);
      has_last_ = true;
      last_position_ = snapshot;
      last_uncertainty_m_ = T(3) * math::sqrt(fix->covariance.trace() > T(0) ? fix->covariance.trace() : T(0));
      last_t_ = cycle.t_s;
      last_room_ = fix->room;
      rejected_cycles_ = 0;
    } else if ((gated_count >= 2 || short_gated_ > 0) && ++rejected_cycles_ >= options_.reset_after_rejected_cycles) {
      forget();
    } else if (options_.filter == RangeFilter::kMotion && m >= 1 && motion_.started() &&
               cycle.t_s - motion_fix_t_ <= options_.filter_reset_s &&
               (fix->status == FixStatus::kTooFewReadings || fix->status == FixStatus::kPoorGeometry)) {
      // One reading, or two nearly in line with the robot: no fix, but ranges the range gate
      // passed, which the motion filter can use along their own directions.
      motion_.predict(cycle.t_s);
      motion_update(m);
    }
  }

 private:
  // How far the cycle's first solution may lie from where the apothems were projected
  // towards before they are projected again from it: a robot moves about 1 cm a cycle, and
  // 10 cm move a projection by micrometres.
  static constexpr double kFarReference_m = 0.1;
  static constexpr int kMaxRefinePasses = 6;
  // start_reading(): how near the line of its two readings before a track's (re)start the
  // cycle's own reading must lie to count as exact. Exact flights lie on it to a millimetre
  // (a range's curve over three bursts at 1 m/s, 0.93 m from its beacon, the nearest it
  // hears); noisy ones scatter 2.4σ (1σ) about it, and one in twelve lies that near.
  static constexpr double kStartOnLineSigmas = 0.25;

  struct HearingLimits {
    ArcTest<T> arc;
    T range2 = T(0);  // slant range, squared
    T d_lo = T(0);    // horizontal distances the vertical cones allow
    T d_hi = T(0);
  };

  struct BeaconState {
    T dh_m = T(0);
    ReceiverNormals<T> normals;  // for the projected receiver apothem
    ArcTest<T> arc;
    HearingLimits hearing[2];  // [0] widened, [1] narrowed by hearing_slack
    uint32_t seen_cycle = 0;
    T last_reading_s = T(0);
    bool has_reading = false;
    RangeSmoother<T, L::kMaxWindow> smoother;
    T raw[3] = {};         // the last three readings before filtering, for restarts
    T raw_t[3] = {};       // and their cycles' times
    uint32_t echo_cycle = 0;  // previous_burst_echoes: the cycle of its last reading,
    T echo_slant = T(0);      // its slant,
    T echo_since = T(0);      // and the slant plus c times the time since the cycle before
    int raw_count = 0;
    int raw_next = 0;
    RangeTracker<T> tracker;
    int gated_in_row = 0;  // readings the gate rejected in a row: > 0 late, < 0 early
    int silent = 0;        // fixes it surely heard without a reading, since its last one
    int long_in_row = 0;   // kMotion: readings in a row far longer than both filters predict
    int new_readings = 0;  // kMotion: readings before its tracker's new track counts in full
  };

  // What reset() forgets, short of the cycle history: the Localizer's own second thoughts
  // (a wrong last fix) keep the cycles frequent, and the trackers restart from held readings.
  void forget() {
    has_last_ = false;
    motion_.reset();
    last_room_ = -1;
    rejected_cycles_ = 0;
    outvoted_cycles_ = 0;
    for (int i = 0; i < L::kMaxBeacons; ++i) reset_filter(beacons_[i]);
  }

  // kMotion: the fix (the cycle's own, from unfiltered ranges) into the motion filter, whose
  // position it reports.
  void follow_motion(T t_s, int m, Fix<T, L>* fix) {
    bool restart = !motion_.started() || t_s - motion_fix_t_ > options_.filter_reset_s;
    motion_fix_t_ = t_s;
    T prior_trace = T(0);  // the filter's, predicted to this cycle
    if (!restart) {
      motion_.predict(t_s);
      prior_trace = motion_.position_covariance().trace();
      const T k = options_.motion_restart_sigmas;
      const T d2 = motion_.distance2(fix->position, fix->covariance);
      motion_far_ = d2 <= k * k ? 0 : motion_far_ + 1;
      restart = motion_far_ >= options_.motion_restart_after;
    }
    if (restart) {
      // One fix may hold a bounce or a late detection its covariance knows nothing of.
      const T k = options_.motion_start_variance_scale;
      motion_.start(fix->position, {k * fix->covariance.xx, k * fix->covariance.xy, k * fix->covariance.yy}, t_s);
      motion_far_ = 0;
      motion_fixes_ = 0;
    } else {
      motion_update(m);
    }
    fix->position = motion_.position();
    fix->room = deployment_->room_at(fix->position, last_room_);
    if (motion_fixes_ < settle_ || motion_fixes_ < options_.motion_confirm_fixes) ++motion_fixes_;
    fix->settled = motion_fixes_ >= settle_;
    if (motion_fixes_ < options_.motion_confirm_fixes) fix->status = FixStatus::kTentative;
    const T most = options_.motion_max_sigma_m;
    const T prior_most = options_.motion_max_prior_sigma_m;
    if (fix->usable() && ((most > T(0) && !(motion_.position_covariance().trace() <= most * most)) ||
                          (prior_most > T(0) && !(prior_trace <= prior_most * prior_most)))) {
      fix->status = FixStatus::kUncertain;
    }
  }

  // The m readings in obs_ into the motion filters.
  void motion_update(int m) {
    // New tracks count for less only beside settled ones: when every track is new (a start)
    // there is nothing to trust more, and the start's own rules apply.
    bool settled_track = false;
    for (int j = 0; j < m; ++j) settled_track = settled_track || !new_track_[j];
    for (int j = 0; j < m; ++j) {
      const T variance = T(1) / obs_[j].weight;
      const T trust = settled_track && new_track_[j] ? options_.motion_new_track_variance_scale : T(1);
      if (options_.motion_bounce_after > 0) {
        // A steady bounce: longer than both filters expect, reading after reading.
        int& run = beacons_[index_[j]].long_in_row;
        const T k = options_.motion_bounce_sigmas;
        const bool longer = motion_.smooth().normalized_innovation(obs_[j].beacon, obs_[j].range_m, variance) > k &&
                            motion_.agile().normalized_innovation(obs_[j].beacon, obs_[j].range_m, variance) > k;
        run = longer ? run + 1 : 0;
        if (run >= options_.motion_bounce_after) continue;
      }
      motion_.update_range(obs_[j].beacon, obs_[j].range_m, trust * variance, options_.motion_gate_sigmas,
                           options_.motion_late_clip_sigmas);
    }
    motion_.finish();
  }

  void reset_filter(BeaconState& s) {
    s.has_reading = false;
    s.long_in_row = 0;
    restart_smoothing(s);
    s.raw_count = 0;
    s.raw_next = 0;
    s.gated_in_row = 0;
    s.tracker.reset();
  }

  static void restart_smoothing(BeaconState& s) { s.smoother.restart(); }

  // The range gate (see LocalizerOptions): kUsed, kOffTrack (rejected) or kUntracked (held
  // until the tracker can start). Keeps the tracker; a (re)start may replace *reading by the
  // value the tracker starts from (start_reading()).
  ReadingStatus pass_gate(BeaconState& s, T* reading, T t_s) {
    const T horizontal = *reading;
    const bool gating = options_.gate_late_sigmas > T(0) || options_.gate_early_sigmas > T(0);
    if (s.tracker.count() == 0) {
      if (!gating || !options_.hold_until_tracked || !cycles_frequent_) {
        s.tracker.start(horizontal, t_s);
        s.new_readings = options_.motion_new_track_readings;
        return ReadingStatus::kUsed;
      }
      // One reading alone cannot be judged (one in ten is late): while cycles come often,
      // start from the median of the first three, and hold them until then.
      if (s.raw_count < 3 || !raw_agree(s)) return ReadingStatus::kUntracked;
      const T median = median3(s.raw);
      s.tracker.start(median, t_s, 3);
      *reading = start_reading(s, median, horizontal, t_s);
      s.new_readings = options_.motion_new_track_readings;
      return ReadingStatus::kUsed;
    }
    const bool gate = gating && s.tracker.count() >= options_.gate_after;
    if (gate) {
      const T innovation = horizontal - s.tracker.predict(t_s);
      const bool late = options_.gate_late_sigmas > T(0) && innovation > options_.gate_late_sigmas * options_.sigma_range_m;
      const bool early = options_.gate_early_sigmas > T(0) && -innovation > options_.gate_early_sigmas * options_.sigma_range_m;
      if (late || early) {
        // A run of rejections on one side (positive: late, negative: early).
        s.gated_in_row = late ? (s.gated_in_row > 0 ? s.gated_in_row + 1 : 1) : (s.gated_in_row < 0 ? s.gated_in_row - 1 : -1);
        if ((late ? s.gated_in_row < options_.gate_restart_after_late : -s.gated_in_row < options_.gate_restart_after) ||
            (s.raw_count >= 3 && !raw_agree(s))) {
          return ReadingStatus::kOffTrack;
        }
        // The readings agree with each other and not with the tracker: it is the tracker
        // that is wrong (the robot turned, or it started on a bad reading). Start again from
        // the median of the last three.
        const T median = s.raw_count >= 3 ? median3(s.raw) : horizontal;
        restart_smoothing(s);
        s.tracker.start(median, t_s, options_.hold_until_tracked && cycles_frequent_ ? 3 : 1);
        s.gated_in_row = 0;
        // Nothing arrives early: a track restarted on early readings is as good as ever.
        s.new_readings = late ? options_.motion_new_track_readings : 0;
        *reading = start_reading(s, median, horizontal, t_s);
        return ReadingStatus::kUsed;
      }
    }
    // An early run goes on through readings that pass but are early too: nothing arrives
    // early, so they say the same as the rejected ones (the tracker is too long).
    if (!(gate && s.gated_in_row < 0 && horizontal < s.tracker.predict(t_s))) s.gated_in_row = 0;
    T z = horizontal;
    if (gate && options_.track_late_clip_sigmas > T(0)) {
      const T most = s.tracker.predict(t_s) + options_.track_late_clip_sigmas * options_.sigma_range_m;
      if (z > most) z = most;
    }
    s.tracker.update(z, t_s);
    return ReadingStatus::kUsed;
  }

  // Whether the last three readings of a beacon agree: within the gate's width of each other
  // and what the robot can have moved between the first and the last. Echoes of an earlier
  // burst lie anywhere, and a track started or restarted on them would follow them.
  bool raw_agree(const BeaconState& s) const {
    if (!(options_.track_agree_sigmas > T(0))) return true;
    T lo = s.raw[0], hi = s.raw[0], t0 = s.raw_t[0], t1 = s.raw_t[0];
    for (int k = 1; k < 3; ++k) {
      lo = s.raw[k] < lo ? s.raw[k] : lo;
      hi = s.raw[k] > hi ? s.raw[k] : hi;
      t0 = s.raw_t[k] < t0 ? s.raw_t[k] : t0;
      t1 = s.raw_t[k] > t1 ? s.raw_t[k] : t1;
    }
    return hi - lo <= options_.track_agree_sigmas * options_.sigma_range_m + top_speed() * (t1 - t0);
  }

  // What a track's (re)start passes on to the cycle's fix. The median of the last three is
  // where the track starts (one reading in ten is late, and one alone cannot be judged), but
  // it is a cycle old: behind a moving robot by what it drove since. The cycle's own reading
  // goes into the fix instead when it is no late detection: on the line of the two readings
  // before it (their range and rate) within kStartOnLineSigmas, as exact flights are at any
  // speed; or within the gate of that line and no later than the gate allows against the
  // median itself (the line of two noisy readings alone would let late ones through). Else
  // the median stands.
  T start_reading(const BeaconState& s, T median, T horizontal, T t_s) const {
    if (s.raw_count < 3) return median;
    const int oldest = s.raw_next, middle = (s.raw_next + 1) % 3;  // the newest is this reading
    const T span = s.raw_t[middle] - s.raw_t[oldest];
    if (!(span > T(0))) return median;
    const T sigma = options_.sigma_range_m;
    const T rate = (s.raw[middle] - s.raw[oldest]) / span;
    const T off_line = horizontal - (s.raw[middle] + rate * (t_s - s.raw_t[middle]));
    const T on_line = T(kStartOnLineSigmas) * sigma;
    if (off_line <= on_line && -off_line <= on_line) return horizontal;
    const T late = options_.gate_late_sigmas * sigma, early = options_.gate_early_sigmas * sigma;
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

  T speed_of_sound_at(T temperature_c) {
    if (!(temperature_c == cached_temperature_c_)) {
      cached_temperature_c_ = temperature_c;
      cached_speed_ = options_.humidity_pct >= T(0)
                          ? speed_of_sound(temperature_c, options_.humidity_pct)
                          : speed_of_sound(temperature_c);
    }
    return cached_speed_;
  }

  // Turns one reading into obs_[slot], horizontal_[slot] and index_[slot], or says why not.
  ReadingStatus prepare(const Reading<T>& reading, T t_s, int slot) {
    const int b = reading.beacon;
    if (b < 0 || b >= deployment_->beacon_count()) return ReadingStatus::kUnknownBeacon;
    BeaconState& s = beacons_[b];
    if (s.seen_cycle == cycle_number_) return ReadingStatus::kDuplicate;
    s.seen_cycle = cycle_number_;
    const BeaconSite<T>& site = deployment_->beacon(b);
    const T c = speed_of_sound_at(reading.temperature_c);
    const T slant = slant_from_flight_m(reading.tof_us, site.latency_us, c);
    if (!(slant > T(0)) || !(slant < math::limits<T>::max())) {
      return ReadingStatus::kInvalidTime;
    }
    if (echo_of_previous_burst(s, slant, c)) return ReadingStatus::kEcho;
    T horizontal;
    if (!project_to_floor(slant, s.dh_m, &horizontal)) return ReadingStatus::kBelowHeight;
    const T apothems = has_reference_ ? apothems_toward(b, reference_) : ring_projected_apothem_ + receiver_apothem_;
    if (has_last_ && options_.max_speed_mps >= T(0) && t_s - last_t_ <= options_.fix_expiry_s) {
      // |range − |last − beacon|| > allowed, on squares (no square root per reading).
      const T predicted2 = squared_norm(last_position_ - site.position_m);
      const T dt = t_s > last_t_ ? t_s - last_t_ : T(0);
      // The last fix is itself uncertain: three of its standard deviations widen the gate.
      const T allowed = options_.max_speed_mps * dt + options_.gate_margin_m + last_uncertainty_m_;
      const T hi = horizontal + apothems + allowed;
      const T lo = horizontal + apothems - allowed;
      if (predicted2 > hi * hi || (lo > T(0) && predicted2 < lo * lo)) {
        const bool short_reading = predicted2 > hi * hi;
        if (short_reading) {
          // The last fix stands for where the robot was at the previous burst too.
          const T then = previous_cycle_t_ > last_t_ ? previous_cycle_t_ - last_t_ : last_t_ - previous_cycle_t_;
          const T within = options_.max_speed_mps * then + options_.gate_margin_m + last_uncertainty_m_;
          if (previous_echo(b, slant, c, last_position_, within)) return ReadingStatus::kEcho;
        }
        short_gated_ += short_reading;
        unused(b, slant, c, horizontal + apothems);
        return ReadingStatus::kGated;
      }
    }
    if (s.has_reading && t_s - s.last_reading_s > options_.filter_reset_s) reset_filter(s);
    s.has_reading = true;
    s.last_reading_s = t_s;
    s.raw[s.raw_next] = horizontal;
    s.raw_t[s.raw_next] = t_s;
    s.raw_next = (s.raw_next + 1) % 3;
    if (s.raw_count < 3) ++s.raw_count;
    const T raw = horizontal;
    ReadingStatus judged = pass_gate(s, &horizontal, t_s);
    if (judged == ReadingStatus::kOffTrack && rescued_early(s, site.position_m, raw, apothems, slant, t_s)) {
      judged = ReadingStatus::kUsed;
      horizontal = raw;
    }
    if (judged != ReadingStatus::kUsed) {
      unused(b, slant, c, raw + apothems);
      return judged;
    }
    if (options_.filter == RangeFilter::kTrack) {
      horizontal = s.tracker.value();
      s.smoother.count(settle_);
    } else if (options_.filter != RangeFilter::kNone && options_.filter != RangeFilter::kMotion) {
      horizontal = s.smoother.update(options_.filter, horizontal);
      s.smoother.count(settle_);
    }
    obs_[slot] = {site.position_m, horizontal + apothems, range_weight(horizontal / slant)};
    new_track_[slot] = s.new_readings > 0;
    if (s.new_readings > 0) --s.new_readings;
    horizontal_[slot] = horizontal;
    index_[slot] = b;
    return ReadingStatus::kUsed;
  }

  // previous_burst_echoes, without a position: a beacon's reading and its reading of the cycle
  // before agree as the flights of one bounce of the burst before each (the slant plus the
  // path the previous burst had gone before this one's sync), and not as direct ranges. Needs
  // cycles whose lengths differ: a random wait after the last reply.
  bool echo_of_previous_burst(BeaconState& s, T slant, T c) {
    if (!options_.previous_burst_echoes || !has_previous_cycle_) return false;
    const T dt = cycle_t_ - previous_cycle_t_;
    const T since_echo = slant + c * dt;
    bool echo = false;
    if (s.echo_cycle + 1 == cycle_number_ && s.echo_cycle != 0) {
      const T within = T(2) * options_.gate_late_sigmas * options_.sigma_range_m +
                       top_speed() * dt;
      const T as_echo = since_echo - s.echo_since, as_direct = slant - s.echo_slant;
      echo = as_echo <= within && -as_echo <= within && !(as_direct <= within && -as_direct <= within);
    }
    s.echo_cycle = cycle_number_;
    s.echo_slant = slant;
    s.echo_since = since_echo;
    return echo;
  }

  // The robot's top speed for the echo checks and the quiet cycle (a negative max_speed_mps,
  // no gating, counts as standing still).
  T top_speed() const { return options_.max_speed_mps > T(0) ? options_.max_speed_mps : T(0); }

  // The slant between the transducers of beacon b and a robot `centre_m` away, centre to
  // centre on the floor (a direct path, or a bounce unfolded): the core's model of a flight.
  T slant_from_centres(int b, T centre_m) const {
    const T h = centre_m - ring_projected_apothem_ - receiver_apothem_;
    const T dh = beacons_[b].dh_m;
    return math::sqrt((h > T(0) ? h * h : T(0)) + dh * dh);
  }

  // previous_burst_echoes: whether beacon b's slant is where a wall bounce of the previous
  // burst arrives after this burst's sync, for a robot at `from` then (within `allowed`).
  bool previous_echo(int b, T slant, T c, Vec2<T> from, T allowed) const {
    if (!options_.previous_burst_echoes || !has_previous_cycle_ || !(cycle_t_ > previous_cycle_t_)) return false;
    const T head_start = c * (cycle_t_ - previous_cycle_t_);  // the previous burst's path so far
    bool match = false;
    deployment_->for_each_bounce(b, from, [&](T unfolded) {
      const T arrival = slant_from_centres(b, unfolded) - head_start;
      match = match || (arrival - slant <= allowed && slant - arrival <= allowed);
    });
    return match;
  }

  // The weight (inverse variance) of a horizontal range b from a slant s, ratio = b / s: the
  // slant's variance, scaled by (s/b)² through eq. 14.
  T range_weight(T ratio) const {
    const T r = ratio > T(1e-3) ? ratio : T(1e-3);
    return r * r * inverse_variance_;
  }

  // kMotion: whether a reading the range tracker rejected as early is near enough the agile
  // filter's prediction to use all the same (the tracker lags behind a turn; echoes of an
  // earlier burst, the early readings it is there for, lie anywhere). One a little farther
  // short of it contradicts the filters, and widens them (see LocalizerOptions).
  bool rescued_early(const BeaconState& s, Vec2<T> beacon, T horizontal, T apothems, T slant, T t_s) {
    const T rescue = options_.motion_early_sigmas, doubt = options_.motion_doubt_sigmas;
    if (options_.filter != RangeFilter::kMotion || !(rescue > T(0) || doubt > T(0))) return false;
    if (!motion_.started() || t_s - motion_fix_t_ > options_.filter_reset_s) return false;
    if (!(horizontal < s.tracker.predict(t_s))) return false;
    motion_.predict(t_s);
    const T range_m = horizontal + apothems;
    const T variance = T(1) / range_weight(horizontal / slant);
    const T z = motion_.agile().normalized_innovation(beacon, range_m, variance);
    if (rescue > T(0) && !(z < -rescue)) return true;
    if (doubt > T(0) && !(z < -doubt)) motion_.widen_to(beacon, range_m, variance, options_.motion_widen_sigmas);
    return false;
  }

  // Keeps a reading that goes into no fix (gated, off the track, untracked) for the check
  // that no reading is shorter than the fix allows.
  void unused(int b, T slant, T c, T range_m) {
    if (unused_count_ < L::kMaxReadings) unused_[unused_count_++] = {b, range_m, slant, c};
  }

  // Counts, for each beacon without a reading this cycle that surely hears p, one more silent
  // fix; whether one has been silent silent_beacon_cycles fixes (and not yet given up on).
  bool silenced(Vec2<T> p, int room) {
    if (options_.silent_beacon_cycles <= 0) return false;
    bool silent = false;
    for (int b = 0; b < deployment_->beacon_count(); ++b) {
      BeaconState& s = beacons_[b];
      if (s.seen_cycle == cycle_number_) {
        s.silent = 0;
        continue;
      }
      if (s.silent >= options_.silent_beacon_give_up || !hears(b, p, room, false)) continue;
      ++s.silent;
      silent = silent || (s.silent >= options_.silent_beacon_cycles && s.silent < options_.silent_beacon_give_up);
    }
    return silent;
  }

  // Whether a root is where the robot can be: in a room (when the deployment has rooms), on
  // its navigable region give or take `tolerance` (navigable_tolerance_m when negative) and
  // within the arcs of the beacons that heard it.
  bool feasible(Vec2<T> p, int m, T tolerance = T(-1)) const {
    if (deployment_->room_count() > 0 && deployment_->room_at(p, last_room_) < 0) return false;
    if (!(tolerance >= T(0))) tolerance = options_.navigable_tolerance_m;
    if (deployment_->robot_radius_m > T(0) && !deployment_->navigable(p, tolerance)) return false;
    for (int j = 0; j < m; ++j) {
      if (!beacons_[index_[j]].arc.contains(p - obs_[j].beacon)) return false;
    }
    return true;
  }

  T distance_to_last(Vec2<T> p) const { return squared_norm(p - last_position_); }

  // Whether every beacon that gave one of the m readings hears p directly (SPEC §3, through
  // the walls, openings and furniture the deployment knows).
  bool hearable(Vec2<T> p, int m) const {
    const int room = deployment_->room_count() > 0 ? deployment_->room_at(p, last_room_) : -1;
    for (int j = 0; j < m; ++j) {
      if (!hears(index_[j], p, room, true)) return false;
    }
    return true;
  }

  // Deployment::hears() with the limits cached and widened (kept readings) or narrowed (to
  // call a reading an echo); a path inside one open room needs no wall or obstacle test.
  bool hears(int beacon, Vec2<T> p, int room_of_p, bool widened) const {
    const BeaconState& s = beacons_[beacon];
    const HearingLimits& h = s.hearing[widened ? 0 : 1];
    const BeaconSite<T>& b = deployment_->beacon(beacon);
    const Vec2<T> d = p - b.position_m;
    const T d2 = squared_norm(d);
    if (d2 + s.dh_m * s.dh_m > h.range2) return false;
    if (d2 < h.d_lo * h.d_lo || d2 > h.d_hi * h.d_hi) return false;
    if (!h.arc.contains(d)) return false;
    if (room_of_p >= 0 && room_of_p == b.room && room_of_p < L::kMaxRooms && room_open_[room_of_p]) return true;
    // Line of sight has the slack too: a noisy position a few centimetres from the edge of a
    // shadow (a wall's end, a tall cabinet) may fall on either side of it. Widened, p is heard
    // when the path to it or to a point the slack away is clear; narrowed, only when all are.
    const bool clear = deployment_->clear_path(beacon, p);
    const T e = options_.hearing_slack;
    if (clear != widened && e > T(0)) {
      const Vec2<T> near[4] = {{p.x + e, p.y}, {p.x - e, p.y}, {p.x, p.y + e}, {p.x, p.y - e}};
      for (const Vec2<T>& q : near) {
        if (deployment_->clear_path(beacon, q) == widened) return widened;
      }
    }
    return clear;
  }

  // Whether the last fix is recent enough to say where the robot is now (gating on).
  bool last_fix_recent() const {
    if (!has_last_) return false;
    const T dt = cycle_t_ > last_t_ ? cycle_t_ - last_t_ : T(0);
    return options_.max_speed_mps >= T(0) && dt <= options_.fix_expiry_s && options_.max_speed_mps * dt <= T(0.5);
  }

  // Which of two positions the last fix picks: the nearer one, when the other is farther than
  // the robot can have moved since (with gating off, always the nearer). -1: it cannot tell.
  int last_fix_picks(Vec2<T> p0, Vec2<T> p1) const {
    if (!has_last_) return -1;
    const T d0 = distance_to_last(p0), d1 = distance_to_last(p1);
    const int nearer = d1 < d0 ? 1 : 0;
    if (options_.max_speed_mps < T(0)) return nearer;
    if (!last_fix_recent()) return -1;
    const T dt = cycle_t_ > last_t_ ? cycle_t_ - last_t_ : T(0);
    const T allowed = options_.max_speed_mps * dt + options_.gate_margin_m;
    return (nearer ? d0 : d1) > allowed * allowed ? nearer : -1;
  }

  // Whether p is where the robot can be now, given a recent last fix and its top speed.
  bool within_reach(Vec2<T> p) const {
    if (!last_fix_recent()) return true;
    const T dt = cycle_t_ > last_t_ ? cycle_t_ - last_t_ : T(0);
    const T allowed = options_.max_speed_mps * dt + options_.gate_margin_m;
    return distance_to_last(p) <= allowed * allowed;
  }

  // Picks one of two candidate roots (seed §11.2): the one in a room, on its navigable region
  // (but not for lying off it by less than mirror_navigable_tolerance_m), in the hearing
  // beacons' arcs and within the robot's reach of a recent last fix; if both are, the one both beacons
  // can hear (line of sight); if still both, the one near the last fix when the other is out
  // of the robot's reach since. Returns 0 or 1, and the status the choice leaves.
  int choose(const Vec2<T> roots[2], int m, FixStatus* status) const {
    bool f0 = feasible(roots[0], m) && within_reach(roots[0]);
    bool f1 = feasible(roots[1], m) && within_reach(roots[1]);
    // A lone survivor must be where its beacons hear it: an echo can put one root in a room
    // and in the arcs, and a last fix that followed the mirror image would keep choosing it.
    if (f0 != f1) {
      if (f0) f0 = hearable(roots[0], m);
      if (f1) f1 = hearable(roots[1], m);
    }
    if (f0 && f1) {
      const bool h0 = hearable(roots[0], m), h1 = hearable(roots[1], m);
      if (h0 != h1) {
        f0 = h0;
        f1 = h1;
      }
    }
    if (f0 != f1) {
      // Dismissing a root for its mirror takes a clear margin off the navigable region.
      const int loser = f0 ? 1 : 0;
      if (!feasible(roots[loser], m) && feasible(roots[loser], m, options_.mirror_navigable_tolerance_m) &&
          within_reach(roots[loser]) && hearable(roots[loser], m)) {
        f0 = f1 = true;
      }
    }
    if (f0 != f1) {
      *status = FixStatus::kOk;
      return f0 ? 0 : 1;
    }
    const int picked = last_fix_picks(roots[0], roots[1]);
    if (!f0) {
      *status = FixStatus::kNoFeasibleRoot;
      return picked < 0 ? 0 : picked;
    }
    *status = picked < 0 ? FixStatus::kAmbiguous : FixStatus::kOk;
    return picked < 0 ? 0 : picked;
  }

  // How reading j sits against a position: +1 within the tolerance, 0 longer (an echo or a
  // late detection can be), -1 shorter (nothing arrives before the direct path).
  int consistency(Vec2<T> p, int j, T* excess_out = nullptr) const {
    const RangeObservation<T>& o = obs_[j];
    const T sigma = T(1) / math::sqrt(o.weight);
    T tolerance = options_.consistency_sigmas * sigma;
    if (tolerance < options_.consistency_floor_m) tolerance = options_.consistency_floor_m;
    const T excess = o.range_m - norm(p - o.beacon);
    if (excess_out) *excess_out = excess - tolerance;
    if (excess <= tolerance && -excess <= tolerance) return 1;
    return excess > T(0) ? 0 : -1;
  }

  // With three or more readings: if some reading does not fit the fix, or the fix lies
  // outside every room or outside a hearing beacon's arc (a mirror image that an echo made
  // look consistent), keep the largest subset that fits (smallest cost among equals),
  // dropping only readings that are longer than the distance the subset's fix gives them. Returns the readings kept; obs_ and the
  // statuses are rearranged accordingly. Subsets are searched only up to kMaxConsistencyReadings
  // readings (enough for one room; beyond, the plain solution stands).
  static constexpr int kMaxConsistencyReadings = 8;
  // The number of readings a subset mask holds (portable: no compiler builtin).
  static int bit_count(unsigned mask) {
    int n = 0;
    for (; mask != 0u; mask &= mask - 1u) ++n;
    return n;
  }
  int keep_consistent(int m, int n, Fix<T, L>* fix) {
    if (fix->usable() && feasible(fix->position, m) && hearable(fix->position, m)) {
      bool all = true;
      for (int j = 0; j < m && all; ++j) all = consistency(fix->position, j) == 1;
      if (all) return m;
    }
    if (m > kMaxConsistencyReadings) return m;
    unsigned best_mask = 0;
    bool best_both_roots = false;  // both roots of a two-reading subset fit: still a mirror choice
    Vec2<T> best_position;
    T best_cost = math::limits<T>::max();
    // Another layout of the same size that fits, at a position of its own: without a recent
    // last fix nothing tells which readings are the echoes.
    bool rival = false;
    Vec2<T> rival_position;
    const bool guided = last_fix_recent();  // a recent last fix decides between layouts
    RangeObservation<T> sub[kMaxConsistencyReadings];
    for (int size = m - 1; size >= 2 && best_mask == 0; --size) {
      for (unsigned mask = 0; mask < (1u << m); ++mask) {
        if (bit_count(mask) != size) continue;
        int k = 0;
        for (int j = 0; j < m; ++j) {
          if (mask & (1u << j)) sub[k++] = obs_[j];
        }
        Vec2<T> candidates[2];
        int count = 0;
        if (size == 2) {
          const CircleIntersection<T> ci = intersect_circles(sub[0].beacon, sub[0].range_m, sub[1].beacon, sub[1].range_m);
          if (ci.kind == CircleCase::kConcentric) continue;
          candidates[count++] = ci.roots[0];
          if (ci.kind == CircleCase::kTwoPoints) candidates[count++] = ci.roots[1];
        } else {
          Vec2<T> x;
          if (!linearized_position(sub, size, &x)) continue;
          const SolverSummary<T> summary = solve_ranges(sub, size, &x, options_.solver);
          if (summary.status != SolverStatus::kConverged && summary.status != SolverStatus::kMaxIterations) continue;
          candidates[count++] = x;
        }
        int fitting = 0;
        for (int c = 0; c < count; ++c) {
          const Vec2<T> p = candidates[c];
          const int room = deployment_->room_count() > 0 ? deployment_->room_at(p, last_room_) : -1;
          if (deployment_->room_count() > 0 && room < 0) continue;
          if (!within_reach(p)) continue;
          bool fits = true;
          T cost = T(0);
          T excess = T(0);
          for (int j = 0; j < m && fits; ++j) {
            T beyond = T(0);  // how far a longer reading exceeds the tolerance
            const int verdict = consistency(p, j, &beyond);
            if (mask & (1u << j)) {
              // A kept reading fits and its beacon hears the position directly.
              fits = verdict == 1 && hears(index_[j], p, room, true);
              const T r = norm(p - obs_[j].beacon) - obs_[j].range_m;
              cost += obs_[j].weight * r * r;
            } else {
              // A dropped one is longer: a late detection if its beacon hears the position,
              // else an echo.
              fits = verdict == 0 && (beyond <= options_.late_detection_m || !hears(index_[j], p, room, false));
              excess += beyond;
            }
          }
          if (!fits) continue;
          ++fitting;
          // Between layouts that fit equally, a recent last fix knows where the robot is; two
          // readings fit their own circles exactly, so without it the smaller excess decides,
          // and a rival layout elsewhere leaves the fix kAmbiguous.
          cost = guided ? distance_to_last(p) : cost + excess * excess;
          if (!guided && best_mask != 0 && squared_norm(p - best_position) > T(0.01)) {
            rival = true;
            rival_position = cost < best_cost ? best_position : p;
          }
          if (cost < best_cost) {
            best_cost = cost;
            best_mask = mask;
            best_position = p;
          }
        }
        if (best_mask == mask) best_both_roots = fitting == 2;
      }
    }
    if (best_mask == 0) {
      // Nothing fits: with no consistent subset, a solution outside the rooms or the arcs is
      // no fix at all.
      if (fix->usable() && !feasible(fix->position, m)) fix->status = FixStatus::kNoFeasibleRoot;
      return m;
    }
    // Compact the kept readings, mark the others, and solve again with the kept ones.
    int k = 0;
    for (int j = 0; j < m; ++j) {
      if (best_mask & (1u << j)) {
        obs_[k] = obs_[j];
        horizontal_[k] = horizontal_[j];
        index_[k] = index_[j];
        new_track_[k] = new_track_[j];
        reading_of_[k] = reading_of_[j];
        ++k;
      } else if (reading_of_[j] < n) {
        fix->reading_status[reading_of_[j]] = ReadingStatus::kInconsistent;
        fix->range_m[reading_of_[j]] = T(0);
      }
    }
    fix->position = best_position;
    if (k == 2) {
      solve_two(fix);
      // When the dropped readings rule out one root, the other is the fix.
      if (!best_both_roots && fix->has_alternative) {
        if (squared_norm(fix->alternative - best_position) < squared_norm(fix->position - best_position)) {
          const Vec2<T> t = fix->position;
          fix->position = fix->alternative;
          fix->alternative = t;
          covariance_and_cost(2, fix);
        }
        fix->status = FixStatus::kOk;
      }
    } else {
      least_squares(k, fix);
    }
    if (rival && fix->usable()) {
      fix->status = FixStatus::kAmbiguous;
      fix->has_alternative = true;
      fix->alternative = rival_position;
    }
    return k;
  }

  void solve(int m, Fix<T, L>* fix) {
    if (m == 2) {
      solve_two(fix);
    } else {
      solve_many(m, fix);
    }
  }

  // Two readings: circle intersection and the choice between its roots.
  void solve_two(Fix<T, L>* fix) {
    const CircleIntersection<T> ci = intersect_circles(obs_[0].beacon, obs_[0].range_m,
                                                       obs_[1].beacon, obs_[1].range_m);
    if (ci.kind == CircleCase::kConcentric) {
      fix->status = FixStatus::kSingular;
      return;
    }
    if ((ci.kind == CircleCase::kApart || ci.kind == CircleCase::kNested) &&
        ci.gap_m > options_.max_circle_gap_m) {
      fix->status = FixStatus::kNoIntersection;
      fix->position = ci.roots[0];
      return;
    }
    int chosen = 0;
    FixStatus status = FixStatus::kOk;
    if (ci.kind == CircleCase::kTwoPoints) {
      chosen = choose(ci.roots, 2, &status);
      fix->has_alternative = true;
      fix->alternative = ci.roots[1 - chosen];
    } else if (!feasible(ci.roots[0], 2)) {
      status = FixStatus::kNoFeasibleRoot;
    }
    fix->status = status;
    fix->position = ci.roots[chosen];
    if (ci.kind == CircleCase::kTwoPoints) {
      // On both circles: no residual, and the Jacobian rows need no square root.
      Sym2<T> a;
      for (int j = 0; j < 2; ++j) {
        const Vec2<T> u = (T(1) / obs_[j].range_m) * (fix->position - obs_[j].beacon);
        a.xx += obs_[j].weight * u.x * u.x;
        a.xy += obs_[j].weight * u.x * u.y;
        a.yy += obs_[j].weight * u.y * u.y;
      }
      a.invert(&fix->covariance);
      fix->initial_cost = fix->final_cost = T(0);
    } else {
      covariance_and_cost(2, fix);
    }
  }

  // The Cramér-Rao covariance and the cost at a position found without least squares.
  void covariance_and_cost(int m, Fix<T, L>* fix) const {
    Vec2<T> g;
    Sym2<T> a;
    const Vec2<T> ref = obs_[0].beacon;
    fix->final_cost = detail::evaluate_ranges(obs_, m, ref, fix->position - ref, &g, &a);
    fix->initial_cost = fix->final_cost;
    a.invert(&fix->covariance);
  }

  // Three or more: least squares from the closed-form start. Beacons on one line leave the
  // mirror choice of two beacons: start from the widest pair's chosen root, and solve from the
  // other one too, as the alternative.
  void solve_many(int m, Fix<T, L>* fix) {
    if (linearized_position(obs_, m, &fix->position)) {
      least_squares(m, fix);
      return;
    }
    int a = 0, b = 1;
    T widest = T(-1);
    for (int i = 0; i < m; ++i) {
      for (int j = i + 1; j < m; ++j) {
        const T d = squared_norm(obs_[i].beacon - obs_[j].beacon);
        if (d > widest) {
          widest = d;
          a = i;
          b = j;
        }
      }
    }
    const CircleIntersection<T> ci = intersect_circles(obs_[a].beacon, obs_[a].range_m,
                                                       obs_[b].beacon, obs_[b].range_m);
    if (ci.kind == CircleCase::kConcentric) {
      fix->status = FixStatus::kSingular;
      return;
    }
    if (ci.kind != CircleCase::kTwoPoints) {
      fix->position = ci.roots[0];
      least_squares(m, fix);
      return;
    }
    FixStatus choice = FixStatus::kOk;
    const int chosen = choose(ci.roots, m, &choice);
    Vec2<T> other = ci.roots[1 - chosen];
    solve_ranges(obs_, m, &other, options_.solver);
    fix->has_alternative = true;
    fix->alternative = other;
    fix->position = ci.roots[chosen];
    least_squares(m, fix);
    if (fix->usable() && choice != FixStatus::kOk) fix->status = choice;
  }

  void least_squares(int m, Fix<T, L>* fix) {
    Vec2<T> x = fix->position;
    const SolverSummary<T> summary = solve_ranges(obs_, m, &x, options_.solver);
    fix->position = x;
    fix->iterations = summary.iterations;
    fix->initial_cost = summary.initial_cost;
    fix->final_cost = summary.final_cost;
    fix->covariance = summary.covariance;
    switch (summary.status) {
      case SolverStatus::kConverged: fix->status = FixStatus::kOk; break;
      case SolverStatus::kMaxIterations: fix->status = FixStatus::kNotConverged; break;
      default: fix->status = FixStatus::kSingular; break;
    }
  }

  // Both apothems projected on the line between each beacon and `robot`: the receiver's by
  // the deviation of its nearest receiver's normal, the ring's as its mean over the emitters'
  // sector (the heading unknown; apothem.hpp).
  T apothems_toward(int b, Vec2<T> robot) const {
    const Vec2<T> d = robot - deployment_->beacon(b).position_m;
    const T d2 = squared_norm(d);
    if (!(d2 > T(1e-6))) return ring_projected_apothem_ + receiver_apothem_;
    return ring_projected_apothem_ + receiver_apothem_ * beacons_[b].normals.nearest_cos(d * (T(1) / math::sqrt(d2)));
  }

  // The apothems projected from the cycle's first solution: when the cycle had nowhere to
  // project them from (no recent fix, or one far from it), and with a known heading, the
  // ring's own emitter nearest each beacon (apothem.hpp). The ranges are corrected so and the
  // fix solved again from there. An alternative that was the mirror root of the same ranges
  // is solved again from its own projections (a robot there would time the same flights);
  // one from other beacons (a rival layout) stays as it was.
  void refine_apothems(const Cycle<T>& cycle, bool heading, int m, Fix<T, L>* fix) {
    bool mirror = fix->has_alternative;
    for (int j = 0; j < m && mirror; ++j) {
      const T miss = norm(fix->alternative - obs_[j].beacon) - obs_[j].range_m;
      mirror = miss < T(0.01) && miss > T(-0.01);
    }
    if (m == 2) {
      // Two circles that nearly touch put both roots close to the line of the beacons, one on
      // either side of a robot there: project towards their midpoint, not one of them.
      const CircleIntersection<T> ci = intersect_circles(obs_[0].beacon, obs_[0].range_m, obs_[1].beacon, obs_[1].range_m);
      if (squared_norm(ci.roots[1] - ci.roots[0]) < T(kFarReference_m * kFarReference_m)) {
        project_apothems(cycle, heading, m, (ci.roots[0] + ci.roots[1]) * T(0.5));
        const CircleIntersection<T> again = intersect_circles(obs_[0].beacon, obs_[0].range_m, obs_[1].beacon, obs_[1].range_m);
        const int nearer = nearer_root_index(again, fix->position);
        fix->position = again.roots[nearer];
        if (mirror) fix->alternative = again.roots[1 - nearer];
        covariance_and_cost(2, fix);
        return;
      }
    }
    if (mirror) {
      project_apothems(cycle, heading, m, fix->alternative);
      if (m == 2) {
        fix->alternative = nearer_root(fix->alternative);
      } else {
        solve_ranges(obs_, m, &fix->alternative, options_.solver);
      }
    }
    project_apothems(cycle, heading, m, fix->position);
    if (m == 2) {
      fix->position = nearer_root(fix->position);
      covariance_and_cost(2, fix);
    } else {
      // From the closed-form start again: in float the solver stops on steps under a
      // millimetre or two, and the correction is of that size.
      Vec2<T> start;
      if (linearized_position(obs_, m, &start)) fix->position = start;
      const FixStatus before = fix->status;
      least_squares(m, fix);
      if (fix->usable() && before == FixStatus::kAmbiguous) fix->status = before;
    }
  }

  // Which of two roots lies nearer p, and the root of obs_'s two circles nearer p.
  static int nearer_root_index(const CircleIntersection<T>& ci, Vec2<T> p) {
    return squared_norm(ci.roots[1] - p) < squared_norm(ci.roots[0] - p) ? 1 : 0;
  }
  Vec2<T> nearer_root(Vec2<T> p) const {
    const CircleIntersection<T> ci = intersect_circles(obs_[0].beacon, obs_[0].range_m, obs_[1].beacon, obs_[1].range_m);
    return ci.roots[nearer_root_index(ci, p)];
  }

  // obs_'s ranges with both apothems projected towards a robot at p.
  void project_apothems(const Cycle<T>& cycle, bool heading, int m, Vec2<T> p) {
    for (int j = 0; j < m; ++j) {
      T apothems = apothems_toward(index_[j], p);
      if (heading) {
        const Vec2<T> d = obs_[j].beacon - p;
        apothems += deployment_->ring.projected_apothem(math::atan2(d.y, d.x) - cycle.heading_rad) - ring_projected_apothem_;
      }
      obs_[j].range_m = horizontal_[j] + apothems;
    }
  }

  const Deployment<T, L>* deployment_;
  LocalizerOptions<T> options_;
  bool valid_ = false;
  T receiver_apothem_ = T(0);
  T inverse_sigma_ = T(1);     // 1/sigma_range_m
  T inverse_variance_ = T(1);  // of a range, 1/sigma_range_m²
  T ring_projected_apothem_ = T(0);  // the ring's, its mean over the emitters' sector
  bool has_reference_ = false;       // this cycle's: where the apothems are projected towards
  Vec2<T> reference_;
  BeaconState beacons_[L::kMaxBeacons];
  bool room_open_[L::kMaxRooms] = {};
  RangeObservation<T> obs_[L::kMaxReadings];
  T horizontal_[L::kMaxReadings] = {};
  int index_[L::kMaxReadings] = {};
  bool new_track_[L::kMaxReadings] = {};  // kMotion: the slot's beacon's track is new
  int settle_ = 1;  // options_.settle_length()
  int reading_of_[L::kMaxReadings] = {};  // which of the cycle's readings fills each slot
  uint32_t cycle_number_ = 0;
  bool has_last_ = false;
  Vec2<T> last_position_;
  MotionModels<T> motion_;
  int motion_far_ = 0;     // fixes in a row far from the motion filter's prediction
  int motion_fixes_ = 0;   // fixes since it (re)started, counted up to what matters
  T motion_fix_t_ = T(0);  // time of its last fix
  T last_t_ = T(0);
  T cycle_t_ = T(0);  // time of the cycle being solved
  bool has_cycle_ = false;        // a cycle since the start or reset()
  T previous_cycle_t_ = T(0);     // the cycle before it, for previous_burst_echoes
  bool has_previous_cycle_ = false;
  bool cycles_frequent_ = false;  // the cycle before came within filter_reset_s / 2
  T last_uncertainty_m_ = T(0);  // 3σ of the last fix
  int last_room_ = -1;
  int rejected_cycles_ = 0;
  int short_gated_ = 0;  // readings this cycle gated for being shorter than the last fix allows
  bool has_contradicted_ = false;  // the last kContradicted position, and when
  Vec2<T> contradicted_;
  T contradicted_t_ = T(0);
  int contradicted_pair_[2] = {-1, -1};  // the two beacons that made it, lower index first
  int unused_count_ = 0;  // readings this cycle that went into no fix, and their ranges
  struct Unused {
    int beacon = 0;
    T range_m = T(0);    // centre to centre
    T slant_m = T(0);    // as measured, for previous_burst_echoes
    T speed_mps = T(0);  // the speed of sound it was measured at
  };
  Unused unused_[L::kMaxReadings];
  int outvoted_cycles_ = 0;
  T cached_temperature_c_ = math::limits<T>::quiet_nan();
  T cached_speed_ = T(0);
};

}  // namespace sappo::core
