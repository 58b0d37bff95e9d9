// The planner: the fewest wall beacons per room that reach a coverage target (docs/spec.md §8).
//
// Per room, for k = 2, 3, … it maximises the room's localizable share over the poses of k
// beacons on the room's mountable walls with NLopt (a discrete seeding over corners and wall
// points, DIRECT-L over all k poses, then Sbplx polishing the best points), checks the best
// layouts on the fine grid, and stops at the first k that reaches the target. The best share
// found with one beacon fewer is kept as the evidence that k is minimal.
#pragma once

#include "sappo/geometry/result.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sappo/coverage/coverage.hpp"
#include "sappo/coverage/routes.hpp"
#include "sappo/planner/doorways.hpp"
#include "sappo/planner/evaluator.hpp"

namespace sappo::planner {

using geometry::FloorPlan;

struct PlannerOptions {
  double target = 0.95;  // share of each room's navigable area to make localizable
  int max_per_room = 8;
  std::uint64_t seed = 1;          // seeds the discrete sampling; runs are deterministic per seed
  int threads = 1;                 // rooms planned in parallel
  std::vector<double> arcs{90.0};  // arc variants a beacon may use
  // The seed's simplified mode: beacon and emitter at the same height, a robot of no size,
  // and two-beacon coverage (not localizability) as the criterion, to compare with its claims.
  bool simplified = false;
  // Rooms marked outdoor (terraces, balconies) get beacons only when asked: a terrace can take a
  // fifth of a house's beacons for a robot that never goes there.
  bool include_outdoor = false;
  double search_cell_m = 0.10;     // grid the optimiser scores on
  double final_cell_m = 0.02;      // grid the chosen layouts are checked and reported on
  int global_evals_per_dim = 250;  // DIRECT-L budget per optimisation variable
  int local_evals_per_dim = 80;    // Sbplx budget per variable and start
  int seed_combinations = 2500;    // discrete layouts tried before the continuous search
  int final_checks = 6;            // best search-grid layouts checked on the final grid
  // NLopt algorithms by name (nlopt::algorithm_from_string): chosen by measurement, see
  // bench/bench_planner.cpp; kept as options so the comparison can be rerun.
  std::string global_algorithm = "GN_DIRECT_L";
  std::string local_algorithm = "LN_SBPLX";

  // SPEC §18: the whole house at once (plan --house). A beacon serves every room it helps
  // localize; every planned room reaches the target counting every beacon of the house.
  bool house = false;
  int budget = 0;  // plan --budget N (implies house): at most N beacons, the most localizable m²; 0: none
  // Whose share the target applies to: each room's navigable floor, or its circulation
  // corridor (plan --cover routes).
  enum class Cover { area, routes } cover = Cover::area;
  // Beacons already on the wall (plan --keep, implies house): kept as they are, ids and all.
  std::vector<coverage::Beacon> keep;
  double house_spacing_m = 0.5;      // candidate poses along a wall, about this far apart
  double house_yaw_step_deg = 22.5;  // and turned this far apart (one receiver's share)
  int house_rounds_per_room = 60;    // destroy-and-repair rounds of the house search, per planned room
  // ... and at most this many in all: a large building's rounds each reach a few rooms of many,
  // and past some thousands they find little (the 200-room building: docs/spec.md §8b).
  int house_max_rounds = 3000;
  int house_refine_evals = 30;  // Sbplx evaluations refining each beacon's pose
  // --cover routes plans the whole house too: a corridor crosses rooms' doorways.
  bool whole_house() const { return house || budget > 0 || !keep.empty() || cover == Cover::routes; }

  bool IsValid(geometry::FieldError* error) const;
};

// What the optimiser found for one room.
struct RoomPlan {
  std::size_t room = 0;
  std::string id;
  std::vector<coverage::Beacon> beacons;  // ids assigned by plan_house
  bool target_met = false;
  double fraction = 0.0;  // on the final grid, this room's beacons alone
  double p95_hdop = 0.0;
  double best_with_one_fewer = 0.0;    // best share found with one beacon less
  std::vector<double> best_by_count;   // best share found with 1, 2, … beacons
  std::size_t evaluations = 0;         // objective evaluations on the search grid
  double seconds = 0.0;                // wall time (reported on stderr, never in files)
  std::string note;                    // why a room has no plan, if it has none
  std::vector<std::string> served_by;  // every beacon of the house that serves it (SPEC §18)
  // Per-room plans: the room's share with the other rooms' beacons alone, when it has beacons
  // of its own (the report names the rooms the neighbours already bring to the target).
  std::optional<double> neighbours_share;
};

// The best house share found with n beacons (SPEC §18's curve).
struct HouseCurvePoint {
  std::size_t beacons = 0;
  double localizable_fraction = 0.0;
  double localizable_m2 = 0.0;
};

// What a whole-house plan (plan --house, --budget, --keep) found beside its beacons.
struct HousePlan {
  bool enabled = false;
  int budget = 0;
  std::size_t kept = 0;
  std::size_t candidates = 0;   // wall poses the search chose from
  std::size_t rounds = 0;       // destroy-and-repair rounds run
  std::size_t evaluations = 0;  // gains, losses and refined poses scored on the search grid
  // With --cover routes: the corridors' area and localizable share over the rooms planned.
  double corridor_m2 = 0.0;
  double corridor_share = 0.0;
  // The evidence that the count is minimal: the best house share found with one beacon fewer,
  // on the final grid, and the rooms that set leaves short of the target.
  double best_with_one_fewer = 0.0;
  std::vector<std::string> one_fewer_short;
  // For n = 2 … the plan's count: the plan's own beacons added in the order that gains most.
  std::vector<HouseCurvePoint> curve;
};

struct PlanResult {
  FloorPlan floorplan;  // as planned (the simplified mode changes heights and radius)
  PlannerOptions options;
  std::vector<RoomPlan> rooms;
  std::vector<coverage::Beacon> beacons;  // every room's, ids B1, B2, … in room order
  coverage::ExactCoverage exact;          // of the whole house with every beacon
  coverage::CoverageGrid grid;            // on the final grid
  // Every beacon of the house at every point; its house share is over the rooms planned
  // (SPEC §18: an unplanned terrace would otherwise pull it down), house.left_out the others.
  coverage::CoverageReport house;
  std::vector<DoorwayCrossing> doorways;
  HousePlan house_plan;
  // With --cover routes: every room's circulation routes and corridor (SPEC §18).
  std::vector<coverage::RoomRoutes> routes;
};

// Called as rooms and beacon counts progress (from the planning threads, serialised).
using PlanProgress =
    std::function<void(std::size_t rooms_done, std::size_t rooms_total, const std::string& room, int beacons)>;

// Called once per room as it is finished, with how many are (from the planning threads,
// serialised): the CLI's progress lines when stderr is not a terminal.
using RoomDone = std::function<void(std::size_t rooms_done, std::size_t rooms_total, const RoomPlan& room)>;

// The floor plan the planner works on: unchanged, or in the seed's simplified mode.
FloorPlan planning_floorplan(const FloorPlan& plan, const PlannerOptions& options);

// Whether there is anything to plan, said before any planning (otherwise the first thing to
// notice would be the firmware, naming a plan.json never written): an error when every room is
// outdoor and not included, when a --cover routes station lies off the robot's floor, or when
// the robot's radius leaves it no floor in any room; a warning naming the rooms it leaves
// without floor. `source` names the floor plan in the messages.
geometry::Result<bool> check_plannable(const FloorPlan& plan, const PlannerOptions& options, const std::string& source);

// Plans room by room (SPEC §8), or the whole house at once when options.whole_house().
PlanResult plan_house(const FloorPlan& plan, const PlannerOptions& options, const PlanProgress& progress = {},
                      const RoomDone& room_done = {});

// The whole-house planner (SPEC §18): plan_house calls it for options.whole_house().
PlanResult plan_whole_house(const FloorPlan& plan, const PlannerOptions& options, const PlanProgress& progress = {});

// Every room of a prepared scene planned on its own (SPEC §8), rooms on `options.threads`
// threads; plan_house's per-room plan, and the whole-house planner's baseline.
std::vector<RoomPlan> plan_rooms(const coverage::Scene& scene, const PlannerOptions& options,
                                 const PlanProgress& progress = {}, const RoomDone& room_done = {});

// Plans one room of a prepared scene (plan_rooms does this for every room).
RoomPlan plan_room(const coverage::Scene& scene, std::size_t room, const PlannerOptions& options,
                   const PlanProgress& progress = {});

// The room's share and p95 HDOP on the final grid for a set of its beacons.
struct RoomCheck {
  double fraction = 0.0;
  double p95_hdop = 0.0;
};
RoomCheck check_room(const coverage::Scene& scene, std::size_t room, std::span<const coverage::Beacon> beacons,
                     const PlannerOptions& options);

}  // namespace sappo::planner
