// The whole-house planner (SPEC §18): one placement for every planned room at once, each room
// counting every beacon of the house. The search runs on the search grid (house_search.hpp);
// what it finds is checked on the final grid, by the same rules, and a room that falls short
// there asks the search for the difference until none does.
#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <cmath>
#include <random>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

#include "house_pool.hpp"
#include "house_search.hpp"
#include "sappo/planner/doorways.hpp"
#include "sappo/planner/planner.hpp"

namespace sappo::planner {
namespace {

using detail::CandidatePool;
using detail::HouseCells;
using detail::HouseSearch;
using detail::HouseSetup;
using detail::HouseState;
using detail::PoolBeacon;
using Clock = std::chrono::steady_clock;

// The chosen beacons on the final grid, by the same state as the search's: what the report
// states, so the plan is finished here (a room the search grid saw as done but the final grid
// does not gets its last beacons here, and the prune here removes what the final grid shows
// redundant).
class FinalGrid {
 public:
  FinalGrid(const coverage::Scene& scene, const PlannerOptions& options, const std::vector<geometry::Region>* corridors)
      : scene_(scene),
        cells_(scene, options.final_cell_m),
        setup_(detail::house_setup(scene, cells_, options, corridors)) {
    pool_.set_rooms(scene.room_count());
    state_.emplace(scene, cells_, pool_, setup_.counted, setup_.goals);
  }

  // What a candidate is besides its cells: kept or not, where in its room's candidate space.
  static void carry(const PoolBeacon& from, PoolBeacon& to) {
    to.kept = from.kept;
    to.space = from.space;
    to.u = from.u;
    to.v = from.v;
  }
  // The final grid's id of a search candidate, its cells computed once.
  std::uint32_t id_of(const PoolBeacon& c) {
    const Beacon& b = c.beacon;
    const auto key = std::make_tuple(b.x, b.y, b.yaw_deg, b.arc_deg);
    if (const auto it = ids_.find(key); it != ids_.end()) return it->second;
    PoolBeacon fine = detail::pool_beacon(scene_, cells_, setup_.counted, b, c.room);
    carry(c, fine);
    return ids_[key] = pool_.add(std::move(fine));
  }
  std::vector<std::uint32_t> ids_of(const std::vector<const PoolBeacon*>& set) {
    std::vector<std::uint32_t> ids(set.size());
    // Footprints of new poses in parallel (the state is not touched).
    std::vector<std::size_t> fresh;
    for (std::size_t i = 0; i < set.size(); ++i) {
      const Beacon& b = set[i]->beacon;
      if (!ids_.count(std::make_tuple(b.x, b.y, b.yaw_deg, b.arc_deg))) fresh.push_back(i);
    }
    std::vector<PoolBeacon> made(fresh.size());
    detail::parallel_for(fresh.size(), threads_, [&](std::size_t k) {
      made[k] = detail::pool_beacon(scene_, cells_, setup_.counted, set[fresh[k]]->beacon, set[fresh[k]]->room);
      carry(*set[fresh[k]], made[k]);
    });
    for (std::size_t k = 0; k < fresh.size(); ++k) {
      const Beacon& b = made[k].beacon;
      const auto key = std::make_tuple(b.x, b.y, b.yaw_deg, b.arc_deg);
      if (!ids_.count(key)) ids_[key] = pool_.add(std::move(made[k]));
    }
    for (std::size_t i = 0; i < set.size(); ++i) ids[i] = id_of(*set[i]);
    return ids;
  }
  // Makes exactly `set` the state's beacons.
  void evaluate(const std::vector<const PoolBeacon*>& set) {
    const std::vector<std::uint32_t> wanted = ids_of(set);
    const std::vector<std::uint32_t> now = state_->chosen();
    for (const std::uint32_t c : now) {
      if (std::find(wanted.begin(), wanted.end(), c) == wanted.end()) state_->remove(c);
    }
    for (const std::uint32_t c : wanted) {
      if (!state_->has(c)) state_->add(c);
    }
  }
  double share(std::size_t r) const {
    const auto& g = setup_.goals[r];
    return g.cells ? static_cast<double>(state_->localizable(r)) / g.cells : 0.0;
  }
  double total_m2() const {
    double total = 0.0;
    for (const auto& g : setup_.goals) total += g.cells * g.weight_m2;
    return total;
  }
  double house_share() const { return total_m2() > 0 ? state_->localizable_m2() / total_m2() : 0.0; }
  void set_threads(int threads) { threads_ = threads; }
  const coverage::Scene& scene() const { return scene_; }
  const HouseSetup& setup() const { return setup_; }
  const HouseCells& cells() const { return cells_; }
  CandidatePool& pool() { return pool_; }
  HouseState& state() { return *state_; }
  const HouseState& state() const { return *state_; }
  // A candidate's place without its cells (the final grid's pool keeps those).
  static PoolBeacon place_of(const PoolBeacon& c) {
    PoolBeacon p;
    p.beacon = c.beacon;
    p.room = c.room;
    carry(c, p);
    return p;
  }

 private:
  const coverage::Scene& scene_;
  HouseCells cells_;
  HouseSetup setup_;
  CandidatePool pool_;
  std::optional<HouseState> state_;
  std::map<std::tuple<double, double, double, double>, std::uint32_t> ids_;
  int threads_ = 1;
};

std::vector<const PoolBeacon*> members(const HouseState& state, const std::vector<std::uint32_t>& set) {
  std::vector<const PoolBeacon*> out;
  for (const std::uint32_t c : set) out.push_back(&state.pool()[c]);
  return out;
}

// A room still short of its need that no candidate helps: its need becomes what it has, so that
// the rest of the search keeps what it has and looks elsewhere.
void settle_unreachable(HouseState& state, std::vector<std::uint8_t>& unreachable) {
  for (std::size_t r = 0; r < state.room_count(); ++r) {
    if (state.satisfied(r)) continue;
    state.set_need(r, state.localizable(r));
    unreachable[r] = 1;
  }
}

// The curve (SPEC §18): the plan's beacons added one at a time, each the one that adds most
// localizable floor on the final grid, so that every count's share is that of a real set of the
// plan's beacons and the curve never falls. `order` receives the order (indices into `plan`).
std::vector<HouseCurvePoint> house_curve(FinalGrid& fine, const std::vector<const PoolBeacon*>& plan, int threads,
                                         std::vector<std::uint32_t>& order) {
  CandidatePool pool;
  pool.set_rooms(fine.setup().goals.size());
  for (const std::uint32_t id : fine.ids_of(plan)) pool.add(fine.pool()[id]);
  HouseState state(fine.scene(), fine.cells(), pool, fine.setup().counted, fine.setup().goals);
  detail::SearchSettings settings;
  settings.budget_mode = true;
  settings.budget = static_cast<int>(plan.size());
  settings.max_per_room = std::numeric_limits<int>::max();
  settings.min_separation_m = 0.0;
  settings.threads = threads;
  HouseSearch search(state, settings);
  search.fill();
  for (std::uint32_t c = 0; c < pool.size(); ++c) {
    if (!state.has(c)) search.add(c);  // those adding nothing, in the plan's order
  }
  order = state.chosen();
  std::vector<HouseCurvePoint> curve;
  const double total = fine.total_m2();
  const auto& best = search.best_m2_by_count();
  for (std::size_t n = 2; n < best.size(); ++n) curve.push_back({n, total > 0 ? best[n] / total : 0.0, best[n]});
  return curve;
}

// The plan's beacons in the order the report lists them: room by room, then by position; kept
// beacons keep their ids, new ones take the next free ones.
std::vector<Beacon> name_beacons(const std::vector<const PoolBeacon*>& chosen) {
  std::vector<const PoolBeacon*> order = chosen;
  std::sort(order.begin(), order.end(), [](const PoolBeacon* a, const PoolBeacon* b) {
    return std::tie(a->room, a->beacon.x, a->beacon.y, a->beacon.yaw_deg) <
           std::tie(b->room, b->beacon.x, b->beacon.y, b->beacon.yaw_deg);
  });
  std::set<std::string> used;
  for (const PoolBeacon* c : chosen) {
    if (c->kept) used.insert(c->beacon.id);
  }
  const bool keeping = !used.empty();
  std::vector<Beacon> out;
  int next = 1;
  for (const PoolBeacon* c : order) {
    Beacon b = c->beacon;
    if (!c->kept) {
      while (used.count("B" + std::to_string(next))) ++next;
      b.id = "B" + std::to_string(next++);
    }
    b.status = !keeping  ? geometry::BeaconStatus::none
               : c->kept ? geometry::BeaconStatus::kept
                         : geometry::BeaconStatus::added;
    out.push_back(std::move(b));
  }
  return out;
}

detail::SearchSettings search_settings(const PlannerOptions& options) {
  detail::SearchSettings settings;
  settings.budget_mode = options.budget > 0;
  settings.budget = options.budget;
  settings.max_per_room = options.max_per_room;
  settings.threads = options.threads;
  return settings;
}

// The search on the search grid: greedy, prune, destroy-and-repair rounds, NLopt's refinement,
// prune again and mains where they do as well. Returns the rounds run.
std::size_t search_house(HouseSearch& search, HouseState& state, CandidatePool& pool, const HouseSetup& setup,
                         const coverage::Scene& scene, const HouseCells& cells, const PlannerOptions& options,
                         std::vector<std::uint8_t>& unreachable, std::size_t& evaluations,
                         const std::function<void(const std::string&)>& say) {
  const bool budget_mode = options.budget > 0;
  say("greedy placement of " + std::to_string(pool.size()) + " candidate poses");
  if (!search.fill() && !budget_mode) {
    settle_unreachable(state, unreachable);
    search.needs_changed();
  }
  search.prune();
  std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ull + 0x5A9904u);
  std::size_t planned = 0;
  for (const auto p : setup.planned) planned += p;
  const int rounds = std::min(options.house_rounds_per_room * static_cast<int>(planned), options.house_max_rounds);
  say("improving");
  search.improve(rounds, rng);
  say("refining the poses");
  evaluations += detail::refine_poses(search, state, pool, setup, scene, cells, options, budget_mode);
  search.prune();
  search.prefer_mains();
  return static_cast<std::size_t>(std::max(0, rounds));
}

// The search's candidates that reach a room short of its need, given their cells on the final grid.
void offer_candidates_for_short_rooms(FinalGrid& fine, const HouseState& coarse) {
  const HouseState& state = fine.state();
  std::vector<const PoolBeacon*> touching;
  for (std::size_t r = 0; r < state.room_count(); ++r) {
    if (state.satisfied(r)) continue;
    for (const std::uint32_t c : coarse.pool().touching(r)) touching.push_back(&coarse.pool()[c]);
  }
  fine.ids_of(touching);
}

// The final grid's word: rooms short of the target there get what they lack from the search's
// candidates (their cells on the final grid), then what the final grid shows redundant goes.
void finish_on_final_grid(FinalGrid& fine, const HouseState& coarse, const PlannerOptions& options,
                          std::vector<std::uint8_t>& unreachable) {
  HouseState& state = fine.state();
  std::vector<std::uint8_t> short_rooms(state.room_count(), 0);
  bool any = false;
  for (std::size_t r = 0; r < state.room_count(); ++r) {
    if (unreachable[r]) state.set_need(r, std::min(state.goal(r).need, state.localizable(r)));
    short_rooms[r] = !state.satisfied(r);
    any = any || short_rooms[r];
  }
  if (!any) return;
  HouseSearch search(state, search_settings(options));
  // A few cells short is most often a beacon a little off: the poses first, then more beacons.
  detail::refine_poses(search, state, fine.pool(), fine.setup(), fine.scene(), fine.cells(), options, false,
                       &short_rooms);
  search.adopt_new_candidates();
  offer_candidates_for_short_rooms(fine, coarse);
  search.adopt_new_candidates();
  if (!search.fill()) {
    settle_unreachable(state, unreachable);
    search.needs_changed();
  }
  search.prune();
}

// How a finished plan on the final grid ranks (SPEC §18): more rooms at the target first, then
// fewer beacons, more mains ones, more localizable floor.
std::tuple<long, std::size_t, int, double> final_rank(const FinalGrid& fine, double target) {
  const HouseState& state = fine.state();
  long at_target = 0;
  for (std::size_t r = 0; r < state.room_count(); ++r) {
    const auto cells = fine.setup().goals[r].cells;
    if (cells > 0 && state.localizable(r) >= static_cast<std::uint32_t>(std::ceil(target * cells - 1e-9))) ++at_target;
  }
  return {-at_target, state.chosen().size(), -state.mains(), -state.localizable_m2()};
}

// The per-room plans' beacons together (and the kept ones), pruned on the final grid for the
// whole house: a plan the house search must beat, so that planning the house never needs more
// beacons than planning it room by room. The better of the two stays in the final grid's state.
void keep_the_better_of_room_plans(FinalGrid& fine, const PlannerOptions& options,
                                   const std::vector<RoomPlan>& room_plans) {
  if (room_plans.empty()) return;
  HouseState& state = fine.state();
  const auto searched_rank = final_rank(fine, options.target);
  std::vector<PoolBeacon> searched, made;
  for (const std::uint32_t c : state.chosen()) {
    searched.push_back(FinalGrid::place_of(state.pool()[c]));
    if (state.pool()[c].kept) made.push_back(searched.back());
  }
  for (const auto& rp : room_plans) {
    for (const Beacon& b : rp.beacons) {
      PoolBeacon p;
      p.beacon = b;
      p.room = rp.room;
      made.push_back(std::move(p));
    }
  }
  std::vector<const PoolBeacon*> baseline;
  for (const auto& p : made) baseline.push_back(&p);
  fine.evaluate(baseline);
  // Each room keeps the target, or what the room plans give it where they miss it.
  std::vector<std::uint32_t> needs;
  for (std::size_t r = 0; r < state.room_count(); ++r) {
    const auto cells = fine.setup().goals[r].cells;
    needs.push_back(state.goal(r).need);
    state.set_need(
        r, std::min(state.localizable(r), static_cast<std::uint32_t>(std::ceil(options.target * cells - 1e-9))));
  }
  HouseSearch search(state, search_settings(options));
  search.prune();
  search.prefer_mains();
  if (final_rank(fine, options.target) < searched_rank) return;
  std::vector<const PoolBeacon*> back;
  for (const auto& p : searched) back.push_back(&p);
  fine.evaluate(back);
  for (std::size_t r = 0; r < state.room_count(); ++r) state.set_need(r, needs[r]);
}

// A room no candidate brings to the target keeps at least what the room's own search gives it
// (SPEC §8's per-room plan): that layout in place of the beacons on the room's walls is tried on
// the final grid, the other rooms repaired around it, and kept when the room gains.
void fall_back_on_room_plans(FinalGrid& fine, const HouseState& coarse, const coverage::Scene& scene,
                             const PlannerOptions& options, const std::vector<RoomPlan>& room_plans,
                             std::vector<std::uint8_t>& unreachable) {
  HouseState& state = fine.state();
  for (std::size_t r = 0; r < state.room_count(); ++r) {
    if (!unreachable[r] || state.goal(r).cells == 0) continue;
    const RoomPlan own = r < room_plans.size() ? room_plans[r] : plan_room(scene, r, options);
    const double before = fine.share(r);
    if (!(own.fraction > before)) continue;
    const std::vector<std::uint32_t> old = state.chosen();
    std::vector<const PoolBeacon*> layout;
    std::vector<PoolBeacon> made;
    made.reserve(own.beacons.size());
    for (const Beacon& b : own.beacons) {
      PoolBeacon p;
      p.beacon = b;
      p.room = r;
      made.push_back(std::move(p));
    }
    for (const auto& p : made) layout.push_back(&p);
    const std::vector<std::uint32_t> ids = fine.ids_of(layout);
    for (const std::uint32_t c : old) {
      if (state.pool()[c].room == r && !state.pool()[c].kept) state.remove(c);
    }
    for (const std::uint32_t c : ids) {
      if (!state.has(c)) state.add(c);
    }
    const std::uint32_t need = state.goal(r).need;
    state.set_need(r, state.localizable(r));
    offer_candidates_for_short_rooms(fine, coarse);
    HouseSearch search(state, search_settings(options));
    const bool repaired = search.fill();
    search.prune();
    if (repaired && fine.share(r) > before) continue;
    // Worse for the others or no better for the room: back to what it was.
    const std::vector<std::uint32_t> now = state.chosen();
    for (const std::uint32_t c : now) {
      if (std::find(old.begin(), old.end(), c) == old.end()) state.remove(c);
    }
    for (const std::uint32_t c : old) {
      if (!state.has(c)) state.add(c);
    }
    state.set_need(r, std::min(need, state.localizable(r)));
  }
}

// The evidence that the count is minimal: the best house share found with one beacon fewer (the
// curve's set of that size, or the search's best), on the final grid, and the rooms it leaves short.
void one_fewer_evidence(FinalGrid& fine, const std::vector<const PoolBeacon*>& plan_set,
                        const std::vector<std::uint32_t>& order, const std::vector<const PoolBeacon*>& searched,
                        const HouseSetup& setup, const FloorPlan& plan, double target, HousePlan& house) {
  if (plan_set.size() < 2) return;
  std::vector<std::vector<const PoolBeacon*>> fewer(1);
  for (std::size_t i = 0; i + 1 < order.size(); ++i) fewer[0].push_back(plan_set[order[i]]);
  if (!searched.empty()) fewer.push_back(searched);
  house.best_with_one_fewer = -1.0;
  for (const auto& set : fewer) {
    fine.evaluate(set);
    if (fine.house_share() <= house.best_with_one_fewer) continue;
    house.best_with_one_fewer = fine.house_share();
    house.one_fewer_short.clear();
    for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
      if (setup.planned[r] && fine.setup().goals[r].cells > 0 && fine.share(r) < target) {
        house.one_fewer_short.push_back(plan.rooms[r].id);
      }
    }
  }
}

// Per room: its beacons, those serving it, its share (its corridor's with --cover routes) and
// whether it reaches the target, from the engine's report on the final grid.
void room_results(PlanResult& result, const FinalGrid& fine, const HouseSetup& setup, bool routes, double seconds) {
  const FloorPlan& plan = result.floorplan;
  const std::size_t rooms = plan.rooms.size();
  const double target = result.options.target;
  result.rooms.resize(rooms);
  for (std::size_t r = 0; r < rooms; ++r) {
    RoomPlan& rp = result.rooms[r];
    rp.room = r;
    rp.id = plan.rooms[r].id;
    for (const auto& b : result.beacons) {
      if (b.room == rp.id) rp.beacons.push_back(b);
      if (std::find(b.serves.begin(), b.serves.end(), rp.id) != b.serves.end()) rp.served_by.push_back(b.id);
    }
    const auto& rc = result.house.rooms[r];
    rp.fraction = rc.localizable_fraction;
    rp.p95_hdop = rc.hdop.valid ? rc.hdop.p95 : 0.0;
    rp.seconds = seconds;
    if (!setup.planned[r]) {
      rp.target_met = true;
      rp.note = "outdoor: not planned (sappo plan --include-outdoor plans it)";
    } else if (fine.setup().goals[r].cells == 0) {
      rp.target_met = true;
      rp.note = routes ? "no circulation route (no open doorway the robot fits through, no station): "
                         "no target with --cover routes"
                       : "no navigable area: nothing to localize";
    } else {
      // The room's share on the final grid: its floor's (the engine's own figure), or its
      // corridor's with --cover routes.
      if (routes) rp.fraction = result.house.corridors[r].localizable_fraction;
      rp.target_met = rp.fraction >= target;
    }
  }
}

}  // namespace

PlanResult plan_whole_house(const FloorPlan& input, const PlannerOptions& options, const PlanProgress& progress) {
  const auto started = Clock::now();
  PlanResult result;
  result.floorplan = planning_floorplan(input, options);
  result.options = options;
  const coverage::Scene scene(result.floorplan);
  const FloorPlan& plan = result.floorplan;
  const std::size_t rooms = scene.room_count();
  // The corridors (--cover routes): the command line checked the floor plan's stations first.
  std::vector<geometry::Region> corridor_regions;
  if (options.cover == PlannerOptions::Cover::routes) {
    auto routes = coverage::circulation_routes(scene);
    if (!routes.ok()) throw std::invalid_argument("plan_whole_house: " + routes.error->str());
    result.routes = std::move(*routes.value);
    for (const auto& r : result.routes) corridor_regions.push_back(r.corridor);
  }
  const std::vector<geometry::Region>* corridors = corridor_regions.empty() ? nullptr : &corridor_regions;
  const bool budget_mode = options.budget > 0;
  std::size_t beacons_now = 0;
  auto say = [&](const std::string& what) {
    if (progress) progress(0, 1, "house: " + what, static_cast<int>(beacons_now));
  };

  // The search grid: the goals, the pool (kept beacons first), the state.
  say("candidate poses");
  const HouseCells cells(scene, options.search_cell_m);
  const HouseSetup setup = detail::house_setup(scene, cells, options, corridors);
  CandidatePool pool;
  pool.set_rooms(rooms);
  for (const Beacon& b : options.keep) {
    PoolBeacon p =
        detail::pool_beacon(scene, cells, setup.counted, b, static_cast<std::size_t>(plan.room_index(b.room)));
    p.kept = true;
    pool.add(std::move(p));
  }
  detail::fill_pool(pool, scene, cells, setup, options);
  HouseState state(scene, cells, pool, setup.counted, setup.goals);
  HouseSearch search(state, search_settings(options));
  for (std::uint32_t c = 0; c < options.keep.size(); ++c) search.add(c);
  std::vector<std::uint8_t> unreachable(rooms, 0);
  std::size_t evaluations = 0;
  // The per-room plan, the baseline the house must beat (area cover; a budget has none).
  std::vector<RoomPlan> room_plans;
  if (!budget_mode && !corridors) {
    say("planning room by room, the baseline");
    room_plans = plan_rooms(scene, options);
    for (const auto& rp : room_plans) evaluations += rp.evaluations;
  }
  HousePlan& house = result.house_plan;
  house.rounds = search_house(search, state, pool, setup, scene, cells, options, unreachable, evaluations,
                              [&](const std::string& what) {
                                beacons_now = state.chosen().size();
                                say(what);
                              });
  beacons_now = state.chosen().size();
  say("checking on the final grid");
  FinalGrid fine(scene, options, corridors);
  fine.set_threads(options.threads);
  fine.evaluate(members(state, state.chosen()));
  if (!budget_mode) {
    finish_on_final_grid(fine, state, options, unreachable);
    fall_back_on_room_plans(fine, state, scene, options, room_plans, unreachable);
    keep_the_better_of_room_plans(fine, options, room_plans);
  }
  beacons_now = fine.state().chosen().size();
  say("done");

  // The plan, named, and the evidence. The final beacons are copied out of the final grid's pool
  // (without their cells, which it keeps): evaluating other sets grows that pool.
  std::vector<PoolBeacon> plan_beacons;
  for (const std::uint32_t c : fine.state().chosen()) {
    const PoolBeacon& p = fine.pool()[c];
    plan_beacons.push_back(FinalGrid::place_of(p));
  }
  std::vector<const PoolBeacon*> final_set;
  for (const auto& p : plan_beacons) final_set.push_back(&p);
  result.beacons = name_beacons(final_set);
  house.enabled = true;
  house.budget = options.budget;
  house.kept = options.keep.size();
  house.candidates = pool.size();
  std::vector<std::uint32_t> order;
  house.curve = house_curve(fine, final_set, options.threads, order);
  if (!budget_mode) {
    const auto searched = members(state, search.best_set_or_none(final_set.size() - 1));
    one_fewer_evidence(fine, final_set, order, searched, setup, plan, options.target, house);
  }
  fine.evaluate(final_set);
  if (corridors) {
    house.corridor_m2 = fine.total_m2();
    house.corridor_share = fine.house_share();
  }
  house.evaluations = evaluations + state.evaluations() + fine.state().evaluations();

  // What every command reports: the house on the final grid, by the coverage engine.
  result.exact = coverage::exact_coverage(scene, result.beacons);
  result.grid = coverage::coverage_grid(scene, result.beacons, result.exact.beacon_regions, options.final_cell_m);
  result.house = coverage::summarize(scene, result.exact, result.grid, result.beacons, options.include_outdoor);
  if (corridors) coverage::add_corridors(result.house, result.grid, *corridors);
  const auto serves = coverage::served_rooms(scene, result.exact, result.grid);
  for (std::size_t b = 0; b < result.beacons.size(); ++b) result.beacons[b].serves = serves[b];
  room_results(result, fine, setup, corridors != nullptr,
               std::chrono::duration<double>(Clock::now() - started).count());
  result.doorways = doorway_crossings(result.floorplan, result.grid);
  return result;
}

}  // namespace sappo::planner
