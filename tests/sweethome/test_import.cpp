// The mapping from a Sweet Home 3D home to a floor plan (docs/spec.md §13), one case per rule,
// on small homes written here.
#include <gtest/gtest.h>

#include <cmath>

#include "homes.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/sweethome/home.hpp"

namespace sappo::test {
namespace {

using namespace sh3d;
using geometry::Box;
using geometry::FloorPlan;
using geometry::Vec2;
using sweethome::ImportedHome;

ImportedHome imported(const std::string& xml, const std::string& level = "") {
  sweethome::ImportOptions options;
  options.level = level;
  auto r = sweethome::import_home_xml(xml, "test.xml", options);
  if (!r.ok()) throw std::runtime_error(r.error->str());
  return std::move(*r.value);
}

std::string import_error(const std::string& xml, const std::string& level = "") {
  sweethome::ImportOptions options;
  options.level = level;
  auto r = sweethome::import_home_xml(xml, "test.xml", options);
  EXPECT_FALSE(r.ok());
  return r.ok() ? std::string() : r.error->str();
}

double area(const geometry::Ring& ring) { return std::abs(geometry::signed_area(ring)); }

const geometry::Room& room_named(const FloorPlan& plan, const std::string& name) {
  for (const auto& r : plan.rooms) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no room " + name);
}

bool mentions(const std::vector<std::string>& lines, const std::string& text) {
  for (const auto& l : lines) {
    if (l.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(Units, CentimetresBecomeMetresAndYIsFlippedNotMirrored) {
  // A 4 × 3 m room; a table in its top-left (north-west on the screen) corner.
  const auto h = imported(home(room("Den", rect(0, 0, 400, 300)) + piece("Table", 50, 50, 100, 100, 75)));
  const auto& den = h.plan.rooms.at(0);
  EXPECT_NEAR(area(den.polygon), 12.0, 1e-9);
  const Box b = geometry::bounds_of(den.polygon);
  EXPECT_NEAR(b.min.x, 0.0, 1e-9);
  EXPECT_NEAR(b.max.x, 4.0, 1e-9);
  EXPECT_NEAR(b.min.y, -3.0, 1e-9);  // down the screen is south
  EXPECT_NEAR(b.max.y, 0.0, 1e-9);
  const Box t = geometry::bounds_of(den.obstacles.at(0).polygon);
  EXPECT_NEAR(t.min.x, 0.0, 1e-9);  // still on the west side: not mirrored
  EXPECT_NEAR(t.max.y, 0.0, 1e-9);  // still on the north side
  EXPECT_NEAR(t.min.y, -1.0, 1e-9);
  EXPECT_NEAR(den.obstacles[0].height_m, 0.75, 1e-9);
}

TEST(North, CompassNorthDirectionBecomesNorthDeg) {
  const std::string body = room("Den", rect(0, 0, 400, 300));
  // Without a compass the plan says nothing (north is +y, the top of the screen).
  EXPECT_FALSE(imported(home(body)).plan.north_deg.has_value());
  auto north = [&](double radians) {
    return *imported(home("  <compass x='0' y='0' diameter='100' northDirection='" + std::to_string(radians) + "'/>\n" +
                          body))
                .plan.north_deg;
  };
  EXPECT_NEAR(north(0.0), 90.0, 1e-3);               // north up the screen: +y
  EXPECT_NEAR(north(geometry::kPi / 2), 0.0, 1e-3);  // turned clockwise a quarter: east on screen, +x
  EXPECT_NEAR(north(geometry::kPi), 270.0, 1e-3);    // down the screen: -y
  EXPECT_NEAR(north(2.9146998), 283.0, 1e-3);        // the Studio example's compass
}

const std::string kLevels =
    "  <level id='l0' name='Ground' elevation='0' floorThickness='12' height='250' elevationIndex='0'/>\n"
    "  <level id='l1' name='Upstairs' elevation='262' floorThickness='12' height='240' elevationIndex='1'/>\n";

TEST(Levels, DefaultIsTheLevelWithMostFloorAreaAndLevelPicksAnother) {
  const std::string xml = home(kLevels + room("Hall", rect(0, 0, 300, 300), "level='l0'") +
                               room("Loft", rect(0, 0, 500, 400), "level='l1'"));
  const auto up = imported(xml);
  EXPECT_EQ(up.summary.level, "Upstairs");
  ASSERT_EQ(up.plan.rooms.size(), 1u);
  EXPECT_EQ(up.plan.rooms[0].name, "Loft");
  EXPECT_NEAR(up.plan.system.ceiling_height_m, 2.40, 1e-9);
  EXPECT_EQ(imported(xml, "Ground").plan.rooms.at(0).name, "Hall");
  EXPECT_EQ(imported(xml, "l0").plan.rooms.at(0).name, "Hall");
}

TEST(Levels, TiesGoToTheLowerLevel) {
  const std::string xml =
      home(kLevels + room("Up", rect(0, 0, 300, 300), "level='l1'") + room("Down", rect(0, 0, 300, 300), "level='l0'"));
  EXPECT_EQ(imported(xml).summary.level, "Ground");
}

TEST(Levels, AnUnknownLevelIsAnErrorListingTheLevels) {
  const std::string xml = home(kLevels + room("Hall", rect(0, 0, 300, 300), "level='l0'"));
  const std::string e = import_error(xml, "Cellar");
  EXPECT_NE(e.find("test.xml: --level: no level named or with id 'Cellar'"), std::string::npos) << e;
  EXPECT_NE(e.find("'Ground' (id l0), 'Upstairs' (id l1)"), std::string::npos) << e;
}

TEST(Levels, AHomeWithoutLevelsIsImportedWhole) {
  const auto h = imported(home(two_rooms()));
  EXPECT_EQ(h.summary.level, "");
  EXPECT_EQ(h.plan.rooms.size(), 2u);
}

TEST(Rooms, NamesAreKeptAndUnnamedRoomsAreNumbered) {
  const auto h = imported(home(room("Kitchen", rect(0, 0, 300, 300)) + room("", rect(310, 0, 610, 300))));
  EXPECT_EQ(h.plan.rooms.at(0).name, "Kitchen");
  EXPECT_EQ(h.plan.rooms.at(0).id, "kitchen");
  EXPECT_EQ(h.plan.rooms.at(1).name, "room-2");
  EXPECT_EQ(h.plan.rooms.at(1).id, "room-2");
}

TEST(Rooms, AnInvisibleFloorIsNoRoomAndANoCeilingRoomIsOutdoor) {
  const auto h = imported(home(room("Shaft", rect(0, 0, 100, 100), "floorVisible='false'") +
                               room("Terrace", rect(310, 0, 610, 300), "ceilingVisible='false'") +
                               room("Den", rect(0, 0, 300, 300))));
  ASSERT_EQ(h.plan.rooms.size(), 2u);
  EXPECT_TRUE(room_named(h.plan, "Terrace").outdoor);
  EXPECT_FALSE(room_named(h.plan, "Den").outdoor);
  // The invisible floor takes nothing from the room it overlaps.
  EXPECT_NEAR(area(room_named(h.plan, "Den").polygon), 9.0, 1e-9);
  EXPECT_EQ(h.summary.outdoor_rooms, std::vector<std::string>{"Terrace"});
  EXPECT_NE(h.summary.text().find("1 outdoor"), std::string::npos);
  EXPECT_TRUE(mentions(h.summary.left_out, "floor is not visible"));
}

TEST(Rooms, TheRoomDrawnLaterKeepsTheOverlap) {
  const auto h = imported(home(room("Big", rect(0, 0, 400, 300)) + room("Nook", rect(300, 0, 500, 300))));
  EXPECT_NEAR(area(room_named(h.plan, "Big").polygon), 9.0, 1e-9);
  EXPECT_NEAR(area(room_named(h.plan, "Nook").polygon), 6.0, 1e-9);
}

TEST(Rooms, ARoomCutInTwoBecomesTwoRooms) {
  // A corridor drawn across the middle of a long room, after it.
  const auto h = imported(home(room("Long", rect(0, 0, 800, 300)) + room("Corridor", rect(350, -100, 450, 400))));
  ASSERT_EQ(h.plan.rooms.size(), 3u);
  EXPECT_EQ(h.plan.rooms[0].name, "Long (part 1)");
  EXPECT_EQ(h.plan.rooms[1].name, "Long (part 2)");
  EXPECT_NEAR(area(h.plan.rooms[0].polygon) + area(h.plan.rooms[1].polygon), 21.0, 1e-9);
}

TEST(Rooms, SliversUnderAQuarterSquareMetreAreDroppedAndReported) {
  const auto h = imported(home(room("Den", rect(0, 0, 400, 300)) + room("Hall", rect(5, -50, 400, 350))));
  ASSERT_EQ(h.plan.rooms.size(), 1u);  // Den keeps a 5 cm × 3 m strip: 0.15 m²
  EXPECT_EQ(h.plan.rooms[0].name, "Hall");
  EXPECT_TRUE(mentions(h.summary.left_out, "room 'Den' (line 3): a piece of 0.15 m²"));
}

TEST(Rooms, ARoomAroundAnotherIsCutAroundItsHoleAndStaysOpen) {
  const auto h = imported(home(room("Hall", rect(0, 0, 600, 600)) + room("Closet", rect(200, 200, 400, 400))));
  ASSERT_EQ(h.plan.rooms.size(), 3u);
  double hall = 0;
  for (const auto& r : h.plan.rooms) {
    if (r.name != "Closet") hall += area(r.polygon);
  }
  EXPECT_NEAR(hall, 32.0, 1e-9);
  // The cut between the hall's pieces is no wall: openings along it, wall thickness 0.
  ASSERT_EQ(h.plan.openings.size(), 2u);
  for (const auto& o : h.plan.openings) {
    EXPECT_EQ(o.wall_thickness_m, 0.0);
    EXPECT_FALSE(o.closed);
  }
}

TEST(Rooms, ManyPointRoomsStayAsDrawn) {
  std::vector<std::pair<double, double>> circle;
  for (int k = 0; k < 64; ++k)
    circle.emplace_back(200 + 150 * std::cos(k * geometry::kPi / 32), 200 + 150 * std::sin(k * geometry::kPi / 32));
  const auto h = imported(home(room("Round", points(circle))));
  EXPECT_EQ(h.plan.rooms.at(0).polygon.size(), 64u);
}

TEST(WallsOnly, RoomsAreTheAreasTheWallsEnclose) {
  // Two 3 × 3 m rooms (inner sides) inside 10 cm walls drawn on their middle lines.
  std::string walls = wall("w1", 0, 0, 620, 0, 10, "wallAtStart='w4' wallAtEnd='w2'") +
                      wall("w2", 620, 0, 620, 310, 10, "wallAtStart='w1' wallAtEnd='w3'") +
                      wall("w3", 620, 310, 0, 310, 10, "wallAtStart='w2' wallAtEnd='w4'") +
                      wall("w4", 0, 310, 0, 0, 10, "wallAtStart='w3' wallAtEnd='w1'") +
                      wall("w5", 310, 0, 310, 310, 10);
  const auto h = imported(home(walls));
  EXPECT_TRUE(h.summary.rooms_from_walls);
  ASSERT_EQ(h.plan.rooms.size(), 2u);
  EXPECT_EQ(h.plan.rooms[0].name, "room-1");
  EXPECT_NEAR(area(h.plan.rooms[0].polygon), 3.0 * 3.0, 1e-6);
  EXPECT_NEAR(area(h.plan.rooms[1].polygon), 3.0 * 3.0, 1e-6);
}

TEST(WallsOnly, ArcWallsAreFollowed) {
  // A half disc: a straight wall and an arc wall of 180° closing it.
  const std::string walls = wall("w1", 0, 0, 400, 0, 10, "wallAtStart='w2' wallAtEnd='w2'") +
                            wall("w2", 400, 0, 0, 0, 10, "wallAtStart='w1' wallAtEnd='w1' arcExtent='3.14159265'");
  const auto h = imported(home(walls));
  ASSERT_EQ(h.plan.rooms.size(), 1u);
  // Inner half disc of radius 1.95 m minus the straight wall's inner half (5 cm × 3.9 m).
  const double expected = geometry::kPi * 1.95 * 1.95 / 2 - 0.05 * 3.9;
  EXPECT_NEAR(area(h.plan.rooms[0].polygon), expected, 0.02);
  EXPECT_GT(h.plan.rooms[0].polygon.size(), 20u);
}

TEST(Doors, ADoorBetweenTwoRoomsIsAnOpeningAsThickAsTheGap) {
  const auto h = imported(home(two_rooms(piece("Door", 305, 150, 90, 10, 210, "angle='1.5707964'", "doorOrWindow"))));
  ASSERT_EQ(h.plan.openings.size(), 1u);
  const auto& o = h.plan.openings[0];
  EXPECT_EQ(o.rooms[0], "left");
  EXPECT_EQ(o.rooms[1], "right");
  EXPECT_NEAR(o.wall_thickness_m, 0.10, 1e-6);
  EXPECT_NEAR(o.segment.a.x, 3.0, 1e-6);
  EXPECT_NEAR(o.segment.length(), 0.90, 1e-6);
  EXPECT_NEAR((o.segment.a.y + o.segment.b.y) / 2, -1.5, 1e-6);
  EXPECT_EQ(h.summary.openings, 1);
}

TEST(Doors, WallThicknessAndDistanceAreFractionsOfTheDepth) {
  // A door with a deep frame: 1 m deep, its wall part the back tenth (10 cm), the piece's
  // centre 45 cm into the left room.
  const auto h = imported(home(two_rooms(piece(
      "Door", 260, 150, 90, 100, 210, "angle='1.5707964' wallThickness='0.1' wallDistance='0'", "doorOrWindow"))));
  ASSERT_EQ(h.plan.openings.size(), 1u);
  EXPECT_NEAR(h.plan.openings[0].wall_thickness_m, 0.10, 1e-6);
  EXPECT_NEAR(h.plan.openings[0].segment.a.x, 3.0, 1e-6);
}

TEST(Doors, ADoorToTheOutsideAndWindowsAreNoMount) {
  const auto h =
      imported(home(two_rooms(piece("Front door", 615, 150, 90, 10, 210, "angle='1.5707964'", "doorOrWindow") +
                              piece("Window", 150, -5, 100, 10, 120, "elevation='90'", "doorOrWindow") +
                              // Named like nothing, but it reaches the floor: a door.
                              piece("Garden", 150, 305, 80, 10, 200, "", "doorOrWindow"))));
  EXPECT_TRUE(h.plan.openings.empty());
  const auto& left = room_named(h.plan, "Left");
  const auto& right = room_named(h.plan, "Right");
  ASSERT_EQ(right.no_mount.size(), 1u);
  EXPECT_NEAR(right.no_mount[0].a.x, 6.10, 1e-6);
  EXPECT_NEAR(right.no_mount[0].length(), 0.90, 1e-6);
  ASSERT_EQ(left.no_mount.size(), 2u);
  EXPECT_EQ(h.summary.windows, 1);
  EXPECT_EQ(h.summary.doors_outside, 2);
}

TEST(Doors, AWindowReachingTheFloorIsStillAWindow) {
  const auto h =
      imported(home(two_rooms(piece("French window", 305, 150, 90, 10, 210, "angle='1.5707964'", "doorOrWindow"))));
  EXPECT_TRUE(h.plan.openings.empty());
  EXPECT_EQ(h.summary.windows, 1);
  EXPECT_EQ(room_named(h.plan, "Left").no_mount.size(), 1u);
  EXPECT_EQ(room_named(h.plan, "Right").no_mount.size(), 1u);
}

TEST(Furniture, ObstaclesHaveTheirRotatedFootprintAndVerticalExtent) {
  const auto h =
      imported(home(room("Den", rect(0, 0, 400, 400)) + piece("Desk", 200, 200, 100, 50, 75, "angle='0.78539816'") +
                    piece("Cabinet", 100, 30, 80, 40, 70, "elevation='150'")));
  const auto& den = h.plan.rooms.at(0);
  ASSERT_EQ(den.obstacles.size(), 2u);
  const auto& desk = den.obstacles[0];
  EXPECT_NEAR(area(desk.polygon), 0.5, 1e-6);
  const Box b = geometry::bounds_of(desk.polygon);
  EXPECT_NEAR(b.max.x - b.min.x, 0.75 * std::sqrt(2.0), 1e-6);
  EXPECT_EQ(desk.base_m, 0.0);
  const auto& cabinet = den.obstacles[1];
  EXPECT_NEAR(cabinet.base_m, 1.50, 1e-9);
  EXPECT_NEAR(cabinet.height_m, 2.20, 1e-9);
}

TEST(Furniture, PiecesAboveTheBandAreKeptWithTheirBase) {
  const auto h = imported(
      home(room("Den", rect(0, 0, 400, 400)) + piece("Pendant", 200, 200, 40, 40, 30, "elevation='200'", "light")));
  const auto& lamp = h.plan.rooms.at(0).obstacles.at(0);
  EXPECT_NEAR(lamp.base_m, 2.0, 1e-9);
  EXPECT_NEAR(lamp.height_m, 2.3, 1e-9);
}

TEST(Furniture, GroupsAreFlattenedInvisiblePiecesAndRugsSkipped) {
  const std::string group = "  <furnitureGroup name='Dining' x='200' y='200' width='200' height='100' depth='200'>\n" +
                            piece("Table", 200, 200, 120, 80, 75) + piece("Chair", 200, 130, 40, 40, 90) +
                            "  </furnitureGroup>\n";
  const auto h =
      imported(home(room("Den", rect(0, 0, 400, 400)) + group + piece("Ghost", 50, 50, 40, 40, 90, "visible='false'") +
                    piece("Carpet", 200, 300, 200, 100, 1)));
  const auto& den = h.plan.rooms.at(0);
  ASSERT_EQ(den.obstacles.size(), 2u);
  EXPECT_EQ(den.obstacles[0].name, "Table");
  EXPECT_EQ(den.obstacles[1].name, "Chair");
  EXPECT_TRUE(mentions(h.summary.left_out, "'Ghost' (line 8): invisible"));
  EXPECT_TRUE(mentions(h.summary.left_out, "'Carpet' (line 9): lower than 3 cm"));
}

TEST(Furniture, APieceAcrossTwoRoomsIsCutToEach) {
  const auto h = imported(home(two_rooms(piece("Bench", 305, 150, 100, 40, 45))));
  EXPECT_EQ(room_named(h.plan, "Left").obstacles.size(), 1u);
  EXPECT_EQ(room_named(h.plan, "Right").obstacles.size(), 1u);
  EXPECT_NEAR(area(room_named(h.plan, "Left").obstacles[0].polygon), 0.45 * 0.4, 1e-6);
}

TEST(Furniture, AWallInsideARoomIsAnObstacleOfItsHeight) {
  const auto h = imported(home(room("Den", rect(0, 0, 600, 400)) + wall("p1", 300, 0, 300, 200, 10, "height='120'")));
  const auto& den = h.plan.rooms.at(0);
  ASSERT_EQ(den.obstacles.size(), 1u);
  EXPECT_EQ(den.obstacles[0].name, "wall p1");
  EXPECT_NEAR(den.obstacles[0].height_m, 1.20, 1e-9);
  EXPECT_NEAR(area(den.obstacles[0].polygon), 0.10 * 2.0, 1e-6);
}

TEST(Furniture, TheWallsAroundARoomAreNoObstacles) {
  const auto h = imported(
      home(room("Den", rect(0, 0, 300, 300)) + wall("w1", 0, -5, 300, -5, 10) + wall("w2", -5, 0, -5, 300, 10)));
  EXPECT_TRUE(h.plan.rooms.at(0).obstacles.empty());
}

TEST(Furniture, OutletsByNameInSeveralLanguages) {
  const auto h = imported(home(room("Den", rect(0, 0, 400, 400)) + piece("Outlet", 100, 2, 8, 4, 8, "elevation='30'") +
                               piece("Prise de courant", 398, 200, 8, 4, 8) + piece("Steckdose", 200, 402, 8, 4, 8) +
                               piece("Box", 200, 200, 30, 30, 30, "catalogId='acme#wallSocket'")));
  EXPECT_EQ(h.plan.outlets.size(), 4u);
  EXPECT_TRUE(h.plan.rooms.at(0).obstacles.empty());
  // On the wall just outside the room: taken onto its boundary.
  EXPECT_NEAR(h.plan.outlets[2].y, -4.0, 1e-9);
}

}  // namespace
}  // namespace sappo::test
