// Loading: what the loaders fill in and normalise, as opposed to what they reject (test_cli).
#include <gtest/gtest.h>

#include <cmath>

#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/geometry/region.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using nlohmann::json;

json one_room(json polygon, json system = json::object()) {
  return {{"format", "sappo-floorplan"},
          {"version", 1},
          {"rooms", json::array({{{"id", "r"}, {"polygon", std::move(polygon)}}})},
          {"outlets", json::array({{0, 1}})},
          {"system", std::move(system)}};
}

TEST(Loading, ClockwiseRingsBecomeCounterClockwise) {
  const FloorPlan plan = plan_from_json(one_room({{0, 0}, {0, 4}, {5, 4}, {5, 0}}));
  EXPECT_GT(geometry::signed_area(plan.rooms[0].polygon), 0.0);
  EXPECT_DOUBLE_EQ(geometry::signed_area(plan.rooms[0].polygon), 20.0);
}

TEST(Loading, AClosingVertexIsTheSamePolygon) {
  const FloorPlan plan = plan_from_json(one_room({{0, 0}, {5, 0}, {5, 4}, {0, 4}, {0, 0}}));
  EXPECT_EQ(plan.rooms[0].polygon.size(), 4u);
}

TEST(Loading, BeaconsTakeTheirDefaultsFromTheSystemBlock) {
  const FloorPlan plan =
      plan_from_json(one_room({{0, 0}, {5, 0}, {5, 4}, {0, 4}}, {{"beacon_height_m", 1.8}, {"transducer", "srf02"}}));
  EXPECT_DOUBLE_EQ(plan.system.range_m, 12.0);  // follows the transducer
  const auto b = beacons_from_json(json::array({{{"id", "A"}, {"room", "r"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}},
                                                {{"id", "B"},
                                                 {"room", "r"},
                                                 {"x", 5},
                                                 {"y", 4},
                                                 {"yaw_deg", 225},
                                                 {"transducer", "long-range"},
                                                 {"z", 1.6},
                                                 {"arc_deg", 90}}}),
                                   plan);
  EXPECT_DOUBLE_EQ(b[0].z, 1.8);
  EXPECT_DOUBLE_EQ(b[0].range_m, 12.0);
  EXPECT_DOUBLE_EQ(b[0].arc_deg, 90.0);
  EXPECT_EQ(b[0].transducer_count(), 4);
  EXPECT_EQ(b[0].power, geometry::Power::mains);    // outlet at (0, 1), 1 m away
  EXPECT_EQ(b[1].power, geometry::Power::battery);  // 5.8 m from it
  EXPECT_DOUBLE_EQ(b[1].range_m, 14.0);
  EXPECT_DOUBLE_EQ(b[1].z, 1.6);
}

TEST(Loading, ARangeGivenExplicitlyWins) {
  const FloorPlan plan =
      plan_from_json(one_room({{0, 0}, {5, 0}, {5, 4}, {0, 4}}, {{"transducer", "srf02"}, {"range_m", 10.5}}));
  EXPECT_DOUBLE_EQ(plan.system.range_m, 10.5);
}

TEST(Loading, WrittenPlansReadBackTheSame) {
  const FloorPlan house = example_house();
  const FloorPlan again = plan_from_text(geometry::floorplan_to_json(house));
  ASSERT_EQ(again.rooms.size(), house.rooms.size());
  for (std::size_t r = 0; r < house.rooms.size(); ++r) {
    EXPECT_EQ(again.rooms[r].polygon, house.rooms[r].polygon);
    EXPECT_EQ(again.rooms[r].obstacles.size(), house.rooms[r].obstacles.size());
  }
  EXPECT_EQ(again.openings.size(), house.openings.size());
  EXPECT_EQ(geometry::floorplan_to_json(again), geometry::floorplan_to_json(house));
  const auto beacons = example_beacons(house);
  auto loaded = geometry::parse_beacons(geometry::beacons_to_json(beacons), "b.json", house);
  ASSERT_TRUE(loaded.ok());
  EXPECT_EQ(geometry::beacons_to_json(*loaded.value), geometry::beacons_to_json(beacons));
}

// SPEC §18's additions: stations, routes and the corridor's width in the floor plan, each
// beacon's served rooms and kept/new status, all read back as written.
TEST(Loading, StationsRoutesAndServedRoomsReadBackTheSame) {
  json doc = nlohmann::json::parse(geometry::floorplan_to_json(example_house()));
  doc["stations"] = json::array({{{"id", "dock"}, {"room", "living"}, {"point", {6.5, 4.5}}}});
  doc["routes"] = json::array({{{"id", "hall-walk"}, {"room", "hall"}, {"points", {{0.5, 5.75}, {11.0, 5.75}}}}});
  doc["system"]["route_half_width_m"] = 0.4;
  const FloorPlan house = plan_from_json(doc);
  ASSERT_EQ(house.stations.size(), 1u);
  EXPECT_EQ(house.stations[0].room, "living");
  EXPECT_EQ(house.stations[0].point, (geometry::Vec2{6.5, 4.5}));
  ASSERT_EQ(house.routes.size(), 1u);
  EXPECT_EQ(house.routes[0].points.size(), 2u);
  EXPECT_DOUBLE_EQ(house.system.route_half_width_m, 0.4);
  EXPECT_EQ(geometry::floorplan_to_json(plan_from_text(geometry::floorplan_to_json(house))),
            geometry::floorplan_to_json(house));

  auto beacons = example_beacons(house);
  beacons[0].serves = {beacons[0].room, "hall"};
  beacons[0].status = geometry::BeaconStatus::kept;
  beacons[1].status = geometry::BeaconStatus::added;
  const std::string text = geometry::beacons_to_json(beacons);
  EXPECT_NE(text.find("\"status\": \"new\""), std::string::npos);
  auto loaded = geometry::parse_beacons(text, "b.json", house);
  ASSERT_TRUE(loaded.ok()) << loaded.error->str();
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ((*loaded.value)[0].serves, beacons[0].serves);
  EXPECT_EQ((*loaded.value)[0].status, geometry::BeaconStatus::kept);
  EXPECT_EQ((*loaded.value)[1].status, geometry::BeaconStatus::added);
  EXPECT_EQ((*loaded.value)[2].status, geometry::BeaconStatus::none);
  EXPECT_EQ(geometry::beacons_to_json(*loaded.value), text);
}

}  // namespace
}  // namespace sappo::test

namespace sappo::test {
namespace {

TEST(PlanFile, RoundTripsAndValidatesWhatItEmbeds) {
  const FloorPlan house = example_house();
  geometry::PlanFile plan;
  plan.floorplan = house;
  plan.beacons = example_beacons(house);
  plan.floorplan_file = "examples/house.json";
  plan.tool_version = "test";
  plan.rooms_json = R"([{"id": "living", "beacons": 3}])";
  const std::string text = geometry::plan_to_json(plan);
  auto loaded = geometry::parse_plan(text, "plan.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error->str();
  EXPECT_EQ(loaded.value->beacons.size(), plan.beacons.size());
  EXPECT_EQ(loaded.value->floorplan.rooms.size(), house.rooms.size());
  EXPECT_EQ(nlohmann::json::parse(geometry::plan_to_json(*loaded.value)), nlohmann::json::parse(text));
  EXPECT_TRUE(loaded.warnings.empty());

  auto doc = nlohmann::json::parse(text);
  doc["floorplan"]["rooms"][1]["polygon"] = {{0, 0}, {1, 1}, {0, 1}, {1, 0}};
  auto bad = geometry::parse_plan(doc.dump(), "plan.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error->path, "floorplan.rooms[1].polygon");
  doc = nlohmann::json::parse(text);
  doc["beacons"][0]["x"] = 100;
  bad = geometry::parse_plan(doc.dump(), "plan.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error->path, "beacons[0]");
}

// The counts of limits.hpp, each refused with the limit and the count before the items are
// read (so fast: a room's polygon checks cost more than linear time in its vertices).
TEST(Limits, CountsPastTheirLimitsAreRefusedWithTheCountAndTheLimit) {
  using geometry::limits::kMaxRingVertices;
  auto refused = [](const json& doc) {
    const auto r = geometry::parse_floorplan(doc.dump(), "big.json");
    EXPECT_FALSE(r.ok());
    return r.error ? r.error->path + ": " + r.error->message : std::string();
  };
  // One polygon: a circle of kMaxRingVertices + 1 vertices (a valid polygon otherwise).
  json circle = json::array();
  for (std::size_t i = 0; i <= kMaxRingVertices; ++i) {
    const double a = 6.283185307179586 * static_cast<double>(i) / static_cast<double>(kMaxRingVertices + 1);
    circle.push_back({5.0 + 5.0 * std::cos(a), 5.0 + 5.0 * std::sin(a)});
  }
  auto round_room = [](const json& polygon) {
    return json{{"format", "sappo-floorplan"}, {"version", 1}, {"rooms", {{{"id", "r"}, {"polygon", polygon}}}}};
  };
  EXPECT_EQ(refused(round_room(circle)), "rooms[0].polygon: a polygon has 5001 vertices, more than the limit of 5000");
  // At the limit it is read.
  circle.erase(circle.end() - 1);
  const auto at_limit = geometry::parse_floorplan(round_room(circle).dump(), "big.json");
  EXPECT_TRUE(at_limit.ok()) << (at_limit.error ? at_limit.error->str() : "");
  // All polygons together: 41 rooms of 5000 vertices each, counted before any is checked.
  json rooms = json::array();
  for (int r = 0; r < 41; ++r) rooms.push_back({{"id", "r" + std::to_string(r)}, {"polygon", circle}});
  EXPECT_EQ(refused({{"format", "sappo-floorplan"}, {"version", 1}, {"rooms", rooms}}),
            "rooms: the rooms' and obstacles' polygons has 205000 vertices, more than the limit of 200000 in all");
  // Rooms: 5001 unit squares in a row.
  rooms = json::array();
  for (int r = 0; r <= 5000; ++r) {
    rooms.push_back({{"id", "r" + std::to_string(r)}, {"polygon", {{r, 0}, {r + 1, 0}, {r + 1, 1}, {r, 1}}}});
  }
  EXPECT_EQ(refused({{"format", "sappo-floorplan"}, {"version", 1}, {"rooms", rooms}}),
            "rooms: has 5001 rooms, more than the limit of 5000");
  // Beacons: 10001 in one room.
  const FloorPlan room = plan_from_json(one_room({{0, 0}, {5, 0}, {5, 4}, {0, 4}}));
  json beacons = json::array();
  for (int b = 0; b <= 10000; ++b) {
    beacons.push_back(
        {{"id", "B" + std::to_string(b)}, {"room", "r"}, {"x", 2}, {"y", 2}, {"yaw_deg", 0}, {"arc_deg", 360}});
  }
  const json doc = {{"format", "sappo-beacons"}, {"version", 1}, {"beacons", beacons}};
  const auto r = geometry::parse_beacons(doc.dump(), "b.json", room);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error->path + ": " + r.error->message, "beacons: has 10001 beacons, more than the limit of 10000");
}

}  // namespace
}  // namespace sappo::test
