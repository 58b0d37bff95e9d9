// plan --house, --budget, --keep and --cover routes (SPEC §18) against what they promise, each
// promise checked by an evaluation the planner does not share: the definition of SPEC §3
// evaluated point by point by ray casting (coverage_at, Scene::hears) on a lattice offset from
// the planner's grids, a greedy pick of the per-room plan's beacons scored by the coverage
// engine, and shortest paths on a fine grid of the navigable floor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

#include "sappo/coverage/routes.hpp"
#include "sappo/planner/planner.hpp"
#include "sappo/planner/report.hpp"
#include "sappo/sweethome/home.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using planner::PlannerOptions;
using planner::PlanResult;

PlannerOptions house_options() {
  PlannerOptions o;
  o.house = true;
  o.threads = 2;
  return o;
}

// Plans computed once and shared by the tests below.
const PlanResult& cached(const std::string& key, const FloorPlan& plan, const PlannerOptions& options) {
  static std::map<std::string, PlanResult> plans;
  auto it = plans.find(key);
  if (it == plans.end()) it = plans.emplace(key, planner::plan_house(plan, options)).first;
  return it->second;
}

const FloorPlan& house() {
  static const FloorPlan h = example_house();
  return h;
}

const FloorPlan& studio() {
  static const FloorPlan s = [] {
    auto r = sweethome::import_home(data_path("sweethome/Studio.xml"), {});
    if (!r.ok()) throw std::runtime_error(r.error->str());
    return r.value->plan;
  }();
  return s;
}

PlannerOptions per_room_options() {
  PlannerOptions o;
  o.threads = 2;
  return o;
}

// A room's share by the definition, at the points of a 7 cm lattice offset from every grid the
// planner uses, counting the points the robot's centre can reach; within `inside` of a region
// when one is given (a corridor).
struct PointShare {
  int points = 0;
  int localizable = 0;
  double share() const { return points ? static_cast<double>(localizable) / points : 0.0; }
};
PointShare share_by_points(const coverage::Scene& scene, std::span<const Beacon> beacons, std::size_t room,
                           const geometry::Region* within = nullptr, double step = 0.07) {
  PointShare s;
  const auto box = scene.room_region(room).bounds();
  for (double y = box.min.y + 0.013; y < box.max.y; y += step) {
    for (double x = box.min.x + 0.029; x < box.max.x; x += step) {
      const Vec2 p{x, y};
      if (!scene.navigable(room).contains(p) || (within && !within->contains(p))) continue;
      ++s.points;
      s.localizable += coverage::coverage_at(scene, beacons, p).localizable;
    }
  }
  return s;
}

// The definition's tolerance for a share measured on a lattice against one on a grid: the
// coverage engine's differential test allows 0.02.
constexpr double kShareTolerance = 0.02;

void expect_every_room_at_target(const PlanResult& plan, const std::string& what) {
  const coverage::Scene scene(plan.floorplan);
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const auto& rp = plan.rooms[r];
    if (!rp.note.empty()) continue;
    const PointShare s = share_by_points(scene, plan.beacons, r);
    if (s.points < 20) continue;
    EXPECT_NEAR(s.share(), rp.fraction, kShareTolerance) << what << " room " << rp.id;
    if (rp.target_met) {
      EXPECT_GE(s.share(), plan.options.target - kShareTolerance) << what << " room " << rp.id;
    }
  }
}

// Each beacon's serves: for a room it names, some point of the room is localizable with that
// beacon among those hearing it; for a room it does not, hardly any (a cell's worth).
void expect_serves_true(const PlanResult& plan, const std::string& what) {
  const coverage::Scene scene(plan.floorplan);
  for (const auto& b : plan.beacons) {
    for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
      const auto box = scene.room_region(r).bounds();
      int served = 0, points = 0;
      for (double y = box.min.y + 0.011; y < box.max.y; y += 0.05) {
        for (double x = box.min.x + 0.017; x < box.max.x; x += 0.05) {
          const Vec2 p{x, y};
          if (!scene.navigable(r).contains(p)) continue;
          ++points;
          served += scene.hears(b, p) && coverage::coverage_at(scene, plan.beacons, p).localizable;
        }
      }
      const bool listed = std::find(b.serves.begin(), b.serves.end(), plan.rooms[r].id) != b.serves.end();
      if (listed) {
        EXPECT_GT(served, 0) << what << ": " << b.id << " serves " << plan.rooms[r].id << " by the plan";
      } else {
        EXPECT_LE(served, std::max(2, points / 500)) << what << ": " << b.id << " does not serve " << plan.rooms[r].id;
      }
    }
  }
}

TEST(HousePlan, TheExampleHouseNeedsFewerBeaconsThanRoomByRoom) {
  const auto& rooms = cached("house/rooms", house(), per_room_options());
  const auto& whole = cached("house/house", house(), house_options());
  EXPECT_LT(whole.beacons.size(), rooms.beacons.size());
  for (const auto& rp : whole.rooms) EXPECT_TRUE(rp.target_met) << rp.id;
  EXPECT_TRUE(whole.house_plan.enabled);
  // The evidence: one beacon fewer leaves the house short of the target somewhere.
  EXPECT_FALSE(whole.house_plan.one_fewer_short.empty());
  expect_every_room_at_target(whole, "example house");
  expect_serves_true(whole, "example house");
}

TEST(HousePlan, AHomeFromSweetHome3DNeedsNoMoreThanRoomByRoomAndItsHardRoomDoesAsWell) {
  const auto& rooms = cached("studio/rooms", studio(), per_room_options());
  const auto& whole = cached("studio/house", studio(), house_options());
  EXPECT_LE(whole.beacons.size(), rooms.beacons.size());
  for (std::size_t r = 0; r < rooms.rooms.size(); ++r) {
    if (!rooms.rooms[r].note.empty()) continue;
    if (rooms.rooms[r].target_met) {
      EXPECT_TRUE(whole.rooms[r].target_met) << whole.rooms[r].id;
    } else {
      // The bedroom: the per-room plan's best is the floor the house plan must not fall below.
      EXPECT_GE(whole.rooms[r].fraction, rooms.rooms[r].fraction - 1e-9) << whole.rooms[r].id;
    }
  }
  expect_every_room_at_target(whole, "studio");
}

TEST(HousePlan, TheCurveRisesToThePlanAndItsSharesAreTheEngines) {
  const auto& whole = cached("house/house", house(), house_options());
  const auto& curve = whole.house_plan.curve;
  ASSERT_EQ(curve.size(), whole.beacons.size() - 1);
  EXPECT_EQ(curve.front().beacons, 2u);
  for (std::size_t i = 1; i < curve.size(); ++i) EXPECT_GE(curve[i].localizable_m2, curve[i - 1].localizable_m2);
  EXPECT_NEAR(curve.back().localizable_fraction, whole.house.house.localizable_fraction, 1e-9);
  EXPECT_LE(whole.house_plan.best_with_one_fewer, curve.back().localizable_fraction);
}

TEST(HousePlan, TheSameSeedGivesTheSamePlanWhateverTheThreads) {
  const auto& two = cached("house/house", house(), house_options());
  PlannerOptions one = house_options();
  one.threads = 1;
  const auto single = planner::plan_house(house(), one);
  EXPECT_EQ(geometry::beacons_to_json(single.beacons), geometry::beacons_to_json(two.beacons));
}

// The baseline the budget must beat: N of the per-room plan's beacons picked greedily, each the
// one that adds most localizable floor, scored by the coverage engine.
double greedy_from_room_plan(const PlanResult& rooms, std::size_t n) {
  const coverage::Scene scene(rooms.floorplan);
  std::vector<Beacon> chosen, left = rooms.beacons;
  double best = 0.0;
  while (chosen.size() < n && !left.empty()) {
    std::size_t pick = 0;
    best = -1.0;
    for (std::size_t i = 0; i < left.size(); ++i) {
      auto trial = chosen;
      trial.push_back(left[i]);
      const double m2 = coverage::evaluate(scene, trial).house.localizable_m2;
      if (m2 > best) {
        best = m2;
        pick = i;
      }
    }
    chosen.push_back(left[pick]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(pick));
  }
  return best;
}

TEST(HousePlan, ABudgetKeepsToItsCountAndBeatsPickingFromTheRoomPlan) {
  const auto& rooms = cached("house/rooms", house(), per_room_options());
  for (const int n : {6, 10}) {
    PlannerOptions o = house_options();
    o.house = false;
    o.budget = n;
    const auto& plan = cached("house/budget" + std::to_string(n), house(), o);
    EXPECT_LE(plan.beacons.size(), static_cast<std::size_t>(n));
    const auto& curve = plan.house_plan.curve;
    ASSERT_FALSE(curve.empty());
    for (std::size_t i = 1; i < curve.size(); ++i) EXPECT_GE(curve[i].localizable_m2, curve[i - 1].localizable_m2) << n;
    const double baseline = greedy_from_room_plan(rooms, static_cast<std::size_t>(n));
    EXPECT_GE(plan.house.house.localizable_m2, baseline) << "budget " << n;
  }
}

TEST(HousePlan, KeptBeaconsComeBackUnchangedAndTheTotalStaysWithinTheRoomPlan) {
  const auto& rooms = cached("house/rooms", house(), per_room_options());
  PlannerOptions o = house_options();
  o.keep = example_beacons(house());
  o.keep.resize(5);
  const auto plan = planner::plan_house(house(), o);
  EXPECT_LE(plan.beacons.size(), rooms.beacons.size());
  std::size_t kept = 0;
  for (const auto& k : o.keep) {
    const auto it =
        std::find_if(plan.beacons.begin(), plan.beacons.end(), [&](const Beacon& b) { return b.id == k.id; });
    ASSERT_NE(it, plan.beacons.end()) << k.id;
    EXPECT_EQ(it->status, geometry::BeaconStatus::kept);
    EXPECT_EQ(it->x, k.x);
    EXPECT_EQ(it->y, k.y);
    EXPECT_EQ(it->yaw_deg, k.yaw_deg);
    EXPECT_EQ(it->power, k.power);
    ++kept;
  }
  EXPECT_EQ(kept, 5u);
  for (const auto& b : plan.beacons) {
    const bool was_kept = std::any_of(o.keep.begin(), o.keep.end(), [&](const Beacon& k) { return k.id == b.id; });
    EXPECT_EQ(b.status, was_kept ? geometry::BeaconStatus::kept : geometry::BeaconStatus::added) << b.id;
  }
  for (const auto& rp : plan.rooms) EXPECT_TRUE(rp.target_met) << rp.id;
}

// Shortest paths on a grid of the navigable floor (16 directions): at most 2.7 % longer than
// the true ones, plus the cell, and never shorter.
class GridFloor {
 public:
  GridFloor(const geometry::Region& floor, double cell) : cell_(cell), box_(floor.bounds()) {
    nx_ = static_cast<int>(std::ceil((box_.max.x - box_.min.x) / cell)) + 1;
    ny_ = static_cast<int>(std::ceil((box_.max.y - box_.min.y) / cell)) + 1;
    free_.resize(static_cast<std::size_t>(nx_ * ny_));
    for (int k = 0; k < nx_ * ny_; ++k) free_[static_cast<std::size_t>(k)] = floor.contains(at(k));
  }
  double path(Vec2 a, Vec2 b) const {
    const auto [s, ds] = nearest(a);
    const auto [t, dt] = nearest(b);
    std::vector<double> dist(free_.size(), 1e300);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
    dist[static_cast<std::size_t>(s)] = 0;
    q.push({0, s});
    const int moves[16][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},  {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                              {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {1, -2}, {-1, 2}, {-1, -2}};
    while (!q.empty()) {
      const auto [d, u] = q.top();
      q.pop();
      if (u == t) break;
      if (d > dist[static_cast<std::size_t>(u)]) continue;
      const int ui = u % nx_, uj = u / nx_;
      for (const auto& m : moves) {
        const int vi = ui + m[0], vj = uj + m[1];
        if (!free_at(vi, vj)) continue;
        // A knight's move crosses two cells: both must be free.
        if (std::abs(m[0]) + std::abs(m[1]) == 3 &&
            (!free_at(ui + m[0] / 2, uj + m[1] / 2) || !free_at(ui + m[0] - m[0] / 2, uj + m[1] - m[1] / 2))) {
          continue;
        }
        const double w = cell_ * std::hypot(m[0], m[1]);
        const int v = vj * nx_ + vi;
        if (d + w < dist[static_cast<std::size_t>(v)]) {
          dist[static_cast<std::size_t>(v)] = d + w;
          q.push({d + w, v});
        }
      }
    }
    return dist[static_cast<std::size_t>(t)] + ds + dt;
  }

 private:
  Vec2 at(int k) const { return {box_.min.x + (k % nx_) * cell_, box_.min.y + (k / nx_) * cell_}; }
  bool free_at(int i, int j) const {
    return i >= 0 && j >= 0 && i < nx_ && j < ny_ && free_[static_cast<std::size_t>(j * nx_ + i)];
  }
  std::pair<int, double> nearest(Vec2 p) const {
    int best = -1;
    double d = 1e300;
    for (int k = 0; k < nx_ * ny_; ++k) {
      if (!free_[static_cast<std::size_t>(k)]) continue;
      const double e = geometry::distance(p, at(k));
      if (e < d) d = e, best = k;
    }
    return {best, d};
  }
  double cell_;
  geometry::Box box_;
  int nx_ = 0, ny_ = 0;
  std::vector<char> free_;
};

TEST(HousePlan, RoutesAreShortestOnTheFloorAndTheirCorridorsReachTheTarget) {
  const auto& area = cached("house/house", house(), house_options());
  PlannerOptions o = house_options();
  o.cover = PlannerOptions::Cover::routes;
  const auto& plan = cached("house/routes", house(), o);
  EXPECT_LT(plan.beacons.size(), area.beacons.size());
  const coverage::Scene scene(plan.floorplan);
  ASSERT_EQ(plan.routes.size(), plan.rooms.size());
  int rooms_with_routes = 0;
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const auto& routes = plan.routes[r];
    const auto& nav = scene.navigable(r);
    const std::size_t n = routes.ends.size();
    // Every pair of ends has its route.
    EXPECT_EQ(routes.routes.size(), n * (n - (n > 0)) / 2) << plan.rooms[r].id;
    if (routes.routes.empty()) continue;
    ++rooms_with_routes;
    const GridFloor grid_floor(nav, 0.02);
    for (const auto& route : routes.routes) {
      // On the navigable floor all the way.
      for (std::size_t i = 1; i < route.points.size(); ++i) {
        for (int k = 0; k <= 20; ++k) {
          const Vec2 p = route.points[i - 1] + (k / 20.0) * (route.points[i] - route.points[i - 1]);
          bool on = nav.contains(p);
          for (const auto& poly : nav.polygons()) {
            on = on || geometry::distance_to_ring_boundary(poly.outer, p) < 1e-3;
            for (const auto& h : poly.holes) on = on || geometry::distance_to_ring_boundary(h, p) < 1e-3;
          }
          EXPECT_TRUE(on) << plan.rooms[r].id << " " << route.from << "-" << route.to << " at (" << p.x << ", " << p.y
                          << ")";
        }
      }
      const double grid = grid_floor.path(route.points.front(), route.points.back());
      EXPECT_LE(route.length_m, grid * 1.02 + 0.05) << plan.rooms[r].id << " " << route.from << "-" << route.to;
    }
    // The centre is within 1 cm of the largest clearance: a 4 cm grid over the floor, refined
    // in millimetres round its best point.
    const auto centre =
        std::find_if(routes.ends.begin(), routes.ends.end(), [](const auto& e) { return e.name == "centre"; });
    ASSERT_NE(centre, routes.ends.end());
    auto clearance = [&](Vec2 p) {
      double d = 1e300;
      for (const auto& poly : nav.polygons()) {
        d = std::min(d, geometry::distance_to_ring_boundary(poly.outer, p));
        for (const auto& h : poly.holes) d = std::min(d, geometry::distance_to_ring_boundary(h, p));
      }
      return d;
    };
    double best = 0.0;
    Vec2 best_at;
    const auto box = nav.bounds();
    for (double y = box.min.y; y <= box.max.y; y += 0.04) {
      for (double x = box.min.x; x <= box.max.x; x += 0.04) {
        if (!nav.contains({x, y}) || clearance({x, y}) <= best) continue;
        best = clearance({x, y});
        best_at = {x, y};
      }
    }
    const Vec2 around = best_at;
    for (double dy = -0.04; dy <= 0.04; dy += 0.002) {
      for (double dx = -0.04; dx <= 0.04; dx += 0.002) {
        const Vec2 p = around + Vec2{dx, dy};
        if (nav.contains(p)) best = std::max(best, clearance(p));
      }
    }
    EXPECT_GE(clearance(centre->point), best - 0.01) << plan.rooms[r].id;
    // corridor_m2: the floor within route_half_width_m of a route, by points.
    int in = 0, all = 0;
    const double w = plan.floorplan.system.route_half_width_m, step = 0.03;
    for (double y = box.min.y + 0.003; y <= box.max.y; y += step) {
      for (double x = box.min.x + 0.007; x <= box.max.x; x += step) {
        const Vec2 p{x, y};
        if (!nav.contains(p)) continue;
        ++all;
        bool near = false;
        for (const auto& route : routes.routes) {
          for (std::size_t i = 1; i < route.points.size() && !near; ++i) {
            near = geometry::distance_to_segment(p, {route.points[i - 1], route.points[i]}) <= w;
          }
        }
        in += near;
      }
    }
    EXPECT_NEAR(routes.corridor_m2, in * step * step, 0.02 * routes.corridor_m2 + 0.05) << plan.rooms[r].id;
    // The corridor reaches the target by the definition, point by point.
    const PointShare s = share_by_points(scene, plan.beacons, r, &routes.corridor, 0.06);
    if (s.points >= 20) {
      EXPECT_GE(s.share(), o.target - kShareTolerance) << plan.rooms[r].id;
    }
  }
  EXPECT_GE(rooms_with_routes, 4);
}

}  // namespace
}  // namespace sappo::test
