// The per-room grid (coverage_grid.cpp) against a dense grid over the house's bounding box
// written here from SPEC §3/§7's definitions, the way the engine computed it before grids went
// room by room: on random houses every cell's figures must be identical, and one room's grid
// (the planner's check) must give that room's cells exactly. Then the limits: a tiny room far
// away costs what a tiny room costs, and a grid past kMaxGridCells is refused up front.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "buildings/buildings.hpp"
#include "scene_generator.hpp"
#include "sappo/coverage/coverage.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using coverage::CellMask;
using coverage::CoverageGrid;
using coverage::GridSpec;

struct Dense {
  GridSpec grid;
  std::vector<int> room;
  std::vector<std::uint8_t> navigable, count, ambiguous, localizable;
  std::vector<float> hdop;
};

// Every room and every beacon rasterized on one grid over the whole house.
Dense dense_grid(const coverage::Scene& scene, std::span<const Beacon> beacons,
                 const std::vector<geometry::Region>& regions, double cell) {
  Dense d;
  d.grid = coverage::grid_covering(scene.bounds(), cell);
  const std::size_t n = d.grid.size();
  d.room.assign(n, -1);
  d.navigable.assign(n, 0);
  d.count.assign(n, 0);
  d.ambiguous.assign(n, 0);
  d.localizable.assign(n, 0);
  d.hdop.assign(n, std::numeric_limits<float>::infinity());
  for (std::size_t r = 0; r < scene.room_count(); ++r) {
    const CellMask in = coverage::rasterize(scene.room_region(r), d.grid);
    const CellMask nav = coverage::rasterize(scene.navigable(r), d.grid);
    for (std::size_t c = 0; c < n; ++c) {
      if (in.test(c) && d.room[c] < 0) d.room[c] = static_cast<int>(r);
      if (nav.test(c)) d.navigable[c] = 1;
    }
  }
  std::vector<CellMask> masks;
  for (const auto& region : regions) masks.push_back(coverage::rasterize(region, d.grid));
  std::vector<int> hearing(beacons.size());
  for (int j = 0; j < d.grid.ny; ++j) {
    for (int i = 0; i < d.grid.nx; ++i) {
      const std::size_t c = d.grid.index(i, j);
      if (d.room[c] < 0) continue;
      int k = 0;
      for (std::size_t b = 0; b < masks.size(); ++b) {
        if (masks[b].test(c)) hearing[static_cast<std::size_t>(k++)] = static_cast<int>(b);
      }
      d.count[c] = static_cast<std::uint8_t>(std::min(k, 255));
      if (k < 2) continue;
      const auto v = coverage::judge_point(d.grid.centre(i, j), d.navigable[c] != 0, beacons, hearing.data(), k,
                                           scene.system().emitter_height_m, scene.system().hdop_max, [&](Vec2 m) {
                                             const auto mc = d.grid.cell_of(m);
                                             if (!mc || !d.navigable[*mc]) return false;
                                             for (int h = 0; h < k; ++h) {
                                               if (!masks[static_cast<std::size_t>(hearing[h])].test(*mc)) return false;
                                             }
                                             return true;
                                           });
      d.hdop[c] = static_cast<float>(v.hdop);
      d.ambiguous[c] = v.ambiguous;
      d.localizable[c] = v.localizable;
    }
  }
  return d;
}

void expect_same(const Dense& d, const CoverageGrid& g, std::optional<std::size_t> only, const std::string& what) {
  ASSERT_EQ(d.grid.nx, g.grid.nx) << what;
  ASSERT_EQ(d.grid.ny, g.grid.ny) << what;
  std::size_t differ = 0, checked = 0;
  for (std::size_t c = 0; c < d.grid.size(); ++c) {
    const auto cell = g.at(c);
    if (only) {
      if (d.room[c] != static_cast<int>(*only) || !d.navigable[c]) continue;
    } else if (cell.navigable != (d.navigable[c] != 0)) {
      ++differ;
      continue;
    }
    ++checked;
    const bool same = cell.room == d.room[c] && cell.count == d.count[c] && cell.ambiguous == (d.ambiguous[c] != 0) &&
                      cell.localizable == (d.localizable[c] != 0) &&
                      (cell.hdop == d.hdop[c] || (std::isnan(cell.hdop) && std::isnan(d.hdop[c])));
    if (!same && differ++ < 3) {
      ADD_FAILURE() << what << ": cell " << c << " room " << cell.room << " vs " << d.room[c] << ", count "
                    << int(cell.count) << " vs " << int(d.count[c]) << ", hdop " << cell.hdop << " vs " << d.hdop[c];
    }
  }
  EXPECT_EQ(differ, 0u) << what;
  EXPECT_GT(checked, 0u) << what;
}

TEST(RoomGrid, SameAsADenseHouseGridOnRandomHouses) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const auto gen = generate_scene(seed);
    const coverage::Scene scene(gen.plan);
    const auto exact = coverage::exact_coverage(scene, gen.loaded_beacons);
    const double cell = 0.05;
    const Dense d = dense_grid(scene, gen.loaded_beacons, exact.beacon_regions, cell);
    const auto g = coverage::coverage_grid(scene, gen.loaded_beacons, exact.beacon_regions, cell);
    expect_same(d, g, std::nullopt, "seed " + std::to_string(seed) + " (" + gen.layout + ")");
    // One room at a time, as the planner checks a room with its own beacons.
    for (std::size_t r = 0; r < scene.room_count(); ++r) {
      const auto one = coverage::coverage_grid(scene, gen.loaded_beacons, exact.beacon_regions, cell, r);
      expect_same(d, one, r, "seed " + std::to_string(seed) + " room " + std::to_string(r));
    }
  }
}

TEST(RoomGrid, TheExampleHouseAtTheDefaultCell) {
  const auto house = example_house();
  const auto beacons = example_beacons(house);
  const coverage::Scene scene(house);
  const auto exact = coverage::exact_coverage(scene, beacons);
  const Dense d = dense_grid(scene, beacons, exact.beacon_regions, 0.02);
  expect_same(d, coverage::coverage_grid(scene, beacons, exact.beacon_regions, 0.02), std::nullopt, "house");
}

TEST(RoomGrid, FarApartRoomsCostTheirOwnCells) {
  // The bounding box is 1001 m square: 2.5e9 cells at 2 cm, the rooms 15 000.
  const coverage::Scene scene(plan_from_json(buildings::far_apart(1000.0), "far.json"));
  EXPECT_FALSE(coverage::check_grid_cells(scene, 0.02).has_value());
  const auto g = coverage::coverage_grid(scene, {}, {}, 0.02);
  std::size_t stored = 0;
  for (const auto& rc : g.rooms) stored += rc.grid.size();
  EXPECT_LT(stored, 40000u);
  EXPECT_GT(g.grid.size(), 2'000'000'000u);  // addressed, not stored
  const auto report = coverage::summarize(scene, coverage::exact_coverage(scene, {}), g, {});
  ASSERT_EQ(report.rooms.size(), 2u);
  // The far room's navigable square (1 m less the robot's radius each side) at 2 cm.
  EXPECT_NEAR(static_cast<double>(report.rooms[1].cells), report.rooms[1].navigable_m2 / (0.02 * 0.02), 1.0);
  EXPECT_GT(report.rooms[1].cells, 0u);
}

TEST(RoomGrid, AGridPastTheLimitIsRefusedNamingTheRoom) {
  // A 1 km square room: 2.5e9 cells at 2 cm.
  const coverage::Scene scene(
      plan_from_json({{"format", "sappo-floorplan"},
                      {"version", 1},
                      {"name", "km"},
                      {"rooms",
                       {{{"id", "small"}, {"polygon", {{-5, 0}, {-1, 0}, {-1, 3}, {-5, 3}}}},
                        {{"id", "km"}, {"polygon", {{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}}}}}},
                     "km.json"));
  const auto too_big = coverage::check_grid_cells(scene, 0.02);
  ASSERT_TRUE(too_big.has_value());
  EXPECT_EQ(too_big->room, 1u);
  EXPECT_NEAR(too_big->area_m2, 1e6, 1.0);
  EXPECT_GT(too_big->room_cells, 2.4e9);
  EXPECT_THROW(coverage::coverage_grid(scene, {}, {}, 0.02), std::length_error);
  // At 20 cm it is 25 million cells: within the limit.
  EXPECT_FALSE(coverage::check_grid_cells(scene, 0.2).has_value());
}

}  // namespace
}  // namespace sappo::test
