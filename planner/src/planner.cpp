// The whole house: every room planned on a pool of threads, then ids, the house's coverage
// with every beacon and the doorway crossings.
#include "sappo/planner/planner.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "beacon_ids.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"
#include "room_search.hpp"
#include "sappo/coverage/routes.hpp"
#include "sappo/planner/doorways.hpp"

namespace sappo::planner {

using geometry::Region;

bool PlannerOptions::IsValid(geometry::FieldError* error) const {
  auto fail = [&](const std::string& field, const std::string& rule) {
    if (error) *error = {field, rule};
    return false;
  };
  if (!(target > 0.0 && target <= 1.0)) return fail("target", "must be in (0, 1], got " + geometry::general(target));
  // One beacon never localizes (a fix needs two ranges, §8): 1 would plan no room at all.
  if (max_per_room < 2 || max_per_room > 32) {
    return fail("max_per_room", "must be in 2..32 (a fix needs two beacons: with " + std::to_string(max_per_room) +
                                    " no room could get any), got " + std::to_string(max_per_room));
  }
  if (threads < 1 || threads > 256) return fail("threads", "must be in 1..256, got " + std::to_string(threads));
  if (arcs.empty()) return fail("arcs", "at least one arc");
  for (double a : arcs) {
    if (!(a > 0.0 && a <= 180.0) || std::fmod(a, 22.5) != 0.0) {
      return fail("arcs", "a wall beacon's arc is a multiple of 22.5 up to 180, got " + std::to_string(a));
    }
  }
  if (!(search_cell_m >= 0.02 && search_cell_m <= 0.5))
    return fail("search_cell_m", "must be in [0.02, 0.5] m, got " + geometry::general(search_cell_m));
  if (!(final_cell_m >= 0.005 && final_cell_m <= 0.2))
    return fail("final_cell_m", "must be in [0.005, 0.2] m, got " + geometry::general(final_cell_m));
  if (!detail::known_algorithm(global_algorithm) || !detail::known_algorithm(local_algorithm)) {
    return fail("algorithms", "unknown NLopt algorithm name");
  }
  if (final_checks < 1) return fail("final_checks", "at least 1");
  if (global_evals_per_dim < 10 || local_evals_per_dim < 0 || seed_combinations < 0) {
    return fail("evaluation budgets", "global ≥ 10, local and seed ≥ 0");
  }
  if (budget != 0 && (budget < 2 || budget > static_cast<int>(geometry::limits::kMaxBeacons))) {
    return fail("budget", "must be in 2.." + std::to_string(geometry::limits::kMaxBeacons) +
                              " (a fix needs two beacons), got " + std::to_string(budget));
  }
  if (budget != 0 && static_cast<std::size_t>(budget) < keep.size()) {
    return fail("budget", std::to_string(budget) + " is fewer than the " + std::to_string(keep.size()) +
                              " beacons kept: the budget counts them too");
  }
  if (!(house_spacing_m >= 0.05 && house_spacing_m <= 5.0)) {
    return fail("house_spacing_m", "must be in [0.05, 5] m, got " + geometry::general(house_spacing_m));
  }
  if (!(house_yaw_step_deg >= 1.0 && house_yaw_step_deg <= 90.0)) {
    return fail("house_yaw_step_deg", "must be in [1, 90]°, got " + geometry::general(house_yaw_step_deg));
  }
  if (house_rounds_per_room < 0 || house_rounds_per_room > 10000) {
    return fail("house_rounds_per_room", "must be in 0..10000, got " + std::to_string(house_rounds_per_room));
  }
  if (house_max_rounds < 0 || house_max_rounds > 10000000) {
    return fail("house_max_rounds", "must be in 0..10000000, got " + std::to_string(house_max_rounds));
  }
  if (house_refine_evals < 0 || house_refine_evals > 10000) {
    return fail("house_refine_evals", "must be in 0..10000, got " + std::to_string(house_refine_evals));
  }
  return true;
}

FloorPlan planning_floorplan(const FloorPlan& plan, const PlannerOptions& options) {
  FloorPlan fp = plan;
  if (options.simplified) {
    fp.system.emitter_height_m = fp.system.beacon_height_m;
    fp.system.robot_radius_m = 0.0;
  }
  return fp;
}

std::vector<RoomPlan> plan_rooms(const coverage::Scene& scene, const PlannerOptions& options,
                                 const PlanProgress& progress, const RoomDone& room_done) {
  const std::size_t rooms = scene.room_count();
  std::vector<RoomPlan> out(rooms);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex report_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    try {
      for (std::size_t r = next++; r < rooms; r = next++) {
        auto room_progress = [&](std::size_t, std::size_t, const std::string& room, int k) {
          std::lock_guard<std::mutex> lock(report_mutex);
          if (progress) progress(done.load(), rooms, room, k);
        };
        out[r] = plan_room(scene, r, options, room_progress);
        ++done;
        std::lock_guard<std::mutex> lock(report_mutex);
        if (progress) progress(done.load(), rooms, out[r].id, static_cast<int>(out[r].beacons.size()));
        if (room_done) room_done(done.load(), rooms, out[r]);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(report_mutex);
      if (!failure) failure = std::current_exception();
      next = rooms;
    }
  };
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(rooms)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return out;
}

geometry::Result<bool> check_plannable(const FloorPlan& floorplan, const PlannerOptions& options,
                                       const std::string& source) {
  using Checked = geometry::Result<bool>;
  const FloorPlan planned = planning_floorplan(floorplan, options);
  std::vector<std::size_t> rooms;
  for (std::size_t r = 0; r < planned.rooms.size(); ++r) {
    if (!planned.rooms[r].outdoor || options.include_outdoor) rooms.push_back(r);
  }
  if (rooms.empty()) {
    return Checked::failure(
        {source, "every room is marked outdoor and --include-outdoor is not given", "no room to plan"});
  }
  const coverage::Scene scene(planned);
  // --cover routes: a station off the robot's floor is the floor plan's error, said now.
  if (options.cover == PlannerOptions::Cover::routes) {
    const auto routes = coverage::circulation_routes(scene);
    if (!routes.ok()) {
      geometry::Diagnostic d = *routes.error;
      d.file = source;
      return Checked::failure(d);
    }
  }
  std::string without_floor;
  std::size_t empty = 0;
  for (const std::size_t r : rooms) {
    if (scene.navigable(r).area() > 0.0) continue;
    ++empty;
    without_floor += (without_floor.empty() ? "" : ", ") + geometry::printable(planned.rooms[r].id);
  }
  const std::string radius = "system.robot_radius_m " + geometry::general(planned.system.robot_radius_m) + " m";
  if (empty == rooms.size()) {
    return Checked::failure({source, radius + " leaves no floor the robot can reach in any room", "no room to plan"});
  }
  Checked out = Checked::success(true);
  if (empty > 0)
    out.warnings.push_back(
        {source, radius + " leaves no floor the robot can reach in " + without_floor, "no beacons there"});
  return out;
}

PlanResult plan_house(const FloorPlan& input, const PlannerOptions& options, const PlanProgress& progress,
                      const RoomDone& room_done) {
  if (options.whole_house()) return plan_whole_house(input, options, progress);
  PlanResult result;
  result.floorplan = planning_floorplan(input, options);
  result.options = options;
  const coverage::Scene scene(result.floorplan);
  result.rooms = plan_rooms(scene, options, progress, room_done);

  result.beacons = detail::assign_beacon_ids(result.rooms);
  // The whole house with every beacon: sound through open doors helps the neighbours.
  result.exact = coverage::exact_coverage(scene, result.beacons);
  result.grid = coverage::coverage_grid(scene, result.beacons, result.exact.beacon_regions, options.final_cell_m);
  result.house = coverage::summarize(scene, result.exact, result.grid, result.beacons, options.include_outdoor);
  const auto serves = coverage::served_rooms(scene, result.exact, result.grid);
  for (std::size_t b = 0; b < result.beacons.size(); ++b) result.beacons[b].serves = serves[b];
  for (auto& rp : result.rooms) {
    for (const auto& b : result.beacons) {
      if (std::find(b.serves.begin(), b.serves.end(), rp.id) != b.serves.end()) rp.served_by.push_back(b.id);
    }
  }

  // Which rooms the neighbours' beacons alone bring to the target: only a room that reaches it
  // with every beacon can (a beacon more never loses a cell).
  for (auto& rp : result.rooms) {
    if (rp.beacons.empty() || result.house.rooms[rp.room].localizable_fraction < options.target) continue;
    std::vector<coverage::Beacon> others;
    std::vector<Region> regions;
    for (std::size_t b = 0; b < result.beacons.size(); ++b) {
      if (result.beacons[b].room == rp.id) continue;
      others.push_back(result.beacons[b]);
      regions.push_back(result.exact.beacon_regions[b]);
    }
    const auto grid = coverage::coverage_grid(scene, others, regions, options.final_cell_m, rp.room);
    rp.neighbours_share = detail::localizable_share(grid.rooms[rp.room]);
  }
  result.doorways = doorway_crossings(result.floorplan, result.grid);
  return result;
}

}  // namespace sappo::planner
