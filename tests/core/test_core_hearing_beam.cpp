// The robot's core under the beam link model (SPEC §14), in float as the robot runs it and in
// double as the tool does, against the host's definition (Scene::hears, coverage::
// beam_margin_db) on the random scenes of tests/coverage heard by the beam: with the default
// link and with random links across the floor plan's legal ranges. Two measurements: random
// points of every room (the verdicts, as test_core_hearing does for the sector), and points on
// the host's own boundary {M = 0} found by bisection along random bearings, where the core's
// margin must be within the band (the band as a distance is measured and printed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "core_hearing_support.hpp"
#include "differential.hpp"
#include "sappo/core/beam.hpp"
#include "sappo/coverage/hearing.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/firmware_config/deployment.hpp"

namespace sappo::test {
namespace {

// The core evaluates the link margin M itself (Deployment::link_margin_db) from the header's
// constants (k·a, floor and α in millionths, R0 in micrometres per beacon). Where its verdict
// before line of sight differs from the host's (coverage::heard_ignoring_sight on the rounded
// plan), the host's margin there must be within kBeamBand_dB of 0: the header's rounding of
// the constants moves M by under 0.002 dB, R0 calibrated from the unrounded range and cone
// against the host's from the rounded ones by under 0.001 dB, and float's own error in M is
// about 1e-5 dB (the series' 4e-7 absolute error in 2·J1(x)/x becomes more only where the
// gain is below −68 dB, near a null). 0.01 dB of margin is 4.5 mm of distance at 9 m, where M
// falls by 2.2 dB per metre. Where line of sight alone differs, the sector's band and rate
// hold (the same walls, openings and furniture).
constexpr double kBeamBand_dB = 0.01;

// A random beam link in the floor plan's legal ranges (geometry/src/floorplan.cpp): carrier,
// piston, floor, air, R0 given or calibrated. Log-uniform where the range spans decades. A
// calibrated R0 beyond the header's 4294 m (a deep floor with little absorption: it may
// calibrate to 10^20 m) is refused by `sappo firmware`; such a draw gives beam_r0_m instead.
void draw_beam(Draw& draw, geometry::FloorPlan& plan, const std::vector<geometry::Beacon>& beacons) {
  auto& s = plan.system;
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, draw.uniform(0.0, 1.0)); };
  s.hearing_model = geometry::HearingModel::beam;
  s.beam_frequency_hz = log_uniform(1000.0, 500000.0);
  s.beam_piston_radius_m = log_uniform(1e-4, 0.1);
  s.beam_floor_db = draw.uniform(-200.0, 0.0);
  s.temperature_c = draw.uniform(-40.0, 60.0);
  if (draw.chance(0.7)) s.humidity_pct = draw.uniform(0.0, 100.0);
  if (draw.chance(0.3)) s.absorption_db_per_m = draw.chance(0.2) ? 0.0 : log_uniform(1e-3, 100.0);
  if (draw.chance(0.4)) s.beam_r0_m = log_uniform(0.5, 1000.0);
  for (const auto& b : beacons) {
    if (!s.beam_r0_m && coverage::hearing_geometry(b, s).beam.r0_m > 4000.0) s.beam_r0_m = log_uniform(0.5, 1000.0);
  }
}

struct BeamTally {
  long compared = 0, heard = 0;
  long margin_differences = 0, margin_outside_band = 0;  // before line of sight
  long sight_differences = 0, sight_outside_band = 0;    // line of sight alone
  double worst_margin_db = 0.0;                          // |M| of the worst margin difference
};

template <class Dep>
void compare_beam(const GeneratedScene& s, const coverage::Scene& scene, const std::vector<geometry::Beacon>& beacons,
                  const Dep& dep, Draw& draw, BeamTally& t, const char* kind) {
  using T = decltype(dep.beacon(0).z_m);
  std::vector<coverage::HearingGeometry> geometries;
  for (const auto& b : beacons) geometries.push_back(coverage::hearing_geometry(b, scene.system()));
  std::vector<std::unique_ptr<geometry::Region>> regions(beacons.size());  // when a sight verdict differs
  for (std::size_t r = 0; r < s.plan.rooms.size(); ++r) {
    const auto& ring = s.plan.rooms[r].polygon;
    const auto box = geometry::bounds_of(ring);
    for (int k = 0; k < 400; ++k) {
      const geometry::Vec2 p{draw.uniform(box.min.x, box.max.x), draw.uniform(box.min.y, box.max.y)};
      if (!geometry::point_in_ring(ring, p)) continue;
      const core::Vec2<T> q{static_cast<T>(p.x), static_cast<T>(p.y)};
      for (std::size_t b = 0; b < beacons.size(); ++b) {
        const int i = static_cast<int>(b);
        const bool host = scene.hears(beacons[b], p);
        const bool robot = dep.hears(i, q);
        ++t.compared;
        t.heard += host;
        if (host == robot) continue;
        const bool host_link = coverage::heard_ignoring_sight(geometries[b], p);
        if (host_link != dep.heard_ignoring_sight(i, q)) {
          const geometry::Vec2 v = p - beacons[b].position();
          const double bearing = std::remainder(std::atan2(v.y, v.x) - geometries[b].yaw_rad, 2.0 * geometry::kPi);
          const double margin = std::abs(coverage::beam_margin_db(geometries[b], geometry::norm(v), bearing));
          ++t.margin_differences;
          if (margin <= kBeamBand_dB) {
            t.worst_margin_db = std::max(t.worst_margin_db, margin);
            continue;
          }
          if (++t.margin_outside_band <= 5) {
            std::cout << kind << ": scene " << s.seed << ", " << beacons[b].id << " at (" << p.x << ", " << p.y
                      << "): the host's margin is " << margin << " dB, yet the core's link verdict differs\n";
          }
          continue;
        }
        ++t.sight_differences;
        if (!regions[b]) regions[b] = std::make_unique<geometry::Region>(scene.covered_region(beacons[b]));
        if (edge_distance(*regions[b], p) <= kBand_m) continue;
        if (++t.sight_outside_band <= 5) {
          std::cout << kind << ": scene " << s.seed << ", " << beacons[b].id << " at (" << p.x << ", " << p.y
                    << "): line of sight differs " << edge_distance(*regions[b], p) * 1000 << " mm from the edge\n";
        }
      }
    }
  }
}

// On the host's boundary: along random bearings from each beacon, every crossing of its
// margin through 0 (256 samples out to the farthest distance heard, each change of sign
// bisected to 1e-10 m; a crossing may be a jump, where a receiver's gain drops to the floor at
// 90° off its axis). The core's own crossing, bisected within kWindow_m of it, must lie within
// kBeamBand_m: float moves it by some micrometres; the header's rounding more: its R0 is
// calibrated from the plan's range_m, the host's here from the range rounded to the
// millimetre, 0.5 mm at most, which moves a calibrated R0 and so a far boundary by about as
// much (measured: up to 0.45 mm, scene 1026). Also the core's margin on the host's boundary,
// where that is a root, not a jump: within kBeamBand_dB.
constexpr double kBeamBand_m = 1e-3;
constexpr double kWindow_m = 5e-3;
constexpr double kDeep_dB = 120.0;

struct BoundaryTally {
  long crossings = 0, outside_band = 0;
  long deep = 0;  // beyond the band in a null deeper than kDeep_dB / 2 (not judged)
  double worst_deep_m = 0.0;
  double worst_m = 0.0;   // between the core's crossing and the host's
  double worst_db = 0.0;  // |core's margin| on the host's boundary (roots only)
};

template <class Dep>
void probe_boundary(const GeneratedScene& s, const std::vector<geometry::Beacon>& beacons,
                    const std::vector<coverage::HearingGeometry>& geometries, const Dep& dep, Draw& draw,
                    BoundaryTally& t, const char* kind) {
  using T = decltype(dep.beacon(0).z_m);
  for (std::size_t b = 0; b < beacons.size(); ++b) {
    const coverage::HearingGeometry& g = geometries[b];
    const double reach = std::min(g.d_max, 60.0) * 1.02;
    if (!(reach > 0.0)) continue;
    const int i = static_cast<int>(b);
    for (int k = 0; k < 12; ++k) {
      const double bearing = draw.uniform(-geometry::kPi, geometry::kPi);
      const geometry::Vec2 u{std::cos(g.yaw_rad + bearing), std::sin(g.yaw_rad + bearing)};
      auto host = [&](double d) { return coverage::beam_margin_db(g, d, bearing); };
      auto core_hears = [&](double d) {
        const geometry::Vec2 p = g.position + d * u;
        return dep.heard_ignoring_sight(i, core::Vec2<T>{static_cast<T>(p.x), static_cast<T>(p.y)});
      };
      double d0 = 0.0, m0 = host(0.0);
      for (int j = 1; j <= 256; ++j) {
        const double d1 = reach * j / 256.0, m1 = host(d1);
        const bool crossed = (m0 >= 0.0) != (m1 >= 0.0);
        const double from = d0;
        d0 = d1;
        const bool heard_lo = m0 >= 0.0;
        m0 = m1;
        if (crossed) {
          double lo = from, hi = d1;
          while (hi - lo > 1e-10) ((host(0.5 * (lo + hi)) >= 0.0) == heard_lo ? lo : hi) = 0.5 * (lo + hi);
          const double at = 0.5 * (lo + hi);
          ++t.crossings;
          // The core's own crossing, within kWindow_m of the host's.
          const double near = std::max(at - kWindow_m, 0.0), far = at + kWindow_m;
          double offset = 1e300;
          const bool heard_near = core_hears(near);
          if (heard_near == (host(near) >= 0.0) && core_hears(far) == (host(far) >= 0.0) &&
              heard_near != core_hears(far)) {
            double clo = near, chi = far;
            while (chi - clo > 1e-9) ((core_hears(0.5 * (clo + chi)) == heard_near) ? clo : chi) = 0.5 * (clo + chi);
            offset = std::abs(0.5 * (clo + chi) - at);
          }
          // Beyond the band only where the gains must cancel more than kDeep_dB of spreading
          // and absorption: at least one end 60 dB down a null's flank, where the float series'
          // 4e-7 no longer gives the gain to 0.01 dB and the boundary runs along the null, a
          // micrometre of geometry moving it by millimetres along the ray. Counted apart.
          const core::beam::Link<double> link{g.beam.k_a, g.beam.floor_db, g.beam.absorption_db_m, g.beam.r0_m};
          if (offset > kBeamBand_m &&
              core::beam::path_margin_db(link, std::hypot(at, g.beacon_z - g.emitter_z)) > kDeep_dB) {
            ++t.deep;
            t.worst_deep_m = std::max(t.worst_deep_m, offset < 1e300 ? offset : kWindow_m);
            continue;
          }
          if (offset <= kBeamBand_m) t.worst_m = std::max(t.worst_m, offset);
          if (offset > kBeamBand_m && ++t.outside_band <= 5) {
            std::cout << kind << ": scene " << s.seed << ", " << beacons[b].id << ", bearing " << bearing
                      << " rad: the core's boundary lies " << (offset < 1e300 ? offset * 1000 : kWindow_m * 1000)
                      << (offset < 1e300 ? "" : "+") << " mm off the host's at " << at << " m (k·a " << g.beam.k_a
                      << ", floor " << g.beam.floor_db << " dB, α " << g.beam.absorption_db_m << " dB/m, R0 "
                      << g.beam.r0_m << " m)\n";
          }
          // A root, not a jump: the host's margin moves by less than 0.1 dB over 0.2 mm.
          if (std::abs(host(at + 1e-4) - host(std::max(at - 1e-4, 0.0))) < 0.1) {
            const geometry::Vec2 p = g.position + at * u;
            const double core_db =
                static_cast<double>(dep.link_margin_db(i, core::Vec2<T>{static_cast<T>(p.x), static_cast<T>(p.y)}));
            t.worst_db = std::max(t.worst_db, std::abs(core_db));
          }
        }
      }
    }
  }
}

TEST(CoreHearing, BeamModelAgreesWithTheHostOnRandomScenesInFloatAndDouble) {
  // Odd seeds hear by the defaults, even ones by a random link (draw_beam).
  BeamTally dbl[2], flt[2];
  BoundaryTally edge_dbl[2], edge_flt[2];
  const char* first_env = std::getenv("SAPPO_DIFFERENTIAL_FIRST");
  const char* count_env = std::getenv("SAPPO_DIFFERENTIAL_SCENES");
  const std::uint64_t first = first_env ? std::strtoull(first_env, nullptr, 10) : 1;
  const std::uint64_t count = count_env ? std::strtoull(count_env, nullptr, 10) : 40;
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    GeneratedScene s = generate_scene(seed);
    const bool random_link = seed % 2 == 0;
    s.plan.system.hearing_model = geometry::HearingModel::beam;
    Draw link_draw(seed * 104729u);
    if (random_link) draw_beam(link_draw, s.plan, s.loaded_beacons);
    Deployments tables;
    ASSERT_TRUE(build_deployments(s.plan, s.loaded_beacons, "scene " + std::to_string(seed), &tables));
    const auto& host = tables.host;
    const auto& robot = tables.robot;
    ASSERT_EQ(host->hearing_model, core::HearingModel::kBeam);
    const coverage::Scene rounded(as_headers(s.plan));
    const auto rounded_beacons = as_headers(s.loaded_beacons);
    Draw draw(seed * 7919u);
    compare_beam(s, rounded, rounded_beacons, *host, draw, dbl[random_link], "double");
    Draw again(seed * 7919u);
    compare_beam(s, rounded, rounded_beacons, *robot, again, flt[random_link], "float");
    std::vector<coverage::HearingGeometry> geometries;
    for (const auto& b : rounded_beacons) geometries.push_back(coverage::hearing_geometry(b, rounded.system()));
    Draw bearings(seed * 15485863u);
    probe_boundary(s, rounded_beacons, geometries, *host, bearings, edge_dbl[random_link], "double");
    Draw same(seed * 15485863u);
    probe_boundary(s, rounded_beacons, geometries, *robot, same, edge_flt[random_link], "float");
  }
  for (int r = 0; r < 2; ++r) {
    for (const BeamTally* t : {&dbl[r], &flt[r]}) {
      EXPECT_EQ(t->margin_outside_band, 0) << "of " << t->compared << (r ? " (random links)" : " (defaults)");
      EXPECT_LE(t->sight_outside_band * kVerdictsPerDifference, t->compared) << t->sight_outside_band;
    }
    for (const BoundaryTally* t : {&edge_dbl[r], &edge_flt[r]}) {
      EXPECT_EQ(t->outside_band, 0) << "of " << t->crossings << " crossings" << (r ? " (random links)" : " (defaults)");
      EXPECT_LE(t->worst_db, kBeamBand_dB) << r;
    }
    EXPECT_GT(edge_dbl[r].crossings, 500) << r;
    EXPECT_LE(edge_flt[r].deep * 200, edge_flt[r].crossings) << "crossings in deep nulls beyond the band";
    std::cout << (r ? "random links: " : "default link: ") << edge_dbl[r].crossings
              << " crossings of the host's boundary; the core's lies within " << edge_dbl[r].worst_m * 1000
              << " mm (double), " << edge_flt[r].worst_m * 1000 << " mm (float) of it, its margin there within "
              << edge_dbl[r].worst_db << " dB (double), " << edge_flt[r].worst_db << " dB (float); beyond "
              << kBeamBand_m * 1000 << " mm: " << edge_dbl[r].outside_band << " and " << edge_flt[r].outside_band
              << "; in nulls deeper than " << kDeep_dB / 2 << " dB (not judged) " << edge_dbl[r].deep << " and "
              << edge_flt[r].deep << ", within " << edge_flt[r].worst_deep_m * 1000 << " mm (float)\n";
    // Enough of both verdicts that the comparison means something.
    EXPECT_GT(dbl[r].heard, dbl[r].compared / 10) << r;
    EXPECT_LT(dbl[r].heard, dbl[r].compared * 9 / 10) << r;
    std::cout << (r ? "random links: " : "default link: ") << dbl[r].compared << " verdicts each, " << dbl[r].heard
              << " heard; the link's verdict differs within " << kBeamBand_dB << " dB at " << dbl[r].margin_differences
              << " (double, worst " << dbl[r].worst_margin_db << " dB), " << flt[r].margin_differences
              << " (float, worst " << flt[r].worst_margin_db << " dB), beyond it at " << dbl[r].margin_outside_band
              << " and " << flt[r].margin_outside_band << "; line of sight alone at " << dbl[r].sight_differences
              << " and " << flt[r].sight_differences << ", beyond 1 mm of an edge " << dbl[r].sight_outside_band
              << " and " << flt[r].sight_outside_band << "\n";
  }
}

}  // namespace
}  // namespace sappo::test
