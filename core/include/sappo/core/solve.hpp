// SAPPO localization core: the cycle's position from its observations (seed §11.2, §12).
//
// Two ranges: the circles' intersection and the root choice (roots.hpp). Three or more:
// least squares from the closed-form start (trilateration.hpp), with the mirror choice left
// open when the beacons stand on one line. Then, when the apothems were projected from afar,
// they are projected again from the solution and the fix solved again (refine_apothems).
#pragma once

#include "sappo/core/geometry.hpp"
#include "sappo/core/readings.hpp"
#include "sappo/core/roots.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/trilateration.hpp"

namespace sappo::core {

template <class T, class L>
class CycleSolver {
 public:
  // How far the cycle's first solution may lie from where the apothems were projected
  // towards before they are projected again from it: a robot moves about 1 cm a cycle, and
  // 10 cm move a projection by micrometres.
  static constexpr double kFarReference_m = 0.1;
  // Each pass takes the projections' error down a hundredfold: a few passes bring the
  // position to rest within a micrometre.
  static constexpr int kMaxRefinePasses = 6;
  // Two least-squares solutions this close are one: the readings left no mirror choice.
  static constexpr double kSameRoot_m = 0.05;

  CycleSolver(const RootChoice<T, L>& roots, Observations<T, L>& observations)
      : roots_(roots), o_(observations), options_(roots.options()) {}

  // The first m observations into fix: position, status, alternative, covariance and cost.
  void solve(int m, Fix<T, L>* fix) {
    if (m == 2) {
      solve_two(fix);
    } else {
      solve_many(m, fix);
    }
  }

  // Two readings: circle intersection and the choice between its roots.
  void solve_two(Fix<T, L>* fix) const {
    const CircleIntersection<T> ci = intersect(0, 1);
    if (ci.kind == CircleCase::kConcentric) {
      fix->status = FixStatus::kSingular;
      return;
    }
    if ((ci.kind == CircleCase::kApart || ci.kind == CircleCase::kNested) && ci.gap_m > options_.max_circle_gap_m) {
      fix->status = FixStatus::kNoIntersection;
      fix->position = ci.roots[0];
      return;
    }
    int chosen = 0;
    FixStatus status = FixStatus::kOk;
    if (ci.kind == CircleCase::kTwoPoints) {
      chosen = roots_.choose(ci.roots, 2, &status, &fix->mirror);
      fix->has_alternative = true;
      fix->alternative = ci.roots[1 - chosen];
    } else {
      // Touching (or missing by noise): the robot on the beacons' line, where the two roots meet.
      fix->mirror = MirrorBasis::kUndecided;
      if (!roots_.feasible(ci.roots[0], 2)) status = FixStatus::kNoFeasibleRoot;
    }
    fix->status = status;
    fix->position = ci.roots[chosen];
    if (ci.kind == CircleCase::kTwoPoints) {
      // On both circles: no residual, and the Jacobian rows need no square root.
      Sym2<T> a;
      for (int j = 0; j < 2; ++j) {
        const Vec2<T> u = (T(1) / o_.obs[j].range_m) * (fix->position - o_.obs[j].beacon);
        a.xx += o_.obs[j].weight * u.x * u.x;
        a.xy += o_.obs[j].weight * u.x * u.y;
        a.yy += o_.obs[j].weight * u.y * u.y;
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
    const Vec2<T> ref = o_.obs[0].beacon;
    fix->final_cost = detail::evaluate_ranges(o_.obs, m, ref, fix->position - ref, &g, &a);
    fix->initial_cost = fix->final_cost;
    a.invert(&fix->covariance);
  }

  // Least squares from fix->position.
  void least_squares(int m, Fix<T, L>* fix) const {
    Vec2<T> x = fix->position;
    const SolverSummary<T> summary = solve_ranges(o_.obs, m, &x, options_.solver);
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

  // Projected from afar (no recent reference, or one farther than kFarReference_m from the
  // solution: the robot has been moved) the apothems may be off by millimetres; from the
  // cycle's own solution they are not, after a pass or two. A known heading always takes the
  // passes: the ring's nearest emitter is known only from a position.
  void refine(const Cycle<T>& cycle, bool has_reference, Vec2<T> reference, int m, Fix<T, L>* fix) {
    const bool heading = cycle.has_heading && roots_.sites().deployment().ring.sides >= 3;
    if (!(fix->usable() || fix->status == FixStatus::kAmbiguous)) return;
    const T off2 = has_reference ? squared_norm(fix->position - reference) : math::limits<T>::max();
    if (!(heading || off2 > T(kFarReference_m * kFarReference_m))) return;
    for (int pass = 0; pass < kMaxRefinePasses; ++pass) {
      const Vec2<T> before = fix->position;
      refine_apothems(cycle, heading, m, fix);
      if (!(squared_norm(fix->position - before) > T(1e-12))) break;
    }
  }

 private:
  // The apothems projected from the cycle's first solution: when the cycle had nowhere to
  // project them from (no recent fix, or one far from it), and with a known heading, the
  // ring's own emitter nearest each beacon (apothem.hpp). The ranges are corrected so and the
  // fix solved again from there. An alternative that was the mirror root of the same ranges
  // is solved again from its own projections (a robot there would time the same flights);
  // one from other beacons (a rival layout) stays as it was.
  void refine_apothems(const Cycle<T>& cycle, bool heading, int m, Fix<T, L>* fix) {
    bool mirror = fix->has_alternative;
    for (int j = 0; j < m && mirror; ++j) {
      const T miss = norm(fix->alternative - o_.obs[j].beacon) - o_.obs[j].range_m;
      mirror = miss < T(0.01) && miss > T(-0.01);
    }
    if (m == 2) {
      // Two circles that nearly touch put both roots close to the line of the beacons, one on
      // either side of a robot there: project towards their midpoint, not one of them.
      const CircleIntersection<T> ci = intersect(0, 1);
      if (squared_norm(ci.roots[1] - ci.roots[0]) < T(kFarReference_m * kFarReference_m)) {
        project_apothems(cycle, heading, m, (ci.roots[0] + ci.roots[1]) * T(0.5));
        const CircleIntersection<T> again = intersect(0, 1);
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
        solve_ranges(o_.obs, m, &fix->alternative, options_.solver);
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
      if (linearized_position(o_.obs, m, &start)) fix->position = start;
      const FixStatus before = fix->status;
      least_squares(m, fix);
      if (fix->usable() && before == FixStatus::kAmbiguous) fix->status = before;
    }
  }

  CircleIntersection<T> intersect(int a, int b) const {
    return intersect_circles(o_.obs[a].beacon, o_.obs[a].range_m, o_.obs[b].beacon, o_.obs[b].range_m);
  }

  // Three or more: least squares from the closed-form start. Beacons on one line leave the
  // mirror choice of two beacons: start from the widest pair's chosen root, and solve from the
  // other one too, as the alternative.
  void solve_many(int m, Fix<T, L>* fix) const {
    if (linearized_position(o_.obs, m, &fix->position)) {
      least_squares(m, fix);
      return;
    }
    int a = 0, b = 1;
    T widest = T(-1);
    for (int i = 0; i < m; ++i) {
      for (int j = i + 1; j < m; ++j) {
        const T d = squared_norm(o_.obs[i].beacon - o_.obs[j].beacon);
        if (d > widest) {
          widest = d;
          a = i;
          b = j;
        }
      }
    }
    const CircleIntersection<T> ci = intersect(a, b);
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
    MirrorBasis basis = MirrorBasis::kNone;
    const int chosen = roots_.choose(ci.roots, m, &choice, &basis);
    Vec2<T> other = ci.roots[1 - chosen];
    solve_ranges(o_.obs, m, &other, options_.solver);
    fix->has_alternative = true;
    fix->alternative = other;
    fix->position = ci.roots[chosen];
    least_squares(m, fix);
    if (fix->usable() && choice != FixStatus::kOk) fix->status = choice;
    // Both starts solved to one position: the other ranges decided, not the choice.
    fix->mirror = squared_norm(fix->alternative - fix->position) < T(kSameRoot_m * kSameRoot_m) ? MirrorBasis::kRanges : basis;
  }

  // Which of two roots lies nearer p, and the root of the first two circles nearer p.
  static int nearer_root_index(const CircleIntersection<T>& ci, Vec2<T> p) {
    return squared_norm(ci.roots[1] - p) < squared_norm(ci.roots[0] - p) ? 1 : 0;
  }
  Vec2<T> nearer_root(Vec2<T> p) const {
    const CircleIntersection<T> ci = intersect(0, 1);
    return ci.roots[nearer_root_index(ci, p)];
  }

  // The first m ranges with both apothems projected towards a robot at p.
  void project_apothems(const Cycle<T>& cycle, bool heading, int m, Vec2<T> p) {
    const SiteModel<T, L>& sites = roots_.sites();
    for (int j = 0; j < m; ++j) {
      T apothems = sites.apothems_toward(o_.index[j], p);
      if (heading) {
        const Vec2<T> d = o_.obs[j].beacon - p;
        apothems += sites.deployment().ring.projected_apothem(math::atan2(d.y, d.x) - cycle.heading_rad) - sites.ring_apothem();
      }
      o_.obs[j].range_m = o_.horizontal[j] + apothems;
    }
  }

  const RootChoice<T, L>& roots_;
  Observations<T, L>& o_;
  const LocalizerOptions<T>& options_;
};

}  // namespace sappo::core
