// The planner judged by the definition and by symmetry (issue: numbers a user can bet beacons
// on): what it states for a room agrees with SPEC §3 evaluated point by point, also with tall
// furniture against the walls it mounts on; moving, turning or mirroring a house changes no
// beacon count and no share beyond the grids' own difference; furniture never adds coverage.
#include <gtest/gtest.h>

#include "differential.hpp"
#include "sappo/planner/planner.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using nlohmann::json;
using planner::PlannerOptions;

// A room's share is counted on 2 cm cells; a moved house lays the cells anew, and the search
// may settle on another layout of the same count: shares within this of each other.
constexpr double kShareTolerance = 0.02;

json room_json(const std::string& id, json polygon, json obstacles) {
  return {{"id", id}, {"polygon", std::move(polygon)}, {"obstacles", std::move(obstacles)}};
}
json floorplan(json rooms, json openings = json::array()) {
  return {{"format", "sappo-floorplan"},
          {"version", 1},
          {"name", "t"},
          {"rooms", std::move(rooms)},
          {"openings", std::move(openings)}};
}
json tall(const std::string& name, json polygon, double height) {
  return {{"name", name}, {"polygon", std::move(polygon)}, {"height_m", height}};
}

// Rooms with tall furniture against walls and in the beacons' blind zones' way.
std::vector<std::pair<std::string, json>> furnished_rooms() {
  return {
      {"bookcase_off_the_wall",  // the room: a 2.1 m bookcase 5 cm off the west wall
       floorplan({room_json("r", {{0, 0}, {7, 0}, {7, 5.5}, {0, 5.5}},
                            {tall("bookcase", {{0.05, 3.5}, {0.4, 3.5}, {0.4, 5.0}, {0.05, 5.0}}, 2.1)})})},
      {"wardrobe_and_bookcase",
       floorplan({room_json("r", {{0, 0}, {6, 0}, {6, 4.5}, {0, 4.5}},
                            {tall("bookcase", {{1.0, 4.1}, {3.2, 4.1}, {3.2, 4.5}, {1.0, 4.5}}, 2.1),
                             tall("wardrobe", {{0, 0.3}, {0.6, 0.3}, {0.6, 1.5}, {0, 1.5}}, 1.8)})})},
      {"l_room_with_shelves",
       floorplan({room_json("r", {{0, 0}, {8, 0}, {8, 3}, {3.5, 3}, {3.5, 6}, {0, 6}},
                            {tall("shelf", {{3.1, 3.4}, {3.5, 3.4}, {3.5, 5.0}, {3.1, 5.0}}, 2.2),
                             tall("cabinet", {{6.0, 0}, {7.5, 0}, {7.5, 0.5}, {6.0, 0.5}}, 1.9)})})},
  };
}

void expect_stated_matches_definition(const std::string& name, const FloorPlan& plan,
                                      const planner::PlanResult& result) {
  GeneratedScene scene;
  scene.seed = std::hash<std::string>{}(name);
  scene.plan = result.floorplan;
  scene.loaded_beacons = result.beacons;
  const DifferentialResult r = compare_with_definition(scene);
  for (const auto& p : r.problems) ADD_FAILURE() << name << ": " << p;
  ASSERT_EQ(r.rooms.size(), result.rooms.size());
  for (std::size_t i = 0; i < r.rooms.size(); ++i) {
    // The share the planner states for the room (its beacons, the final grid) against the
    // point-by-point share with every beacon of the house: one room here, so the same beacons.
    if (plan.rooms.size() == 1) {
      EXPECT_NEAR(result.rooms[i].fraction, r.rooms[i].share_reference, kShareTolerance) << name;
    }
    EXPECT_NEAR(result.house.rooms[i].localizable_fraction, r.rooms[i].share_reference, kShareTolerance) << name;
  }
}

TEST(PlannerTruth, WithTallFurnitureAgainstTheWallsWhatItStatesIsWhatTheDefinitionGives) {
  for (const auto& [name, doc] : furnished_rooms()) {
    const FloorPlan plan = plan_from_json(doc, name + ".json");
    PlannerOptions options;
    options.threads = 2;
    const auto result = planner::plan_house(plan, options);
    ASSERT_FALSE(result.beacons.empty()) << name;
    expect_stated_matches_definition(name, plan, result);
  }
}

TEST(PlannerTruth, TheExampleHousesPlanIsWhatTheDefinitionGives) {
  // Its living room has the bookcase against the west wall: the planner once mounted a
  // beacon 25 cm from it and stated 96.7 % where the definition gives 94.7 %.
  const FloorPlan house = example_house();
  PlannerOptions options;
  options.threads = 2;
  expect_stated_matches_definition("example house", house, planner::plan_house(house, options));
}

TEST(PlannerTruth, OnRandomFurnishedRoomsWhatItStatesIsWhatTheDefinitionGives) {
  // Single rooms of the differential generator, its beacons dropped: the planner's own.
  int planned = 0;
  for (std::uint64_t seed = 1; planned < 4 && seed < 100; ++seed) {
    const GeneratedScene s = generate_scene(seed);
    if (s.plan.rooms.size() != 1 || s.plan.rooms[0].obstacles.size() < 2) continue;
    PlannerOptions options;
    options.threads = 2;
    const auto result = planner::plan_house(s.plan, options);
    if (result.beacons.empty()) continue;
    expect_stated_matches_definition("scene " + std::to_string(seed), s.plan, result);
    ++planned;
  }
  EXPECT_EQ(planned, 4);
}

class HouseMotions : public ::testing::TestWithParam<Motion> {};

TEST_P(HouseMotions, KeepEveryRoomsBeaconCountAndShare) {
  for (const auto& [name, doc] : furnished_rooms()) {
    const FloorPlan plan = plan_from_json(doc, name + ".json");
    PlannerOptions options;
    options.threads = 2;
    const auto before = planner::plan_house(plan, options);
    const auto after = planner::plan_house(moved(plan, GetParam()), options);
    ASSERT_EQ(before.rooms.size(), after.rooms.size());
    for (std::size_t r = 0; r < before.rooms.size(); ++r) {
      EXPECT_EQ(before.rooms[r].beacons.size(), after.rooms[r].beacons.size()) << name << " " << before.rooms[r].id;
      EXPECT_NEAR(before.rooms[r].fraction, after.rooms[r].fraction, kShareTolerance) << name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Planner, HouseMotions,
                         ::testing::Values(Motion{0.0, false, {13.0, -7.0}}, Motion{90.0, false, {0.0, 0.0}},
                                           Motion{180.0, false, {2.0, 3.0}}, Motion{37.0, false, {-4.0, 6.0}},
                                           Motion{90.0, true, {1.0, 1.0}}));

TEST(PlannerTruth, AWallHuggingPillarNeverAddsCoverage) {
  // With the beacons kept, a 3 m obstacle against a wall can only take hearing away (and
  // navigable floor): every covered-k area shrinks or stays. The localizable area may grow
  // only where a mirror image it made unnavigable was all that made a point ambiguous.
  for (const auto& [name, doc] : furnished_rooms()) {
    const FloorPlan plan = plan_from_json(doc, name + ".json");
    const auto result = planner::plan_house(plan, PlannerOptions{});
    for (double along : {0.3, 1.7, 3.1}) {
      json more = doc;
      auto& obstacles = more["rooms"][0]["obstacles"];
      obstacles.push_back(tall("pillar", {{along, 0}, {along + 0.4, 0}, {along + 0.4, 0.4}, {along, 0.4}}, 3.0));
      FloorPlan added;
      try {
        added = plan_from_json(more, name + "+pillar.json");
      } catch (const std::exception&) {
        continue;  // the pillar would stand on a beacon or outside the room
      }
      std::vector<Beacon> kept;
      for (const auto& b : result.beacons) {
        if (!geometry::check_beacon_placement(added, b)) kept.push_back(b);
      }
      if (kept.size() != result.beacons.size()) continue;
      const coverage::Scene s0(plan), s1(added);
      const auto r0 = coverage::evaluate(s0, kept), r1 = coverage::evaluate(s1, kept);
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_LE(r1.rooms[0].covered_m2[k], r0.rooms[0].covered_m2[k] + 1e-6) << name << " at " << along;
      }
      EXPECT_LE(r1.rooms[0].localizable_m2, r0.rooms[0].localizable_m2 + r0.rooms[0].ambiguous_m2 + 0.02)
          << name << " at " << along;
    }
  }
}

}  // namespace
}  // namespace sappo::test
