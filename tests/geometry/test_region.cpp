// Region arithmetic and rasterisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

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
  EXPECT_NEAR(annular_sector({0, 0}, 1.0, r, 0.3, 2 * kPi, kPi / 360).area(), kPi * (r * r - 1),
              1e-8 * kPi * (r * r - 1));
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

// from_simple_paths skips Clipper's strictly-simple pass: on sectors of every shape (what
// annular_sector gives it), and on simple rings with collinear runs, its points must be
// from_paths' (SimplifyPolygons') own, one for one, in order.
TEST(Region, FromSimplePathsGivesSimplifyPolygonsPoints) {
  std::uint64_t state = 12345;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int t = 0; t < 600; ++t) {
    std::vector<FixedPath> paths;
    if (t % 3 != 2) {
      // A covered region's sector, as annular_sector draws it: tiny, whole, thin, far.
      const double r_in = t % 7 == 0 ? 0.0 : uniform(0.0, t % 5 == 0 ? 0.002 : 0.5);
      const Vec2 c{uniform(-300, 300), uniform(-300, 300)};
      const double start = uniform(0, 6.3), sweep = t % 11 == 0 ? 2.0 * kPi : uniform(0.01, 6.3);
      const double r_out = r_in + uniform(0.001, 15.0);
      // The ring annular_sector draws (equal-area chords of at most 0.5°), built here again.
      const bool full = sweep >= 2.0 * kPi - 1e-12;
      const int n = static_cast<int>(std::ceil(sweep / (0.5 * kPi / 180.0) - 1e-9));
      const double step = sweep / n, scale = std::sqrt(step / std::sin(step));
      auto arc = [&](double r, bool reverse) {
        Ring pts;
        for (int k = 0; k < (full ? n : n + 1); ++k) {
          const int i = reverse ? (full ? (n - k) % n : n - k) : k;
          pts.push_back({c.x + r * scale * std::cos(start + step * i), c.y + r * scale * std::sin(start + step * i)});
        }
        return pts;
      };
      auto fixed = [](const Ring& ring) {
        FixedPath path;
        for (const auto& v : ring) {
          const auto q = to_fixed(v);
          if (path.empty() || !(path.back() == q)) path.push_back(q);
        }
        while (path.size() > 1 && path.front() == path.back()) path.pop_back();
        return path;
      };
      if (full) {
        paths.push_back(fixed(arc(r_out, false)));
        if (r_in > 0.0) paths.push_back(fixed(arc(r_in, true)));
      } else {
        Ring ring = arc(r_out, false);
        if (r_in > 0.0) {
          const Ring inner = arc(r_in, true);
          ring.insert(ring.end(), inner.begin(), inner.end());
        } else {
          ring.push_back(c);
        }
        paths.push_back(fixed(ring));
      }
      EXPECT_TRUE(annular_sector(c, r_in, r_out, start, sweep, 0.5 * kPi / 180.0).paths() ==
                  Region::from_paths(paths).paths())
          << "case " << t;
    } else {
      // A simple ring with collinear runs: a staircase of unit steps, some split in two.
      Ring ring;
      const int steps = 2 + t % 9;
      for (int k = 0; k < steps; ++k) {
        ring.push_back({static_cast<double>(k), static_cast<double>(k)});
        if (k % 2) ring.push_back({k + 0.5, static_cast<double>(k)});
        ring.push_back({k + 1.0, static_cast<double>(k)});
      }
      ring.push_back({static_cast<double>(steps), static_cast<double>(steps)});
      ring.push_back({0.0, static_cast<double>(steps)});
      FixedPath path;
      for (const auto& v : ring) path.push_back(to_fixed(v));
      paths.push_back(path);
    }
    const Region fast = Region::from_simple_paths(paths), strict = Region::from_paths(paths);
    EXPECT_TRUE(fast.paths() == strict.paths()) << "case " << t;
  }
}

}  // namespace
}  // namespace sappo::geometry
