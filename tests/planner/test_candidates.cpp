// Where the planner may put beacons.
#include <gtest/gtest.h>

#include "sappo/planner/candidates.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using nlohmann::json;
using planner::MountSite;

json room_doc(json extra_room = json::object(), json openings = json::array(), json outlets = json::array()) {
  json room = {{"id", "r"}, {"polygon", {{0, 0}, {6, 0}, {6, 4}, {0, 4}}}};
  room.update(extra_room);
  json other = {{"id", "next"}, {"polygon", {{6, 0}, {9, 0}, {9, 4}, {6, 4}}}};
  return {{"format", "sappo-floorplan"},
          {"version", 1},
          {"rooms", {room, other}},
          {"openings", openings},
          {"outlets", outlets}};
}

double stretch_length(const planner::CandidateSpace& s) {
  double len = 0;
  for (const auto& site : s.sites) {
    if (site.kind == MountSite::Kind::stretch) len += site.span.length();
  }
  return len;
}

TEST(Candidates, RectangleHasFourCornersAndFourWalls) {
  const FloorPlan plan = plan_from_json(room_doc());
  const auto space = planner::candidate_space(plan, 0, 90.0);
  int corners = 0;
  for (const auto& s : space.sites) corners += s.kind == MountSite::Kind::corner;
  EXPECT_EQ(corners, 4);
  EXPECT_NEAR(stretch_length(space), 20.0 - 8 * 0.02, 1e-9);  // trimmed 2 cm at each corner
  // A 90° corner leaves a 90° arc exactly one yaw: the diagonal.
  for (const auto& s : space.sites) {
    if (s.kind == MountSite::Kind::corner) {
      EXPECT_NEAR(s.yaw_hi_deg, s.yaw_lo_deg, 1e-9);
    }
  }
}

TEST(Candidates, DoorsNoMountAndTallFurnitureAreNotMountable) {
  const FloorPlan plan = plan_from_json(
      room_doc({{"no_mount", {{{1, 0}, {2, 0}}}},
                {"obstacles",
                 {{{"name", "wardrobe"}, {"polygon", {{3, 3.4}, {4, 3.4}, {4, 4}, {3, 4}}}, {"height_m", 2.0}},
                  {{"name", "sideboard"}, {"polygon", {{3, 0}, {4, 0}, {4, 0.5}, {3, 0.5}}}, {"height_m", 0.9}}}}},
               {{{"id", "d"}, {"rooms", {"r", "next"}}, {"segment", {{6, 1}, {6, 2}}}}}));
  const auto space = planner::candidate_space(plan, 0, 90.0);
  const double clearance = 2 * planner::kMountClearance_m;
  // Lost: the no-mount stretch, the door, the wardrobe's metre of wall, each with clearance.
  // The low sideboard does not block the wall above it.
  EXPECT_NEAR(stretch_length(space), 20.0 - 8 * 0.02 - 3 * (1.0 + clearance), 1e-6);
  for (double u = 0.0; u <= 1.0; u += 0.001) {
    const auto b = space.beacon_at(u, 0.5, plan);
    EXPECT_FALSE(b.x > 1 - 0.04 && b.x < 2 + 0.04 && b.y == 0) << b.x;
    EXPECT_FALSE(b.x == 6 && b.y > 1 - 0.04 && b.y < 2 + 0.04) << b.y;
    EXPECT_FALSE(b.y == 4 && b.x > 3 - 0.04 && b.x < 4 + 0.04) << b.x;
    EXPECT_FALSE(geometry::check_beacon_placement(plan, b).has_value()) << b.x << ", " << b.y;
  }
}

TEST(Candidates, ReflexCornersTakeWideArcs) {
  const FloorPlan plan =
      plan_from_json({{"format", "sappo-floorplan"},
                      {"version", 1},
                      {"rooms", {{{"id", "l"}, {"polygon", {{0, 0}, {6, 0}, {6, 3}, {3, 3}, {3, 6}, {0, 6}}}}}}});
  const auto space = planner::candidate_space(plan, 0, 90.0);
  bool reflex = false;
  for (const auto& s : space.sites) {
    if (s.kind == MountSite::Kind::corner && s.span.a == Vec2{3, 3}) {
      reflex = true;
      EXPECT_NEAR(s.yaw_hi_deg - s.yaw_lo_deg, 270.0 - 90.0, 1e-9);
    }
  }
  EXPECT_TRUE(reflex);
  // A 180° arc fits a straight wall but no convex corner.
  const auto wide = planner::candidate_space(plan, 0, 180.0);
  for (const auto& s : wide.sites) {
    if (s.kind == MountSite::Kind::corner) {
      EXPECT_EQ(s.span.a, (Vec2{3, 3}));
    }
  }
}

TEST(Candidates, MainsReachCutsTheWalls) {
  const FloorPlan plan = plan_from_json(room_doc(json::object(), json::array(), {{0, 2}}));
  const auto space = planner::candidate_space(plan, 0, 90.0);
  const auto mains = planner::within_cable_reach(space, plan);
  ASSERT_FALSE(mains.empty());
  for (double u = 0.0; u <= 1.0; u += 0.002) {
    const auto b = mains.beacon_at(u, 0.5, plan);
    EXPECT_EQ(b.power, geometry::Power::mains) << b.x << ", " << b.y;
  }
  // The west wall is all within 2 m of (0, 2), 1.5 m reach: y in [0.5, 3.5], 3 m of it.
  EXPECT_GT(stretch_length(mains), 2.9);
}

TEST(Candidates, WallPositionsInWords) {
  const FloorPlan plan = plan_from_json(room_doc());
  EXPECT_EQ(planner::describe_wall_position(plan, 0, {2.35, 4}), "north wall, 2.35 m from the west corner");
  EXPECT_EQ(planner::describe_wall_position(plan, 0, {6, 1}), "east wall, 1.00 m from the south corner");
  EXPECT_EQ(planner::describe_wall_position(plan, 0, {0, 4}), "north-west corner");
  EXPECT_EQ(planner::compass_point(200.0), "WSW");
  EXPECT_EQ(planner::compass_point(90.0), "N");
  EXPECT_EQ(planner::compass_point(0.0), "E");
}

TEST(Candidates, WallPositionsFollowTheCompassWhenThePlanSaysWhereNorthIs) {
  // North along the plan's +x axis: the plan's "east" wall (x = 6) is the real north wall, and
  // its stretch is measured from its real west end, the plan's top (y = 4).
  FloorPlan plan = plan_from_json(room_doc());
  plan.north_deg = 0.0;
  EXPECT_EQ(planner::describe_wall_position(plan, 0, {6, 1}), "north wall, 3.00 m from the west corner");
  EXPECT_EQ(planner::describe_wall_position(plan, 0, {2.35, 4}), "west wall, 2.35 m from the south corner");
  EXPECT_EQ(planner::describe_wall_position(plan, 0, {6, 4}), "north-west corner");
  EXPECT_EQ(planner::compass_point(0.0, 0.0), "N");
  EXPECT_EQ(planner::compass_point(90.0, 0.0), "W");
  EXPECT_EQ(planner::compass_point(200.0, 20.0), "S");
}

}  // namespace
}  // namespace sappo::test
