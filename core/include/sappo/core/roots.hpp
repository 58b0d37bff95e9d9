// SAPPO localization core: where a root may lie, and which of two the robot is at (seed §11.2).
//
// Two circles meet in two points, a position and its mirror image in the line of their
// beacons; ranges from beacons on one line leave the same choice. A root is feasible when
// the robot can be there: in a room, on the navigable region, in the arcs of the beacons that
// heard it and within reach of a recent last fix. Of two feasible roots, the one the beacons
// can hear wins; of two still, the last fix picks, or the cycle is kAmbiguous.
#pragma once

#include "sappo/core/gate.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/readings.hpp"
#include "sappo/core/sites.hpp"

namespace sappo::core {

// The rules for one cycle: the sites, the last fix and the cycle's observations, by
// reference; made for the cycle and dropped after it.
template <class T, class L>
class RootChoice {
 public:
  RootChoice(const SiteModel<T, L>& sites, const LastFix<T>& last, const LocalizerOptions<T>& options, T now_s,
             const Observations<T, L>& observations)
      : sites_(sites), last_(last), options_(options), now_s_(now_s), observations_(observations) {}

  const SiteModel<T, L>& sites() const { return sites_; }
  const LastFix<T>& last() const { return last_; }
  const LocalizerOptions<T>& options() const { return options_; }
  // The room p lies in (the last fix's tried first), or -1.
  int room_at(Vec2<T> p) const { return sites_.deployment().room_at(p, last_.room()); }
  // Whether the last fix says where the robot is now, and whether p is within its reach.
  bool guided() const { return last_.recent(now_s_, options_); }
  bool within_reach(Vec2<T> p) const { return last_.within_reach(p, now_s_, options_); }

  // Whether a root is where the robot can be: in a room (when the deployment has rooms), on
  // its navigable region give or take `tolerance` (navigable_tolerance_m when negative) and
  // within the arcs of the beacons of the first m observations.
  bool feasible(Vec2<T> p, int m, T tolerance = T(-1)) const {
    const Deployment<T, L>& deployment = sites_.deployment();
    if (deployment.room_count() > 0 && room_at(p) < 0) return false;
    if (!(tolerance >= T(0))) tolerance = options_.navigable_tolerance_m;
    if (deployment.robot_radius_m > T(0) && !deployment.navigable(p, tolerance)) return false;
    for (int j = 0; j < m; ++j) {
      if (!sites_.in_arc(observations_.index[j], p - observations_.obs[j].beacon)) return false;
    }
    return true;
  }

  // Whether every beacon of the first m observations hears p directly (SPEC §3, through the
  // walls, openings and furniture the deployment knows; the slack widening its limits).
  bool hearable(Vec2<T> p, int m) const {
    const int room = sites_.deployment().room_count() > 0 ? room_at(p) : -1;
    for (int j = 0; j < m; ++j) {
      if (!sites_.hears(observations_.index[j], p, room, true)) return false;
    }
    return true;
  }

  // Whether the robot could be at p: within mirror_navigable_tolerance_m of where it can be
  // (p off the navigable region by no more, or a point that far from p in a room, on the
  // navigable region and in the arcs: a doorway's passage through a thick wall is in no room),
  // and heard at p or that far from it. A root moves with the ranges' noise (HDOP times a late
  // detection is centimetres), and rooms and hearing end at a line (a wall's end, a cone's
  // edge), so a root dismissed by a hair is no evidence for its mirror.
  bool possible_near(Vec2<T> p, int m) const {
    const T r = options_.mirror_navigable_tolerance_m, d = r * T(0.70710678);
    const Vec2<T> ring[8] = {{r, T(0)}, {d, d}, {T(0), r}, {-d, d}, {-r, T(0)}, {-d, -d}, {T(0), -r}, {d, -d}};
    bool near_feasible = feasible(p, m, r), near_heard = hearable(p, m);
    for (const Vec2<T>& step : ring) {
      if (!near_feasible) near_feasible = feasible(p + step, m, T(0));
      if (!near_heard) near_heard = hearable(p + step, m);
    }
    return near_feasible && near_heard;
  }

  // Picks one of two candidate roots: the one in a room, on its navigable region (but not for
  // lying off it by less than mirror_navigable_tolerance_m), in the hearing beacons' arcs and
  // within the robot's reach of a recent last fix; if both are, the one both beacons can hear
  // (line of sight); if still both, the one near the last fix when the other is out of the
  // robot's reach since. Returns 0 or 1, and the status the choice leaves.
  // *basis: what decided (MirrorBasis).
  int choose(const Vec2<T> roots[2], int m, FixStatus* status, MirrorBasis* basis) const {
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
      // Evidence, unless the robot could be at the loser or near it: then what dismissed it is
      // the last fix's reach, or a rule missed by a hair.
      *basis = possible_near(roots[f0 ? 1 : 0], m) ? MirrorBasis::kLastFix : MirrorBasis::kFeasibility;
      *status = FixStatus::kOk;
      return f0 ? 0 : 1;
    }
    const int picked = last_.picks(roots[0], roots[1], now_s_, options_);
    *basis = picked < 0 || !f0 ? MirrorBasis::kUndecided : MirrorBasis::kLastFix;
    if (!f0) {
      *status = FixStatus::kNoFeasibleRoot;
      return picked < 0 ? 0 : picked;
    }
    *status = picked < 0 ? FixStatus::kAmbiguous : FixStatus::kOk;
    return picked < 0 ? 0 : picked;
  }

 private:
  const SiteModel<T, L>& sites_;
  const LastFix<T>& last_;
  const LocalizerOptions<T>& options_;
  T now_s_;
  const Observations<T, L>& observations_;
};

}  // namespace sappo::core
