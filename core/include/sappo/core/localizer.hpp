// SAPPO localization core: the Localizer, one cycle of readings in, one fix out.
//
//   Deployment<float, L> deployment;                 // filled once (sappo_deployment::load)
//   Localizer<float, L> localizer(deployment, LocalizerOptions<float>());
//   Reading<float> readings[] = {{beacon_index, tof_us, temperature_c}, ...};
//   Fix<float, L> fix;
//   localizer.update(Cycle<float>{t_s, readings, count}, &fix);
//   if (fix.usable()) use(fix.position, fix.covariance);
//
// update() is the order of things; each concern lives in its own header. Per reading: the
// speed of sound and the height projection (ranging.hpp), the echo rules (echoes.hpp), the
// gate against the last fix (gate.hpp), the range gate (range_gate.hpp), the beacon's range
// filter (filters.hpp) and the projected apothems (sites.hpp). Then the position (solve.hpp,
// with the root choice of roots.hpp), the readings that do not fit it (consistency.hpp), and
// the motion filter (motion_follow.hpp). The Localizer keeps what lasts between cycles; it
// allocates nothing and never fails loudly: every outcome is a status.
#pragma once

#include "sappo/core/apothem.hpp"
#include "sappo/core/consistency.hpp"
#include "sappo/core/deployment.hpp"
#include "sappo/core/echoes.hpp"
#include "sappo/core/filters.hpp"
#include "sappo/core/gate.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/motion_follow.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/range_gate.hpp"
#include "sappo/core/ranging.hpp"
#include "sappo/core/readings.hpp"
#include "sappo/core/roots.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/sites.hpp"
#include "sappo/core/solve.hpp"
#include "sappo/core/trilateration.hpp"

namespace sappo::core {

template <class T, class L = DefaultLimits>
class Localizer {
 public:
  // The deployment must outlive the Localizer and stay unchanged.
  Localizer(const Deployment<T, L>& deployment, const LocalizerOptions<T>& options)
      : deployment_(&deployment), options_(options), sites_(deployment, options), speed_(options.humidity_pct) {
    valid_ = deployment.IsValid(nullptr) && options.IsValid(nullptr);
    settle_ = options.settle_length(L::kMaxWindow);
    motion_.configure(options);
    inverse_sigma_ = T(1) / options.sigma_range_m;
    inverse_variance_ = inverse_sigma_ * inverse_sigma_;
    for (int i = 0; i < deployment.beacon_count() && i < L::kMaxBeacons; ++i) {
      beacons_[i].gate.set_gains(options.track_alpha, options.track_beta);
      beacons_[i].smoother.configure(options.window, options.ema_alpha, options.kalman_q_m2,
                                     options.sigma_range_m * options.sigma_range_m);
    }
  }

  // Forgets the last fix, the gating history and every filter: the next cycle is taken as
  // the first (its readings count at once).
  void reset() {
    forget();
    has_doubt_ = false;
    clock_.reset();
    contradicted_.reset();
    silence_.reset();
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
    if (!last_.has() || !clock_.has_cycle || !(clock_.t_s - last_.t_s() <= options_.fix_expiry_s)) return latest_s;
    return EchoRules<T, L>::quiet_delay_s(ready_s, latest_s, speed_.at(temperature_c), clock_, last_, sites_, options_);
  }

  bool has_fix() const { return last_.has(); }
  Vec2<T> last_position() const { return last_.position(); }
  int current_room() const { return last_.room(); }
  const LocalizerOptions<T>& options() const { return options_; }

  void update(const Cycle<T>& cycle, Fix<T, L>* fix) {
    const int n = begin(cycle, fix);
    if (!valid_) {
      fix->status = FixStatus::kInvalidSetup;
      return;
    }
    clock_.tick(cycle.t_s, options_.filter_reset_s);
    aim_apothems(cycle.t_s);
    // Each reading: into observations_, or its status says why not.
    int gated = 0, short_gated = 0;
    observations_.count = 0;
    left_out_.clear();
    for (int i = 0; i < n; ++i) {
      fix->range_m[i] = T(0);
      const ReadingStatus status = prepare(cycle.readings[i], cycle.t_s, &short_gated);
      fix->reading_status[i] = status;
      if (status == ReadingStatus::kUsed) {
        const int slot = observations_.count++;
        observations_.reading[slot] = i;
        fix->range_m[i] = observations_.obs[slot].range_m;
      }
      gated += status == ReadingStatus::kGated;
    }
    fix->used = observations_.count;
    // The position, from the readings that fit it.
    if (observations_.count >= 2) solve(cycle, n, fix);
    const int m = observations_.count;
    fix->settled = m >= 2;
    if (options_.filter != RangeFilter::kNone && options_.filter != RangeFilter::kMotion) {
      for (int j = 0; j < m; ++j) {
        fix->settled = fix->settled && beacons_[observations_.index[j]].smoother.filtered() >= settle_;
      }
    }
    if (fix->usable() || fix->status == FixStatus::kAmbiguous) {
      fix->room = deployment_->room_at(fix->position, last_.room());
      if (fix->usable()) {
        const T trace = fix->covariance.trace();
        fix->hdop = trace >= T(0) ? math::sqrt(trace) * inverse_sigma_ : math::limits<T>::max();
        if (!(fix->hdop <= options_.max_hdop)) fix->status = FixStatus::kPoorGeometry;
      }
    }
    // What the readings left out of it, and the beacons that stayed silent, say of it.
    const bool guided = last_.recent(cycle.t_s, options_) && last_.within_reach(fix->position, cycle.t_s, options_);
    if (fix->usable() && left_out_.contradict(*fix, guided, sites_, clock_, options_)) fix->status = FixStatus::kContradicted;
    if (fix->usable() && silenced(fix->position, fix->room)) fix->status = FixStatus::kContradicted;
    if (m == 2) contradicted_.judge(observations_.index[0], observations_.index[1], cycle.t_s, options_, fix);
    mirror_lock(fix);
    doubt(m, fix);
    // Gated readings outvote the used ones, or one is shorter than the last fix allows, cycle
    // after cycle: the last fix is wrong (it locked onto a bad solution, such as an echo's).
    if (last_.outvoted(gated, fix->used, short_gated, options_)) {
      let_go();
      return;
    }
    if (fix->usable()) {
      const Vec2<T> snapshot = fix->position;
      if (options_.filter == RangeFilter::kMotion) {
        motion_.follow(cycle.t_s, observations_, last_.room(), settle_, *deployment_, options_, fix);
      }
      last_.remember(snapshot, fix->covariance, fix->room, cycle.t_s);
    } else if (last_.rejected(gated, short_gated, options_)) {
      let_go();
    } else if (options_.filter == RangeFilter::kMotion && m >= 1 && motion_.active(cycle.t_s, options_) &&
               (fix->status == FixStatus::kTooFewReadings || fix->status == FixStatus::kPoorGeometry)) {
      // One reading, or two nearly in line with the robot: no fix, but ranges the range gate
      // passed, which the motion filter can use along their own directions.
      motion_.predict(cycle.t_s);
      motion_.update(observations_, m, options_);
    }
  }

 private:
  // What the Localizer keeps of each beacon between cycles, beyond its site (sites_).
  struct BeaconState {
    uint32_t seen_cycle = 0;  // the last cycle with a reading of it
    T last_reading_s = T(0);
    T last_filtered_s = T(0);  // the last reading its range filter took
    bool has_reading = false;
    RangeGate<T> gate;
    RangeSmoother<T, L::kMaxWindow> smoother;
  };

  // The fix as a cycle starts it; returns how many of its readings are examined.
  int begin(const Cycle<T>& cycle, Fix<T, L>* fix) const {
    fix->status = FixStatus::kTooFewReadings;
    fix->t_s = cycle.t_s;
    fix->has_alternative = false;
    fix->mirror = MirrorBasis::kNone;
    fix->covariance = {};
    fix->hdop = T(0);
    fix->used = 0;
    fix->settled = false;
    fix->iterations = 0;
    fix->initial_cost = fix->final_cost = T(0);
    fix->position = last_.has() ? last_.position() : Vec2<T>{};
    fix->alternative = fix->position;
    fix->room = -1;
    const int n = cycle.count < L::kMaxReadings ? (cycle.count > 0 ? cycle.count : 0) : L::kMaxReadings;
    fix->reading_count = n;
    fix->readings_dropped = cycle.count > n ? cycle.count - n : 0;
    return n;
  }

  // Where the apothems are projected towards this cycle: the motion filter's position (it
  // averages), else a recent last fix, else nowhere (their mean, then refined from the
  // cycle's own solution).
  void aim_apothems(T t_s) {
    has_reference_ = false;
    if (motion_.active(t_s, options_)) {
      reference_ = motion_.position();
      has_reference_ = true;
    } else if (last_.has() && t_s - last_.t_s() <= options_.fix_expiry_s) {
      reference_ = last_.position();
      has_reference_ = true;
    }
  }

  // The mirror lock (docs/firmware.md §5.4): a choice between a position and its mirror image
  // that only the last fix made is usable only while the side is known. It is lost where the
  // two roots come close (the robot near the beacons' line, where they meet and swap: HDOP
  // beyond the limit, or roots within mirror_lock_m), where the last fix cannot tell them
  // apart, and whenever the last fix is forgotten; it is found again by evidence alone: three
  // readings off one line, or the mirror root where the robot cannot be or the beacons cannot
  // hear it. Until then such a fix is kAmbiguous, whatever the filter.
  void mirror_lock(Fix<T, L>* fix) {
    switch (fix->mirror) {
      case MirrorBasis::kNone:  // three readings or more off one line: no mirror at all
      case MirrorBasis::kRanges:
      case MirrorBasis::kFeasibility:
        if (fix->usable()) side_known_ = true;
        return;
      case MirrorBasis::kUndecided:
        side_known_ = false;
        return;
      case MirrorBasis::kLastFix:
        // The side is known only through a chain of recent fixes: after a gap the last fix
        // no longer says where the robot is, nor which side it is on.
        if (!last_.recent(fix->t_s, options_) || fix->status == FixStatus::kPoorGeometry ||
            (fix->has_alternative && squared_norm(fix->alternative - fix->position) <
                                         options_.mirror_lock_m * options_.mirror_lock_m)) {
          side_known_ = false;
        }
        if (!side_known_ && fix->usable()) fix->status = FixStatus::kAmbiguous;
        return;
    }
  }

  // The Localizer's second thoughts: the last fix is forgotten, but doubted (GateOptions::
  // doubt_s) rather than disproved.
  void let_go() {
    has_doubt_ = last_.has();
    doubted_ = last_.position();
    doubted_t_s_ = last_.t_s();
    forget();
  }

  // A two-reading fix is no evidence for or against a doubted last fix (echoes fit two circles
  // anywhere): kContradicted while the doubt lasts. Three readings or more that fit, or a fix
  // where the doubted one was (give or take the margin and 3σ), settle it.
  void doubt(int m, Fix<T, L>* fix) {
    if (!has_doubt_) return;
    const T dt = fix->t_s > doubted_t_s_ ? fix->t_s - doubted_t_s_ : T(0);
    if (!(dt <= options_.doubt_s)) {
      has_doubt_ = false;
      return;
    }
    if (!fix->usable()) return;
    // Within the robot's reach is no proof: two echoes cross anywhere, near it too.
    const T margin = options_.gate_margin_m + fix->covariance.three_sigma();
    if (m >= 3 || squared_norm(fix->position - doubted_) <= margin * margin) {
      has_doubt_ = false;
    } else {
      fix->status = FixStatus::kContradicted;
    }
  }

  // What reset() forgets, short of the cycle history: the Localizer's own second thoughts
  // (a wrong last fix) keep the cycles frequent, and the trackers restart from held readings.
  void forget() {
    side_known_ = false;
    last_.forget();
    motion_.reset();
    for (int i = 0; i < L::kMaxBeacons; ++i) reset_beacon(i);
  }

  void reset_beacon(int b) {
    BeaconState& s = beacons_[b];
    s.has_reading = false;
    motion_.forget_beacon(b);
    s.smoother.restart();
    s.gate.reset();
  }

  // Turns one reading into the next observation, or says why not. *short_gated counts the
  // readings gated for being shorter than the last fix allows.
  ReadingStatus prepare(const Reading<T>& reading, T t_s, int* short_gated) {
    const int b = reading.beacon;
    if (b < 0 || b >= deployment_->beacon_count()) return ReadingStatus::kUnknownBeacon;
    BeaconState& s = beacons_[b];
    if (s.seen_cycle == clock_.number) return ReadingStatus::kDuplicate;
    s.seen_cycle = clock_.number;
    const BeaconSite<T>& site = deployment_->beacon(b);
    // Flight → slant → horizontal range (eq. 14), and the apothems it lacks.
    const T c = speed_.at(reading.temperature_c);
    const T slant = slant_from_flight_m(reading.tof_us, site.latency_us, c);
    if (!(slant > T(0)) || !(slant < math::limits<T>::max())) return ReadingStatus::kInvalidTime;
    if (echoes_.echo_by_flight(b, slant, c, clock_, options_)) return ReadingStatus::kEcho;
    T horizontal;
    if (!project_to_floor(slant, sites_.dh_m(b), &horizontal)) return ReadingStatus::kBelowHeight;
    const T apothems = has_reference_ ? sites_.apothems_toward(b, reference_) : sites_.mean_apothems();
    // The gate against the last fix.
    const GateVerdict verdict = last_.judge(horizontal + apothems, site.position_m, t_s, options_);
    if (verdict != GateVerdict::kPass) {
      const bool short_reading = verdict == GateVerdict::kShort;
      if (short_reading) {
        // The last fix stands for where the robot was at the previous burst too.
        const T prev = clock_.previous_t_s, then = prev > last_.t_s() ? prev - last_.t_s() : last_.t_s() - prev;
        const T within = last_.allowance(then, options_);
        if (EchoRules<T, L>::echo_by_bounce(b, slant, c, last_.position(), within, clock_, sites_, options_)) {
          return ReadingStatus::kEcho;
        }
      }
      *short_gated += short_reading;
      left_out_.add(b, slant, c, horizontal + apothems);
      return ReadingStatus::kGated;
    }
    // The range gate, after a silence from a fresh start.
    if (s.has_reading && t_s - s.last_reading_s > options_.filter_reset_s) reset_beacon(b);
    s.has_reading = true;
    s.last_reading_s = t_s;
    s.gate.remember(horizontal, t_s, options_.filter_gap_s);
    const T raw = horizontal;
    bool restarted = false;
    ReadingStatus judged = s.gate.judge(&horizontal, t_s, clock_.frequent, options_, &restarted);
    if (restarted) s.smoother.restart();
    if (judged == ReadingStatus::kOffTrack &&
        motion_.rescued_early(site.position_m, raw, s.gate.tracker().predict(t_s), raw + apothems,
                              T(1) / range_weight(raw / slant), t_s, options_)) {
      judged = ReadingStatus::kUsed;
      horizontal = raw;
    }
    if (judged != ReadingStatus::kUsed) {
      left_out_.add(b, slant, c, raw + apothems);
      return judged;
    }
    // The beacon's range filter.
    if (options_.filter == RangeFilter::kTrack) {
      horizontal = s.gate.tracker().value();
      s.smoother.count(settle_);
    } else if (options_.filter != RangeFilter::kNone && options_.filter != RangeFilter::kMotion) {
      // Ranges from before a gap are of a robot that has moved since: no average spans it.
      if (t_s - s.last_filtered_s > options_.filter_gap_s) s.smoother.restart();
      s.last_filtered_s = t_s;
      horizontal = s.smoother.update(options_.filter, horizontal);
      s.smoother.count(settle_);
    }
    const int slot = observations_.count;
    observations_.obs[slot] = {site.position_m, horizontal + apothems, range_weight(horizontal / slant)};
    observations_.new_track[slot] = s.gate.take_new_track();
    observations_.horizontal[slot] = horizontal;
    observations_.index[slot] = b;
    return ReadingStatus::kUsed;
  }

  // The weight (inverse variance) of a horizontal range b from a slant s, ratio = b / s: the
  // slant's variance, scaled by (s/b)² through eq. 14.
  T range_weight(T ratio) const {
    const T r = ratio > T(1e-3) ? ratio : T(1e-3);
    return r * r * inverse_variance_;
  }

  // The cycle's observations (two or more) into the fix: solved, the inconsistent ones
  // dropped, the apothems projected again from the solution when they came from afar.
  void solve(const Cycle<T>& cycle, int n, Fix<T, L>* fix) {
    const RootChoice<T, L> roots(sites_, last_, options_, clock_.t_s, observations_);
    CycleSolver<T, L> solver(roots, observations_);
    solver.solve(observations_.count, fix);
    if (observations_.count >= 3 && options_.consistency_sigmas > T(0)) {
      ContradictedLayout<T> ruled_out;
      keep_consistent(solver, roots, observations_, n, fix, &ruled_out);
      contradicted_.remember(ruled_out, cycle.t_s);
    }
    const int m = observations_.count;
    fix->used = m;
    solver.refine(cycle, has_reference_, reference_, m, fix);
    // Report the ranges actually used (the refinement may have changed them).
    for (int i = 0, j = 0; i < n && j < m; ++i) {
      if (fix->reading_status[i] == ReadingStatus::kUsed) fix->range_m[i] = observations_.obs[j++].range_m;
    }
  }

  // Silence::silenced() for this cycle's readings.
  bool silenced(Vec2<T> p, int room) {
    const uint32_t cycle = clock_.number;
    return silence_.silenced(p, room, sites_, options_, [this, cycle](int b) { return beacons_[b].seen_cycle == cycle; });
  }

  const Deployment<T, L>* deployment_;
  LocalizerOptions<T> options_;
  SiteModel<T, L> sites_;
  SpeedOfSound<T> speed_;
  bool valid_ = false;
  int settle_ = 1;             // options_.settle_length()
  T inverse_sigma_ = T(1);     // 1/sigma_range_m
  T inverse_variance_ = T(1);  // of a range, 1/sigma_range_m²
  CycleClock<T> clock_;
  LastFix<T> last_;
  bool side_known_ = false;     // the mirror lock: which side of a pair's line the robot is on
  bool has_doubt_ = false;      // a last fix let go of on second thoughts (let_go), where and when
  Vec2<T> doubted_;
  T doubted_t_s_ = T(0);
  bool has_reference_ = false;  // this cycle's: where the apothems are projected towards
  Vec2<T> reference_;
  BeaconState beacons_[L::kMaxBeacons];
  Observations<T, L> observations_;
  LeftOut<T, L> left_out_;
  EchoRules<T, L> echoes_;
  Silence<T, L> silence_;
  ContradictedPair<T> contradicted_;
  MotionFollower<T, L> motion_;
};

}  // namespace sappo::core
