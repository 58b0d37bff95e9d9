#include "house_pool.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "house_search.hpp"
#include "room_search.hpp"
#include "sappo/geometry/walls.hpp"

namespace sappo::planner::detail {
namespace {

double normalise_deg(double a) {
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}

// v in [0, 1] turning a site's beacon to face `yaw`, if the site allows it.
std::optional<double> v_facing(const MountSite& site, double yaw) {
  const double span = site.yaw_hi_deg - site.yaw_lo_deg;
  double rel = normalise_deg(yaw - site.yaw_lo_deg);
  if (rel > span + 1e-9) return std::nullopt;
  return span > 0 ? rel / span : 0.5;
}

// The open openings' midpoints a room's beacons may look through, on its side of each.
std::vector<Vec2> doorway_targets(const FloorPlan& plan, std::size_t room) {
  std::vector<Vec2> out;
  const std::string& id = plan.rooms[room].id;
  for (const auto& o : plan.openings) {
    if (o.closed || (o.rooms[0] != id && o.rooms[1] != id)) continue;
    const auto& first = plan.rooms[static_cast<std::size_t>(plan.room_index(o.rooms[0]))];
    const Segment s = o.rooms[0] == id ? o.segment : geometry::opening_far_side(o, first);
    out.push_back(0.5 * (s.a + s.b));
  }
  return out;
}

struct Pose {
  Beacon beacon;
  std::size_t room = 0;
  std::size_t space = 0;
  double u = 0.0, v = 0.0;
};

void site_poses(const FloorPlan& plan, const CandidateSpace& space, std::size_t s, std::size_t index,
                const std::vector<Vec2>& doorways, const PlannerOptions& options, std::vector<Pose>& out) {
  const MountSite& site = space.sites[index];
  std::vector<double> alongs;
  if (site.kind == MountSite::Kind::corner) {
    alongs.push_back(0.5 * site.param_length);
  } else {
    const int n = std::max(1, static_cast<int>(std::round(site.param_length / options.house_spacing_m)));
    for (int k = 0; k < n; ++k) alongs.push_back(site.param_length * (k + 0.5) / n);
  }
  const double span = site.yaw_hi_deg - site.yaw_lo_deg;
  const int turns =
      span > 1e-9 ? std::max(1, static_cast<int>(std::ceil(span / options.house_yaw_step_deg - 1e-9))) : 0;
  for (const double along : alongs) {
    const double u = space.u_of(index, along);
    std::vector<double> vs;
    for (int t = 0; t <= turns; ++t) vs.push_back(turns ? static_cast<double>(t) / turns : 0.5);
    const Beacon at = space.beacon_at(u, 0.5, plan);
    for (const Vec2 d : doorways) {
      if (geometry::distance(d, at.position()) < 1e-6) continue;
      const double yaw = geometry::rad_to_deg(std::atan2(d.y - at.y, d.x - at.x));
      if (const auto v = v_facing(site, yaw)) vs.push_back(*v);
    }
    for (const double v : vs) {
      Pose p;
      p.beacon = rounded(plan, space.beacon_at(u, v, plan));
      p.room = space.room;
      p.space = s;
      p.u = u;
      p.v = v;
      out.push_back(std::move(p));
    }
  }
}

}  // namespace

HouseSetup house_setup(const coverage::Scene& scene, const HouseCells& cells, const PlannerOptions& options,
                       const std::vector<geometry::Region>* corridors) {
  const FloorPlan& plan = scene.plan();
  HouseSetup setup;
  const std::size_t rooms = plan.rooms.size();
  setup.planned.assign(rooms, 0);
  setup.spaces.resize(rooms);
  setup.goals.resize(rooms);
  setup.counted.assign(cells.size(), 0);
  for (std::size_t r = 0; r < rooms; ++r) {
    const auto& room = plan.rooms[r];
    const bool kept_here =
        std::any_of(options.keep.begin(), options.keep.end(), [&](const Beacon& b) { return b.room == room.id; });
    setup.planned[r] = !room.outdoor || options.include_outdoor || kept_here;
    if (!setup.planned[r]) continue;
    for (const double arc : options.arcs) {
      auto space = candidate_space(plan, r, arc);
      if (!space.empty()) setup.spaces[r].push_back(std::move(space));
    }
    RoomGoal& goal = setup.goals[r];
    double counted_m2 = scene.navigable(r).area();
    std::vector<std::uint32_t> in_corridor;
    if (corridors) {
      in_corridor = cells.cells_in((*corridors)[r]);
      counted_m2 = (*corridors)[r].area();
    }
    for (std::uint32_t c = cells.room_begin(r); c < cells.room_end(r); ++c) {
      if (corridors && !std::binary_search(in_corridor.begin(), in_corridor.end(), c)) continue;
      setup.counted[c] = 1;
      ++goal.cells;
    }
    goal.need = static_cast<std::uint32_t>(std::ceil(options.target * goal.cells - 1e-9));
    goal.weight_m2 = goal.cells ? counted_m2 / goal.cells : 0.0;
  }
  return setup;
}

PoolBeacon pool_beacon(const coverage::Scene& scene, const HouseCells& cells, const std::vector<std::uint8_t>& counted,
                       Beacon beacon, std::size_t room) {
  PoolBeacon p;
  p.cells = cells.cells_in(scene.covered_region(beacon));
  for (const std::uint32_t c : p.cells) {
    if (!counted[c]) continue;
    const auto r = static_cast<std::uint32_t>(cells.room(c));
    if (p.rooms.empty() || p.rooms.back() != r) p.rooms.push_back(r);
  }
  p.room = room;
  p.mains = beacon.power == geometry::Power::mains;
  p.beacon = std::move(beacon);
  return p;
}

void fill_pool(CandidatePool& pool, const coverage::Scene& scene, const HouseCells& cells, const HouseSetup& setup,
               const PlannerOptions& options) {
  const FloorPlan& plan = scene.plan();
  std::vector<Pose> poses;
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const auto doorways = doorway_targets(plan, r);
    for (std::size_t s = 0; s < setup.spaces[r].size(); ++s) {
      const CandidateSpace& space = setup.spaces[r][s];
      for (std::size_t i = 0; i < space.sites.size(); ++i) site_poses(plan, space, s, i, doorways, options, poses);
      // The stretches within an outlet's cable reach, so that mains poses are never missed.
      const CandidateSpace mains = within_cable_reach(space, plan);
      for (std::size_t i = 0; i < mains.sites.size(); ++i) {
        std::vector<Pose> more;
        site_poses(plan, mains, s, i, doorways, options, more);
        for (auto& p : more) {
          // Its place in the whole space, for the refinement.
          const auto& site = mains.sites[i];
          for (std::size_t k = 0; k < space.sites.size(); ++k) {
            const auto& whole = space.sites[k];
            if (whole.edge != site.edge || whole.kind != site.kind) continue;
            const double along = geometry::distance(whole.span.a, p.beacon.position());
            if (along <= whole.param_length + 1e-6 &&
                (whole.kind == MountSite::Kind::corner ||
                 geometry::distance_to_segment(p.beacon.position(), whole.span) < 1e-3)) {
              p.u = space.u_of(k, whole.kind == MountSite::Kind::corner ? 0.5 * whole.param_length : along);
              break;
            }
          }
          poses.push_back(std::move(p));
        }
      }
    }
  }
  // One pose of each kind: the same place, facing and arc.
  std::set<std::tuple<std::int64_t, std::int64_t, std::int64_t, std::int64_t>> seen;
  std::vector<Pose> unique;
  for (auto& p : poses) {
    const auto key = std::make_tuple(std::llround(p.beacon.x * 1e3), std::llround(p.beacon.y * 1e3),
                                     std::llround(p.beacon.yaw_deg * 10), std::llround(p.beacon.arc_deg * 10));
    if (seen.insert(key).second) unique.push_back(std::move(p));
  }
  std::vector<PoolBeacon> made(unique.size());
  parallel_for(unique.size(), options.threads, [&](std::size_t i) {
    made[i] = pool_beacon(scene, cells, setup.counted, unique[i].beacon, unique[i].room);
    made[i].space = unique[i].space;
    made[i].u = unique[i].u;
    made[i].v = unique[i].v;
  });
  for (auto& m : made) {
    if (!m.rooms.empty()) pool.add(std::move(m));
  }
}

}  // namespace sappo::planner::detail
