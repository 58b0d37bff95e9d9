// Metamorphic checks over the example house: moving the whole house changes no exact area,
// more beacons never hear less, and closing a door never lets more sound through.
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace sappo::test {
namespace {

using coverage::ExactCoverage;
using coverage::Scene;

// Exact areas are computed on a 0.1 µm grid; moving the house rounds every vertex anew, which
// changes an area by far less than this (SPEC-level promise: 1e-6 relative).
constexpr double kMotionRelTol = 1e-6;
// Adding or removing shapes re-rounds crossing points by at most half a grid unit (0.05 µm)
// along a region's boundary: for the house's rooms that is below 1e-9 m² per metre of boundary.
constexpr double kRoundingSlack_m2 = 1e-8;

struct Areas {
  std::vector<double> room, navigable;
  std::vector<std::array<double, 3>> covered;
};

Areas areas_of(const FloorPlan& plan, const std::vector<Beacon>& beacons) {
  const Scene scene(plan);
  const ExactCoverage exact = coverage::exact_coverage(scene, beacons);
  Areas a;
  for (std::size_t r = 0; r < scene.room_count(); ++r) {
    a.room.push_back(scene.room_region(r).area());
    a.navigable.push_back(scene.navigable(r).area());
    a.covered.push_back(
        {exact.room_levels[r][0].area(), exact.room_levels[r][1].area(), exact.room_levels[r][2].area()});
  }
  return a;
}

void expect_close(double a, double b, const std::string& what) {
  const double scale = std::max(std::abs(a), std::abs(b));
  if (scale == 0.0) return;
  EXPECT_LE(std::abs(a - b) / scale, kMotionRelTol) << what << ": " << a << " vs " << b;
}

class Motions : public ::testing::TestWithParam<Motion> {};

TEST_P(Motions, LeaveEveryAreaUnchanged) {
  const FloorPlan house = example_house();
  const auto beacons = example_beacons(house);
  const Areas before = areas_of(house, beacons);
  const FloorPlan moved_house = moved(house, GetParam());
  const Areas after = areas_of(moved_house, moved(beacons, GetParam(), moved_house));
  ASSERT_EQ(before.room.size(), after.room.size());
  for (std::size_t r = 0; r < before.room.size(); ++r) {
    const std::string id = house.rooms[r].id;
    expect_close(before.room[r], after.room[r], id + " area");
    expect_close(before.navigable[r], after.navigable[r], id + " navigable");
    for (std::size_t k = 0; k < 3; ++k) {
      expect_close(before.covered[r][k], after.covered[r][k], id + " covered-" + std::to_string(k + 1));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ExampleHouse, Motions,
                         ::testing::Values(Motion{0.0, false, {1234.5, -987.25}}, Motion{90.0, false, {0.0, 0.0}},
                                           Motion{17.3, false, {0.0, 0.0}}, Motion{123.456, false, {-3.0, 7.0}},
                                           Motion{271.9, false, {50.0, 50.0}}, Motion{0.0, true, {0.0, 0.0}},
                                           Motion{33.0, true, {-12.0, 4.0}}));

TEST(Metamorphic, AddingABeaconNeverLowersCoveredOne) {
  const FloorPlan house = example_house();
  const auto beacons = example_beacons(house);
  const Areas before = areas_of(house, beacons);
  // Extra beacons on walls and corners around the house, each valid for its room.
  const std::vector<nlohmann::json> extras = {
      {{"id", "X1"}, {"room", "living"}, {"x", 0}, {"y", 5}, {"yaw_deg", 315}},
      {{"id", "X2"}, {"room", "kitchen"}, {"x", 11.6}, {"y", 2.5}, {"yaw_deg", 180}, {"arc_deg", 180}},
      {{"id", "X3"}, {"room", "hall"}, {"x", 11.6}, {"y", 6.5}, {"yaw_deg", 225}},
      {{"id", "X4"}, {"room", "study"}, {"x", 8}, {"y", 10.5}, {"yaw_deg", 270}, {"arc_deg", 180}},
      {{"id", "X5"}, {"room", "bath"}, {"x", 5.5}, {"y", 8}, {"yaw_deg", 0}, {"arc_deg", 360}}};
  for (const auto& extra : extras) {
    auto more = beacons;
    more.push_back(beacons_from_json(nlohmann::json::array({extra}), house)[0]);
    const Areas after = areas_of(house, more);
    for (std::size_t r = 0; r < before.room.size(); ++r) {
      EXPECT_GE(after.covered[r][0], before.covered[r][0] - kRoundingSlack_m2)
          << extra.at("id").get<std::string>() << " in " << house.rooms[r].id;
    }
  }
}

TEST(Metamorphic, ClosingAnOpeningNeverRaisesCoveredOne) {
  const FloorPlan house = example_house();
  const auto beacons = example_beacons(house);
  const Areas before = areas_of(house, beacons);
  int closed_any = 0;
  for (std::size_t o = 0; o < house.openings.size(); ++o) {
    if (house.openings[o].closed) continue;
    FloorPlan shut = house;
    shut.openings[o].closed = true;
    ++closed_any;
    const Areas after = areas_of(shut, beacons);
    for (std::size_t r = 0; r < before.room.size(); ++r) {
      EXPECT_LE(after.covered[r][0], before.covered[r][0] + kRoundingSlack_m2)
          << "closing " << house.openings[o].id << ", room " << house.rooms[r].id;
    }
  }
  EXPECT_GE(closed_any, 3);
}

}  // namespace
}  // namespace sappo::test
