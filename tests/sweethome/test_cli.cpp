// Homes through the `sappo` tool: import, homes wherever a FLOORPLAN goes, export and the round
// trip back, and every bad input (exit 2, one message naming the file, element, line and rule,
// nothing written).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <pugixml.hpp>

#include "homes.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/sweethome/home.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using namespace sh3d;
namespace fs = std::filesystem;

// Two rooms with a door, a window, a wardrobe and an outlet.
std::string small_home() {
  return home(two_rooms(piece("Door", 305, 150, 90, 10, 210, "angle='1.5707964'", "doorOrWindow") +
                        piece("Window", 150, -5, 100, 10, 120, "elevation='90'", "doorOrWindow") +
                        piece("Wardrobe", 60, 250, 100, 60, 200) + piece("Outlet", 600, 100, 8, 4, 8)),
              "name='small.sh3d'");
}

// Corner beacons in both rooms, facing their rooms' diagonals (plan frame: y is minus the home's).
std::vector<geometry::Beacon> corner_beacons() {
  auto beacon = [](std::string id, std::string room, double x, double y, double yaw) {
    geometry::Beacon b;
    b.id = std::move(id), b.room = std::move(room), b.x = x, b.y = y, b.yaw_deg = yaw;
    return b;
  };
  return {beacon("B1", "left", 0, 0, 315), beacon("B2", "left", 3, -3, 135), beacon("B3", "right", 3.1, 0, 315),
          beacon("B4", "right", 6.1, -3, 135)};
}

// A plan file for the small home with the corner beacons, as `sappo plan` would write it.
std::string plan_for(const std::string& home_path) {
  auto imported = sweethome::import_home(home_path, {});
  if (!imported.ok()) throw std::runtime_error(imported.error->str());
  geometry::PlanFile plan;
  plan.floorplan = imported.value->plan;
  plan.beacons =
      beacons_from_json(nlohmann::json::parse(geometry::beacons_to_json(corner_beacons()))["beacons"], plan.floorplan);
  return geometry::plan_to_json(plan);
}

TEST(ImportCommand, WritesTheFloorPlanAndSaysWhatItTook) {
  const std::string dir = temp_dir("sh3d-import");
  write_file(dir + "/small.sh3d", zip_of({{"Home.xml", small_home()}}));
  const RunResult r = run_sappo({"import", dir + "/small.sh3d", "-o", dir + "/small.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("imported: 2 rooms, 1 door between rooms, 0 doors to the outside and 1 window (no_mount), 1 "
                       "obstacle, 1 outlet"),
            std::string::npos)
      << r.err;
  const FloorPlan plan = plan_from_text(read_file(dir + "/small.json"));
  EXPECT_EQ(plan.rooms.size(), 2u);
  EXPECT_EQ(plan.openings.size(), 1u);
  EXPECT_EQ(plan.outlets.size(), 1u);
  fs::remove_all(dir);
}

TEST(ImportCommand, HomesGoWhereverAFloorPlanGoesWithTheirLevel) {
  const std::string dir = temp_dir("sh3d-any");
  const std::string levels =
      "  <level id='l0' name='Ground' elevation='0' floorThickness='12' height='250'/>\n"
      "  <level id='l1' name='Attic' elevation='262' floorThickness='12' height='250'/>\n";
  write_file(dir + "/Home.xml", home(levels + room("Hall", rect(0, 0, 300, 300), "level='l0'") +
                                     room("Loft", rect(0, 0, 600, 400), "level='l1'")));
  auto in_hall = std::vector<geometry::Beacon>{corner_beacons()[0], corner_beacons()[1]};
  for (auto& b : in_hall) b.room = "hall";
  write_file(dir + "/beacons.json", geometry::beacons_to_json(in_hall));
  // Bare Home.xml, recognised by its content; --level (a global flag) picks the ground floor.
  RunResult r =
      run_sappo({"coverage", dir + "/Home.xml", "--beacons", dir + "/beacons.json", "--level", "Ground", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["rooms"][0]["name"], "Hall");
  EXPECT_NE(r.err.find("imported level 'Ground' (of 2)"), std::string::npos) << r.err;
  // A home with no beacons of its own needs --beacons.
  r = run_sappo({"coverage", dir + "/Home.xml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds no sappo beacons"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(Export, RoundTripGivesTheSameFloorPlanAndTheBeaconsBack) {
  const std::string dir = temp_dir("sh3d-export");
  const std::string original = small_home();
  // As Sweet Home 3D 6 saves: the serialized Home first, then Home.xml and the content.
  write_file(dir + "/small.sh3d", zip_of({{"Home", "\xac\xed serialized"},
                                          {"Home.xml", original},
                                          {"0", "model bytes"},
                                          {"ContentDigests", "digests"}}));
  write_file(dir + "/plan.json", plan_for(dir + "/small.sh3d"));
  RunResult r = run_sappo({"export", dir + "/plan.json", "--into", dir + "/small.sh3d", "-o", dir + "/planned.sh3d"});
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // Entries: the serialized Home and the stale digests dropped, the rest kept in order, the model added.
  const auto entries = unzip(read_file(dir + "/planned.sh3d"));
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].first, "Home.xml");
  EXPECT_EQ(entries[1].first, "0");
  EXPECT_EQ(entries[1].second, "model bytes");
  EXPECT_EQ(entries[2].first, "sappo/beacon.obj");

  // Every original element with every attribute as it was, in order; one piece and one label per beacon.
  pugi::xml_document before, after;
  ASSERT_TRUE(before.load_string(original.c_str()));
  ASSERT_TRUE(after.load_string(entries[0].second.c_str()));
  std::vector<pugi::xml_node> kept;
  int pieces = 0, labels = 0;
  for (const auto& n : after.document_element().children()) {
    const std::string name = n.attribute("name").as_string();
    if (name.size() > 13 && name.substr(name.size() - 13) == " sappo beacon") {
      ++pieces;
      EXPECT_EQ(std::string(n.attribute("model").as_string()), "sappo/beacon.obj");
    } else if (std::string_view(n.name()) == "label") {
      ++labels;
      EXPECT_EQ(std::string(n.child("text").text().as_string()).substr(0, 1), "B");
    } else {
      kept.push_back(n);
    }
  }
  EXPECT_EQ(pieces, 4);
  EXPECT_EQ(labels, 4);
  std::size_t i = 0;
  for (const auto& n : before.document_element().children()) {
    ASSERT_LT(i, kept.size());
    EXPECT_EQ(std::string(n.name()), kept[i].name());
    auto a = n.attributes_begin();
    auto b = kept[i].attributes_begin();
    for (; a != n.attributes_end(); ++a, ++b) {
      ASSERT_NE(b, kept[i].attributes_end());
      EXPECT_EQ(std::string(a->name()), b->name());
      EXPECT_EQ(std::string(a->value()), b->value());
    }
    ++i;
  }
  // The DTD's order: the beacons' pieces before the walls and rooms, labels last.
  std::vector<std::string> order;
  for (const auto& n : after.document_element().children()) {
    const std::string name = n.attribute("name").as_string();
    order.push_back(name.find("sappo beacon") != std::string::npos ? "beacon" : n.name());
  }
  const auto first_room = std::find(order.begin(), order.end(), "room") - order.begin();
  const auto last_beacon = std::find(order.rbegin(), order.rend(), "beacon").base() - order.begin() - 1;
  EXPECT_LT(last_beacon, first_room);
  EXPECT_EQ(order.back(), "label");

  // Import again: the same floor plan (the beacons are no obstacles), and the beacons back.
  auto first = sweethome::import_home(dir + "/small.sh3d", {});
  auto again = sweethome::import_home(dir + "/planned.sh3d", {});
  ASSERT_TRUE(first.ok()) << first.error->str();
  ASSERT_TRUE(again.ok()) << again.error->str();
  first.value->plan.source = again.value->plan.source = "";
  EXPECT_EQ(geometry::floorplan_to_json(first.value->plan), geometry::floorplan_to_json(again.value->plan));
  ASSERT_EQ(again.value->beacons.size(), 4u);
  const auto wanted = corner_beacons();
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& want = wanted[k];
    const auto& got = again.value->beacons[k];
    EXPECT_EQ(got.id, want.id);
    EXPECT_EQ(got.room, want.room);
    EXPECT_NEAR(got.x, want.x, 1e-4);
    EXPECT_NEAR(got.y, want.y, 1e-4);
    EXPECT_NEAR(got.z, 1.70, 1e-4);
    EXPECT_NEAR(got.yaw_deg, want.yaw_deg, 1e-3);
  }
  // And any command finds them: coverage without --beacons.
  r = run_sappo({"coverage", dir + "/planned.sh3d", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["beacons"], 4);
  // Exporting into the exported home replaces its beacons rather than adding more.
  r = run_sappo({"export", dir + "/plan.json", "--into", dir + "/planned.sh3d", "-o", dir + "/twice.sh3d"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto twice = unzip(read_file(dir + "/twice.sh3d"));
  ASSERT_FALSE(twice.empty());
  EXPECT_EQ(twice[0].second, entries[0].second);
  fs::remove_all(dir);
}

// Bad homes: (file name, bytes, extra arguments, expected place, expected rule).
struct BadHome {
  std::string name;
  std::string file;
  std::string bytes;
  std::vector<std::string> args;
  std::string place;
  std::string rule;
};
void PrintTo(const BadHome& b, std::ostream* os) { *os << b.name; }

std::vector<BadHome> bad_homes() {
  const std::string ok = home(room("Den", rect(0, 0, 300, 300)));
  return {
      {"SerializedOnly",
       "old.sh3d",
       zip_of({{"Home", "\xac\xed serialized"}, {"0", "model"}}),
       {},
       "zip",
       "re-save|save it again with Sweet Home 3D 5.3 or later"},
      {"ZipWithoutHomeXml", "other.sh3d", zip_of({{"readme.txt", "hello"}}), {}, "zip", "holds no Home.xml entry"},
      {"CorruptZip", "broken.sh3d", zip_of({{"Home.xml", ok}}).substr(0, 60), {}, "zip", "corrupt zip archive"},
      {"MalformedXml",
       "Home.xml",
       "<?xml version='1.0'?>\n<home>\n  <room name='Den'>\n  <point x='0' y='0'/>\n</home>\n",
       {},
       "line 5",
       "malformed XML"},
      {"NotANumber",
       "Home.xml",
       home(room("Den", points({{0, 0}, {300, 0}, {300, 300}}) + "<point x='abc' y='1'/>")),
       {},
       "point (line 3)",
       "x='abc' is not a number"},
      {"UnknownLevel",
       "Home.xml",
       home("  <level id='l0' name='Ground' elevation='0' floorThickness='12' height='250'/>\n" +
            room("Den", rect(0, 0, 300, 300), "level='l0'")),
       {"--level", "Cellar"},
       "--level",
       "the levels are 'Ground' (id l0)"},
      {"NothingToPlan",
       "Home.xml",
       home(wall("w1", 0, 0, 300, 0, 10)),
       {},
       "home",
       "no rooms and no walls that close an area"},
      {"RoomWithTwoPoints",
       "Home.xml",
       home(room("Slit", points({{0, 0}, {300, 0}}), "id='r7'")),
       {},
       "room 'r7' (line 3)",
       "cannot be made a valid room: it has 2 distinct points"},
      {"RoomWithoutArea",
       "Home.xml",
       home(room("Line", points({{0, 0}, {100, 0}, {300, 0}}))),
       {},
       "room 'Line' (line 3)",
       "its points enclose no area"},
  };
}

class BadHomeInput : public ::testing::TestWithParam<BadHome> {};

TEST_P(BadHomeInput, ExitsWithTwoNamesThePlaceAndWritesNothing) {
  const BadHome& c = GetParam();
  const std::string dir = temp_dir("sh3d-bad");
  write_file(dir + "/" + c.file, c.bytes);
  std::vector<std::string> args{"import", dir + "/" + c.file, "-o", dir + "/out.json"};
  args.insert(args.end(), c.args.begin(), c.args.end());
  const RunResult r = run_sappo(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(dir + "/" + c.file + ": " + c.place + ": "), std::string::npos) << r.err;
  bool found = false;
  for (std::size_t at = 0, bar; at <= c.rule.size(); at = bar + 1) {
    bar = c.rule.find('|', at);
    if (bar == std::string::npos) bar = c.rule.size();
    found = found || r.err.find(c.rule.substr(at, bar - at)) != std::string::npos;
  }
  EXPECT_TRUE(found) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out.json"));
  // One message: a single line.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  fs::remove_all(dir);
}

std::string bad_home_name(const ::testing::TestParamInfo<BadHome>& param) { return param.param.name; }
INSTANTIATE_TEST_SUITE_P(Rules, BadHomeInput, ::testing::ValuesIn(bad_homes()), bad_home_name);

}  // namespace
}  // namespace sappo::test
