// SAPPO localization core: the Localizer's options, one struct per concern.
//
// LocalizerOptions inherits them all, so every option is reached by its own name
// (`o.gate_late_sigmas`, `o.motion_accel_psd`); each concern checks its own fields in
// IsValid(const char** why). Why the defaults are what they are: docs/firmware.md §5.
#pragma once

#include "sappo/core/filters.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/trilateration.hpp"

namespace sappo::core {

// What a reading is: its noise, the air it crossed, and how it comes late.
template <class T>
struct RangingOptions {
  // 1σ of a slant range, c·σ_t (SPEC §2: 25 µs at 343 m/s is 8.6 mm): weights and covariance.
  T sigma_range_m = T(0.0086);
  // Relative humidity for the speed of sound; negative: not known, dry-air formula.
  T humidity_pct = T(-1);
  // How much longer than the direct path a late detection makes a reading of a beacon that
  // does hear the robot directly (seed §13: whole 40 kHz cycles of 8.6 mm; six of them). A
  // reading longer than that comes from a beacon that cannot hear the position: an echo.
  T late_detection_m = T(0.06);
  // The late detections as the motion filter models them: 1 to late_cycles whole cycles of
  // the carrier (late_cycle_m), as likely.
  T late_cycle_m = T(0.0086);
  int late_cycles = 6;

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (!(sigma_range_m > T(0))) why = "sigma_range_m: must be > 0";
    else if (!(humidity_pct <= T(100))) why = "humidity_pct: must be <= 100 (negative: unknown)";
    else if (!(late_detection_m >= T(0))) why = "late_detection_m: must be >= 0";
    else if (!(late_cycle_m > T(0)) || late_cycles < 1) why = "late_cycle_m: must be > 0, late_cycles >= 1";
    if (error) *error = why;
    return why == nullptr;
  }
};

// The gate against the last fix (seed §11.1.2): a robot cannot have moved farther than its
// top speed allows since.
template <class T>
struct GateOptions {
  // A reading whose horizontal range differs from the distance between the last fix and its
  // beacon by more than max_speed_mps·Δt + gate_margin_m (+ 3σ of the last fix) is kGated.
  // 0: the robot stands still (only the margin); negative disables gating. A last fix older
  // than fix_expiry_s gates nothing: the robot may have been carried anywhere since.
  T max_speed_mps = T(1);
  T gate_margin_m = T(0.05);
  T fix_expiry_s = T(1);
  // Cycles that gated two readings or more, or one shorter than the last fix allows, and
  // gave no usable fix: after this many in a row the last fix is forgotten (it was probably
  // wrong) and the next readings are taken ungated.
  int reset_after_rejected_cycles = 5;
  // Cycles in which at least two readings are gated and fewer are used, or one is gated for
  // being shorter than the last fix allows (an echo or a late detection is only ever longer):
  // after this many in a row it is the last fix that is wrong, and it is forgotten. A single
  // reading gated for being too long is more likely an echo, no evidence against the fix.
  int reset_after_outvoted_cycles = 3;
  // The last fix let go of on those second thoughts is doubted, not disproved: the readings
  // that outvoted it may be echoes (a robot close under two beacons' cones hears only their
  // echoes, which fit a two-beacon solution metres away). For this long after it, a fix from
  // two readings is kContradicted; three readings that fit, or a fix where it was, settle the
  // doubt.
  T doubt_s = T(3);

  // The top speed for the echo checks and the quiet cycle: no gating counts as standing still.
  T top_speed() const { return max_speed_mps > T(0) ? max_speed_mps : T(0); }

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (!(max_speed_mps == max_speed_mps)) why = "max_speed_mps: must be a number";
    else if (!(fix_expiry_s > T(0))) why = "fix_expiry_s: must be > 0";
    else if (!(gate_margin_m >= T(0))) why = "gate_margin_m: must be >= 0";
    else if (reset_after_rejected_cycles < 1) why = "reset_after_rejected_cycles: must be >= 1";
    else if (reset_after_outvoted_cycles < 1) why = "reset_after_outvoted_cycles: must be >= 1";
    else if (!(doubt_s >= T(0))) why = "doubt_s: must be >= 0";
    if (error) *error = why;
    return why == nullptr;
  }
};

// The range gate: each beacon's range tracked on range and rate (range_gate.hpp).
template <class T>
struct TrackOptions {
  // Once the tracker has gate_after readings, a reading later than its prediction by more
  // than gate_late_sigmas·σ, or earlier by more than gate_early_sigmas·σ, is kOffTrack: a
  // late detection or an echo. After gate_restart_after early rejections in a row, or
  // gate_restart_after_late late ones, the readings agree with each other and not with the
  // tracker, so the tracker restarts from the median of the last three. Late detections come
  // in runs by chance, early readings do not: the late run must be longer. 0 sigmas: no gate.
  T gate_late_sigmas = T(3);
  T gate_early_sigmas = T(4);
  int gate_after = 2;
  int gate_restart_after = 3;
  int gate_restart_after_late = 5;
  // While cycles come within filter_reset_s / 2 of each other, a tracker starts from the
  // median of its beacon's first three readings and holds the first two (kUntracked): one
  // reading alone cannot be judged, and one in ten is late. Sparser cycles (a log of single
  // bursts, the first burst after a pause) take every reading at once.
  bool hold_until_tracked = true;
  T track_alpha = T(0.4);
  T track_beta = T(0.1);
  // A reading the gate lets through moves the tracker as if it were at most this many σ later
  // than predicted: a late detection of a cycle or two passes the gate, and would otherwise
  // drag the tracker (and the next gate) after it. Nothing arrives early, so an early reading
  // is not limited. 0: no limit.
  T track_late_clip_sigmas = T(1.5);
  // A tracker starts, or restarts, only from three readings in a row that agree: within
  // track_agree_sigmas·σ of each other plus max_speed_mps times their time span. Echoes of an
  // earlier burst lie anywhere, and the median of three took one of them. 0: no such check.
  T track_agree_sigmas = T(7);

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (!(gate_late_sigmas >= T(0)) || !(gate_early_sigmas >= T(0))) why = "gate sigmas: must be >= 0";
    else if (gate_after < 1 || gate_restart_after < 1 || gate_restart_after_late < 1) why = "gate_after, gate_restart_after, gate_restart_after_late: must be >= 1";
    else if (!(track_alpha > T(0) && track_alpha <= T(1)) || !(track_beta >= T(0) && track_beta <= T(1))) why = "track_alpha in (0, 1], track_beta in [0, 1]";
    else if (!(track_late_clip_sigmas >= T(0))) why = "track_late_clip_sigmas: must be >= 0";
    else if (!(track_agree_sigmas >= T(0))) why = "track_agree_sigmas: must be >= 0";
    if (error) *error = why;
    return why == nullptr;
  }
};

// Where a root may lie, and when a fix is good enough to report (roots.hpp).
template <class T>
struct RootOptions {
  // A fix whose HDOP exceeds this (the beacons nearly in line with the robot) is
  // kPoorGeometry: its position stays in the Fix, but it is not usable and gates nothing.
  T max_hdop = T(5);
  // Two circles that miss each other by less than this (noise near the line of the two
  // beacons) are read as touching; by more, the cycle gives kNoIntersection.
  T max_circle_gap_m = T(0.05);
  // A root must lie within each hearing beacon's arc widened by this much on both sides:
  // the projected receiver apothem is taken as valid that far out, no direct path beyond.
  T arc_margin_rad = T(0.1745329);  // 10°
  // Margin on the range, arc and cone limits when the hearing model judges a position: a
  // kept beacon may hear a position this far outside them, a dropped one must not hear it
  // even this far inside to be taken for an echo (metres; radians for the angles). A noisy
  // position near a limit may fall on either side of it.
  T hearing_slack = T(0.035);
  // A root must be where the robot's centre can be (the navigable region), give or take
  // this much: the mirror image of a position near a wall often is not.
  T navigable_tolerance_m = T(0.05);
  // Of two roots, one is dismissed in favour of the other for lying off the navigable region
  // only when it lies off by more than this: a late detection puts a true root near a wall
  // past navigable_tolerance_m now and then, and a mirror image chosen for it once is what
  // every later two-beacon fix stays nearest to. Closer, the pair is ambiguous (or the last
  // fix picks). At least navigable_tolerance_m.
  T mirror_navigable_tolerance_m = T(0.10);
  // The mirror lock (localizer.hpp): a position and its mirror image closer than this (the
  // robot within 15 cm of the beacons' line) are too close for the last fix to say which the
  // robot is at: a late detection (8.6 mm), the gate's margin and a few cycles' drive swap
  // them. The side is then unknown until evidence says it.
  T mirror_lock_m = T(0.30);

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (!(max_hdop > T(0))) why = "max_hdop: must be > 0";
    else if (!(max_circle_gap_m >= T(0))) why = "max_circle_gap_m: must be >= 0";
    else if (!(arc_margin_rad >= T(0))) why = "arc_margin_rad: must be >= 0";
    else if (!(hearing_slack >= T(0))) why = "hearing_slack: must be >= 0";
    else if (!(mirror_navigable_tolerance_m >= navigable_tolerance_m)) why = "mirror_navigable_tolerance_m: must be >= navigable_tolerance_m";
    else if (!(mirror_lock_m >= T(0))) why = "mirror_lock_m: must be >= 0";
    if (error) *error = why;
    return why == nullptr;
  }
};

// Whether a fix agrees with every reading, and with every beacon's silence (consistency.hpp).
template <class T>
struct ConsistencyOptions {
  // Seed §11.1.2: with three or more readings, a reading farther than consistency_sigmas·σ
  // (at least consistency_floor_m) from the fix marks the cycle as holding a bad reading; the
  // largest subset that fits is kept, provided every dropped reading is longer than its
  // beacon's distance (an echo or a late detection: nothing arrives before the direct path).
  // 0 disables the check.
  T consistency_sigmas = T(4);
  T consistency_floor_m = T(0.02);
  // A beacon that surely hears a fix's position (the hearing model with hearing_slack inside
  // its limits, a clear path) but has given no reading at the last silent_beacon_cycles fixes
  // it should have heard says the fix is wrong (kContradicted): a direct beacon and an echo
  // that put the robot where a third beacon would hear it, or a two-beacon solution followed
  // into its mirror image. A reply is lost one time in fifty; five in a row are no chance.
  // After silent_beacon_give_up such fixes the beacon is taken for switched off or covered,
  // and its silence no longer counts until it answers again. 0: no check.
  int silent_beacon_cycles = 5;
  int silent_beacon_give_up = 300;

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (!(consistency_sigmas >= T(0))) why = "consistency_sigmas: must be >= 0";
    else if (silent_beacon_cycles < 0 || silent_beacon_give_up < silent_beacon_cycles) why = "silent_beacon_cycles: must be >= 0 and <= silent_beacon_give_up";
    else if (!(consistency_floor_m >= T(0))) why = "consistency_floor_m: must be >= 0";
    if (error) *error = why;
    return why == nullptr;
  }
};

// Echoes of the previous burst (echoes.hpp).
template <class T>
struct EchoOptions {
  // When bursts come sooner than their echoes die out (the seed's confirmation cycle,
  // §11.1.2: the next burst as soon as every beacon has answered), a beacon may time a wall
  // bounce of the previous burst before the new burst's direct path. Such a reading is kEcho,
  // not used and no evidence against any fix, when (1) with its beacon's reading of the cycle
  // before it agrees as the flight of one bounce of each previous burst and not as a direct
  // range (cycles of different lengths tell them apart), or (2) it is shorter than the last
  // fix allows and lies where a wall bounce of the previous burst from there arrives. A
  // reading shorter than a fix allows contradicts it unless it lies where such a bounce from
  // the fix arrives. false: no such checks (the echo-wait cycle has no such bounces).
  bool previous_burst_echoes = true;

  bool IsValid(const char** error) const {
    if (error) *error = nullptr;
    return true;
  }
};

// The motion filter, RangeFilter::kMotion (motion.hpp, motion_follow.hpp): the ranges go
// unfiltered (but gated) into the cycle's fix, and the fix's ranges into a constant-velocity
// Kalman filter of the robot's position and velocity, whose position the Fix reports.
template <class T>
struct MotionOptions {
  // How briskly the robot may change its velocity (white acceleration, m²/s³), and the agile
  // twin's for turns and stops: the two are one interacting multiple model, the robot
  // switching from smooth driving to manoeuvring at motion_to_agile_hz and back at
  // motion_to_smooth_hz (per second). 0 agile psd: the smooth filter alone.
  T motion_accel_psd = T(0.03);
  T motion_agile_accel_psd = T(0.5);
  T motion_to_agile_hz = T(0.5);
  T motion_to_smooth_hz = T(2);
  // In a turn the range tracker lags behind a range's rate and rejects good readings as
  // early: one it rejects as early is used all the same when it lies within
  // motion_early_sigmas of the agile filter's prediction (echoes, what that gate is for, lie
  // anywhere; 0: never). One farther short, within motion_doubt_sigmas, says the filters are
  // off (nothing arrives before the direct path): their position covariance is widened along
  // its direction until it lies within motion_widen_sigmas, so the fixes after it are
  // kUncertain until the ranges have pulled the filters back (0 doubt: never).
  T motion_early_sigmas = T(3.5);
  T motion_doubt_sigmas = T(12);
  T motion_widen_sigmas = T(2);
  // A beacon whose readings lie more than motion_bounce_sigmas longer than both filters
  // predict motion_bounce_after times in a row is left out of them until one does not: a wall
  // bounce its tracker settled on. A late detection is one reading in ten, rarely three in a
  // row. 0 after: never.
  T motion_bounce_sigmas = T(4);
  int motion_bounce_after = 3;
  // A fix whose 1σ (the root of the trace of the filters' position covariance) exceeds
  // motion_max_sigma_m is kUncertain: after a gap, a turn without ranges or a start, the
  // filter says itself that it may be off by 5 cm (4.3σ), the error a usable fix must stay
  // within (docs/firmware.md §5.6; 0: no limit).
  T motion_max_sigma_m = T(0.0115);
  // So is one whose prediction, before the cycle's ranges, had a 1σ above
  // motion_max_prior_sigma_m: ranges after a gap can agree with a filter that drifted in it,
  // through a late detection, and shrink its covariance at once (0: no limit). By default
  // kMotionPriorSigmaRatio times motion_max_sigma_m.
  static constexpr double kMotionPriorSigmaRatio = 1.5;
  T motion_max_prior_sigma_m = T(kMotionPriorSigmaRatio) * motion_max_sigma_m;
  // One knob for both limits, as `sappo verify --motion-max-sigma` and `sappo firmware
  // --motion-max-sigma` set them.
  void set_motion_max_sigma(T m) {
    motion_max_sigma_m = m;
    motion_max_prior_sigma_m = T(kMotionPriorSigmaRatio) * m;
  }
  // The filter starts at a fix, standing still give or take motion_start_speed_mps (1σ), with
  // the fix's covariance times motion_start_variance_scale (2σ for σ): a single fix may hold
  // a bounce or a late detection its covariance knows nothing of.
  T motion_start_speed_mps = T(0.2);
  T motion_start_variance_scale = T(4);
  // A beacon's tracker (re)started from a few readings, one in ten late, has not seen its
  // track through: a run of late detections looks like a range that grows, and where that
  // beacon alone fixes one direction no residual shows it. Its first motion_new_track_readings
  // readings count with motion_new_track_variance_scale times their variance beside beacons
  // whose tracks are settled (a restart on early readings excepted: nothing arrives early).
  // 0 readings: never.
  int motion_new_track_readings = 3;
  T motion_new_track_variance_scale = T(4);
  // It starts again after filter_reset_s without a fix, or when motion_restart_after fixes in
  // a row lie farther than motion_restart_sigmas from its prediction (the fix's covariance and
  // the filter's together): the robot was carried, or the filter followed a wrong fix. After
  // a (re)start the first motion_confirm_fixes − 1 fixes are kTentative: one fix alone is the
  // cycle's noise, the filter has nothing to average yet.
  T motion_restart_sigmas = T(5);
  int motion_restart_after = 2;
  int motion_confirm_fixes = 2;
  // A range farther than motion_gate_sigmas from the prediction is left out; one longer than
  // predicted counts as at most motion_late_clip_sigmas longer (late detections pass any gate;
  // 0: no limit); and a range counts as much as the chance that it is not late:
  // motion_late_share of the readings come late (seed §13: about one in ten), by 1 to
  // late_cycles whole cycles of late_cycle_m (0 share: off).
  T motion_gate_sigmas = T(6);
  T motion_late_clip_sigmas = T(1);
  T motion_late_share = T(0.1);

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (!(motion_accel_psd > T(0))) why = "motion_accel_psd: must be > 0";
    else if (!(motion_agile_accel_psd >= T(0))) why = "motion_agile_accel_psd: must be >= 0";
    else if (!(motion_to_agile_hz > T(0)) || !(motion_to_smooth_hz > T(0))) why = "motion_to_agile_hz, motion_to_smooth_hz: must be > 0";
    else if (!(motion_early_sigmas >= T(0))) why = "motion_early_sigmas: must be >= 0";
    else if (!(motion_doubt_sigmas == T(0) || motion_doubt_sigmas >= motion_early_sigmas)) why = "motion_doubt_sigmas: must be 0 or >= motion_early_sigmas";
    else if (!(motion_widen_sigmas > T(0))) why = "motion_widen_sigmas: must be > 0";
    else if (!(motion_bounce_sigmas > T(0)) || motion_bounce_after < 0) why = "motion_bounce_sigmas: must be > 0, motion_bounce_after >= 0";
    else if (!(motion_max_prior_sigma_m >= T(0))) why = "motion_max_prior_sigma_m: must be >= 0";
    else if (!(motion_max_sigma_m >= T(0))) why = "motion_max_sigma_m: must be >= 0";
    else if (!(motion_start_speed_mps > T(0))) why = "motion_start_speed_mps: must be > 0";
    else if (!(motion_start_variance_scale >= T(1))) why = "motion_start_variance_scale: must be >= 1";
    else if (motion_new_track_readings < 0 || !(motion_new_track_variance_scale >= T(1))) why = "motion_new_track_readings: must be >= 0, motion_new_track_variance_scale >= 1";
    else if (!(motion_restart_sigmas > T(0))) why = "motion_restart_sigmas: must be > 0";
    else if (motion_restart_after < 1 || motion_confirm_fixes < 1) why = "motion_restart_after, motion_confirm_fixes: must be >= 1";
    else if (!(motion_gate_sigmas >= T(0))) why = "motion_gate_sigmas: must be >= 0";
    else if (!(motion_late_clip_sigmas >= T(0))) why = "motion_late_clip_sigmas: must be >= 0";
    else if (!(motion_late_share >= T(0) && motion_late_share < T(1))) why = "motion_late_share: must be in [0, 1)";
    if (error) *error = why;
    return why == nullptr;
  }
};

// The optional range filter per beacon (filters.hpp) and when a fix counts as settled.
template <class T>
struct FilterOptions {
  RangeFilter filter = RangeFilter::kNone;
  int window = 4;             // moving average and median, 1..Limits::kMaxWindow
  T ema_alpha = T(0.5);       // EMA, (0, 1]
  T kalman_q_m2 = T(1e-4);    // Kalman process variance per reading; r is sigma_range_m²
  T filter_reset_s = T(1);    // a beacon silent for longer restarts its filter
  // A moving average, median, EMA or Kalman filter whose last reading is older than this
  // starts again: averaged across a gap in its readings (lost replies, late detections set
  // aside), stale ranges of a robot that has moved since put the fix decimetres off where
  // the geometry magnifies them. Five 30 ms cycles.
  T filter_gap_s = T(0.15);
  // A fix is settled (Fix::settled) when every reading in it has been through its beacon's
  // filter at least this many times since the filter (re)started: before that the filter has
  // averaged nothing yet (after a start, a kidnap, a silence). 0: the filter's own length
  // (LocalizerOptions::settle_length()). With kMotion: this many fixes since the motion filter
  // (re)started (0: four). Without a filter every fix is settled.
  int settle_readings = 0;

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (window < 1) why = "window: must be >= 1";
    else if (!(ema_alpha > T(0) && ema_alpha <= T(1))) why = "ema_alpha: must be in (0, 1]";
    else if (!(kalman_q_m2 >= T(0))) why = "kalman_q_m2: must be >= 0";
    else if (!(filter_reset_s >= T(0))) why = "filter_reset_s: must be >= 0";
    else if (!(filter_gap_s >= T(0))) why = "filter_gap_s: must be >= 0";
    else if (settle_readings < 0) why = "settle_readings: must be >= 0";
    if (error) *error = why;
    return why == nullptr;
  }
};

template <class T>
struct LocalizerOptions : RangingOptions<T>, GateOptions<T>, TrackOptions<T>, RootOptions<T>,
                          ConsistencyOptions<T>, EchoOptions<T>, MotionOptions<T>, FilterOptions<T> {
  SolverOptions<T> solver;  // least squares for three readings or more

  // How many readings (kMotion: fixes) a filter needs behind it before its output is an
  // average: settle_readings, or the filter's own length, at most max_window.
  int settle_length(int max_window) const {
    if (this->settle_readings > 0) return this->settle_readings;
    T n = T(1);
    switch (this->filter) {
      case RangeFilter::kMovingAverage:
      case RangeFilter::kMedian: n = T(this->window); break;
      case RangeFilter::kEma: n = T(2) / this->ema_alpha - T(1); break;
      case RangeFilter::kTrack: n = T(2) / this->track_alpha - T(1); break;
      case RangeFilter::kMotion: n = T(4); break;  // fixes since the motion filter started
      case RangeFilter::kKalman: {
        const T r = this->sigma_range_m * this->sigma_range_m;
        n = this->kalman_q_m2 > T(0) ? math::sqrt(r / this->kalman_q_m2) : T(max_window);
        break;
      }
      default: break;
    }
    if (!(n < T(max_window))) return max_window;  // also NaN
    int k = static_cast<int>(n);
    if (T(k) < n) ++k;  // ceil
    return k < 1 ? 1 : k;
  }

  // Each concern in turn, then the solver's; the first rule broken names itself.
  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (RangingOptions<T>::IsValid(&why) && GateOptions<T>::IsValid(&why) && TrackOptions<T>::IsValid(&why) &&
        RootOptions<T>::IsValid(&why) && ConsistencyOptions<T>::IsValid(&why) && EchoOptions<T>::IsValid(&why) &&
        MotionOptions<T>::IsValid(&why) && FilterOptions<T>::IsValid(&why)) {
      solver.IsValid(&why);
    }
    if (error) *error = why;
    return why == nullptr;
  }
};

}  // namespace sappo::core
