// Region arithmetic and rasterisation.
#include <gtest/gtest.h>

#include <cmath>

#include "sappo/coverage/grid.hpp"
#include "sappo/geometry/region.hpp"

namespace sappo::geometry {
namespace {

Region square(double x0, double y0, double side) {
  return Region::from_ring({{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}});
}

TEST(Region, EitherOrientationGivesTheSameArea) {
  const Ring ccw{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  const Ring cw(ccw.rbegin(), ccw.rend());
  EXPECT_DOUBLE_EQ(Region::from_ring(ccw).area(), 2.0);
  EXPECT_DOUBLE_EQ(Region::from_ring(cw).area(), 2.0);
}

TEST(Region, BooleansOnSharedEdgesAreExact) {
  const Region a = square(0, 0, 1), b = square(1, 0, 1);  // touching along x = 1
  EXPECT_DOUBLE_EQ(union_of(a, b).area(), 2.0);
  EXPECT_DOUBLE_EQ(intersection(a, b).area(), 0.0);
  EXPECT_DOUBLE_EQ(difference(union_of(a, b), a).area(), 1.0);
}

TEST(Region, AtLeastCountsOverlaps) {
  const std::vector<Region> r = {square(0, 0, 2), square(1, 0, 2), square(0.5, 0, 1)};
  // Pairwise overlaps: x 1..2 (2 m²) and the small square's 1 m² in the first, sharing 0.5 m².
  EXPECT_NEAR(Region::at_least(r, 1).area(), 6.0, 1e-12);
  EXPECT_NEAR(Region::at_least(r, 2).area(), 2.5, 1e-12);
  EXPECT_NEAR(Region::at_least(r, 3).area(), 0.5, 1e-12);
  EXPECT_TRUE(Region::at_least(r, 4).empty());
}

TEST(Region, SectorsKeepTheirExactArea) {
  // Exact up to rounding the vertices to the 0.1 µm grid (relative 1e-8 at most here).
  const double r = 9.0;
  EXPECT_NEAR(annular_sector({0, 0}, 0.0, r, 0.0, kPi / 2, kPi / 360).area(), kPi * r * r / 4, 1e-8 * kPi * r * r / 4);
  EXPECT_NEAR(annular_sector({3, 4}, 0.0, r, 1.0, 2 * kPi, kPi / 360).area(), kPi * r * r, 1e-8 * kPi * r * r);
  EXPECT_NEAR(annular_sector({0, 0}, 1.0, r, 0.3, kPi / 2, kPi / 360).area(), kPi * (r * r - 1) / 4,
              1e-8 * kPi * (r * r - 1) / 4);
  EXPECT_NEAR(annular_sector({0, 0}, 1.0, r, 0.3, 2 * kPi, kPi / 360).area(), kPi * (r * r - 1), 1e-8 * kPi * (r * r - 1));
}

TEST(Region, HolesSurviveAndContainmentIsExact) {
  const Region donut = difference(square(0, 0, 4), square(1, 1, 2));
  EXPECT_DOUBLE_EQ(donut.area(), 12.0);
  EXPECT_TRUE(donut.contains({0.5, 0.5}));
  EXPECT_FALSE(donut.contains({2, 2}));
  EXPECT_TRUE(donut.contains({1, 2}));  // on the hole's edge
  const auto polys = donut.polygons();
  ASSERT_EQ(polys.size(), 1u);
  EXPECT_EQ(polys[0].holes.size(), 1u);
  EXPECT_GT(signed_area(polys[0].outer), 0);
  EXPECT_LT(signed_area(polys[0].holes[0]), 0);
}

TEST(Region, CapsulesAroundSegments) {
  const Segment s{{0, 0}, {4, 0}};
  const Region c = Region::around_segments(std::span<const Segment>(&s, 1), 0.5);
  EXPECT_NEAR(c.area(), 4.0 + kPi * 0.25, 1e-4);
}

TEST(Grid, RasterCountsMatchAreas) {
  const coverage::GridSpec grid = coverage::grid_covering({{0, 0}, {10, 10}}, 0.02);
  const Region disc = annular_sector({5, 5}, 0.0, 3.0, 0.0, 2 * kPi, kPi / 360);
  const auto mask = coverage::rasterize(disc, grid);
  EXPECT_NEAR(static_cast<double>(mask.count()) * 0.02 * 0.02, kPi * 9.0, 0.01);
  // Adjacent squares share an edge; the half-open rule gives each centre to exactly one.
  const auto left = coverage::rasterize(square(0, 0, 5), grid);
  const auto right = coverage::rasterize(square(5, 0, 5), grid);
  EXPECT_EQ(left.count() + right.count(), 500u * 250u);
}

}  // namespace
}  // namespace sappo::geometry
