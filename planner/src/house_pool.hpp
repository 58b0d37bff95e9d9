// What the house planner chooses from (internal header): the rooms' goals on the search grid
// and the pool of wall poses, each with the cells it hears.
#pragma once

#include <vector>

#include "house_state.hpp"
#include "sappo/planner/candidates.hpp"
#include "sappo/planner/planner.hpp"

namespace sappo::planner::detail {

struct HouseSetup {
  std::vector<std::uint8_t> planned;                // per room: it has a target
  std::vector<std::vector<CandidateSpace>> spaces;  // per room, one per arc; empty when unplanned
  std::vector<std::uint8_t> counted;                // per cell: it counts towards its room's share
  std::vector<RoomGoal> goals;                      // per room
};

// Goals per room: every navigable cell of a planned room counts, or those of its corridor
// (`corridors`, one region per room, for --cover routes); the need is the target's share of
// them, rounded up.
HouseSetup house_setup(const coverage::Scene& scene, const HouseCells& cells, const PlannerOptions& options,
                       const std::vector<geometry::Region>* corridors);

// A beacon and the cells it hears.
PoolBeacon pool_beacon(const coverage::Scene& scene, const HouseCells& cells, const std::vector<std::uint8_t>& counted,
                       Beacon beacon, std::size_t room);

// Every candidate pose of the planned rooms' walls: corners, points along each mountable stretch
// about house_spacing_m apart, each turned through its allowed yaws house_yaw_step_deg apart
// and towards each open opening of the room (a beacon that looks into the next room), rounded
// as an installer measures. Poses that hear no counted cell are left out. Deterministic.
void fill_pool(CandidatePool& pool, const coverage::Scene& scene, const HouseCells& cells, const HouseSetup& setup,
               const PlannerOptions& options);

class HouseSearch;

// NLopt's refinement of every chosen beacon but the kept ones, one at a time (house_refine.cpp),
// or of those reaching the rooms flagged in `rooms`; returns the evaluations it made.
std::size_t refine_poses(HouseSearch& search, HouseState& state, CandidatePool& pool, const HouseSetup& setup,
                         const coverage::Scene& scene, const HouseCells& cells, const PlannerOptions& options,
                         bool budget_mode, const std::vector<std::uint8_t>* rooms = nullptr);

}  // namespace sappo::planner::detail
