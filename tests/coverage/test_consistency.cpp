// The exact covered regions against the definition evaluated point by point (SPEC §3).
#include <gtest/gtest.h>

#include "sappo/coverage/coverage.hpp"
#include "random.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using coverage::Scene;
using geometry::from_fixed;

// Arcs are chords at most 0.5° apart on an equal-area radius: the boundary moves by less than
// r·δ²/8 ≈ 0.09 mm at 9 m. Points this close to a region's boundary may go either way.
constexpr double kBoundaryBand_m = 1e-3;

double distance_to_boundary(const geometry::Region& region, Vec2 p) {
  double best = 1e300;
  for (const auto& path : region.paths()) {
    for (std::size_t i = 0, n = path.size(); i < n; ++i) {
      best = std::min(best, geometry::distance_to_segment(p, {from_fixed(path[i]), from_fixed(path[(i + 1) % n])}));
    }
  }
  return best;
}

void check_plan(const FloorPlan& plan, const std::vector<Beacon>& beacons, int samples) {
  const Scene scene(plan);
  const geometry::Box box = scene.bounds();
  PortableRandom rng(12345);  // the same sample points with every standard library
  for (const auto& beacon : beacons) {
    const geometry::Region region = scene.covered_region(beacon);
    int heard = 0, mismatches = 0;
    for (int k = 0; k < samples; ++k) {
      const Vec2 p{rng.uniform(box.min.x, box.max.x), rng.uniform(box.min.y, box.max.y)};
      const bool exact = region.contains(p);
      const bool direct = scene.hears(beacon, p);
      heard += direct;
      if (exact != direct && distance_to_boundary(region, p) > kBoundaryBand_m) {
        ++mismatches;
        ADD_FAILURE() << beacon.id << " at (" << p.x << ", " << p.y << "): region says " << exact
                      << ", ray casting says " << direct;
      }
    }
    EXPECT_EQ(mismatches, 0) << beacon.id;
    EXPECT_GT(heard, 0) << beacon.id << " hears none of the samples";
  }
}

TEST(Consistency, ExampleHouseRegionsMatchRayCasting) {
  const FloorPlan house = example_house();
  check_plan(house, example_beacons(house), 4000);
}

TEST(Consistency, RotatedHouseRegionsMatchRayCasting) {
  const FloorPlan house = example_house();
  const Motion m{37.0, true, {5.0, -2.0}};
  const FloorPlan turned = moved(house, m);
  check_plan(turned, moved(example_beacons(house), m, turned), 2000);
}

TEST(Consistency, PointCoverageAgreesWithTheGridAtCellCentres) {
  // coverage_at() evaluates SPEC §3 at a point by ray casting; the grid evaluates it at cell
  // centres from the exact regions. They may differ only within a hair of a region's edge.
  const FloorPlan house = example_house();
  const auto beacons = example_beacons(house);
  const Scene scene(house);
  const auto exact = coverage::exact_coverage(scene, beacons);
  const auto grid = coverage::coverage_grid(scene, beacons, exact.beacon_regions, 0.02);
  int compared = 0, localizable = 0, mismatches = 0;
  for (int j = 0; j < grid.grid.ny; j += 5) {
    for (int i = 0; i < grid.grid.nx; i += 5) {
      const auto cell = grid.at(grid.grid.index(i, j));
      if (cell.room < 0) continue;
      const auto at = coverage::coverage_at(scene, beacons, grid.grid.centre(i, j));
      const bool by_grid = cell.localizable && cell.navigable;
      ++compared;
      localizable += at.localizable;
      mismatches += at.localizable != by_grid || at.count != cell.count;
    }
  }
  EXPECT_GT(compared, 3000);
  EXPECT_GT(localizable, compared / 4);
  EXPECT_LE(mismatches, compared / 500) << mismatches << " of " << compared;
}

}  // namespace
}  // namespace sappo::test
