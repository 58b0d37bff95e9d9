// The robot's own hearing rule (the core's Deployment::hears, in float as the robot runs it and
// in double as the tool does) against the host's definition (Scene::hears) on random scenes:
// the robot must not believe a beacon hears it where the plan says it cannot, or the reverse,
// except within a band around the edge of the heard region.
//
// The robot's header carries millimetres and hundredths of a degree. The rule is compared on
// the geometry as rounded so (band 1 mm: float's own error); what the rounding itself moves
// is measured apart, against the plan as drawn.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>

#include "core_hearing_support.hpp"
#include "differential.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/firmware_config/deployment.hpp"

namespace sappo::test {
namespace {

// What the header's rounding alone changes, against the plan as drawn: a shadow's edge moves
// by the rounding times its lever and a gap between two shadows may open; measured 34 in
// 336 129 here, 642 in 4 995 573 over seeds 100 000-102 999.
constexpr long kVerdictsPerRoundingFlip = 3000;

struct Tally {
  long compared = 0, heard = 0, outside_band = 0;
  double worst_inside_band = 0.0;
};

// Random points of every room; for each, every beacon's verdict by `host(b, p)` and by `robot`.
template <class Robot>
void compare(const GeneratedScene& s, const coverage::Scene& scene, const std::vector<geometry::Beacon>& beacons,
             Robot&& robot_hears, const std::vector<geometry::Region>& regions, Draw& draw, Tally& t,
             const char* kind) {
  for (std::size_t r = 0; r < s.plan.rooms.size(); ++r) {
    const auto& ring = s.plan.rooms[r].polygon;
    const auto box = geometry::bounds_of(ring);
    for (int k = 0; k < 400; ++k) {
      const geometry::Vec2 p{draw.uniform(box.min.x, box.max.x), draw.uniform(box.min.y, box.max.y)};
      if (!geometry::point_in_ring(ring, p)) continue;
      for (std::size_t b = 0; b < beacons.size(); ++b) {
        const bool host = scene.hears(beacons[b], p);
        const bool robot = robot_hears(static_cast<int>(b), p);
        ++t.compared;
        t.heard += host;
        if (host == robot) continue;
        const double edge = edge_distance(regions[b], p);
        if (edge <= kBand_m) {
          t.worst_inside_band = std::max(t.worst_inside_band, edge);
          continue;
        }
        ++t.outside_band;
        if (t.outside_band <= 5) {
          std::cout << kind << ": scene " << s.seed << ", " << beacons[b].id << " at (" << p.x << ", " << p.y
                    << "): the plan says " << (host ? "heard" : "deaf") << ", the robot's core "
                    << (robot ? "heard" : "deaf") << ", " << edge * 1000 << " mm from the region's edge\n";
        }
      }
    }
  }
}

template <class Dep>
auto core_of(const Dep& dep) {
  return [&dep](int b, geometry::Vec2 p) {
    using T = decltype(dep.beacon(0).z_m);
    return dep.hears(b, core::Vec2<T>{static_cast<T>(p.x), static_cast<T>(p.y)});
  };
}

TEST(CoreHearing, AgreesWithTheDefinitionOnRandomScenesInFloatAndDouble) {
  Tally dbl, flt, rounding;
  int scenes = 0;
  // CI: seeds 1..200. The long run: SAPPO_DIFFERENTIAL_FIRST and SAPPO_DIFFERENTIAL_SCENES.
  const char* first_env = std::getenv("SAPPO_DIFFERENTIAL_FIRST");
  const char* count_env = std::getenv("SAPPO_DIFFERENTIAL_SCENES");
  const std::uint64_t first = first_env ? std::strtoull(first_env, nullptr, 10) : 1;
  const std::uint64_t count = count_env ? std::strtoull(count_env, nullptr, 10) : 200;
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    const GeneratedScene s = generate_scene(seed);
    Deployments tables;
    ASSERT_TRUE(build_deployments(s.plan, s.loaded_beacons, "scene " + std::to_string(seed), &tables));
    const auto& host = tables.host;
    const auto& robot = tables.robot;
    const coverage::Scene rounded(as_headers(s.plan));
    const auto rounded_beacons = as_headers(s.loaded_beacons);
    std::vector<geometry::Region> regions;
    for (const auto& b : rounded_beacons) regions.push_back(rounded.covered_region(b));
    Draw draw(seed * 7919u);
    compare(s, rounded, rounded_beacons, core_of(*host), regions, draw, dbl, "double");
    Draw again(seed * 7919u);
    compare(s, rounded, rounded_beacons, core_of(*robot), regions, again, flt, "float");
    ++scenes;
    // What the millimetres alone change: the plan as drawn against the plan as rounded.
    const coverage::Scene drawn(s.plan);
    std::vector<geometry::Region> drawn_regions;
    for (const auto& b : s.loaded_beacons) drawn_regions.push_back(drawn.covered_region(b));
    Draw third(seed * 7919u);
    for (std::size_t r = 0; r < s.plan.rooms.size(); ++r) {
      const auto& ring = s.plan.rooms[r].polygon;
      const auto box = geometry::bounds_of(ring);
      for (int k = 0; k < 400; ++k) {
        const geometry::Vec2 p{third.uniform(box.min.x, box.max.x), third.uniform(box.min.y, box.max.y)};
        if (!geometry::point_in_ring(ring, p)) continue;
        for (std::size_t b = 0; b < s.loaded_beacons.size(); ++b) {
          ++rounding.compared;
          if (drawn.hears(s.loaded_beacons[b], p) == rounded.hears(rounded_beacons[b], p)) continue;
          ++rounding.heard;  // here: verdicts the rounding flips
          rounding.worst_inside_band = std::max(rounding.worst_inside_band, edge_distance(drawn_regions[b], p));
        }
      }
    }
  }
  EXPECT_LE(dbl.outside_band * kVerdictsPerDifference, dbl.compared) << dbl.outside_band << " of " << dbl.compared;
  EXPECT_LE(flt.outside_band * kVerdictsPerDifference, flt.compared) << flt.outside_band << " of " << flt.compared;
  // Enough of both verdicts that the comparison means something.
  EXPECT_GT(dbl.heard, dbl.compared / 5);
  EXPECT_LT(dbl.heard, dbl.compared * 4 / 5);
  EXPECT_LE(rounding.heard * kVerdictsPerRoundingFlip, rounding.compared)
      << rounding.heard << " of " << rounding.compared;
  std::cout << scenes << " scenes, " << dbl.compared << " verdicts each; differing within the band: worst "
            << dbl.worst_inside_band * 1000 << " mm (double), " << flt.worst_inside_band * 1000
            << " mm (float); beyond it " << dbl.outside_band << " (double), " << flt.outside_band
            << " (float); rounding to the header flips " << rounding.heard << " of " << rounding.compared
            << ", the farthest " << rounding.worst_inside_band * 1000 << " mm from the edge\n";
}

}  // namespace
}  // namespace sappo::test
