// The house planner's own state against the coverage engine: on the same grid, for the same
// beacons, every room's localizable cells are the engine's, cell for cell in count. The
// planner's claims rest on this; the engine is itself checked against the definition.
#include <gtest/gtest.h>

#include <random>

#include "house_state.hpp"
#include "house_pool.hpp"
#include "sappo/planner/planner.hpp"
#include "scene_generator.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using planner::detail::CandidatePool;
using planner::detail::HouseCells;
using planner::detail::HouseState;
using planner::detail::RoomGoal;

// Per room, the engine's localizable cells and the state's, after adding every beacon.
void expect_same_counts(const FloorPlan& plan, const std::vector<Beacon>& beacons, double cell_m,
                        const std::string& what) {
  const coverage::Scene scene(plan);
  const HouseCells cells(scene, cell_m);
  std::vector<std::uint8_t> counted(cells.size(), 0);
  std::vector<RoomGoal> goals(plan.rooms.size());
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    for (std::uint32_t c = cells.room_begin(r); c < cells.room_end(r); ++c) counted[c] = 1;
    goals[r].cells = cells.room_end(r) - cells.room_begin(r);
  }
  CandidatePool pool;
  pool.set_rooms(plan.rooms.size());
  for (const auto& b : beacons) {
    pool.add(planner::detail::pool_beacon(scene, cells, counted, b, static_cast<std::size_t>(plan.room_index(b.room))));
  }
  HouseState state(scene, cells, pool, counted, goals);
  for (std::uint32_t c = 0; c < pool.size(); ++c) state.add(c);
  const auto exact = coverage::exact_coverage(scene, beacons);
  const auto grid = coverage::coverage_grid(scene, beacons, exact.beacon_regions, cell_m);
  const auto report = coverage::summarize(scene, exact, grid, beacons);
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    EXPECT_EQ(goals[r].cells, report.rooms[r].cells) << what << " room " << plan.rooms[r].id;
    const auto engine = static_cast<std::uint32_t>(
        std::llround(report.rooms[r].localizable_fraction * static_cast<double>(report.rooms[r].cells)));
    EXPECT_EQ(state.localizable(r), engine) << what << " room " << plan.rooms[r].id;
  }
  // Taking the beacons out again in another order leaves nothing.
  for (auto c = static_cast<std::uint32_t>(pool.size()); c-- > 0;) state.remove(c);
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) EXPECT_EQ(state.localizable(r), 0u) << what;
}

TEST(HouseCells, TheExampleHouseCountsAsTheEngineDoes) {
  const FloorPlan house = example_house();
  expect_same_counts(house, example_beacons(house), 0.1, "search grid");
  expect_same_counts(house, example_beacons(house), 0.02, "final grid");
}

TEST(HouseCells, RandomHousesCountAsTheEngineDoes) {
  int houses = 0;
  for (std::uint64_t seed = 7100; seed < 7130; ++seed) {
    const auto scene = generate_scene(seed);
    expect_same_counts(scene.plan, scene.loaded_beacons, 0.05, "seed " + std::to_string(seed));
    ++houses;
  }
  EXPECT_EQ(houses, 30);
}

}  // namespace
}  // namespace sappo::test

namespace sappo::test {
namespace {

// Random houses (L-shaped rooms, doors open, closed and thick, furniture of every height): the
// whole-house plan never needs more beacons than room by room, and no room the per-room plan
// brings to the target falls short. Seeds no tuning has seen.
TEST(HouseVsRooms, RandomHousesNeverNeedMoreBeaconsThanRoomByRoom) {
  int houses = 0;
  for (std::uint64_t seed = 91000; seed < 91012; ++seed) {
    const auto scene = generate_scene(seed);
    planner::PlannerOptions rooms;
    rooms.threads = 2;
    planner::PlannerOptions house = rooms;
    house.house = true;
    const auto a = planner::plan_house(scene.plan, rooms);
    const auto b = planner::plan_house(scene.plan, house);
    EXPECT_LE(b.beacons.size(), a.beacons.size()) << "seed " << seed << " (" << scene.layout << ")";
    for (std::size_t r = 0; r < a.rooms.size(); ++r) {
      if (a.rooms[r].target_met && a.rooms[r].note.empty()) {
        EXPECT_TRUE(b.rooms[r].target_met) << "seed " << seed << " room " << a.rooms[r].id;
      }
    }
    ++houses;
  }
  EXPECT_EQ(houses, 12);
}

}  // namespace
}  // namespace sappo::test
