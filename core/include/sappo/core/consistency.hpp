// SAPPO localization core: whether a fix agrees with every reading (seed §11.1.2).
//
// Nothing arrives before the direct path: a reading may be longer than its beacon's distance
// (a late detection, an echo), never shorter but for noise. With three or more readings the
// largest subset that fits is kept (keep_consistent); a reading left out of the fix that is
// shorter than the fix allows contradicts it (LeftOut), and so does a beacon that surely
// hears the fix's position but stays silent (Silence). Two readings fit any position they
// make, an echo's too: a contradicted two-beacon solution stays so for a while
// (ContradictedPair), so a lost reply of the third beacon does not bring it back.
#pragma once

#include "sappo/core/echoes.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/readings.hpp"
#include "sappo/core/roots.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/sites.hpp"
#include "sappo/core/solve.hpp"

namespace sappo::core {

// How an observation sits against a position: +1 within the tolerance, 0 longer (an echo or a
// late detection can be), -1 shorter (nothing arrives before the direct path). *excess_out:
// how far it is longer than the tolerance allows.
template <class T>
int consistency(const RangeObservation<T>& o, Vec2<T> p, const ConsistencyOptions<T>& options, T* excess_out = nullptr) {
  const T sigma = T(1) / math::sqrt(o.weight);
  T tolerance = options.consistency_sigmas * sigma;
  if (tolerance < options.consistency_floor_m) tolerance = options.consistency_floor_m;
  const T excess = o.range_m - norm(p - o.beacon);
  if (excess_out) *excess_out = excess - tolerance;
  if (excess <= tolerance && -excess <= tolerance) return 1;
  return excess > T(0) ? 0 : -1;
}

// The number of readings a subset mask holds (portable: no compiler builtin).
inline int bit_count(unsigned mask) {
  int n = 0;
  for (; mask != 0u; mask &= mask - 1u) ++n;
  return n;
}

// Subsets are searched only up to this many readings (2⁸ subsets; enough for one room; beyond,
// the plain solution stands).
constexpr int kMaxConsistencyReadings = 8;

// A two-reading layout of a cycle that a third reading rules out: its beacon hears the
// layout's position and the reading is shorter, or longer than a late detection. Two echoes
// make such layouts where the robot cannot be; ContradictedPair keeps them from coming back
// as a fix when that third reading is lost.
template <class T>
struct ContradictedLayout {
  bool has = false;
  int b0 = -1, b1 = -1;  // the pair's beacons
  Vec2<T> position;
};

// keep_consistent() found no subset that fits: a solution outside the rooms or the arcs is no
// fix at all; nor one where a beacon whose reading it fits cannot hear it (that reading is an
// echo whose path only happens to match), nor one that leaves a reading further off than noise
// and a late detection explain: the readings contradict each other (echoes of all of them, as
// where no beacon hears the robot directly), and the least squares' compromise between them
// can be metres off.
template <class T, class L>
void judge_unfitted(const RootChoice<T, L>& roots, const RangeObservation<T>* obs, int m, Fix<T, L>* fix) {
  const LocalizerOptions<T>& options = roots.options();
  if (fix->usable() && !roots.feasible(fix->position, m)) fix->status = FixStatus::kNoFeasibleRoot;
  if (fix->usable() && !roots.hearable(fix->position, m)) fix->status = FixStatus::kContradicted;
  for (int j = 0; j < m && fix->usable(); ++j) {
    T beyond = T(0);
    if (consistency(obs[j], fix->position, options, &beyond) == 1) continue;
    const T shorter = norm(fix->position - obs[j].beacon) - obs[j].range_m;
    if (beyond > options.late_detection_m || shorter > options.late_detection_m) fix->status = FixStatus::kContradicted;
  }
}

// With three or more observations: if one does not fit the fix, or the fix lies outside every
// room or outside a hearing beacon's arc (a mirror image that an echo made look consistent),
// keep the largest subset that fits (smallest cost among equals), dropping only readings
// longer than the distance the subset's fix gives them: those are kInconsistent. n: the
// cycle's readings in the fix. Returns the observations kept, compacted, and solved again;
// *contradicted: the first two-reading layout a third reading ruled out, if any.
template <class T, class L>
int keep_consistent(CycleSolver<T, L>& solver, const RootChoice<T, L>& roots, Observations<T, L>& observations,
                    int n, Fix<T, L>* fix, ContradictedLayout<T>* contradicted) {
  const int m = observations.count;
  const RangeObservation<T>* obs = observations.obs;
  const LocalizerOptions<T>& options = roots.options();
  if (fix->usable() && roots.feasible(fix->position, m) && roots.hearable(fix->position, m)) {
    bool all = true;
    for (int j = 0; j < m && all; ++j) all = consistency(obs[j], fix->position, options) == 1;
    if (all) return m;
  }
  if (m > kMaxConsistencyReadings) return m;
  const Deployment<T, L>& deployment = roots.sites().deployment();
  unsigned best_mask = 0;
  bool best_both_roots = false;  // both roots of a two-reading subset fit: still a mirror choice
  Vec2<T> best_position;
  T best_cost = math::limits<T>::max();
  // Another layout of the same size that fits, at a position of its own: without a recent
  // last fix nothing tells which readings are the echoes.
  bool rival = false;
  Vec2<T> rival_position;
  const bool guided = roots.guided();  // a recent last fix decides between layouts
  RangeObservation<T> sub[kMaxConsistencyReadings];
  for (int size = m - 1; size >= 2 && best_mask == 0; --size) {
    for (unsigned mask = 0; mask < (1u << m); ++mask) {
      if (bit_count(mask) != size) continue;
      int k = 0;
      for (int j = 0; j < m; ++j) {
        if (mask & (1u << j)) sub[k++] = obs[j];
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
        const SolverSummary<T> summary = solve_ranges(sub, size, &x, options.solver);
        if (summary.status != SolverStatus::kConverged && summary.status != SolverStatus::kMaxIterations) continue;
        candidates[count++] = x;
      }
      int fitting = 0;
      for (int c = 0; c < count; ++c) {
        const Vec2<T> p = candidates[c];
        const int room = deployment.room_count() > 0 ? roots.room_at(p) : -1;
        if (deployment.room_count() > 0 && room < 0) continue;
        if (!roots.within_reach(p)) continue;
        bool fits = true, ruled_out = false;
        T cost = T(0);
        T excess = T(0);
        for (int j = 0; j < m && fits; ++j) {
          T beyond = T(0);  // how far a longer reading exceeds the tolerance
          const int verdict = consistency(obs[j], p, options, &beyond);
          if (mask & (1u << j)) {
            // A kept reading fits and its beacon hears the position directly.
            fits = verdict == 1 && roots.sites().hears(observations.index[j], p, room, true);
            const T r = norm(p - obs[j].beacon) - obs[j].range_m;
            cost += obs[j].weight * r * r;
          } else {
            // A dropped one is longer: a late detection if its beacon hears the position,
            // else an echo, when its beacon surely does not hear it (with the slack: by a hair
            // is no evidence, and calling a direct reading an echo puts the robot at the echoes').
            fits = verdict == 0 &&
                   (beyond <= options.late_detection_m || !roots.sites().hears(observations.index[j], p, room, true));
            ruled_out = !fits && (verdict == -1 || roots.sites().hears(observations.index[j], p, room, false));
            excess += beyond;
          }
        }
        if (!fits && ruled_out && size == 2 && !contradicted->has) {
          int pair[2], k2 = 0;
          for (int j = 0; j < m; ++j) {
            if (mask & (1u << j)) pair[k2++] = observations.index[j];
          }
          *contradicted = {true, pair[0], pair[1], p};
        }
        if (!fits) continue;
        ++fitting;
        // Between layouts that fit equally, a recent last fix knows where the robot is; two
        // readings fit their own circles exactly, so without it the smaller excess decides,
        // and a rival layout elsewhere leaves the fix kAmbiguous.
        cost = guided ? roots.last().distance2(p) : cost + excess * excess;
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
    judge_unfitted(roots, obs, m, fix);
    return m;
  }
  // Keep the subset, mark the others, and solve again with the kept ones.
  observations.keep(best_mask, n, fix);
  const int k = observations.count;
  fix->position = best_position;
  if (k == 2) {
    solver.solve_two(fix);
    // When the dropped readings rule out one root, the other is the fix.
    if (!best_both_roots && fix->has_alternative) {
      fix->mirror = MirrorBasis::kRanges;
      if (squared_norm(fix->alternative - best_position) < squared_norm(fix->position - best_position)) {
        const Vec2<T> t = fix->position;
        fix->position = fix->alternative;
        fix->alternative = t;
        solver.covariance_and_cost(2, fix);
      }
      fix->status = FixStatus::kOk;
    }
  } else {
    solver.least_squares(k, fix);
    // Three readings or more that fit, their beacons off one line: no mirror choice left.
    bool in_line = true;
    const Vec2<T> a = observations.obs[0].beacon, d = observations.obs[1].beacon - a;
    for (int j = 2; j < k && in_line; ++j) {
      const T c = cross(d, observations.obs[j].beacon - a);
      in_line = c < T(1e-6) && c > T(-1e-6);
    }
    if (!in_line) fix->mirror = MirrorBasis::kRanges;
  }
  if (rival && fix->usable()) {
    fix->status = FixStatus::kAmbiguous;
    fix->has_alternative = true;
    fix->alternative = rival_position;
  }
  return k;
}

// The cycle's readings that went into no fix (gated, off their track, held), kept for the
// check that none is shorter than the fix allows.
template <class T, class L>
class LeftOut {
 public:
  void clear() { count_ = 0; }
  // Beacon b's reading: its slant as measured at speed of sound c, and its range centre to centre.
  void add(int b, T slant, T c, T range_m) {
    if (count_ < L::kMaxReadings) items_[count_++] = {b, range_m, slant, c};
  }

  // Whether one of them is shorter than the usable fix allows and no bounce of the previous
  // burst from the fix (EchoRules::echo_by_bounce) explains it: the fix is contradicted. So is
  // a fix from two readings that no recent last fix vouches for (`guided`: one within the
  // robot's reach) when one left out is longer than a late detection explains and its beacon
  // surely hears the fix's position directly: such a beacon times the direct path first. (Two
  // readings fit any position they make: two echoes, with the direct readings set aside off
  // their tracks, put the robot metres away; the beacons that timed it say it is not there.
  // Guided, the long one is more likely an echo past someone standing in its way.)
  bool contradict(const Fix<T, L>& fix, bool guided, const SiteModel<T, L>& sites, const CycleClock<T>& clock,
                  const LocalizerOptions<T>& o) const {
    const T sigma3 = fix.covariance.three_sigma();
    for (int k = 0; k < count_; ++k) {
      const Item& u = items_[k];
      const T distance = norm(fix.position - sites.deployment().beacon(u.beacon).position_m);
      if (u.range_m + o.gate_margin_m < distance) {
        const T within = o.top_speed() * (clock.t_s - clock.previous_t_s) + o.gate_margin_m + sigma3;
        if (!EchoRules<T, L>::echo_by_bounce(u.beacon, u.slant_m, u.speed_mps, fix.position, within, clock, sites, o)) {
          return true;
        }
      } else if (!guided && fix.used == 2 && u.range_m > distance + o.late_detection_m + o.gate_margin_m + sigma3 &&
                 sites.hears(u.beacon, fix.position, fix.room, false)) {
        return true;
      }
    }
    return false;
  }

 private:
  struct Item {
    int beacon = 0;
    T range_m = T(0);    // centre to centre
    T slant_m = T(0);    // as measured, for the echo rules
    T speed_mps = T(0);  // the speed of sound it was measured at
  };
  Item items_[L::kMaxReadings];
  int count_ = 0;
};

// Silent beacons (ConsistencyOptions::silent_beacon_cycles): for each beacon without a
// reading this cycle that surely hears a fix's position, one more silent fix.
template <class T, class L>
class Silence {
 public:
  void reset() {
    for (int i = 0; i < L::kMaxBeacons; ++i) silent_[i] = 0;
  }
  // Counts the fix at p (in `room`); whether a beacon has now been silent for
  // silent_beacon_cycles fixes (and not yet given up on). heard(b): beacon b gave a reading.
  template <class Heard>
  bool silenced(Vec2<T> p, int room, const SiteModel<T, L>& sites, const ConsistencyOptions<T>& o, Heard heard) {
    if (o.silent_beacon_cycles <= 0) return false;
    bool silent = false;
    for (int b = 0; b < sites.deployment().beacon_count(); ++b) {
      if (heard(b)) {
        silent_[b] = 0;
        continue;
      }
      if (silent_[b] >= o.silent_beacon_give_up || !sites.hears(b, p, room, false)) continue;
      ++silent_[b];
      silent = silent || (silent_[b] >= o.silent_beacon_cycles && silent_[b] < o.silent_beacon_give_up);
    }
    return silent;
  }

 private:
  int silent_[L::kMaxBeacons] = {};  // fixes each surely heard without a reading, since its last
};

// The last contradicted two-reading solution: the same two beacons putting the robot where a
// shorter reading said it is not are not believed for fix_expiry_s because that reading was
// lost this time.
template <class T>
class ContradictedPair {
 public:
  void reset() { has_ = false; }
  // A two-reading layout that a third reading ruled out at t_s (keep_consistent).
  void remember(const ContradictedLayout<T>& layout, T t_s) {
    if (!layout.has) return;
    has_ = true;
    position_ = layout.position;
    t_s_ = t_s;
    pair_[0] = layout.b0 < layout.b1 ? layout.b0 : layout.b1;
    pair_[1] = layout.b0 ^ layout.b1 ^ pair_[0];
  }
  // A two-reading fix from beacons b0 and b1 at t_s: remembered when contradicted, else
  // contradicted when it lies where the remembered one was (within the robot's reach).
  template <class L>
  void judge(int b0, int b1, T t_s, const GateOptions<T>& o, Fix<T, L>* fix) {
    const int lo = b0 < b1 ? b0 : b1, hi = b0 ^ b1 ^ lo;
    if (fix->status == FixStatus::kContradicted) {
      has_ = true;
      position_ = fix->position;
      t_s_ = t_s;
      pair_[0] = lo;
      pair_[1] = hi;
    } else if (fix->usable() && has_ && lo == pair_[0] && hi == pair_[1] && t_s - t_s_ <= o.fix_expiry_s) {
      // Give or take three σ of the fix: two circles' crossing moves by centimetres with the noise.
      const T reach = o.max_speed_mps * (t_s - t_s_) + o.gate_margin_m + fix->covariance.three_sigma();
      if (squared_norm(fix->position - position_) <= reach * reach) fix->status = FixStatus::kContradicted;
    }
  }

 private:
  bool has_ = false;
  Vec2<T> position_;
  T t_s_ = T(0);
  int pair_[2] = {-1, -1};  // the two beacons that made it, lower index first
};

}  // namespace sappo::core
