// Real homes: two of Sweet Home 3D's own example homes (tests/data/sweethome/, CC BY 3.0)
// import with the room areas the home draws, plan, and export back.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <cmath>
#include <filesystem>

#include "sappo/geometry/plan_file.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/sweethome/home.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

sweethome::ImportedHome import_example(const std::string& name) {
  auto r = sweethome::import_home(data_path("sweethome/" + name), {});
  if (!r.ok()) throw std::runtime_error(r.error->str());
  return std::move(*r.value);
}

// The floor area the home's visible rooms draw (shoelace on their points), m², and their count.
std::pair<double, int> drawn_area(const std::string& name) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(data_path("sweethome/" + name).c_str()));
  double total = 0;
  int rooms = 0;
  for (const auto& room : doc.document_element().children("room")) {
    if (std::string_view(room.attribute("floorVisible").as_string("true")) == "false") continue;
    std::vector<std::pair<double, double>> p;
    for (const auto& pt : room.children("point"))
      p.emplace_back(pt.attribute("x").as_double(), pt.attribute("y").as_double());
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      a += p[i].first * p[(i + 1) % p.size()].second - p[(i + 1) % p.size()].first * p[i].second;
    total += std::abs(a) / 2 / 1e4;
    ++rooms;
  }
  return {total, rooms};
}

double imported_area(const FloorPlan& plan) {
  double a = 0;
  for (const auto& r : plan.rooms) a += std::abs(geometry::signed_area(r.polygon));
  return a;
}

TEST(Examples, StudioImportsWithItsRoomsDoorsAndFurniture) {
  const auto h = import_example("Studio.xml");
  EXPECT_EQ(h.plan.rooms.size(), 5u);
  EXPECT_EQ(h.summary.outdoor_rooms, std::vector<std::string>{"Balcony"});
  EXPECT_EQ(h.plan.openings.size(), 1u);  // bathroom-hall
  EXPECT_EQ(h.summary.doors_outside, 1);
  EXPECT_EQ(h.summary.windows, 3);
  EXPECT_GT(h.summary.obstacles, 30);
  EXPECT_NEAR(*h.plan.north_deg, 283.0, 1e-3);
  // The rooms overlap by half a millimetre at a door; otherwise the areas are the home's.
  const auto [drawn, count] = drawn_area("Studio.xml");
  EXPECT_EQ(count, 5);
  EXPECT_NEAR(imported_area(h.plan), drawn, 0.01);
}

TEST(Examples, RoundWallApartmentKeepsItsCurvedRoom) {
  const auto h = import_example("1BedroomApartmentWithRoundWall.xml");
  EXPECT_EQ(h.plan.rooms.size(), 3u);
  EXPECT_EQ(h.plan.openings.size(), 2u);
  std::size_t most = 0;
  for (const auto& r : h.plan.rooms) most = std::max(most, r.polygon.size());
  EXPECT_GT(most, 20u);  // the room along the round wall, as many-point polygon
  const auto [drawn, count] = drawn_area("1BedroomApartmentWithRoundWall.xml");
  EXPECT_EQ(count, 3);
  EXPECT_NEAR(imported_area(h.plan), drawn, 0.01);
}

// The whole way on a real home: plan the Studio straight from its Home.xml, export, read back.
TEST(Examples, StudioPlansExportsAndReadsBack) {
  const std::string dir = temp_dir("sh3d-studio");
  const std::string home = data_path("sweethome/Studio.xml");
  RunResult r = run_sappo({"plan", home, "-o", dir + "/out", "--threads", "2", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = geometry::load_plan(dir + "/out/plan.json");
  ASSERT_TRUE(plan.ok()) << plan.error->str();
  const auto& beacons = plan.value->beacons;
  EXPECT_GE(beacons.size(), 8u);
  EXPECT_LE(beacons.size(), 24u);
  for (const auto& b : beacons) EXPECT_NE(b.room, "balcony");  // outdoor: not planned
  const auto coverage = nlohmann::json::parse(plan.value->coverage_json);
  EXPECT_GT(coverage["house"]["localizable_fraction"].get<double>(), 0.8);

  r = run_sappo({"export", dir + "/out/plan.json", "--into", home, "-o", dir + "/planned.sh3d"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_sappo({"coverage", dir + "/planned.sh3d", "--json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto again = nlohmann::json::parse(r.out);
  EXPECT_EQ(again["beacons"].get<std::size_t>(), beacons.size());
  EXPECT_NEAR(again["house"]["localizable_fraction"].get<double>(),
              coverage["house"]["localizable_fraction"].get<double>(), 1e-3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
