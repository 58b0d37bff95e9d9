// One room's plan: the search for k = 2, 3, … beacons until the target is met, each count's
// best layouts checked on the final grid and ordered by SPEC §8.
#include "sappo/planner/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "room_search.hpp"
#include "rounding.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/planner/candidates.hpp"

namespace sappo::planner {
namespace {

using Clock = std::chrono::steady_clock;
using detail::RoomSearch;
using detail::round_to;
using detail::rounded;
using detail::TopPoints;
using geometry::Region;

int mains_count(const std::vector<coverage::Beacon>& beacons) {
  return static_cast<int>(
      std::count_if(beacons.begin(), beacons.end(), [](const auto& b) { return b.power == geometry::Power::mains; }));
}

struct Candidate {
  std::vector<coverage::Beacon> beacons;
  RoomCheck check;
};

// SPEC §8's order among layouts of one count: mains first, then share, then p95 HDOP.
bool better(const Candidate& a, const Candidate& b, double target) {
  const bool am = a.check.fraction >= target, bm = b.check.fraction >= target;
  if (am != bm) return am;
  if (am) {
    const int ma = mains_count(a.beacons), mb = mains_count(b.beacons);
    if (ma != mb) return ma > mb;
  }
  if (a.check.fraction != b.check.fraction) return a.check.fraction > b.check.fraction;
  return a.check.p95_hdop < b.check.p95_hdop;
}

}  // namespace

double detail::localizable_share(const coverage::RoomCells& rc) {
  std::size_t cells = 0, good = 0;
  for (std::size_t c = 0; c < rc.grid.size(); ++c) {
    if (!rc.mine.test(c) || !rc.navigable.test(c)) continue;
    ++cells;
    good += rc.localizable[c] != 0;
  }
  return cells ? static_cast<double>(good) / static_cast<double>(cells) : 0.0;
}

coverage::Beacon detail::rounded(const FloorPlan& plan, coverage::Beacon b) {
  coverage::Beacon r = b;
  r.x = round_to(b.x, 0.001);
  r.y = round_to(b.y, 0.001);
  r.yaw_deg = round_to(b.yaw_deg, 0.1);
  if (r.yaw_deg >= 360.0) r.yaw_deg -= 360.0;
  r.power = geometry::power_for(plan, r.position());
  return geometry::check_beacon_placement(plan, r) ? b : r;
}

RoomCheck check_room(const coverage::Scene& scene, std::size_t room, std::span<const coverage::Beacon> beacons,
                     const PlannerOptions& options) {
  RoomCheck out;
  if (beacons.size() < 2) return out;
  std::vector<Region> regions;
  regions.reserve(beacons.size());
  for (const auto& b : beacons) regions.push_back(scene.covered_region(b));
  if (options.simplified) {
    // The seed's criterion, exactly: two-beacon area over the navigable area.
    const Region& nav = scene.navigable(room);
    std::vector<Region> inside;
    for (const auto& r : regions) inside.push_back(intersection(r, nav));
    const double area = nav.area();
    out.fraction = area > 0 ? Region::at_least(inside, 2).area() / area : 0.0;
  }
  const auto grid = coverage::coverage_grid(scene, beacons, regions, options.final_cell_m, room);
  std::vector<double> hdops;
  const coverage::RoomCells& rc = grid.rooms[room];
  for (std::size_t c = 0; c < rc.grid.size(); ++c) {
    if (rc.mine.test(c) && rc.navigable.test(c) && rc.localizable[c]) hdops.push_back(static_cast<double>(rc.hdop[c]));
  }
  if (!options.simplified) out.fraction = detail::localizable_share(rc);
  out.p95_hdop = hdops.empty() ? 0.0 : coverage::percentile(hdops, 95.0);
  return out;
}

RoomPlan plan_room(const coverage::Scene& scene, std::size_t room, const PlannerOptions& options,
                   const PlanProgress& progress) {
  const auto started = Clock::now();
  const FloorPlan& plan = scene.plan();
  RoomPlan rp;
  rp.room = room;
  rp.id = plan.rooms[room].id;
  auto finish = [&]() -> RoomPlan {
    rp.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return rp;
  };
  if (plan.rooms[room].outdoor && !options.include_outdoor) {
    rp.target_met = true;
    rp.note = "outdoor: not planned (sappo plan --include-outdoor plans it)";
    return finish();
  }
  std::vector<CandidateSpace> spaces, mains_spaces;
  for (double arc : options.arcs) {
    auto space = candidate_space(plan, room, arc);
    if (space.empty()) continue;
    mains_spaces.push_back(within_cable_reach(space, plan));
    spaces.push_back(std::move(space));
  }
  const Criterion criterion = options.simplified ? Criterion::covered_two : Criterion::localizable;
  RoomEvaluator evaluator(scene, room, options.search_cell_m, criterion);
  if (evaluator.navigable_cells() == 0) {
    rp.target_met = true;
    rp.note = "no navigable area: nothing to localize";
    return finish();
  }
  if (spaces.empty()) {
    rp.note = "no mountable wall stretch or corner for the allowed arcs";
    return finish();
  }
  RoomSearch search(plan, std::move(spaces), std::move(mains_spaces), evaluator, options, room);
  // The final-grid check of the best few layouts a search found.
  auto best_of = [&](const TopPoints& top, int k, int mains, Candidate& best) {
    bool have = false;
    for (std::size_t i = 0;
         i < std::min<std::size_t>(static_cast<std::size_t>(options.final_checks), top.points().size()); ++i) {
      if (top.points()[i].second < -0.5) continue;  // a penalised (stacked) layout
      Candidate c;
      for (auto& b : search.decode(top.points()[i].first.data(), k, mains)) c.beacons.push_back(rounded(plan, b));
      c.check = check_room(scene, room, c.beacons, options);
      if (!have || better(c, best, options.target)) {
        best = std::move(c);
        have = true;
      }
    }
    return have;
  };
  rp.best_by_count.push_back(0.0);  // one beacon never localizes: k(p) ≥ 2 is required
  Candidate best_overall;
  bool have_best = false;
  std::optional<TopPoints> fewer;
  for (int k = 2; k <= options.max_per_room; ++k) {
    if (progress) progress(0, 0, rp.id, k);
    // The search grid ranks layouts; the final grid decides between the best few.
    Candidate best;
    TopPoints found = search.run(k, 0, fewer ? &*fewer : nullptr);
    const bool have = best_of(found, k, 0, best);
    fewer = std::move(found);
    rp.best_by_count.push_back(have ? best.check.fraction : 0.0);
    if (have && (!have_best || best.check.fraction > best_overall.check.fraction)) {
      best_overall = best;
      have_best = true;
    }
    if (have && best.check.fraction >= options.target) {
      best_overall = best;
      rp.target_met = true;
      // Among layouts of this count, mains power comes first (SPEC §8): try putting more of
      // them within reach of an outlet, most first, and keep the first that still reaches
      // the target.
      // Two tries bound the cost: all on mains, then one more than found so far.
      const int mains_now = mains_count(best.beacons);
      std::vector<int> tries;
      if (mains_now < k) tries.push_back(k);
      if (mains_now + 1 < k) tries.push_back(mains_now + 1);
      for (int m : tries) {
        if (!search.can_reach_mains()) break;
        if (progress) progress(0, 0, rp.id, k);
        Candidate powered;
        if (best_of(search.run(k, m), k, m, powered) && better(powered, best_overall, options.target)) {
          best_overall = std::move(powered);
          break;
        }
      }
      break;
    }
  }
  rp.evaluations = evaluator.evaluations();
  if (have_best) {
    rp.beacons = best_overall.beacons;
    rp.fraction = best_overall.check.fraction;
    rp.p95_hdop = best_overall.check.p95_hdop;
    const std::size_t n = rp.beacons.size();
    rp.best_with_one_fewer = n >= 2 ? rp.best_by_count[n - 2] : 0.0;
  }
  return finish();
}

}  // namespace sappo::planner
