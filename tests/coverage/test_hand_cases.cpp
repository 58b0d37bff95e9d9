// Hand-checked coverage cases: each expected value is worked out on paper in the comment.
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace sappo::test {
namespace {

using coverage::Scene;
using nlohmann::json;

constexpr double kPi = geometry::kPi;

// The seed's simplification (Δh = 0, no robot radius) keeps the paper geometry planar.
json simplified() { return {{"emitter_height_m", 1.70}, {"robot_radius_m", 0.0}}; }

json plan_doc(json rooms, json openings = json::array(), json system = simplified()) {
  return {{"format", "sappo-floorplan"},
          {"version", 1},
          {"rooms", std::move(rooms)},
          {"openings", std::move(openings)},
          {"system", std::move(system)}};
}

const coverage::RoomCoverage& room(const coverage::CoverageReport& r, const std::string& id) {
  for (const auto& room : r.rooms) {
    if (room.id == id) return room;
  }
  throw std::runtime_error("no room " + id);
}

TEST(HandCases, ReflexCornerOfAnLShapedRoomHidesATriangle) {
  // L: the 6 × 3 bottom arm plus the 3 × 3 upper-left arm (27 m²). A beacon in the bottom-right
  // corner facing 135° sees all of it (farthest point (0, 6) is 8.49 m away) except the part
  // of the upper arm behind the reflex corner (3, 3): the triangle (3,3)-(3,6)-(0,6), 4.5 m².
  const FloorPlan plan = plan_from_json(
      plan_doc(json::array({{{"id", "l"}, {"polygon", {{0, 0}, {6, 0}, {6, 3}, {3, 3}, {3, 6}, {0, 6}}}}})));
  const auto beacons =
      beacons_from_json(json::array({{{"id", "B"}, {"room", "l"}, {"x", 6}, {"y", 0}, {"yaw_deg", 135}}}), plan);
  const Scene scene(plan);
  const auto report = coverage::evaluate(scene, beacons);
  EXPECT_NEAR(room(report, "l").covered_m2[0], 22.5, 22.5 * 1e-4);
  EXPECT_FALSE(scene.hears(beacons[0], {2.5, 5.5}));  // behind the corner
  EXPECT_TRUE(scene.hears(beacons[0], {0.5, 3.5}));   // upper arm, in sight
}

TEST(HandCases, PillarCastsAFullShadow) {
  // Beacon at (0, 0) facing 45°, pillar (4,4)-(5,5) to the ceiling. The pillar hides the wedge
  // between the rays through (5, 4) and (4, 5) beyond its back edges: the wedge's sector of
  // radius 9 minus the quadrilateral (0,0),(5,4),(5,5),(4,5) of area 5. Covered-1 is the
  // quarter disc minus that shadow and minus the pillar itself (not navigable).
  const FloorPlan plan = plan_from_json(plan_doc(json::array(
      {{{"id", "r"},
        {"polygon", {{0, 0}, {10, 0}, {10, 10}, {0, 10}}},
        {"obstacles", json::array({{{"name", "pillar"}, {"polygon", {{4, 4}, {5, 4}, {5, 5}, {4, 5}}}}})}}})));
  const auto beacons =
      beacons_from_json(json::array({{{"id", "B"}, {"room", "r"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}}}), plan);
  const Scene scene(plan);
  const double wedge = std::atan2(5.0, 4.0) - std::atan2(4.0, 5.0);
  const double shadow = 81.0 * wedge / 2.0 - 5.0;
  const double expected = kPi * 81.0 / 4.0 - 1.0 - shadow;
  const auto report = coverage::evaluate(scene, beacons);
  EXPECT_NEAR(room(report, "r").covered_m2[0], expected, expected * 1e-4);
  EXPECT_FALSE(scene.hears(beacons[0], {6.0, 6.0}));
  EXPECT_FALSE(scene.hears(beacons[0], {6.3, 6.3}));  // 8.9 m out, still in the shadow
  EXPECT_TRUE(scene.hears(beacons[0], {6.0, 3.0}));
}

// Default heights (beacon 1.70 m, emitter 1.45 m) for the height rule.
json default_heights() { return {{"robot_radius_m", 0.0}}; }

TEST(HandCases, LowSofaBlocksNothing) {
  // A 0.8 m sofa is below the 1.45 m emitter: no ray passes below its top.
  auto doc = [](bool with_sofa) {
    json room = {{"id", "r"}, {"polygon", {{0, 0}, {10, 0}, {10, 10}, {0, 10}}}};
    if (with_sofa) {
      room["obstacles"] =
          json::array({{{"name", "sofa"}, {"polygon", {{3, 3}, {5, 3}, {5, 4}, {3, 4}}}, {"height_m", 0.8}}});
    }
    return plan_doc(json::array({room}), json::array(), default_heights());
  };
  const FloorPlan with = plan_from_json(doc(true)), without = plan_from_json(doc(false));
  const json b = json::array({{{"id", "B"}, {"room", "r"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}}});
  const Scene sw(with), so(without);
  const auto bw = beacons_from_json(b, with);
  EXPECT_NEAR(sw.covered_region(bw[0]).area(), so.covered_region(beacons_from_json(b, without)[0]).area(), 1e-9);
  EXPECT_TRUE(sw.hears(bw[0], {6.0, 5.0}));  // straight over the sofa
}

TEST(HandCases, CabinetShadowEndsWhereTheRayClearsItsTop) {
  // Beacon at 1.70 m on the west wall facing east, emitter at 1.45 m, a 1.60 m cabinet
  // spanning x 2..2.5 across the beam. The ray to a point at distance D passes over the
  // cabinet's far edge (2.5 m out) at height 1.70 − 0.25·2.5/D, which clears 1.60 m when
  // D > 2.5 · 0.25 / 0.10 = 6.25 m.
  const FloorPlan plan = plan_from_json(
      plan_doc(json::array({{{"id", "r"},
                             {"polygon", {{0, 0}, {10, 0}, {10, 10}, {0, 10}}},
                             {"obstacles", json::array({{{"name", "cabinet"},
                                                         {"polygon", {{2, 4.5}, {2.5, 4.5}, {2.5, 5.5}, {2, 5.5}}},
                                                         {"height_m", 1.6}}})}}}),
               json::array(), default_heights()));
  const auto beacons =
      beacons_from_json(json::array({{{"id", "B"}, {"room", "r"}, {"x", 0}, {"y", 5}, {"yaw_deg", 0}}}), plan);
  const Scene scene(plan);
  EXPECT_FALSE(scene.hears(beacons[0], {2.7, 5.0}));
  EXPECT_FALSE(scene.hears(beacons[0], {6.24, 5.0}));
  EXPECT_TRUE(scene.hears(beacons[0], {6.26, 5.0}));
  const geometry::Region region = scene.covered_region(beacons[0]);
  EXPECT_FALSE(region.contains({6.24, 5.0}));
  EXPECT_TRUE(region.contains({6.26, 5.0}));
  // Along the ray through the cabinet's corner (2.5, 5.5) the shadow ends 2.5× as far out.
  const Vec2 corner{2.5, 0.5};  // relative to the beacon
  EXPECT_FALSE(region.contains({2.49 * corner.x, 5.0 + 2.49 * corner.y}));
  EXPECT_TRUE(region.contains({2.51 * corner.x, 5.0 + 2.51 * corner.y}));
}

TEST(HandCases, SoundPassesAnOpenDoorAndNotAClosedOne) {
  auto doc = [](bool closed) {
    return plan_doc(
        json::array({{{"id", "a"}, {"polygon", {{0, 0}, {5, 0}, {5, 5}, {0, 5}}}},
                     {{"id", "b"}, {"polygon", {{5, 0}, {10, 0}, {10, 5}, {5, 5}}}}}),
        json::array({{{"id", "door"}, {"rooms", {"a", "b"}}, {"segment", {{5, 2}, {5, 3}}}, {"closed", closed}}}));
  };
  const json b = json::array({{{"id", "B"}, {"room", "a"}, {"x", 0}, {"y", 2.5}, {"yaw_deg", 0}, {"arc_deg", 180}}});
  const FloorPlan open = plan_from_json(doc(false)), shut = plan_from_json(doc(true));
  const Scene so(open), ss(shut);
  const auto bo = beacons_from_json(b, open), bs = beacons_from_json(b, shut);
  EXPECT_TRUE(so.hears(bo[0], {8.0, 2.5}));
  EXPECT_FALSE(ss.hears(bs[0], {8.0, 2.5}));
  EXPECT_FALSE(so.hears(bo[0], {8.0, 4.5}));  // beside the doorway: the wall still blocks
  // Through a 1 m door at 5 m the beam into room b is the wedge between the rays through the
  // door posts, cut at the 9 m range: strictly positive, and nothing at all when closed.
  EXPECT_GT(room(coverage::evaluate(so, bo), "b").covered_m2[0], 1.0);
  EXPECT_EQ(room(coverage::evaluate(ss, bs), "b").covered_m2[0], 0.0);
}

TEST(HandCases, BlindZoneWithDefaultHeights) {
  // Δh = 0.25 m and 15° half cones: the beacon cannot hear closer than 0.25 / tan 15°.
  const FloorPlan plan =
      plan_from_json(plan_doc(json::array({{{"id", "r"}, {"polygon", {{0, 0}, {12, 0}, {12, 12}, {0, 12}}}}}),
                              json::array(), default_heights()));
  const auto beacons =
      beacons_from_json(json::array({{{"id", "B"}, {"room", "r"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}}}), plan);
  const Scene scene(plan);
  const double blind = 0.25 / std::tan(kPi / 12.0);
  EXPECT_NEAR(coverage::blind_radius(beacons[0], plan.system), 0.933, 0.0005);
  EXPECT_NEAR(coverage::blind_radius(beacons[0], plan.system), blind, 1e-12);
  EXPECT_FALSE(scene.hears(beacons[0], {0.9 * std::cos(kPi / 4), 0.9 * std::sin(kPi / 4)}));
  EXPECT_TRUE(scene.hears(beacons[0], {0.95 * std::cos(kPi / 4), 0.95 * std::sin(kPi / 4)}));
  // A quarter annulus from the blind radius to the horizontal range sqrt(9² − 0.25²).
  const double expected = kPi / 4.0 * (81.0 - 0.0625 - blind * blind);
  const auto report = coverage::evaluate(scene, beacons);
  EXPECT_NEAR(room(report, "r").covered_m2[0], expected, expected * 1e-4);
}

TEST(HandCases, MirrorAmbiguityDependsOnTheLayout) {
  // Two beacons on one wall: every mirror image lies behind that wall, never ambiguous.
  // Beacons in opposite corners: the mirror across the diagonal is in the room and heard by
  // both, so most of the two-beacon area is ambiguous.
  const FloorPlan plan =
      plan_from_json(plan_doc(json::array({{{"id", "r"}, {"polygon", {{0, 0}, {10, 0}, {10, 4.5}, {0, 4.5}}}}})));
  const Scene scene(plan);
  const auto same_wall =
      beacons_from_json(json::array({{{"id", "A"}, {"room", "r"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}},
                                     {{"id", "B"}, {"room", "r"}, {"x", 0}, {"y", 4.5}, {"yaw_deg", -45}}}),
                        plan);
  const auto diagonal =
      beacons_from_json(json::array({{{"id", "A"}, {"room", "r"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}},
                                     {{"id", "B"}, {"room", "r"}, {"x", 10}, {"y", 4.5}, {"yaw_deg", 225}}}),
                        plan);
  const auto r1 = room(coverage::evaluate(scene, same_wall), "r");
  const auto r2 = room(coverage::evaluate(scene, diagonal), "r");
  EXPECT_EQ(r1.ambiguous_m2, 0.0);
  EXPECT_GT(r1.localizable_fraction, 0.6);
  EXPECT_GT(r2.ambiguous_m2, 0.5 * r2.covered_m2[1]);
  EXPECT_LT(r2.localizable_m2, r2.covered_m2[1] - r2.ambiguous_m2 + 0.05);
}

TEST(HandCases, AWallCabinetShadesOnlyWhereTheRayPassesBetweenItsBaseAndTop) {
  // Default heights: beacon 1.70 m, emitters 1.45 m, robot radius 0.2 m. A cabinet from 1.50 to
  // 2.20 m over x in [2, 2.5] of a 6 × 3 m room, a beacon in the middle of the west wall facing
  // east. A ray to a point at distance D falls 0.25 m over D: at x it is 1.70 − 0.25·x/D,
  // above the cabinet's base while x < 0.8·D. It passes through the cabinet when that holds at
  // the cabinet's near side x = 2, i.e. for D > 2.5 m: everything beyond the cabinet is
  // shaded, the robot under it (the ray already below 1.50 m at x = 2) is heard. The robot
  // passes under it: the navigable area keeps its footprint.
  const FloorPlan plan = plan_from_json(
      plan_doc(json::array({{{"id", "r"},
                             {"polygon", {{0, 0}, {6, 0}, {6, 3}, {0, 3}}},
                             {"obstacles", json::array({{{"name", "cabinet"},
                                                         {"polygon", {{2, 1}, {2.5, 1}, {2.5, 2}, {2, 2}}},
                                                         {"height_m", 2.2},
                                                         {"base_m", 1.5}}})}}}),
               json::array(), json::object()));
  ASSERT_DOUBLE_EQ(plan.rooms[0].obstacles[0].base_m, 1.5);
  const auto beacons =
      beacons_from_json(json::array({{{"id", "B"}, {"room", "r"}, {"x", 0}, {"y", 1.5}, {"yaw_deg", 0}}}), plan);
  const Scene scene(plan);
  EXPECT_TRUE(scene.hears(beacons[0], {2.3, 1.5}));  // under the cabinet: below its base
  EXPECT_TRUE(scene.hears(beacons[0], {2.45, 1.5}));
  EXPECT_FALSE(scene.hears(beacons[0], {2.6, 1.5}));  // D > 2.5: through the cabinet
  EXPECT_FALSE(scene.hears(beacons[0], {5.0, 1.5}));
  const geometry::Region region = scene.covered_region(beacons[0]);
  EXPECT_TRUE(region.contains({2.3, 1.5}));
  EXPECT_FALSE(region.contains({2.6, 1.5}));
  EXPECT_NEAR(scene.navigable(0).area(), 5.6 * 2.6, 1e-6);  // the cabinet takes nothing from the floor
}

TEST(HandCases, APendantLampAboveTheBeaconsBlocksNothing) {
  // Rays run between the emitters (1.45 m) and the beacon (1.70 m): a lamp from 1.80 m up
  // casts no shadow, and the robot passes under it.
  json rooms = json::array({{{"id", "r"},
                             {"polygon", {{0, 0}, {6, 0}, {6, 3}, {0, 3}}},
                             {"obstacles", json::array({{{"name", "lamp"},
                                                         {"polygon", {{2, 1}, {3, 1}, {3, 2}, {2, 2}}},
                                                         {"height_m", 2.4},
                                                         {"base_m", 1.8}}})}}});
  const FloorPlan lamp = plan_from_json(plan_doc(rooms, json::array(), json::object()));
  rooms[0].erase("obstacles");
  const FloorPlan empty = plan_from_json(plan_doc(rooms, json::array(), json::object()));
  const json beacon = json::array({{{"id", "B"}, {"room", "r"}, {"x", 0}, {"y", 1.5}, {"yaw_deg", 0}}});
  const auto a = coverage::evaluate(Scene(lamp), beacons_from_json(beacon, lamp));
  const auto b = coverage::evaluate(Scene(empty), beacons_from_json(beacon, empty));
  EXPECT_NEAR(a.rooms[0].covered_m2[0], b.rooms[0].covered_m2[0], 1e-9);
  EXPECT_NEAR(a.rooms[0].navigable_m2, b.rooms[0].navigable_m2, 1e-9);
}

}  // namespace
}  // namespace sappo::test
