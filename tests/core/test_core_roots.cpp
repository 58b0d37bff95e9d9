// The Localizer's geometry: noiseless flights give the true position, noisy ones the
// Cramér-Rao accuracy, the mirror root is told apart by the rooms, the arcs and the evidence,
// and bad readings and setups have their status.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "localizer_support.hpp"

namespace sappo::core {
namespace {

using namespace localizer_test;

TEST(Localizer, NoiselessFlightsGiveTheTruePositionFor2And3And4Beacons) {
  const auto s = seed_room<double>();
  const std::vector<std::vector<int>> sets = {{0, 1}, {0, 2}, {0, 1, 2}, {1, 2, 3}, {0, 1, 2, 3}};
  for (const auto& set : sets) {
    for (const Vec2<double> p : {Vec2<double>{3.0, 2.0}, Vec2<double>{6.5, 1.2}, Vec2<double>{8.0, 3.3}}) {
      Localizer<double> loc(s.deployment, at_once<double>());
      const auto fix = run(loc, s.readings(set, p.x, p.y));
      ASSERT_TRUE(fix.usable()) << set.size() << " beacons at " << p.x << ", " << p.y;
      EXPECT_EQ(fix.status, FixStatus::kOk);
      EXPECT_NEAR(fix.position.x, p.x, 1e-6);
      EXPECT_NEAR(fix.position.y, p.y, 1e-6);
      EXPECT_EQ(fix.used, static_cast<int>(set.size()));
      EXPECT_EQ(fix.room, 0);
      EXPECT_GT(fix.hdop, 0.5);
      EXPECT_LT(fix.final_cost, 1e-9);
    }
  }
}

TEST(Localizer, FloatOnTheRobotKeepsASubMillimetreFix) {
  const auto s = seed_room<float>();
  Localizer<float> loc(s.deployment, at_once<float>());
  for (const auto& set : std::vector<std::vector<int>>{{0, 1}, {0, 1, 2, 3}}) {
    const auto fix = run(loc, s.readings(set, 4.2, 2.9));
    ASSERT_TRUE(fix.usable());
    EXPECT_NEAR(fix.position.x, 4.2f, 2e-4f);
    EXPECT_NEAR(fix.position.y, 2.9f, 2e-4f);
  }
}

// SPEC §3's HDOP and the exact Cramér-Rao bound of this measurement model (the noise is on the
// transducer slant, whose sensitivity to the position is its horizontal part over itself).
struct Bounds {
  double hdop_spec;
  double crb_m;
};
Bounds bounds(const Bench<double>& s, const std::vector<int>& set, Vec2<double> p, double sigma) {
  Sym2<double> spec, exact;
  for (int b : set) {
    const auto& site = s.deployment.beacon(b);
    const Vec2<double> d = p - site.position_m;
    const double dh = site.z_m - s.deployment.emitter_z_m;
    const double dist = norm(d);
    const double slant = std::hypot(dist, dh);
    spec.xx += d.x * d.x / (slant * slant);
    spec.xy += d.x * d.y / (slant * slant);
    spec.yy += d.y * d.y / (slant * slant);
    const double h = dist - s.deployment.ring.mean_projected_apothem() - s.deployment.receivers.apothem();
    const double k = h / std::hypot(h, dh) / dist;
    exact.xx += k * k * d.x * d.x;
    exact.xy += k * k * d.x * d.y;
    exact.yy += k * k * d.y * d.y;
  }
  Sym2<double> inv_spec, inv_exact;
  spec.invert(&inv_spec);
  exact.invert(&inv_exact);
  return {std::sqrt(inv_spec.trace()), sigma * std::sqrt(inv_exact.trace())};
}

TEST(Localizer, RmseOf10000NoisyFixesIsWithin10PercentOfTheCramerRaoBound) {
  const auto s = seed_room<double>();
  const double sigma = 0.0086;  // 25 µs at 343 m/s
  const double c = speed_of_sound(20.0);
  LocalizerOptions<double> options = at_once<double>();
  options.sigma_range_m = sigma;
  options.max_speed_mps = 0;  // independent trials: no gating against the previous one
  PortableRandom rng(20240601);
  struct Case {
    std::vector<int> set;
    Vec2<double> p;
  };
  const std::vector<Case> cases = {{{0, 2}, {5.0, 2.5}},    {{0, 1}, {4.0, 2.25}},       {{0, 1, 2}, {3.0, 1.5}},
                                   {{1, 2, 3}, {6.0, 2.0}}, {{0, 1, 2, 3}, {5.0, 2.25}}, {{0, 1, 2, 3}, {2.5, 3.0}}};
  for (const auto& k : cases) {
    const Bounds b = bounds(s, k.set, k.p, sigma);
    ASSERT_LE(b.hdop_spec, 2.5) << "pick points that SPEC §3 calls localizable";
    Localizer<double> loc(s.deployment, options);
    double sum2 = 0;
    const int trials = 10000;
    for (int t = 0; t < trials; ++t) {
      auto r = s.readings(k.set, k.p.x, k.p.y);
      for (auto& reading : r) reading.tof_us += rng.normal(0.0, sigma) / c * 1e6;
      loc.reset();
      const auto fix = run(loc, r);
      ASSERT_TRUE(fix.usable()) << "trial " << t;
      sum2 += squared_norm(fix.position - k.p);
    }
    const double rmse = std::sqrt(sum2 / trials);
    std::printf("%zu beacons at (%.2f, %.2f): HDOP %.2f, RMSE %.2f mm, bound %.2f mm, ratio %.3f\n", k.set.size(),
                k.p.x, k.p.y, b.hdop_spec, rmse * 1e3, b.crb_m * 1e3, rmse / b.crb_m);
    EXPECT_NEAR(rmse / b.crb_m, 1.0, 0.10)
        << k.set.size() << " beacons at (" << k.p.x << ", " << k.p.y << "): RMSE " << rmse * 1e3 << " mm, bound "
        << b.crb_m * 1e3 << " mm, HDOP·σ " << b.hdop_spec * sigma * 1e3 << " mm";
    EXPECT_NEAR(b.crb_m / (b.hdop_spec * sigma), 1.0, 0.05);  // SPEC's HDOP is that bound
  }
}

TEST(Localizer, MirrorRootOutsideTheRoomIsRejected) {
  const auto s = posts();
  Localizer<double> loc(s.deployment, at_once<double>());
  const auto fix = run(loc, s.readings({0, 1}, 4.0, 3.5));  // the mirror is at y = -1.5
  EXPECT_EQ(fix.status, FixStatus::kOk);
  EXPECT_NEAR(fix.position.x, 4.0, 1e-6);
  EXPECT_NEAR(fix.position.y, 3.5, 1e-6);
  ASSERT_TRUE(fix.has_alternative);
  EXPECT_NEAR(fix.alternative.y, -1.5, 1e-6);
  // The same with the beacons' order swapped (the roots come out the other way round).
  const auto swapped = run(loc, s.readings({1, 0}, 4.0, 3.5));
  EXPECT_NEAR(swapped.position.y, 3.5, 1e-6);
}

TEST(Localizer, BothRootsInTheRoomAreAmbiguousUntilALastFixDecides) {
  const auto s = posts();
  Localizer<double> loc(s.deployment, at_once<double>());
  auto fix = run(loc, s.readings({0, 1}, 4.0, 1.6));  // mirror at y = 0.4, also in the room
  EXPECT_EQ(fix.status, FixStatus::kAmbiguous);
  EXPECT_FALSE(fix.usable());
  ASSERT_TRUE(fix.has_alternative);
  EXPECT_NEAR(fix.position.y + fix.alternative.y, 2.0, 1e-6);  // both roots, either order
  EXPECT_FALSE(loc.has_fix());
  // A three-beacon fix nearby settles it; then the two-beacon fix takes the nearer root.
  Bench<double> s3 = posts();
  s3.add({4, 4.5, 270, 180});
  Localizer<double> loc3(s3.deployment, at_once<double>());
  ASSERT_TRUE(run(loc3, s3.readings({0, 1, 2}, 4.0, 1.7)).usable());
  fix = run(loc3, s3.readings({0, 1}, 4.0, 1.6), 0.1);
  EXPECT_EQ(fix.status, FixStatus::kOk);
  EXPECT_NEAR(fix.position.y, 1.6, 1e-6);
  EXPECT_NEAR(fix.alternative.y, 0.4, 1e-6);
}

TEST(Localizer, AfterCrossingTheBeaconsLineTheSideIsUnknownUntilEvidenceSaysIt) {
  // The mirror lock (docs/firmware.md §5.4). Three beacons settle the side; the third then falls
  // silent and the robot drives at 0.3 m/s from (4, 1.6) down across the posts' line (y = 1) to
  // (4, 0.4). North of the line the last fix's chain knows the side: kOk, on the robot. Near the
  // line the roots meet and the side is lost; beyond it every fix is kAmbiguous, never the
  // mirror root given as kOk, in every filter. Back with the third beacon, kOk again.
  Bench<double> s = posts();
  s.add({4, 4.5, 270, 180});
  for (const RangeFilter filter : {RangeFilter::kNone, RangeFilter::kMedian, RangeFilter::kMotion}) {
    LocalizerOptions<double> o = at_once<double>();
    o.filter = filter;
    o.silent_beacon_cycles = 0;  // beacon 2 falls silent on purpose
    Localizer<double> loc(s.deployment, o);
    double t = 0.0;
    for (int k = 0; k < 20; ++k, t += 0.03) {
      const auto f = run(loc, s.readings({0, 1, 2}, 4.0, 1.6), t);
      if (k >= 5) {  // the motion filter confirms its first fixes
        ASSERT_TRUE(f.usable()) << k << " status " << int(f.status);
      }
    }
    int ok_north = 0, ambiguous_south = 0;
    for (double y = 1.6; y >= 0.4; y -= 0.009, t += 0.03) {
      const auto f = run(loc, s.readings({0, 1}, 4.0, y), t);
      if (f.usable()) {
        EXPECT_LT(norm(f.position - Vec2<double>{4.0, y}), 0.03)
            << "y " << y << ", filter " << int(filter);  // the median lags
        ok_north += y > 1.2;
      }
      if (y < 0.8) {
        EXPECT_FALSE(f.usable()) << "y " << y << ", filter " << int(filter);
        ambiguous_south += f.status == FixStatus::kAmbiguous;
      }
    }
    // (The motion filter holds back fixes while it catches up with the start: uncertain.)
    EXPECT_GT(ok_north, filter == RangeFilter::kMotion ? 0 : 30) << int(filter);
    EXPECT_GT(ambiguous_south, 30) << int(filter);
    bool back = false;
    for (int k = 0; k < 20; ++k, t += 0.03) back = run(loc, s.readings({0, 1, 2}, 4.0, 0.4), t).usable();
    EXPECT_TRUE(back) << int(filter);
  }
  // The options that hold the rule are checked.
  LocalizerOptions<double> bad = at_once<double>();
  bad.mirror_lock_m = -1;
  const char* why = nullptr;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(std::string(why ? why : "").find("mirror_lock_m"), std::string::npos);
  bad = at_once<double>();
  bad.doubt_s = -1;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(std::string(why ? why : "").find("doubt_s"), std::string::npos);
  bad = at_once<double>();
  bad.filter_gap_s = -1;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(std::string(why ? why : "").find("filter_gap_s"), std::string::npos);
}

TEST(Localizer, ALastFixDoesNotVouchForARootItsBeaconsCannotHear) {
  // Two posts; a tall cabinet hides (4, 0.4) from post 0. The last fix is there (from post 1
  // and two wall beacons). Then posts 0 and 1 time the robot at (4, 1.6): the root near the last fix is the
  // mirror (4, 0.4), which post 0 cannot hear, so it is no fix; the true root is farther than
  // the robot can have moved. Following the last fix there would lock onto the mirror.
  Bench<double> s = posts();
  s.add({4, 4.5, 270, 180});
  s.add({8, 4.5, 270, 180});
  const Vec2<double> cabinet[4] = {{2.9, 0.6}, {3.1, 0.6}, {3.1, 0.8}, {2.9, 0.8}};
  ASSERT_TRUE(s.deployment.add_obstacle_with(
      4, [&](int i) { return cabinet[i]; }, 2.0));
  Localizer<double> loc(s.deployment, at_once<double>());
  const auto before = run(loc, s.readings({1, 2, 3}, 4.0, 0.4), 0.0);
  ASSERT_TRUE(before.usable());
  ASSERT_NEAR(before.position.y, 0.4, 1e-6);
  const auto fix = run(loc, s.readings({0, 1}, 4.0, 1.6), 0.03);
  EXPECT_FALSE(fix.usable());
  EXPECT_EQ(fix.status, FixStatus::kNoFeasibleRoot);
}

TEST(Localizer, MirrorBehindTheWallIsOutsideTheBeaconsArcs) {
  // Two rooms sharing the wall y = 0; both beacons on it face north: the mirror root lies in
  // the south room, a room, but behind both beacons.
  Bench<double> s;
  s.add_room(0, 0, 10, 4.5);
  s.add_room(0, -4, 10, 0);
  s.add({1, 0, 90, 180});
  s.add({7, 0, 90, 180});
  Localizer<double> loc(s.deployment, at_once<double>());
  const auto fix = run(loc, s.readings({0, 1}, 4.0, 2.0));
  EXPECT_EQ(fix.status, FixStatus::kOk);
  EXPECT_NEAR(fix.position.y, 2.0, 1e-6);
  EXPECT_EQ(fix.room, 0);
}

TEST(Localizer, WithoutRoomsTheArcsAloneChooseTheRoot) {
  Bench<double> s;
  s.add({0, 0, 45}, 0.0, -1);
  s.add({6, 0, 135}, 0.0, -1);
  Localizer<double> loc(s.deployment, at_once<double>());
  const auto fix = run(loc, s.readings({0, 1}, 3.0, 2.0));
  EXPECT_EQ(fix.status, FixStatus::kOk);
  EXPECT_NEAR(fix.position.y, 2.0, 1e-6);
  EXPECT_EQ(fix.room, -1);
}

TEST(Localizer, CollinearBeaconsTakeTheirMirrorChoiceFromTheArcs) {
  Bench<double> s;
  s.add_room(0, 0, 10, 4.5);
  s.add({0, 0, 45});
  s.add({5, 0, 90, 180});
  s.add({10, 0, 135});
  Localizer<double> loc(s.deployment, at_once<double>());
  const auto fix = run(loc, s.readings({0, 1, 2}, 3.0, 2.0));
  EXPECT_EQ(fix.status, FixStatus::kOk);
  EXPECT_NEAR(fix.position.x, 3.0, 1e-6);
  EXPECT_NEAR(fix.position.y, 2.0, 1e-6);
  ASSERT_TRUE(fix.has_alternative);
  // The alternative is where a robot would time the same flights: behind the beacons' line,
  // where they face away and their apothems project as at the edge of their reach (the arc
  // margin), about a centimetre short of the plain mirror at y = -2.
  EXPECT_NEAR(fix.alternative.y, -2.0, 0.02);
  EXPECT_GT(fix.alternative.y, -2.0);
}

TEST(Localizer, KnownHeadingProjectsTheNearestEmitter) {
  auto s = seed_room<double>();
  s.deployment.ring = RingGeometry<double>{12, 0.045, 0.04};  // halves 4 cm apart
  const Vec2<double> p{3.0, 2.0};
  const double heading = 40 * kDeg;  // no emitter faces a beacon squarely
  std::vector<Reading<double>> r;
  for (int b : {0, 1, 2, 3}) {
    const Vec2<double> d = s.deployment.beacon(b).position_m - p;
    // The emitter whose offset reaches farthest towards the beacon, as far as it does.
    r.push_back({b, s.tof_us(b, p.x, p.y, s.deployment.ring.projected_apothem(std::atan2(d.y, d.x) - heading)), 20.0});
  }
  Localizer<double> loc(s.deployment, at_once<double>());
  Fix<double> blind, told;
  loc.update(Cycle<double>{0.0, r.data(), 4}, &blind);  // heading unknown: the mean projection
  EXPECT_GT(norm(blind.position - p), 1e-4);
  loc.reset();
  loc.update(Cycle<double>{0.0, r.data(), 4, true, heading}, &told);
  EXPECT_NEAR(told.position.x, p.x, 1e-6);
  EXPECT_NEAR(told.position.y, p.y, 1e-6);
}

TEST(Localizer, EveryBadReadingHasItsStatus) {
  const auto s = seed_room<double>();
  Localizer<double> loc(s.deployment, at_once<double>());
  auto r = s.readings({0, 1, 2}, 5.0, 2.0);
  r.push_back({7, 9000.0, 20.0});        // no such beacon
  r.push_back({0, 9000.0, 20.0});        // beacon 0 again
  r.push_back({3, std::nan(""), 20.0});  // not a number
  r[2].tof_us = 300.0;                   // 0.1 m slant < 0.25 m of height
  const auto fix = run(loc, r);
  EXPECT_EQ(fix.reading_status[0], ReadingStatus::kUsed);
  EXPECT_EQ(fix.reading_status[2], ReadingStatus::kBelowHeight);
  EXPECT_EQ(fix.reading_status[3], ReadingStatus::kUnknownBeacon);
  EXPECT_EQ(fix.reading_status[4], ReadingStatus::kDuplicate);
  EXPECT_EQ(fix.reading_status[5], ReadingStatus::kInvalidTime);
  EXPECT_EQ(fix.used, 2);
  EXPECT_EQ(fix.status, FixStatus::kOk);
  EXPECT_NEAR(fix.position.x, 5.0, 1e-6);
  // Beacon 0 has 120 µs of latency: a flight of 100 µs is impossible.
  const Reading<double> early[2] = {{0, 100.0, 20.0}, {1, s.tof_us(1, 5.0, 2.0), 20.0}};
  Fix<double> f;
  loc.update(Cycle<double>{1.0, early, 2}, &f);
  EXPECT_EQ(f.reading_status[0], ReadingStatus::kInvalidTime);
  EXPECT_EQ(f.status, FixStatus::kTooFewReadings);
}

TEST(Localizer, TooManyReadingsAreCountedNotRead) {
  auto s = seed_room<double, Limits<4, 1, 4, 2>>();
  Localizer<double, Limits<4, 1, 4, 2>> loc(s.deployment, at_once<double>());
  const auto r = s.readings({0, 2, 1, 3}, 5.0, 2.0);
  Fix<double, Limits<4, 1, 4, 2>> fix;
  loc.update(Cycle<double>{0.0, r.data(), 4}, &fix);
  EXPECT_EQ(fix.reading_count, 2);
  EXPECT_EQ(fix.readings_dropped, 2);
  EXPECT_EQ(fix.status, FixStatus::kOk);
}

TEST(Localizer, CirclesThatMissTooFarGiveNoIntersection) {
  const auto s = seed_room<double>();
  Localizer<double> loc(s.deployment, at_once<double>());
  auto r = s.readings({0, 2}, 5.0, 0.3);
  r[0].tof_us -= 0.6 / speed_of_sound(20.0) * 1e6;
  r[1].tof_us -= 0.6 / speed_of_sound(20.0) * 1e6;
  EXPECT_EQ(run(loc, r).status, FixStatus::kNoIntersection);
}

TEST(Localizer, InvalidSetupIsAStatusAndOptionsNameTheRule) {
  Deployment<double> empty;
  Localizer<double> loc(empty, at_once<double>());
  Fix<double> fix;
  loc.update(Cycle<double>{}, &fix);
  EXPECT_EQ(fix.status, FixStatus::kInvalidSetup);
  const char* why = nullptr;
  EXPECT_FALSE(empty.IsValid(&why));
  EXPECT_STREQ(why, "no beacons");
  LocalizerOptions<double> o;
  o.ema_alpha = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_STREQ(why, "ema_alpha: must be in (0, 1]");
  o = LocalizerOptions<double>();
  o.solver.max_iterations = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_STREQ(why, "max_iterations: must be >= 1");
  for (int bad : {0, 1}) {
    o = LocalizerOptions<double>();
    if (bad == 0) o.motion_new_track_readings = -1;
    if (bad == 1) o.motion_new_track_variance_scale = 0.5;
    EXPECT_FALSE(o.IsValid(&why));
    EXPECT_STREQ(why, "motion_new_track_readings: must be >= 0, motion_new_track_variance_scale >= 1");
  }
}

TEST(Deployment, CapacitiesAndIdsAreChecked) {
  Deployment<double, Limits<2, 1, 4, 2>> d;
  BeaconSite<double> b;
  const char* why = nullptr;
  b.id = 0;
  EXPECT_FALSE(d.add_beacon(b, &why));
  EXPECT_STREQ(why, "add_beacon: id must be 1..254");
  b.id = 1;
  EXPECT_TRUE(d.add_beacon(b, &why));
  EXPECT_FALSE(d.add_beacon(b, &why));
  EXPECT_STREQ(why, "add_beacon: id already used");
  b.id = 2;
  EXPECT_TRUE(d.add_beacon(b));
  b.id = 3;
  EXPECT_FALSE(d.add_beacon(b, &why));
  EXPECT_STREQ(why, "add_beacon: Limits::kMaxBeacons reached");
  const Vec2<double> five[5] = {{0, 0}, {1, 0}, {2, 1}, {1, 2}, {0, 1}};
  EXPECT_FALSE(d.add_room(five, 5, &why));
  EXPECT_STREQ(why, "add_room: Limits::kMaxVertices reached");
  EXPECT_TRUE(d.add_room(five, 4));
  EXPECT_EQ(d.index_of_id(2), 1);
  EXPECT_EQ(d.index_of_id(9), -1);
  EXPECT_EQ(d.room_at({0.5, 0.5}), 0);
  EXPECT_EQ(d.room_at({5, 5}), -1);
}

}  // namespace
}  // namespace sappo::core
