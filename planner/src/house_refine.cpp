// The house planner's last step on the search grid: NLopt moves each chosen beacon along its
// walls and turns it, off the pool's discrete poses, while the others stay where they are. The
// pose kept is the one that still meets every room's need and makes the most floor localizable
// (in budget mode: the most floor). NLopt stays in this file.
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "house_pool.hpp"
#include "house_search.hpp"
#include "room_search.hpp"

namespace sappo::planner::detail {
namespace {

constexpr double kInfeasible = -1e12;

struct Refinement {
  const coverage::Scene& scene;
  const HouseCells& cells;
  const HouseSetup& setup;
  HouseState& state;
  CandidatePool& pool;
  const CandidateSpace& space;
  std::uint32_t candidate;
  bool budget_mode;
  double min_separation_m;
  std::uint32_t deficit = 0;
  std::size_t evaluations = 0;
  double best = kInfeasible;
  std::optional<PoolBeacon> best_pose;
  std::map<std::tuple<std::int64_t, std::int64_t, std::int64_t>, double> seen;

  // What a pose is worth with the other beacons in place: the floor it adds, if the rooms'
  // needs are all met with it; otherwise how far they fall short, below any feasible pose.
  double value_of(std::uint32_t id) const {
    std::uint32_t restored = 0;
    double m2 = 0.0;
    for (const RoomDelta& d : state.gain(id, false)) {
      restored += std::min(d.localizable, state.deficit(d.room));
      m2 += d.localizable * state.goal(d.room).weight_m2;
    }
    if (budget_mode || restored == deficit) return m2;
    return kInfeasible + static_cast<double>(restored);
  }

  double operator()(const double* x) {
    ++evaluations;
    Beacon b = rounded(scene.plan(), space.beacon_at(x[0], x[1], scene.plan()));
    const auto key = std::make_tuple(std::llround(b.x * 1e3), std::llround(b.y * 1e3), std::llround(b.yaw_deg * 10));
    if (const auto it = seen.find(key); it != seen.end()) return it->second;
    for (const std::uint32_t other : state.chosen()) {
      const PoolBeacon& o = pool[other];
      if (o.room == space.room && geometry::distance(o.beacon.position(), b.position()) < min_separation_m) {
        return seen[key] = 2 * kInfeasible;
      }
    }
    PoolBeacon pose = pool_beacon(scene, cells, setup.counted, std::move(b), space.room);
    pose.space = pool[candidate].space;
    pose.u = x[0];
    pose.v = x[1];
    pool.set_scratch(pose);
    const double value = value_of(pool.scratch());
    if (value > best) {
      best = value;
      best_pose = std::move(pose);
    }
    return seen[key] = value;
  }
};

}  // namespace

std::size_t refine_poses(HouseSearch& search, HouseState& state, CandidatePool& pool, const HouseSetup& setup,
                         const coverage::Scene& scene, const HouseCells& cells, const PlannerOptions& options,
                         bool budget_mode, const std::vector<std::uint8_t>* rooms) {
  std::size_t evaluations = 0;
  if (options.house_refine_evals <= 0) return 0;
  const std::vector<std::uint32_t> chosen = state.chosen();
  for (const std::uint32_t c : chosen) {
    const PoolBeacon& here = pool[c];
    if (here.kept || setup.spaces[here.room].empty()) continue;
    if (rooms && std::none_of(here.rooms.begin(), here.rooms.end(), [&](std::uint32_t r) { return (*rooms)[r] != 0; }))
      continue;
    const CandidateSpace& space = setup.spaces[here.room][here.space];
    search.remove(c);
    Refinement job{scene, cells, setup, state, pool, space, c, budget_mode, 0.25, 0, 0, kInfeasible, std::nullopt, {}};
    for (std::size_t r = 0; r < state.room_count(); ++r) job.deficit += state.deficit(r);
    const double now = job.value_of(c);
    try {
      nlopt::opt local(options.local_algorithm.c_str(), 2);
      local.set_lower_bounds({0.0, 0.0});
      local.set_upper_bounds({1.0, 1.0});
      local.set_max_objective(
          [](unsigned, const double* x, double*, void* data) { return (*static_cast<Refinement*>(data))(x); }, &job);
      local.set_maxeval(options.house_refine_evals);
      local.set_initial_step({std::min(0.25, 0.5 / std::max(space.total_length, 1e-9)), 0.15});
      local.set_xtol_abs(1e-5);
      std::vector<double> x{here.u, here.v};
      double fx = 0.0;
      local.optimize(x, fx);
    } catch (const std::runtime_error&) {
      // NLopt stops this way too (roundoff_limited); the best pose seen is kept either way.
    }
    evaluations += job.evaluations;
    if (job.best_pose && job.best > now + 1e-9) {
      const std::uint32_t id = pool.add(std::move(*job.best_pose));
      search.adopt_new_candidates();
      search.add(id);
    } else {
      search.add(c);
    }
  }
  return evaluations;
}

}  // namespace sappo::planner::detail
