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
// (filters.hpp), the apothem correction (apothem.hpp). Then two ranges are intersected
// (trilateration.hpp) and the root is chosen by the room polygons, the beacons' arcs and the
// last fix; three or more go to least squares from the closed-form start. The Localizer keeps
// the last fix, the filters and the gating state between cycles; it allocates nothing and
// never fails loudly: every outcome is a status.
#pragma once


#include "sappo/core/apothem.hpp"
#include "sappo/core/deployment.hpp"
#include "sappo/core/filters.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/ranging.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/trilateration.hpp"

namespace sappo::core {

enum class RangeFilter : uint8_t { kNone, kMovingAverage, kEma, kKalman };

template <class T>
struct LocalizerOptions {
  // 1σ of a slant range, c·σ_t (SPEC §2: 25 µs at 343 m/s is 8.6 mm): weights and covariance.
  T sigma_range_m = T(0.0086);
  // Relative humidity for the speed of sound; negative: not known, dry-air formula.
  T humidity_pct = T(-1);
  // Gating (seed §11.1.2): a reading whose horizontal range differs from the distance between
  // the last fix and its beacon by more than max_speed_mps·Δt + gate_margin_m is dropped.
  // 0 disables gating.
  T max_speed_mps = T(1);
  T gate_margin_m = T(0.05);
  // After this many cycles in a row that gated readings and produced no usable fix, the last
  // fix is forgotten (it was probably wrong) and the next readings are taken ungated.
  int reset_after_rejected_cycles = 5;
  // Two circles that miss each other by less than this (noise near the line of the two
  // beacons) are read as touching; by more, the cycle gives kNoIntersection.
  T max_circle_gap_m = T(0.05);
  // A root must lie within each hearing beacon's arc widened by this much on both sides.
  T arc_margin_rad = T(0.1745329);  // 10°
  RangeFilter filter = RangeFilter::kNone;
  int window = 4;             // moving average, 1..Limits::kMaxWindow
  T ema_alpha = T(0.5);       // EMA, (0, 1]
  T kalman_q_m2 = T(1e-4);    // Kalman process variance per reading; r is sigma_range_m²
  T filter_reset_s = T(1);    // a beacon silent for longer restarts its filter
  SolverOptions<T> solver;

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (!(sigma_range_m > T(0))) why = "sigma_range_m: must be > 0";
    else if (!(humidity_pct <= T(100))) why = "humidity_pct: must be <= 100 (negative: unknown)";
    else if (!(max_speed_mps >= T(0))) why = "max_speed_mps: must be >= 0";
    else if (!(gate_margin_m >= T(0))) why = "gate_margin_m: must be >= 0";
    else if (reset_after_rejected_cycles < 1) why = "reset_after_rejected_cycles: must be >= 1";
    else if (!(max_circle_gap_m >= T(0))) why = "max_circle_gap_m: must be >= 0";
    else if (!(arc_margin_rad >= T(0))) why = "arc_margin_rad: must be >= 0";
    else if (window < 1) why = "window: must be >= 1";
    else if (!(ema_alpha > T(0) && ema_alpha <= T(1))) why = "ema_alpha: must be in (0, 1]";
    else if (!(kalman_q_m2 >= T(0))) why = "kalman_q_m2: must be >= 0";
    else if (!(filter_reset_s >= T(0))) why = "filter_reset_s: must be >= 0";
    else solver.IsValid(&why);
    if (error) *error = why;
    return why == nullptr;
  }
};

// One beacon's report for this cycle.
template <class T>
struct Reading {
  int beacon = -1;          // index in the Deployment (plan order)
  T tof_us = T(0);          // as timed by the beacon: sync to burst, transducer to transducer
  T temperature_c = T(20);  // air temperature for this flight
};

template <class T>
struct Cycle {
  T t_s = T(0);  // time of the burst, seconds, increasing
  const Reading<T>* readings = nullptr;
  int count = 0;
  // The robot's heading (radians, counter-clockwise from +x), when it knows it: with a gap
  // between the ring's halves it picks each emitter's own modified apothem.
  bool has_heading = false;
  T heading_rad = T(0);
};

enum class FixStatus : uint8_t {
  kOk,               // position usable
  kNotConverged,     // least squares stopped at max_iterations; position usable
  kAmbiguous,        // both mirror roots possible and no last fix: position and alternative
  kTooFewReadings,   // fewer than two usable readings
  kNoIntersection,   // two circles miss by more than max_circle_gap_m
  kNoFeasibleRoot,   // neither root lies in a room and in both beacons' arcs
  kSingular,         // coincident beacons, or a degenerate least-squares problem
  kInvalidSetup,     // the Deployment or the options fail IsValid
};

enum class ReadingStatus : uint8_t {
  kUsed,
  kUnknownBeacon,  // index outside the deployment
  kDuplicate,      // a second reading of one beacon in this cycle (the first counts)
  kInvalidTime,    // not finite, or not later than the beacon's latency
  kBelowHeight,    // slant shorter than the height difference
  kGated,          // farther from the last fix than the robot can have moved
};

template <class T, class L = DefaultLimits>
struct Fix {
  FixStatus status = FixStatus::kTooFewReadings;
  T t_s = T(0);
  Vec2<T> position;      // floor plan frame, metres; meaningful when usable() or kAmbiguous
  Vec2<T> alternative;   // the other root (two beacons or collinear ones), when has_alternative
  bool has_alternative = false;
  Sym2<T> covariance;    // m², Cramér-Rao for independent ranges of sigma_range_m
  T hdop = T(0);         // sqrt(trace(covariance)) / sigma_range_m
  int room = -1;         // room containing the position, -1 when none
  int used = 0;          // readings that went into the fix
  int iterations = 0;    // least-squares iterations (0 for two beacons)
  T initial_cost = T(0);
  T final_cost = T(0);   // ½ Σ wᵢ rᵢ²: about (used − 2)/2 when the noise is as assumed
  int reading_count = 0;     // readings examined: min(count, Limits::kMaxReadings)
  int readings_dropped = 0;  // beyond Limits::kMaxReadings
  ReadingStatus reading_status[L::kMaxReadings] = {};
  T range_m[L::kMaxReadings] = {};  // corrected centre-to-centre horizontal range, if used

  bool usable() const { return status == FixStatus::kOk || status == FixStatus::kNotConverged; }
};

template <class T, class L = DefaultLimits>
class Localizer {
 public:
  // The deployment must outlive the Localizer and stay unchanged.
  Localizer(const Deployment<T, L>& deployment, const LocalizerOptions<T>& options)
      : deployment_(&deployment), options_(options) {
    valid_ = deployment.IsValid(nullptr) && options.IsValid(nullptr);
    receiver_apothem_ = deployment.receivers.apothem();
    inverse_sigma_ = T(1) / options.sigma_range_m;
    inverse_variance_ = inverse_sigma_ * inverse_sigma_;
    ring_mean_apothem_ = deployment.ring.mean_apothem();
    const int emitters = deployment.ring.emitter_count();
    per_emitter_ = deployment.ring.gap_m > T(0) && emitters > 1 && emitters <= kMaxEmitters;
    for (int k = 0; k < emitters && k < kMaxEmitters; ++k) {
      emitter_apothem_[k] = deployment.ring.modified_apothem(k);
    }
    for (int i = 0; i < deployment.beacon_count() && i < L::kMaxBeacons; ++i) {
      const BeaconSite<T>& b = deployment.beacon(i);
      BeaconState& s = beacons_[i];
      s.dh_m = b.z_m - deployment.emitter_z_m;
      s.arc = ArcTest<T>(b.yaw_rad, b.arc_rad + T(2) * options.arc_margin_rad);
      s.moving_average.set_window(options.window);
      s.ema.set_alpha(options.ema_alpha);
      s.kalman.set_noise(options.kalman_q_m2, options.sigma_range_m * options.sigma_range_m);
    }
  }

  // Forgets the last fix, the gating history and every filter.
  void reset() {
    has_last_ = false;
    last_room_ = -1;
    rejected_cycles_ = 0;
    for (int i = 0; i < L::kMaxBeacons; ++i) reset_filter(beacons_[i]);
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
    bool gated = false;
    int m = 0;  // usable readings, in obs_/horizontal_/index_
    for (int i = 0; i < n; ++i) {
      fix->range_m[i] = T(0);
      const ReadingStatus status = prepare(cycle.readings[i], cycle.t_s, m);
      fix->reading_status[i] = status;
      if (status == ReadingStatus::kUsed) fix->range_m[i] = obs_[m++].range_m;
      gated = gated || status == ReadingStatus::kGated;
    }
    fix->used = m;
    if (m >= 2) {
      solve(m, fix);
      if (fix->usable() && cycle.has_heading && per_emitter_) refine_for_heading(cycle, m, fix);
      // Report the ranges actually used (the refinement may have changed them).
      for (int i = 0, j = 0; i < n && j < m; ++i) {
        if (fix->reading_status[i] == ReadingStatus::kUsed) fix->range_m[i] = obs_[j++].range_m;
      }
    }
    if (fix->usable() || fix->status == FixStatus::kAmbiguous) {
      fix->room = deployment_->room_at(fix->position, last_room_);
      if (fix->usable()) {
        const T trace = fix->covariance.trace();
        fix->hdop = math::sqrt(trace) * inverse_sigma_;
      }
    }
    if (fix->usable()) {
      has_last_ = true;
      last_position_ = fix->position;
      last_t_ = cycle.t_s;
      last_room_ = fix->room;
      rejected_cycles_ = 0;
    } else if (gated && ++rejected_cycles_ >= options_.reset_after_rejected_cycles) {
      reset();
    }
  }

 private:
  static constexpr int kMaxEmitters = 64;

  struct BeaconState {
    T dh_m = T(0);
    ArcTest<T> arc;
    uint32_t seen_cycle = 0;
    T last_reading_s = T(0);
    bool has_reading = false;
    MovingAverage<T, L::kMaxWindow> moving_average;
    Ema<T> ema;
    ScalarKalman<T> kalman;
  };

  void reset_filter(BeaconState& s) {
    s.has_reading = false;
    s.moving_average.reset();
    s.ema.reset();
    s.kalman.reset();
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
    const T slant = slant_from_flight_m(reading.tof_us, site.latency_us,
                                        speed_of_sound_at(reading.temperature_c));
    if (!(slant > T(0)) || !(slant < math::limits<T>::max())) {
      return ReadingStatus::kInvalidTime;
    }
    T horizontal;
    if (!project_to_floor(slant, s.dh_m, &horizontal)) return ReadingStatus::kBelowHeight;
    const T apothems = ring_mean_apothem_ + receiver_apothem_;
    if (has_last_ && options_.max_speed_mps > T(0)) {
      // |range − |last − beacon|| > allowed, on squares (no square root per reading).
      const T predicted2 = squared_norm(last_position_ - site.position_m);
      const T dt = t_s > last_t_ ? t_s - last_t_ : T(0);
      const T allowed = options_.max_speed_mps * dt + options_.gate_margin_m;
      const T hi = horizontal + apothems + allowed;
      const T lo = horizontal + apothems - allowed;
      if (predicted2 > hi * hi || (lo > T(0) && predicted2 < lo * lo)) return ReadingStatus::kGated;
    }
    if (s.has_reading && t_s - s.last_reading_s > options_.filter_reset_s) reset_filter(s);
    s.has_reading = true;
    s.last_reading_s = t_s;
    switch (options_.filter) {
      case RangeFilter::kNone: break;
      case RangeFilter::kMovingAverage: horizontal = s.moving_average.update(horizontal); break;
      case RangeFilter::kEma: horizontal = s.ema.update(horizontal); break;
      case RangeFilter::kKalman: horizontal = s.kalman.update(horizontal); break;
    }
    // Variance of the horizontal range: the slant's, scaled by (s/b)² through eq. 14.
    const T ratio = horizontal > T(1e-3) * slant ? horizontal / slant : T(1e-3);
    obs_[slot] = {site.position_m, horizontal + apothems, ratio * ratio * inverse_variance_};
    horizontal_[slot] = horizontal;
    index_[slot] = b;
    return ReadingStatus::kUsed;
  }

  // Whether a root is where the robot can be: in a room (when the deployment has rooms) and
  // within the arcs of the beacons that heard it.
  bool feasible(Vec2<T> p, int m) const {
    if (deployment_->room_count() > 0 && deployment_->room_at(p, last_room_) < 0) return false;
    for (int j = 0; j < m; ++j) {
      if (!beacons_[index_[j]].arc.contains(p - obs_[j].beacon)) return false;
    }
    return true;
  }

  T distance_to_last(Vec2<T> p) const { return squared_norm(p - last_position_); }

  // Picks one of two candidate roots (seed §11.2): feasible ones first, then the one nearer
  // the last fix. Returns 0 or 1, and the status the choice leaves.
  int choose(const Vec2<T> roots[2], int m, FixStatus* status) const {
    const bool f0 = feasible(roots[0], m);
    const bool f1 = feasible(roots[1], m);
    if (f0 != f1) {
      *status = FixStatus::kOk;
      return f0 ? 0 : 1;
    }
    const int nearer = has_last_ && distance_to_last(roots[1]) < distance_to_last(roots[0]) ? 1 : 0;
    if (!f0) {
      *status = FixStatus::kNoFeasibleRoot;
    } else {
      *status = has_last_ ? FixStatus::kOk : FixStatus::kAmbiguous;
    }
    return nearer;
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

  // With a gap between the ring's halves and a known heading: each range gets the modified
  // apothem of the emitter that faces its beacon from the first solution, and the fix is
  // solved again from there.
  void refine_for_heading(const Cycle<T>& cycle, int m, Fix<T, L>* fix) {
    const Vec2<T> first = fix->position;
    for (int j = 0; j < m; ++j) {
      const Vec2<T> d = obs_[j].beacon - first;
      const T bearing = math::atan2(d.y, d.x) - cycle.heading_rad;
      const int k = deployment_->ring.facing_emitter(bearing);
      obs_[j].range_m = horizontal_[j] + emitter_apothem_[k] + receiver_apothem_;
    }
    if (m == 2) {
      const CircleIntersection<T> ci = intersect_circles(obs_[0].beacon, obs_[0].range_m,
                                                         obs_[1].beacon, obs_[1].range_m);
      // The root on the side of the first solution.
      const bool second = squared_norm(ci.roots[1] - first) < squared_norm(ci.roots[0] - first);
      fix->position = ci.roots[second ? 1 : 0];
      covariance_and_cost(2, fix);
    } else {
      least_squares(m, fix);
    }
  }

  const Deployment<T, L>* deployment_;
  LocalizerOptions<T> options_;
  bool valid_ = false;
  T receiver_apothem_ = T(0);
  T ring_mean_apothem_ = T(0);
  T inverse_sigma_ = T(1);     // 1/sigma_range_m
  T inverse_variance_ = T(1);  // of a range, 1/sigma_range_m²
  bool per_emitter_ = false;
  T emitter_apothem_[kMaxEmitters] = {};
  BeaconState beacons_[L::kMaxBeacons];
  RangeObservation<T> obs_[L::kMaxReadings];
  T horizontal_[L::kMaxReadings] = {};
  int index_[L::kMaxReadings] = {};
  uint32_t cycle_number_ = 0;
  bool has_last_ = false;
  Vec2<T> last_position_;
  T last_t_ = T(0);
  int last_room_ = -1;
  int rejected_cycles_ = 0;
  T cached_temperature_c_ = math::limits<T>::quiet_nan();
  T cached_speed_ = T(0);
};

}  // namespace sappo::core
