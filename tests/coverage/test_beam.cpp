// The beam link model's regions (SPEC §14) against things the engine did not compute: a fine
// polar integration of the margin evaluated here from its definition (J1 by the standard
// library's cyl_bessel_j, angles by acos), the sector's own annular sectors through the same
// polar machinery (a brick-wall margin), and monotonicity properties.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sappo/coverage/hearing.hpp"
#include "sappo/coverage/scene.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using coverage::Scene;
using nlohmann::json;

constexpr double kPi = geometry::kPi;
constexpr double kDeg = kPi / 180.0;

// One 12 × 12 m room, robot radius 0, a beacon in the middle of the south wall facing north.
json room_doc(json system, json obstacles = json::array()) {
  system["robot_radius_m"] = 0.0;
  return {
      {"format", "sappo-floorplan"},
      {"version", 1},
      {"rooms",
       json::array(
           {{{"id", "r"}, {"polygon", {{0, 0}, {12, 0}, {12, 12}, {0, 12}}}, {"obstacles", std::move(obstacles)}}})},
      {"system", std::move(system)}};
}

json beacon_at(double x, double y, double yaw, json extra = json::object()) {
  json b = {{"id", "B"}, {"room", "r"}, {"x", x}, {"y", y}, {"yaw_deg", yaw}};
  for (auto it = extra.begin(); it != extra.end(); ++it) b[it.key()] = it.value();
  return json::array({b});
}

// SPEC §14 from its text, independently of the engine and of the core's series.
struct Definition {
  double k_a, floor_db, alpha, r0, delta_t, tilt, dz;
  int receivers;
  double gain(double theta) const {
    if (theta >= kPi / 2) return floor_db;  // the piston's back half-space
    const double x = k_a * std::sin(theta);
    if (x >= 3.8317059702075123) return floor_db;
    const double d = x < 1e-9 ? 1.0 : 2.0 * std::cyl_bessel_j(1.0, x) / x;
    return std::max(floor_db, 20.0 * std::log10(std::fabs(d)));
  }
  // Margin at horizontal distance d and bearing beta relative to the yaw.
  double margin(double d, double beta) const {
    const double s = std::hypot(d, dz);
    const double eps = std::atan2(dz, d);
    double best_r = 1e9;
    for (int i = 0; i < receivers; ++i) {
      const double psi = (i - (receivers - 1) / 2.0) * 22.5 * kDeg;
      const double c = std::cos(tilt) * std::cos(eps) * std::cos(beta - psi) + std::sin(tilt) * std::sin(eps);
      best_r = std::min(best_r, std::acos(std::clamp(c, -1.0, 1.0)));
    }
    const double theta_t = std::acos(std::cos(eps) * std::cos(delta_t));
    return 20.0 * std::log10(r0 / s) + alpha * (r0 - s) + gain(theta_t) + gain(best_r);
  }
};

Definition definition_of(const coverage::HearingGeometry& g, int ring_sides, double tilt_deg) {
  const auto& l = g.beam;
  return {
      l.k_a,      l.floor_db, l.absorption_db_m, l.r0_m, kPi / ring_sides, tilt_deg * kDeg, g.beacon_z - g.emitter_z,
      l.receivers};
}

// The heard area of a beacon at (6, 0) facing north in the 12 × 12 room, by the midpoint rule in
// bearing and distance, each ray stopped at the walls.
double integrated_area(const Definition& def, int bearings, int steps_per_m) {
  double area = 0.0;
  const double db = kPi / bearings;
  for (int i = 0; i < bearings; ++i) {
    const double phi = (i + 0.5) * db;  // absolute direction, 0 (east) to π (west)
    const double c = std::cos(phi), s = std::sin(phi);
    double wall = 12.0 / s;
    if (c > 1e-12) wall = std::min(wall, 6.0 / c);
    if (c < -1e-12) wall = std::min(wall, -6.0 / c);
    const int n = static_cast<int>(std::ceil(wall * steps_per_m));
    const double dr = wall / n;
    for (int k = 0; k < n; ++k) {
      const double r = (k + 0.5) * dr;
      if (def.margin(r, phi - kPi / 2) >= 0.0) area += r * dr * db;
    }
  }
  return area;
}

struct Case {
  const char* name;
  json system;
  json beacon;
};

class OpenRoom : public ::testing::TestWithParam<Case> {};

TEST_P(OpenRoom, HeardAreaAgreesWithAFinePolarIntegrationWithinATenthOfAPercent) {
  json system = GetParam().system;
  system["hearing_model"] = "beam";
  const auto plan = plan_from_json(room_doc(system));
  const auto beacons = beacons_from_json(beacon_at(6, 0, 90, GetParam().beacon), plan);
  const Scene scene(plan);
  const double engine = scene.covered_region(beacons[0]).area();
  const auto g = coverage::hearing_geometry(beacons[0], plan.system);
  const double reference = integrated_area(definition_of(g, plan.system.ring_sides, beacons[0].tilt_deg), 900, 250);
  EXPECT_NEAR(engine, reference, 1e-3 * reference) << GetParam().name;
  std::cout << GetParam().name << ": engine " << engine << " m², integration " << reference << " m², relative "
            << (engine - reference) / reference << "\n";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, OpenRoom,
    ::testing::Values(Case{"defaults", json::object(), json::object()},
                      Case{"deep floor", {{"beam_floor_db", -35.0}}, json::object()},
                      Case{"tilted half circle", json::object(), {{"tilt_deg", 10.0}, {"arc_deg", 180.0}}},
                      Case{"short R0, hot and dry",
                           {{"beam_r0_m", 5.0}, {"temperature_c", 35.0}, {"humidity_pct", 10.0}},
                           json::object()},
                      Case{"beacon below the emitter", {{"emitter_height_m", 2.2}}, {{"arc_deg", 45.0}}}),
    [](const auto& param_info) {
      std::string s = param_info.param.name;
      for (auto& c : s) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return s;
    });

TEST(BeamModel, DefaultsPredictNoBlindZoneAndTheSpecsFarRanges) {
  const auto plan = plan_from_json(room_doc({{"hearing_model", "beam"}}));
  const auto beacons = beacons_from_json(beacon_at(6, 0, 90), plan);
  const auto g = coverage::hearing_geometry(beacons[0], plan.system);
  EXPECT_EQ(g.d_min, 0.0);  // SPEC §14: the floor stays inside the short path's margin
  EXPECT_NEAR(g.beam.r0_m, 10.44, 0.01);
  // Far range straight ahead and on an outer receiver's axis: where the margin crosses 0.
  auto far = [&](double bearing) {
    double lo = 1.0, hi = g.beam.r0_m;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (coverage::beam_margin_db(g, mid, bearing) >= 0.0 ? lo : hi) = mid;
    }
    return lo;
  };
  EXPECT_NEAR(far(0.0), 9.29, 0.01);
  EXPECT_NEAR(far(33.75 * kDeg), 9.69, 0.01);
  // The heard region's own reach is the farthest of them.
  // (to the bearing grid's resolution: 33.75° lies between two bearings of 0.5°).
  EXPECT_NEAR(g.d_max, far(33.75 * kDeg), 1e-3);
  EXPECT_LE(g.d_max, far(33.75 * kDeg) + 1e-9);
  // A deeper floor brings back deafness at the foot.
  auto deep = plan_from_json(room_doc({{"hearing_model", "beam"}, {"beam_floor_db", -35.0}}));
  const auto gd = coverage::hearing_geometry(beacons[0], deep.system);
  EXPECT_GT(gd.d_min, 0.05);
  EXPECT_LT(gd.d_min, 0.5);
  EXPECT_FALSE(Scene(deep).hears(beacons[0], {6.0, gd.d_min * 0.5}));
  EXPECT_TRUE(Scene(deep).hears(beacons[0], {6.0, 2.0}));
}

// A brick-wall margin (+1 inside SPEC §3's annular sector, −1 outside) through the polar
// profile gives back the sector's area: the chords on equal-area radii are the sector's own.
TEST(BeamModel, BrickWallMarginReproducesTheSectorsAreas) {
  for (const double arc : {22.5, 45.0, 67.5, 90.0, 180.0, 360.0}) {
    for (const double emitter : {1.70, 1.45, 1.0}) {
      geometry::SystemParams system;
      system.emitter_height_m = emitter;
      geometry::Beacon b;
      b.x = 1.0;
      b.y = 2.0;
      b.z = 1.70;
      b.yaw_deg = 30.0;
      b.arc_deg = arc;
      b.cone_deg = 30.0;
      b.range_m = 9.0;
      const auto g = coverage::hearing_geometry(b, system);
      ASSERT_EQ(g.model, coverage::HearingModel::sector);
      // The grid of bearings must hold the arc's ends for an exact reproduction: 0.5° holds
      // ±45° and ±90°, 0.25° also ±11.25° and ±33.75°.
      const double step = std::fmod(arc / 2.0, 0.5) == 0.0 ? 0.5 * kDeg : 0.25 * kDeg;
      const auto profile = coverage::polar_profile(
          [&](double d, double bearing) {
            const double t = g.yaw_rad + bearing;
            return coverage::heard_ignoring_sight(g, g.position + d * geometry::Vec2{std::cos(t), std::sin(t)}) ? 1.0
                                                                                                                : -1.0;
          },
          g.d_max, step);
      const double polar = coverage::profile_region(profile, g.position, g.yaw_rad).area();
      const double sector =
          geometry::annular_sector(g.position, g.d_min, g.d_max, g.yaw_rad - g.arc_rad / 2, g.arc_rad, step).area();
      const double exact = 0.5 * std::min(arc * kDeg, 2 * kPi) * (g.d_max * g.d_max - g.d_min * g.d_min);
      EXPECT_NEAR(polar, sector, 1e-6 * sector) << arc << "° at emitter " << emitter;
      EXPECT_NEAR(polar, exact, 1e-5 * exact) << arc << "° at emitter " << emitter;
    }
  }
}

double area_outside(const geometry::Region& a, const geometry::Region& b) { return difference(a, b).area(); }

TEST(BeamModel, RaisingR0NeverShrinksARegion) {
  json obstacles = json::array({{{"polygon", {{5, 4}, {7, 4}, {7, 5}, {5, 5}}}, {"height_m", 1.6}}});
  geometry::Region last;
  for (const double r0 : {3.0, 6.0, 9.0, 10.5, 12.0, 15.0}) {
    const auto plan = plan_from_json(room_doc({{"hearing_model", "beam"}, {"beam_r0_m", r0}}, obstacles));
    const auto beacons = beacons_from_json(beacon_at(6, 0, 90), plan);
    const auto region = Scene(plan).covered_region(beacons[0]);
    // Chords of one profile may cut a hair inside another's at bearings only one refined.
    EXPECT_LT(area_outside(last, region), 1e-3) << "R0 " << r0;
    EXPECT_GT(region.area(), last.area()) << "R0 " << r0;
    last = region;
  }
}

TEST(BeamModel, ATallerObstacleNeverEnlargesARegion) {
  geometry::Region last;
  bool first = true;
  for (const double top : {1.0, 1.5, 1.6, 1.69, 2.0, 3.0}) {
    json obstacles = json::array({{{"polygon", {{5, 3}, {7, 3}, {7, 4}, {5, 4}}}, {"height_m", top}}});
    const auto plan = plan_from_json(room_doc({{"hearing_model", "beam"}}, obstacles));
    const auto beacons = beacons_from_json(beacon_at(6, 0, 90), plan);
    const auto region = Scene(plan).covered_region(beacons[0]);
    if (!first) {
      EXPECT_LT(area_outside(region, last), 1e-6) << "top " << top;
    }
    first = false;
    last = region;
  }
}

TEST(BeamModel, MirroredBeaconsHearMirroredRegions) {
  const auto plan = plan_from_json(room_doc({{"hearing_model", "beam"}}));
  const auto left = beacons_from_json(beacon_at(0, 5, 10), plan);
  const auto right = beacons_from_json(beacon_at(12, 5, 170), plan);
  const Scene scene(plan);
  const auto a = scene.covered_region(left[0]), b = scene.covered_region(right[0]);
  EXPECT_NEAR(a.area(), b.area(), 1e-4 * a.area());
  for (const geometry::Vec2 p : {geometry::Vec2{3, 7}, {9, 1}, {0.3, 5.1}, {8, 11}}) {
    EXPECT_EQ(scene.hears(left[0], p), scene.hears(right[0], {12 - p.x, p.y})) << p.x << "," << p.y;
  }
}

TEST(BeamModel, SectorStaysTheDefaultAndTheFloorPlanSaysWhichModel) {
  EXPECT_EQ(plan_from_json(room_doc(json::object())).system.hearing_model, geometry::HearingModel::sector);
  EXPECT_THROW(plan_from_json(room_doc({{"hearing_model", "cone"}})), std::exception);
  EXPECT_THROW(plan_from_json(room_doc({{"beam_floor_db", 3.0}})), std::exception);
  EXPECT_THROW(plan_from_json(room_doc({{"beam_r0_m", -1.0}})), std::exception);
  EXPECT_THROW(plan_from_json(room_doc({{"absorption_db_per_m", -0.5}})), std::exception);
  EXPECT_THROW(plan_from_json(room_doc({{"beam_piston_radius_m", 0.0}})), std::exception);
}

}  // namespace
}  // namespace sappo::test
