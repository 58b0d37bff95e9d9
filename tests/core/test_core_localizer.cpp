// The Localizer end to end: noiseless flights give the true position, noisy ones the
// Cramér-Rao accuracy, the mirror root is told apart, outliers are gated, filters apply.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "random.hpp"
#include "sappo/core/core.hpp"

namespace sappo::core {
namespace {

using sappo::test::PortableRandom;

constexpr double kDeg = kPi<double> / 180.0;

struct Site {
  double x, y, yaw_deg, arc_deg = 90;
};

// A deployment in one or more rectangles, and the flights its beacons would time.
template <class T, class L = DefaultLimits>
struct Bench {
  Deployment<T, L> deployment;
  double temperature_c = 20.0;

  void add_room(double x0, double y0, double x1, double y1) {
    const Vec2<T> v[4] = {{T(x0), T(y0)}, {T(x1), T(y0)}, {T(x1), T(y1)}, {T(x0), T(y1)}};
    ASSERT_TRUE(deployment.add_room(v, 4));
  }
  void add(const Site& s, double latency_us = 0.0, int room = 0) {
    BeaconSite<T> b;
    b.id = static_cast<std::uint8_t>(deployment.beacon_count() + 1);
    b.position_m = {T(s.x), T(s.y)};
    b.yaw_rad = T(s.yaw_deg * kDeg);
    b.arc_rad = T(s.arc_deg * kDeg);
    b.transducers = static_cast<int>(s.arc_deg / 22.5);
    b.latency_us = T(latency_us);
    b.room = room;
    ASSERT_TRUE(deployment.add_beacon(b));
  }
  // The flight the model assumes: centre distance less both apothems projected on the line
  // between the centres, lifted to the slant, at the speed of sound, plus the latency.
  // `emitter_apothem` < 0: the ring's mean projection (the heading unknown).
  double tof_us(int beacon, double x, double y, double emitter_apothem = -1.0) const {
    const BeaconSite<T>& b = deployment.beacon(beacon);
    const double a_r = emitter_apothem >= 0 ? emitter_apothem : double(deployment.ring.mean_projected_apothem());
    const double h =
        double(deployment.model_floor_distance_m(beacon, {T(x), T(y)}, T(a_r), LocalizerOptions<T>().arc_margin_rad));
    const double dh = double(b.z_m) - double(deployment.emitter_z_m);
    return flight_from_horizontal_us(h, dh, double(b.latency_us), speed_of_sound(temperature_c));
  }
  std::vector<Reading<T>> readings(const std::vector<int>& beacons, double x, double y) const {
    std::vector<Reading<T>> out;
    for (int b : beacons) out.push_back({b, T(tof_us(b, x, y)), T(temperature_c)});
    return out;
  }
};

// The seed's test room (10 × 4.5 m) with a beacon in each corner facing the room.
template <class T, class L = DefaultLimits>
Bench<T, L> seed_room() {
  Bench<T, L> s;
  s.add_room(0, 0, 10, 4.5);
  s.add({0, 0, 45}, 120.0);
  s.add({0, 4.5, -45}, 80.0);
  s.add({10, 0, 135}, 0.0);
  s.add({10, 4.5, 225}, 200.0);
  return s;
}

// Each reading taken as it comes, one cycle one fix: the tests of the geometry and the
// gating do without the range tracker's start-up hold (tested on its own).
template <class T>
LocalizerOptions<T> at_once() {
  LocalizerOptions<T> o;
  o.hold_until_tracked = false;
  return o;
}

template <class T, class L>
Fix<T, L> run(Localizer<T, L>& loc, const std::vector<Reading<T>>& r, double t = 0.0) {
  Fix<T, L> fix;
  loc.update(Cycle<T>{T(t), r.data(), static_cast<int>(r.size())}, &fix);
  return fix;
}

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

// Two 360° beacons in the middle of a room: only the room polygon can reject a root.
Bench<double> posts() {
  Bench<double> s;
  s.add_room(0, 0, 10, 4.5);
  s.add({2, 1, 0, 360});
  s.add({6, 1, 0, 360});
  return s;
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

TEST(Localizer, AGatedOutlierDoesNotMoveTheFix) {
  const auto s = seed_room<double>();
  Localizer<double> loc(s.deployment, at_once<double>());
  const Vec2<double> p{4.0, 2.0};
  ASSERT_TRUE(run(loc, s.readings({0, 1, 2, 3}, p.x, p.y), 0.0).usable());
  // 30 ms later, beacon 2 reports a reflection 0.5 m long: beyond 1 m/s · 0.03 s + 5 cm.
  auto r = s.readings({0, 1, 2, 3}, p.x, p.y);
  r[2].tof_us += 0.5 / speed_of_sound(20.0) * 1e6;
  auto fix = run(loc, r, 0.03);
  EXPECT_EQ(fix.reading_status[2], ReadingStatus::kGated);
  EXPECT_EQ(fix.used, 3);
  EXPECT_EQ(fix.status, FixStatus::kOk);
  EXPECT_NEAR(fix.position.x, p.x, 1e-9);
  EXPECT_NEAR(fix.position.y, p.y, 1e-9);
  // With only two beacons the outlier leaves one reading: no fix, and the last one stays.
  r = s.readings({0, 1}, p.x, p.y);
  r[1].tof_us += 0.5 / speed_of_sound(20.0) * 1e6;
  fix = run(loc, r, 0.06);
  EXPECT_EQ(fix.status, FixStatus::kTooFewReadings);
  EXPECT_EQ(fix.reading_status[1], ReadingStatus::kGated);
  EXPECT_NEAR(loc.last_position().x, p.x, 1e-9);
  EXPECT_NEAR(loc.last_position().y, p.y, 1e-9);
  // Ungated, the same outlier would have moved it by centimetres.
  LocalizerOptions<double> open = at_once<double>();
  open.max_speed_mps = 0;
  Localizer<double> naive(s.deployment, open);
  auto all = s.readings({0, 1, 2, 3}, p.x, p.y);
  all[2].tof_us += 0.5 / speed_of_sound(20.0) * 1e6;
  EXPECT_GT(norm(run(naive, all).position - p), 0.05);
}

TEST(Localizer, GateWidensWithTimeAndForgetsAWrongFix) {
  const auto s = seed_room<double>();
  Localizer<double> loc(s.deployment, at_once<double>());
  ASSERT_TRUE(run(loc, s.readings({0, 1, 2, 3}, 2.0, 2.0), 0.0).usable());
  // Two seconds later the robot is 1.5 m away: within 1 m/s · 2 s.
  EXPECT_EQ(run(loc, s.readings({0, 1, 2, 3}, 3.5, 2.0), 2.0).status, FixStatus::kOk);
  // Carried 5 m in 0.1 s (kidnapped): gated; when every reading disagrees with the last fix
  // for reset_after_outvoted_cycles cycles (3), the Localizer lets go of it.
  double t = 2.0;
  for (int i = 0; i < at_once<double>().reset_after_outvoted_cycles; ++i) {
    t += 0.1;
    EXPECT_EQ(run(loc, s.readings({0, 1, 2, 3}, 8.5, 2.0), t).status, FixStatus::kTooFewReadings);
  }
  EXPECT_FALSE(loc.has_fix());
  const auto fix = run(loc, s.readings({0, 1, 2, 3}, 8.5, 2.0), t + 0.1);
  EXPECT_EQ(fix.status, FixStatus::kOk);
  EXPECT_NEAR(fix.position.x, 8.5, 1e-6);
}

TEST(Localizer, MovingAverageFilterAveragesABeaconsRanges) {
  const auto s = seed_room<double>();
  LocalizerOptions<double> options = at_once<double>();
  options.filter = RangeFilter::kMovingAverage;
  options.window = 2;
  Localizer<double> loc(s.deployment, options);
  const double c = speed_of_sound(20.0);
  auto r = s.readings({0, 1, 2}, 5.0, 2.0);
  r[0].tof_us += 0.01 / c * 1e6;  // +1 cm (slant)
  auto first = run(loc, r, 0.0);
  EXPECT_GT(norm(first.position - Vec2<double>{5.0, 2.0}), 1e-3);
  r = s.readings({0, 1, 2}, 5.0, 2.0);
  // −1 cm on the slant is not exactly −1 cm on the floor; the mean is off by micrometres.
  r[0].tof_us -= 0.01 / c * 1e6;
  auto second = run(loc, r, 0.03);
  EXPECT_LT(norm(second.position - Vec2<double>{5.0, 2.0}), 1e-4);
}

TEST(Localizer, AFixIsSettledOnceEveryFilterHasItsWindowBehindIt) {
  const auto s = seed_room<double>();
  const auto r = s.readings({0, 1, 2}, 5.0, 2.0);
  {
    Localizer<double> loc(s.deployment, at_once<double>());  // no filter: always settled
    EXPECT_TRUE(run(loc, r, 0.0).settled);
  }
  LocalizerOptions<double> options = at_once<double>();
  options.filter = RangeFilter::kMovingAverage;
  options.window = 3;
  EXPECT_EQ(options.settle_length(16), 3);
  Localizer<double> loc(s.deployment, options);
  EXPECT_FALSE(run(loc, r, 0.00).settled);
  EXPECT_FALSE(run(loc, r, 0.03).settled);
  const auto third = run(loc, r, 0.06);
  EXPECT_TRUE(third.usable());
  EXPECT_TRUE(third.settled);
  // A beacon silent for longer than filter_reset_s starts its filter again: unsettled.
  const auto after = run(loc, r, 2.0);
  EXPECT_TRUE(after.usable());
  EXPECT_FALSE(after.settled);
  // The other filters' lengths: 2/alpha - 1 for the EMA, sqrt(r/q) for the Kalman filter.
  options.filter = RangeFilter::kEma;
  options.ema_alpha = 0.2;
  EXPECT_EQ(options.settle_length(16), 9);
  options.filter = RangeFilter::kKalman;
  options.kalman_q_m2 = options.sigma_range_m * options.sigma_range_m / 25.0;
  EXPECT_EQ(options.settle_length(16), 5);
  options.kalman_q_m2 = 0.0;
  EXPECT_EQ(options.settle_length(16), 16);
  options.settle_readings = 2;
  EXPECT_EQ(options.settle_length(16), 2);
}

TEST(Localizer, TrackFilterFollowsAMovingRobotWithLessNoiseAndNoLag) {
  // The robot drives across the seed room at 0.3 m/s, one burst every 30 ms, 25 µs of jitter.
  const auto s = seed_room<double>();
  LocalizerOptions<double> track_options = at_once<double>(), slow_options = at_once<double>();
  track_options.filter = RangeFilter::kTrack;
  EXPECT_EQ(track_options.settle_length(16), 4);  // 2/alpha - 1 at the default alpha 0.4
  slow_options.filter = RangeFilter::kMovingAverage;
  slow_options.window = 8;  // DefaultLimits' longest
  Localizer<double> raw(s.deployment, at_once<double>()), track(s.deployment, track_options),
      slow(s.deployment, slow_options);
  PortableRandom rng(5);
  double sq_raw = 0, sq_track = 0, along_track = 0, along_slow = 0;
  int n = 0;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.03 * k, x = 2.0 + 0.3 * t, y = 1.5;
    auto r = s.readings({0, 1, 2, 3}, x, y);
    for (auto& reading : r) reading.tof_us += rng.normal(0.0, 25.0);
    const auto a = run(raw, r, t), b = run(track, r, t), m = run(slow, r, t);
    // The gate turns down a reading now and then (3σ late), and two beacons alone
    // sometimes fix poorly here: such cycles are left out of the comparison.
    if (k < 20 || !a.usable() || !b.usable() || !m.usable()) continue;  // k < 20: past every filter's start
    sq_raw += std::pow(norm(a.position - Vec2<double>{x, y}), 2);
    sq_track += std::pow(norm(b.position - Vec2<double>{x, y}), 2);
    along_track += b.position.x - x;
    along_slow += m.position.x - x;
    ++n;
  }
  ASSERT_GT(n, 350);
  // Less noise than the raw fixes (about half their RMSE) ...
  EXPECT_LT(std::sqrt(sq_track / n), 0.75 * std::sqrt(sq_raw / n));
  // ... and no lag: the mean error along the track is a fraction of a millimetre, where a
  // moving average of 8 readings trails the robot by 3.5 of them, 3.2 cm at 0.3 m/s.
  EXPECT_LT(std::abs(along_track / n), 1e-3);
  EXPECT_LT(along_slow / n, -0.025);
}

// The robot's position along a drive across the seed room: 0.3 m/s along x from (2, 1.5),
// and from t_back on (if >= 0) back the way it came at the same speed.
Vec2<double> drive(double t, double t_back = -1.0) {
  if (t_back < 0 || t <= t_back) return {2.0 + 0.3 * t, 1.5};
  return {2.0 + 0.3 * t_back - 0.3 * (t - t_back), 1.5};
}

TEST(Localizer, MotionFilterHoldsTwoBeaconFixesBetterThanARangeFilter) {
  // Two beacons of the seed room, 25 µs of jitter, one burst every 30 ms: the fix's error
  // along the poorly determined direction is HDOP times a range's. The motion filter shares
  // one velocity between the two ranges and averages in the frame where the robot drives
  // straight; the range tracker cannot average as long without lagging the curving ranges.
  // One 18 s drive is a small sample (its errors are correlated over many cycles): the
  // statistics are pooled over ten noise seeds.
  const auto s = seed_room<double>();
  LocalizerOptions<double> raw_options = at_once<double>();
  raw_options.silent_beacon_cycles = 0;  // the other two are silent on purpose
  LocalizerOptions<double> track_options = raw_options, motion_options = raw_options;
  track_options.filter = RangeFilter::kTrack;
  motion_options.filter = RangeFilter::kMotion;
  const int seeds = 10;
  double sq_raw = 0, sq_track = 0, sq_motion = 0, along = 0;
  int n = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    Localizer<double> raw(s.deployment, raw_options), track(s.deployment, track_options),
        motion(s.deployment, motion_options);
    PortableRandom rng(static_cast<std::uint64_t>(seed));
    for (int k = 0; k < 600; ++k) {
      const double t = 0.03 * k;
      const Vec2<double> p = drive(t);
      auto r = s.readings({0, 2}, p.x, p.y);
      for (auto& reading : r) reading.tof_us += rng.normal(0.0, 25.0);
      const auto a = run(raw, r, t), b = run(track, r, t), m = run(motion, r, t);
      if (k == 0) {
        EXPECT_EQ(m.status, FixStatus::kTentative);  // one fix: nothing to average yet
      }
      if (k < 30 || !a.usable() || !b.usable() || !m.usable()) continue;
      sq_raw += std::pow(norm(a.position - p), 2);
      sq_track += std::pow(norm(b.position - p), 2);
      sq_motion += std::pow(norm(m.position - p), 2);
      along += m.position.x - p.x;
      ++n;
    }
  }
  const double rmse_raw = std::sqrt(sq_raw / n), rmse_track = std::sqrt(sq_track / n),
               rmse_motion = std::sqrt(sq_motion / n);
  std::printf("%d usable fixes of %d; RMSE raw %.2f mm, track %.2f mm, motion %.2f mm; along %.3f mm\n", n, seeds * 570,
              rmse_raw * 1e3, rmse_track * 1e3, rmse_motion * 1e3, along / n * 1e3);
  // About 233 of each drive's 570 fixes after the first 30 are usable (200 to 253 over 40
  // seeds): the filter's 1σ on these HDOP-2 fixes lies about the 1.15 cm limit, a little wider
  // for allowing for late detections (one reading in ten, by default), which this log has
  // none of.
  ASSERT_GT(n, seeds * 200);
  // Pooled, 18.0 mm raw, 10.4 mm through the range tracker, 9.3 mm through the motion filter.
  // A single drive's ratios spread 0.41-0.59 (to raw) and 0.83-0.94 (to the tracker) over 40
  // seeds; pooled over ten, 0.52 and 0.89, give or take about 0.01.
  EXPECT_LT(rmse_motion, 0.6 * rmse_raw);
  EXPECT_LT(rmse_motion, 0.95 * rmse_track);
  // And no lag at constant speed: a drive's mean error along the track is noise, ±1.2 mm
  // (±0.2 mm pooled), where a moving average of a few readings trails by centimetres.
  EXPECT_LT(std::abs(along / n), 1e-3);
}

TEST(Localizer, MotionFilterInFloatMatchesDoubleOverAnHourOfDriving) {
  // An hour of laps of the seed room at 0.3 m/s, half of it by two beacons, half by four,
  // 25 µs of jitter: the filter's float covariance must stay sound (no drift, no NaN) and its
  // error that of double.
  const auto sd = seed_room<double>();
  const auto sf = seed_room<float>();
  LocalizerOptions<double> od = at_once<double>();
  LocalizerOptions<float> of = at_once<float>();
  od.filter = RangeFilter::kMotion;
  of.filter = RangeFilter::kMotion;
  Localizer<double> ld(sd.deployment, od);
  Localizer<float> lf(sf.deployment, of);
  PortableRandom rng(3);
  double sq_d = 0, sq_f = 0, worst_gap = 0;
  int n = 0, differ = 0, apart = 0, withheld = 0;
  const int per_lap = 720;  // 21.6 s a lap
  for (int k = 0; k < 120000; ++k) {
    const int i = k % per_lap;
    const double a = 2 * kPi<double> * i / per_lap, t = 0.03 * k;
    const Vec2<double> p{5.0 + 2.0 * std::cos(a), 2.25 + 1.0 * std::sin(a)};
    const std::vector<int> set = k < 60000 ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2, 3};
    auto rd = sd.readings(set, p.x, p.y);
    std::vector<Reading<float>> rf;
    for (auto& r : rd) {
      r.tof_us += rng.normal(0.0, 25.0);
      rf.push_back({r.beacon, float(r.tof_us), float(r.temperature_c)});
    }
    const auto fd = run(ld, rd, t);
    const auto ff = run(lf, rf, t);
    if (fd.usable() != ff.usable()) ++differ;
    withheld += fd.status == FixStatus::kUncertain;
    if (!fd.usable() || !ff.usable()) continue;
    ASSERT_TRUE(std::isfinite(ff.position.x) && std::isfinite(ff.position.y)) << k;
    sq_d += std::pow(norm(fd.position - p), 2);
    sq_f += std::pow(norm(Vec2<double>{ff.position.x, ff.position.y} - p), 2);
    const double gap = norm(Vec2<double>{ff.position.x, ff.position.y} - fd.position);
    worst_gap = std::max(worst_gap, gap);
    apart += gap > 1e-4;
    ++n;
  }
  // Of 120 000 cycles, the first fix of each start is tentative, and in the two-beacon half
  // (beacons 0 and 2 on one wall, HDOP up to 2.6) about one fix in four is uncertain: the
  // filter's 1σ above 1.15 cm (14 319; 14 196-14 633 over ten other seeds).
  ASSERT_GT(n + withheld, 110000);
  EXPECT_LT(withheld, 15500);
  // Both 7.0 mm. The two take the same decisions but for a handful of fixes at a threshold
  // (a restart, the 1.15 cm limit) where float's rounding tips the verdict: rare events, 16
  // here and 4-14 over ten other seeds, about 9 on average with a Poisson count's spread of
  // 3; 30 is far beyond that and far below what a float covariance gone wrong would give
  // (thousands). They part by up to 5 mm (up to 13 mm on other seeds) for a few cycles
  // where the two models' weights differ in float: 250 of 103 861 fixes are more than
  // 0.1 mm apart.
  EXPECT_LT(std::abs(std::sqrt(sq_f / n) - std::sqrt(sq_d / n)), 0.01 * std::sqrt(sq_d / n));
  EXPECT_LT(differ, 30);
  EXPECT_LT(apart, n / 100);
  EXPECT_LT(worst_gap, 0.03);
}

TEST(Localizer, MotionFilterFollowsARobotThatBacksOffThroughItsAgileTwin) {
  // Exact ranges; the robot bumps into something and backs off at once. The smooth filter
  // alone expects it to go on and overshoots; mixed with its agile twin, the twin's weight
  // rises while the ranges disagree with the smooth one.
  const auto s = seed_room<double>();
  LocalizerOptions<double> with = at_once<double>(), without = at_once<double>();
  with.filter = without.filter = RangeFilter::kMotion;
  without.motion_agile_accel_psd = 0.0;
  Localizer<double> agile(s.deployment, with), stiff(s.deployment, without);
  double worst_agile = 0, worst_stiff = 0;
  for (int k = 0; k < 300; ++k) {
    const double t = 0.03 * k;
    const Vec2<double> p = drive(t, 4.0);
    const auto r = s.readings({0, 1, 2, 3}, p.x, p.y);
    const auto a = run(agile, r, t), b = run(stiff, r, t);
    // The first fix starts the filters (kTentative), the second has a prediction from one fix
    // behind it, 1σ above motion_max_prior_sigma_m (kUncertain).
    ASSERT_TRUE(k <= 1 || (a.usable() && b.usable())) << k;
    if (k == 0) continue;
    worst_agile = std::max(worst_agile, norm(a.position - p));
    worst_stiff = std::max(worst_stiff, norm(b.position - p));
  }
  // 14 mm against 22 mm; the fix itself is exact.
  EXPECT_LT(worst_agile, 0.7 * worst_stiff);
  EXPECT_LT(worst_agile, 0.016);
}

TEST(Localizer, MotionFilterUsesEarlyReadingsTheRangeTrackerRejectsInATurn) {
  // Ten minutes of wandering like `sappo simulate`'s walk (0.3 m/s, the heading a random
  // walk of 0.5 rad/√s, reversing at the room's edges) with 25 µs of jitter and one reading
  // in ten one to six cycles late, by two and by four beacons, ten seeds each. A late reading
  // drags its range tracker's rate, a turn changes it, and the tracker then rejects good
  // readings as early; the agile filter, which sees every beacon, expects them, and the
  // motion filter uses them (and, for one farther short of its prediction, widens the
  // filters): fewer readings left out on every walk, the worst fix never worse, and on
  // average 20 % better (measured: 40 against 51 mm).
  const auto s = seed_room<double>();
  LocalizerOptions<double> rescue = at_once<double>(), strict = at_once<double>();
  rescue.filter = strict.filter = RangeFilter::kMotion;
  strict.motion_early_sigmas = 0.0;
  strict.motion_doubt_sigmas = 0.0;
  double sum_a = 0, sum_b = 0;
  for (const std::vector<int>& set : {std::vector<int>{0, 2}, std::vector<int>{0, 1, 2, 3}}) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
      Localizer<double> a(s.deployment, rescue), b(s.deployment, strict);
      PortableRandom rng(seed);
      int rejected_a = 0, rejected_b = 0;
      double worst_a = 0, worst_b = 0;
      Vec2<double> p{2.0, 2.0};
      double heading = 0.0;
      for (int k = 0; k < 20000; ++k) {
        const double t = 0.03 * k;
        heading += 0.5 * std::sqrt(0.03) * rng.normal();
        const Vec2<double> next{p.x + 0.009 * std::cos(heading), p.y + 0.009 * std::sin(heading)};
        if (next.x < 1 || next.x > 9 || next.y < 0.8 || next.y > 3.7) {
          heading += kPi<double>;  // turns on the spot: no burst meanwhile
          continue;
        }
        p = next;
        auto r = s.readings(set, p.x, p.y);
        for (auto& reading : r) {
          reading.tof_us += 25.0 * rng.normal();
          if (rng.uniform() < 0.1) reading.tof_us += 25.0 * (1 + static_cast<int>(rng.uniform() * 6));
        }
        const auto fa = run(a, r, t), fb = run(b, r, t);
        for (std::size_t i = 0; i < r.size(); ++i) {
          rejected_a += fa.reading_status[i] == ReadingStatus::kOffTrack;
          rejected_b += fb.reading_status[i] == ReadingStatus::kOffTrack;
        }
        if (k < 10) continue;
        if (fa.usable()) worst_a = std::max(worst_a, norm(fa.position - p));
        if (fb.usable()) worst_b = std::max(worst_b, norm(fb.position - p));
      }
      EXPECT_LT(rejected_a, rejected_b) << set.size() << " beacons, seed " << seed;
      EXPECT_LE(worst_a, worst_b + 1e-4) << set.size() << " beacons, seed " << seed;
      sum_a += worst_a;
      sum_b += worst_b;
    }
  }
  EXPECT_LT(sum_a, 0.9 * sum_b);
}

TEST(Localizer, MotionFilterCallsAFixUncertainWhenItsOwnSigmaIsTooLarge) {
  // Exact ranges from all four beacons, then half a second without any (inside
  // filter_reset_s: the filter goes on, its covariance growing), then two beacons: the first
  // fixes after the gap carry the filter's doubt and are kUncertain until it has averaged
  // enough again. With motion_max_sigma_m and motion_max_prior_sigma_m 0 they are kOk.
  const auto s = seed_room<double>();
  for (double most : {0.012, 0.0}) {
    LocalizerOptions<double> o = at_once<double>();
    o.filter = RangeFilter::kMotion;
    o.motion_max_sigma_m = most;
    o.motion_max_prior_sigma_m = 1.5 * most;
    o.silent_beacon_cycles = 0;  // beacons 1 and 3 fall silent on purpose
    Localizer<double> loc(s.deployment, o);
    double t = 0;
    for (int k = 0; k < 100; ++k, t += 0.03) {
      const Vec2<double> p = drive(t);
      const auto f = run(loc, s.readings({0, 1, 2, 3}, p.x, p.y), t);
      if (k > 1 || (k == 1 && most == 0.0)) {  // the second fix's prediction: one fix
        ASSERT_EQ(f.status, FixStatus::kOk) << k;
      }
    }
    for (int k = 0; k < 16; ++k, t += 0.03) run(loc, {}, t);
    int uncertain = 0, ok = 0;
    for (int k = 0; k < 40; ++k, t += 0.03) {
      const Vec2<double> p = drive(t);
      const auto f = run(loc, s.readings({0, 2}, p.x, p.y), t);
      if (f.status == FixStatus::kUncertain) {
        ++uncertain;
        EXPECT_EQ(ok, 0) << "uncertain again after " << ok << " good fixes";
      } else {
        ASSERT_EQ(f.status, FixStatus::kOk) << k;
        ++ok;
      }
      EXPECT_LT(norm(f.position - p), 0.01) << k;  // the position is still given
    }
    if (most > 0) {
      EXPECT_GT(uncertain, 0);
      EXPECT_GT(ok, 20);
    } else {
      EXPECT_EQ(uncertain, 0);
    }
  }
}

TEST(Localizer, AMirrorWinsOnlyWhenTheOtherRootIsClearlyOffTheNavigableRegion) {
  // Posts at (2, 1) and (6, 1), a robot of radius 0.2 m: its centre keeps y >= 0.2. Noise puts
  // the true root of a robot near the wall at y = 0.13 (7 cm past the line, beyond the 5 cm
  // navigable_tolerance_m); its mirror (4, 1.87) is open floor. Taking the mirror for that would
  // lock every later fix onto it: the pair stays ambiguous. At y = 0.08 (12 cm past) the mirror
  // is the robot. With mirror_navigable_tolerance_m at 5 cm, the first mirror is taken too.
  Bench<double> s = posts();
  s.deployment.robot_radius_m = 0.2;
  for (double tolerance : {0.10, 0.05}) {
    LocalizerOptions<double> o = at_once<double>();
    o.mirror_navigable_tolerance_m = tolerance;
    Localizer<double> near_wall(s.deployment, o), past_wall(s.deployment, o);
    const auto a = run(near_wall, s.readings({0, 1}, 4.0, 0.13));
    if (tolerance > 0.07) {
      EXPECT_EQ(a.status, FixStatus::kAmbiguous);
    } else {
      EXPECT_EQ(a.status, FixStatus::kOk);
      EXPECT_NEAR(a.position.y, 1.87, 1e-6);
    }
    const auto b = run(past_wall, s.readings({0, 1}, 4.0, 0.08));
    EXPECT_EQ(b.status, FixStatus::kOk) << tolerance;
    EXPECT_NEAR(b.position.y, 1.92, 1e-6) << tolerance;
  }
  LocalizerOptions<double> bad = at_once<double>();
  bad.mirror_navigable_tolerance_m = 0.01;  // below navigable_tolerance_m
  const char* why = nullptr;
  EXPECT_FALSE(bad.IsValid(&why));
  ASSERT_NE(why, nullptr);
  EXPECT_NE(std::string(why).find("mirror_navigable_tolerance_m"), std::string::npos);
}

TEST(Localizer, MotionFilterLeavesOutASteadyBounce) {
  // Three beacons, a robot standing still, exact flights; from the 20th cycle on, beacon 2 is
  // heard only by way of a wall: 6σ long, every time. Its range tracker rejects it, then
  // starts again on it; the motion filter, where each such reading would pull 1σ, leaves the
  // beacon out after three in a row (motion_bounce_after) and returns to the robot. A reading
  // 6σ long is a late detection rather than noise, so that each counts for almost nothing
  // even without that rule; with neither, the filter settles 9 mm off (measured: 0.0, 0.0
  // and 8.8 mm after six seconds).
  const auto s = seed_room<double>();
  const double c = speed_of_sound(20.0);
  for (int after : {3, 0, -1}) {
    LocalizerOptions<double> o = at_once<double>();
    o.filter = RangeFilter::kMotion;
    o.motion_bounce_after = after > 0 ? after : 0;
    if (after < 0) o.motion_late_share = 0.0;
    o.silent_beacon_cycles = 0;  // beacon 3 is silent on purpose
    Localizer<double> loc(s.deployment, o);
    double worst = 0, last = 0;
    for (int k = 0; k < 200; ++k) {
      auto r = s.readings({0, 1, 2}, 5.0, 2.0);
      if (k >= 20) r[2].tof_us += 6.0 * o.sigma_range_m / c * 1e6;
      const auto f = run(loc, r, 0.03 * k);
      if (k < 20 || !f.usable()) continue;
      last = norm(f.position - Vec2<double>{5.0, 2.0});
      worst = std::max(worst, last);
    }
    if (after >= 0) {
      EXPECT_LT(last, 1e-4) << after;
      EXPECT_LT(worst, 0.006) << after;  // the first few, before the run of three
    } else {
      EXPECT_GT(last, 0.005);
    }
  }
}

TEST(Localizer, AnEarlyReadingFarShortOfTheMotionFilterWidensIt) {
  // Two beacons, a robot standing still, exact flights; then it is nudged 5 cm towards
  // beacon 0 (a bump). Beacon 0's range is suddenly 6σ short: its tracker rejects it as early
  // three times before starting again, and it lies beyond motion_early_sigmas of the agile
  // filter's prediction. Nothing arrives early: the filters are widened along it, and the
  // first fix after the tracker's restart puts the robot at its new place (measured: 2.9 mm
  // off, usable after four uncertain fixes while beacon 2's track, restarted on the longer
  // range, is new); without, the filters crawl there over six uncertain fixes (14.2 mm off
  // at first).
  const auto s = seed_room<double>();
  const Vec2<double> b0{0.0, 0.0}, start{5.0, 2.0};
  const Vec2<double> moved = start - (0.05 / norm(start - b0)) * (start - b0);
  for (double doubt : {12.0, 0.0}) {
    LocalizerOptions<double> o = at_once<double>();
    o.filter = RangeFilter::kMotion;
    o.motion_doubt_sigmas = doubt;
    o.silent_beacon_cycles = 0;  // beacons 1 and 3 are silent on purpose
    Localizer<double> loc(s.deployment, o);
    int uncertain = 0;
    double first = -1;
    for (int k = 0; k < 200; ++k) {
      const Vec2<double> p = k < 100 ? start : moved;
      const auto f = run(loc, s.readings({0, 2}, p.x, p.y), 0.03 * k);
      if (k < 100) continue;
      if (k < 103) {
        EXPECT_EQ(f.status, FixStatus::kTooFewReadings) << k;  // beacon 0 rejected
      }
      uncertain += f.status == FixStatus::kUncertain;
      if (first < 0 && f.used == 2) first = norm(f.position - p);
      if (f.usable()) {
        EXPECT_LT(norm(f.position - p), 0.002) << doubt << " " << k;
      }
    }
    if (doubt > 0) {
      EXPECT_LT(first, 0.003);
      EXPECT_LE(uncertain, 4);
    } else {
      EXPECT_GT(first, 0.01);
      EXPECT_GE(uncertain, 6);
    }
  }
}

TEST(Localizer, AFreshTrackCountsForLessBesideSettledOnesInTheMotionFilter) {
  // Three beacons (corners 0, 2, 3), a robot standing near the line from beacon 0 to beacon 3,
  // exact flights. Beacon 2 falls silent for two seconds and comes back with a run of late
  // detections (2, 4, 6, 7σ) before its flights are exact again. Beacon 2 alone fixes the
  // robot across the line of the other two, whose residuals cannot tell; its tracker takes
  // the first two. With its first motion_new_track_readings readings counting for a quarter
  // of their weight beside the settled beacons, the motion filter follows the run less and
  // comes back sooner (measured: 37.8 against 45.1 mm at the second fix, both kUncertain;
  // the usable fixes after, 4.3 against 6.9 mm).
  const auto s = seed_room<double>();
  const double c = speed_of_sound(20.0);
  const Vec2<double> p{4.2, 2.0};
  double second[2] = {0, 0}, worst[2] = {0, 0};
  for (int fresh : {3, 0}) {
    LocalizerOptions<double> o = at_once<double>();
    o.filter = RangeFilter::kMotion;
    o.motion_new_track_readings = fresh;
    o.silent_beacon_cycles = 0;  // beacon 2 is silent on purpose
    Localizer<double> loc(s.deployment, o);
    const int i = fresh > 0 ? 0 : 1;
    for (int k = 0; k < 220; ++k) {
      const bool silent = k >= 100 && k < 167;
      auto r = s.readings(silent ? std::vector<int>{0, 3} : std::vector<int>{0, 2, 3}, p.x, p.y);
      const double late[] = {2, 4, 6, 7};
      if (k >= 167 && k < 171) r[1].tof_us += late[k - 167] * o.sigma_range_m / c * 1e6;
      const auto f = run(loc, r, 0.03 * k);
      if (k == 168) {
        EXPECT_EQ(f.status, FixStatus::kUncertain) << fresh;
        second[i] = norm(f.position - p);
      }
      if (k > 168 && f.usable()) worst[i] = std::max(worst[i], norm(f.position - p));
    }
  }
  EXPECT_LT(second[0], 0.9 * second[1]);
  EXPECT_LT(worst[0], 0.75 * worst[1]);
  EXPECT_LT(worst[0], 0.005);
}

TEST(MotionFilter, AClippedLateRangeBeyondTwoSigmaTellsTheCovarianceLess) {
  // σ 1 cm along the beacon's direction, a range of σ 1 cm: the innovation's σ is √2 cm.
  const Vec2<double> beacon{0.0, 2.0};
  const double variance = 1e-4, s = 2e-4;
  auto along = [&](const MotionFilter<double>& f) {  // HPHᵀ after the update, from a probe
    const double probe = 0.01;
    const double x = f.position().x - beacon.x;
    const double z = f.normalized_innovation(beacon, x + probe, variance);
    return probe * probe / (z * z) - variance;
  };
  double moved[3], after[3];
  const double sigmas[3] = {0.5, 1.5, 4.0};  // as it is; clipped to 1σ; clipped from 4σ
  for (int i = 0; i < 3; ++i) {
    MotionFilter<double> f;
    f.start({5.0, 2.0}, {1e-4, 0.0, 1e-4}, 0.0);
    ASSERT_TRUE(f.update_range(beacon, 5.0 + sigmas[i] * std::sqrt(s), variance, 6.0, 1.0));
    moved[i] = f.position().x - 5.0;
    after[i] = along(f);
  }
  // Kalman: the state moves half the (clipped) innovation, the variance halves.
  EXPECT_NEAR(moved[0], 0.5 * 0.5 * std::sqrt(s), 1e-12);
  EXPECT_NEAR(moved[1], 0.5 * std::sqrt(s), 1e-12);
  EXPECT_NEAR(moved[2], moved[1], 1e-12);
  EXPECT_NEAR(after[0], 0.5e-4, 1e-10);
  EXPECT_NEAR(after[1], 0.5e-4, 1e-10);  // within 2σ: noise, as Gaussian
  // From 4σ the range counts as one of twice the innovation's variance: 1e-4 − 1e-8/4e-4.
  EXPECT_NEAR(after[2], 0.75e-4, 1e-10);
}

TEST(MotionFilter, ARangeCountsByTheChanceThatItIsNotLate) {
  // One reading in ten late by 1-6 cycles of 8.6 mm: the chance that a range off the
  // prediction by ν is noise is (1 − ε)·φ(ν) over that plus ε/6·Σ φ(ν − kλ), all of the
  // innovation's variance s, written here from the densities themselves.
  const double share = 0.1, cycle = 0.0086, s = 2e-4;
  auto density = [&](double x) { return std::exp(-0.5 * x * x / s) / std::sqrt(2 * kPi<double> * s); };
  auto expected = [&](double nu) {
    double late = 0;
    for (int k = 1; k <= 6; ++k) late += share / 6 * density(nu - k * cycle);
    return (1 - share) * density(nu) / ((1 - share) * density(nu) + late);
  };
  MotionFilter<double> f;
  f.set_late(share, cycle, 6);
  double previous = 2;
  for (double sigmas = -4; sigmas <= 6; sigmas += 0.25) {
    const double nu = sigmas * std::sqrt(s), w = f.chance_not_late(nu, s);
    EXPECT_NEAR(w, expected(nu), 1e-12) << sigmas;
    EXPECT_LT(w, previous) << sigmas;  // the longer, the likelier late
    previous = w;
  }
  EXPECT_GT(f.chance_not_late(0.0, s), 0.97);                // on the prediction: noise
  EXPECT_LT(f.chance_not_late(3 * std::sqrt(s), s), 0.25);   // 3σ long: likelier late
  EXPECT_LT(f.chance_not_late(5 * std::sqrt(s), s), 0.002);  // 5σ long: late
  // Float: no overflow far out, where the chance is nil.
  MotionFilter<float> g;
  g.set_late(0.1f, 0.0086f, 6);
  const float far = g.chance_not_late(1.0f, 1e-5f);
  EXPECT_TRUE(far >= 0.0f && far < 1e-30f) << far;
  // and float follows double wherever the chance is not nil, for any innovation variance.
  for (double v : {2e-5, 2e-4, 2e-3}) {
    for (double sigmas = -6; sigmas <= 10; sigmas += 0.5) {
      const double nu = sigmas * std::sqrt(v);
      EXPECT_NEAR(g.chance_not_late(float(nu), float(v)), f.chance_not_late(nu, v), 1e-5) << v << " " << sigmas;
    }
  }
  EXPECT_GT(g.chance_not_late(-1.0f, 1e-5f), 0.999f);

  // In the update, the state moves and the covariance shrinks by that chance: the clipped
  // 1.5σ range of the test below moves it w·½ of its 1σ clip, and P loses w of its Kalman share.
  const Vec2<double> beacon{0.0, 2.0};
  const double variance = 1e-4;
  const double w = f.chance_not_late(1.5 * std::sqrt(s), s);
  f.start({5.0, 2.0}, {1e-4, 0.0, 1e-4}, 0.0);
  ASSERT_TRUE(f.update_range(beacon, 5.0 + 1.5 * std::sqrt(s), variance, 6.0, 1.0));
  EXPECT_NEAR(f.position().x - 5.0, w * 0.5 * std::sqrt(s), 1e-12);
  const double x = f.position().x - beacon.x, probe = 0.01;
  const double z = f.normalized_innovation(beacon, x + probe, variance);
  EXPECT_NEAR(probe * probe / (z * z) - variance, 1e-4 - w * 0.5e-4, 1e-10);
  // Off: the plain update (MotionFilter's default).
  MotionFilter<double> plain;
  plain.set_late(0.0, cycle, 6);
  EXPECT_EQ(plain.chance_not_late(0.05, s), 1.0);
}

TEST(MotionFilter, WidensAlongABeaconJustEnoughForAShortRange) {
  MotionFilter<double> f;
  f.start({5.0, 2.0}, {1e-4, 0.0, 1e-4}, 0.0);
  const Vec2<double> beacon{0.0, 2.0};  // along x
  const double variance = 1e-4;
  // 0.1 m short: −7.1σ of the innovation's √(1e-4 + 1e-4).
  ASSERT_LT(f.normalized_innovation(beacon, 4.9, variance), -7.0);
  EXPECT_TRUE(f.widen_to(beacon, 4.9, variance, 2.0));
  EXPECT_NEAR(f.normalized_innovation(beacon, 4.9, variance), -2.0, 1e-9);
  // Across the beacon's direction nothing changed: a beacon along y sees the old σ.
  EXPECT_NEAR(f.normalized_innovation({5.0, 0.0}, 2.0 - 0.02, variance), -0.02 / std::sqrt(2e-4), 1e-9);
  // Within 2σ already: nothing to widen.
  EXPECT_FALSE(f.widen_to(beacon, 4.99, variance, 2.0));
  EXPECT_NEAR(f.normalized_innovation(beacon, 4.9, variance), -2.0, 1e-9);
}

TEST(Localizer, MotionFilterDoesNotVouchForItsFirstFixesAlone) {
  // A start takes one fix's covariance times motion_start_variance_scale (4: 2σ for σ): that
  // fix may hold a bounce its covariance does not know. Three beacons, exact flights, the
  // fix's own 1σ 1.4 cm: with the scale the second fix is uncertain too, the filter having
  // only two fixes to go on; taking the first at face value it would vouch for the second.
  const auto s = seed_room<double>();
  for (double scale : {4.0, 1.0}) {
    LocalizerOptions<double> o = at_once<double>();
    o.filter = RangeFilter::kMotion;
    o.silent_beacon_cycles = 0;  // beacon 3 is silent on purpose
    o.motion_start_variance_scale = scale;
    Localizer<double> loc(s.deployment, o);
    const auto r = s.readings({0, 1, 2}, 4.5, 2.0);
    const auto first = run(loc, r, 0.0);
    ASSERT_EQ(first.status, FixStatus::kTentative);
    ASSERT_GT(std::sqrt(first.covariance.trace()), o.motion_max_sigma_m);
    const auto second = run(loc, r, 0.03);
    EXPECT_EQ(second.status, scale > 1 ? FixStatus::kUncertain : FixStatus::kOk) << scale;
    for (int k = 2; k < 20; ++k) EXPECT_EQ(run(loc, r, 0.03 * k).status, FixStatus::kOk) << scale << " " << k;
  }
}

TEST(Localizer, MotionFilterStartsAgainWhenTheFixesLeaveIt) {
  // Without gating (max_speed_mps < 0), the robot is carried 0.5 m between two bursts. The
  // first fix there is taken for a wrong one (the filter stays); the second in a row starts
  // the filter again at the new place, tentatively; the third, predicted from one fix, is
  // uncertain; the fourth is usable.
  const auto s = seed_room<double>();
  LocalizerOptions<double> o = at_once<double>();
  o.filter = RangeFilter::kMotion;
  o.max_speed_mps = -1.0;
  o.gate_late_sigmas = o.gate_early_sigmas = 0.0;  // nor the range gate
  Localizer<double> loc(s.deployment, o);
  const std::vector<int> all = {0, 1, 2, 3};
  for (int k = 0; k < 10; ++k) {
    const auto f = run(loc, s.readings(all, 3.0, 2.0), 0.03 * k);
    EXPECT_EQ(f.status, k == 0 ? FixStatus::kTentative : k == 1 ? FixStatus::kUncertain : FixStatus::kOk) << k;
    EXPECT_NEAR(f.position.x, 3.0, 1e-6);
  }
  auto f = run(loc, s.readings(all, 3.5, 2.0), 0.30);
  EXPECT_EQ(f.status, FixStatus::kOk);
  EXPECT_NEAR(f.position.x, 3.0, 1e-3);  // every range 6σ off the prediction: none taken
  f = run(loc, s.readings(all, 3.5, 2.0), 0.33);
  EXPECT_EQ(f.status, FixStatus::kTentative);
  EXPECT_NEAR(f.position.x, 3.5, 1e-6);
  // The next predicted from that one fix (and an unknown speed): 1σ above 1.725 cm.
  f = run(loc, s.readings(all, 3.5, 2.0), 0.36);
  EXPECT_EQ(f.status, FixStatus::kUncertain);
  EXPECT_NEAR(f.position.x, 3.5, 1e-6);
  f = run(loc, s.readings(all, 3.5, 2.0), 0.39);
  EXPECT_EQ(f.status, FixStatus::kOk);
  EXPECT_NEAR(f.position.x, 3.5, 1e-6);
  // A silence longer than filter_reset_s starts it again too.
  f = run(loc, s.readings(all, 3.5, 2.0), 2.0);
  EXPECT_EQ(f.status, FixStatus::kTentative);
}

TEST(Localizer, ALateReadingInsideTheGateMovesTheTrackerLittle) {
  // A robot standing still; after five clean cycles beacon 0 answers 2.5σ late (inside the
  // 3σ gate). With the track filter its range moves by at most alpha · 1.5σ, not alpha · 2.5σ.
  const auto s = seed_room<double>();
  const double c = speed_of_sound(20.0);
  for (double clip : {0.0, 1.5}) {
    LocalizerOptions<double> options = at_once<double>();
    options.filter = RangeFilter::kTrack;
    options.track_late_clip_sigmas = clip;
    Localizer<double> loc(s.deployment, options);
    const auto r = s.readings({0, 1, 2, 3}, 5.0, 2.0);
    Fix<double> before;
    for (int k = 0; k < 5; ++k) before = run(loc, r, 0.03 * k);
    auto late = r;
    late[0].tof_us += 2.5 * options.sigma_range_m / c * 1e6;
    const auto after = run(loc, late, 0.15);
    ASSERT_EQ(after.reading_status[0], ReadingStatus::kUsed);
    const double moved = after.range_m[0] - before.range_m[0];
    const double limit = options.track_alpha * (clip > 0 ? clip : 2.5) * options.sigma_range_m;
    EXPECT_NEAR(moved, limit, 0.1 * limit) << "clip " << clip;
  }
}

TEST(Localizer, LateReadingsTheRangeGateCatchesDoNotForgetTheFixOrTheFilters) {
  // Two beacons, a robot standing still, the track filter settled. Then beacon 1 falls silent
  // and beacon 0 answers late, twice in every three cycles: the range gate rejects those
  // readings (kOffTrack) and no cycle gives a fix. That says nothing against the last fix or
  // the other filters: once beacon 1 is back, the fix is usable and settled at once.
  const auto s = seed_room<double>();
  LocalizerOptions<double> options;
  options.filter = RangeFilter::kTrack;
  options.silent_beacon_cycles = 0;  // beacons 2 and 3 are silent on purpose
  Localizer<double> loc(s.deployment, options);
  const auto both = s.readings({0, 1}, 5.0, 2.0);
  double t = 0.0;
  Fix<double> fix;
  for (int k = 0; k < 8; ++k, t += 0.03) fix = run(loc, both, t);
  ASSERT_TRUE(fix.usable() && fix.settled);
  auto late = s.readings({0}, 5.0, 2.0);
  late[0].tof_us += 5 * 25.0;  // five carrier cycles, 43 mm
  const auto alone = s.readings({0}, 5.0, 2.0);
  for (int k = 0; k < 12; ++k, t += 0.03) {
    fix = run(loc, k % 3 == 2 ? alone : late, t);
    EXPECT_FALSE(fix.usable());
    if (k % 3 != 2) {
      EXPECT_EQ(fix.reading_status[0], ReadingStatus::kOffTrack);
    }
  }
  ASSERT_TRUE(loc.has_fix());
  const auto back = run(loc, both, t);
  EXPECT_TRUE(back.usable());
  EXPECT_TRUE(back.settled);
  EXPECT_NEAR(back.position.x, 5.0, 0.01);
  EXPECT_NEAR(back.position.y, 2.0, 0.01);
}

TEST(Localizer, ATrackerStartsFromTheMedianOfItsBeaconsFirstThreeReadings) {
  // One reading in ten is late, and a reading alone cannot be judged: while cycles come
  // often, a beacon that comes into reach has its first two readings held (kUntracked) and
  // its tracker starts from the median of three.
  const auto s = seed_room<double>();
  const Vec2<double> p{4.0, 2.0};
  const auto exact = s.readings({0, 1}, p.x, p.y);
  auto late = exact;
  late[0].tof_us += 5 * 25.0;                     // five carrier cycles late, 43 mm
  const auto before = s.readings({1}, p.x, p.y);  // beacon 0 not yet in reach
  Localizer<double> loc(s.deployment, LocalizerOptions<double>());
  EXPECT_EQ(run(loc, before, 0.0).reading_status[0], ReadingStatus::kUsed);  // the first cycle: at once
  for (int k = 1; k <= 2; ++k) {
    const auto held = run(loc, k == 1 ? late : exact, 0.03 * k);
    EXPECT_EQ(held.status, FixStatus::kTooFewReadings);
    EXPECT_EQ(held.reading_status[0], ReadingStatus::kUntracked);
    EXPECT_EQ(held.reading_status[1], ReadingStatus::kUsed);
  }
  const auto fix = run(loc, exact, 0.09);
  ASSERT_TRUE(fix.usable());
  EXPECT_NEAR(fix.position.x, p.x, 1e-6);
  EXPECT_NEAR(fix.position.y, p.y, 1e-6);
  // Taken at once, the late first reading is the fix: centimetres off.
  Localizer<double> eager(s.deployment, at_once<double>());
  run(eager, before, 0.0);
  const auto first = run(eager, late, 0.03);
  ASSERT_TRUE(first.usable());
  EXPECT_GT(norm(first.position - p), 0.03);
  // Cycles far apart (a log of single bursts): nothing to hold for, every reading counts.
  Localizer<double> sparse(s.deployment, LocalizerOptions<double>());
  run(sparse, before, 0.0);
  EXPECT_TRUE(run(sparse, exact, 2.0).usable());
}

TEST(Localizer, AStartingTrackPassesItsOwnReadingToAMovingRobotsFix) {
  // The median of three is a cycle old: 8 mm behind a robot driving 0.3 m/s away from the
  // beacon. The third reading, on the line of the two before it, goes into the fix itself;
  // one late by five carrier cycles (43 mm) does not, and the median stands in for it.
  const auto s = seed_room<double>();
  for (const bool late_third : {false, true}) {
    SCOPED_TRACE(late_third ? "late third reading" : "exact readings");
    Localizer<double> loc(s.deployment, LocalizerOptions<double>());
    auto at = [](int k) { return Vec2<double>{4.0 + 0.009 * k, 2.0}; };  // 0.3 m/s, 30 ms apart
    run(loc, s.readings({1}, at(0).x, at(0).y), 0.0);                    // beacon 0 not yet in reach
    for (int k = 1; k <= 2; ++k) {
      EXPECT_EQ(run(loc, s.readings({0, 1}, at(k).x, at(k).y), 0.03 * k).reading_status[0], ReadingStatus::kUntracked);
    }
    auto third = s.readings({0, 1}, at(3).x, at(3).y);
    if (late_third) third[0].tof_us += 5 * 25.0;
    const auto fix = run(loc, third, 0.09);
    ASSERT_TRUE(fix.usable());
    EXPECT_EQ(fix.reading_status[0], ReadingStatus::kUsed);
    if (late_third) {
      // The reading before it, 9 mm behind, instead of 43 mm: the fix a centimetre off at most.
      EXPECT_LT(norm(fix.position - at(3)), 0.01);
      EXPECT_GT(norm(fix.position - at(3)), 0.001);
    } else {
      EXPECT_LT(norm(fix.position - at(3)), 1e-6);
    }
  }
}

TEST(Localizer, ARunOfLateReadingsTakesLongerToRestartTheTrackerThanAnEarlyOne) {
  // Late detections come in runs by chance; early readings do not. A settled tracker, then
  // four late readings in a row: rejected, and the tracker stays where it was. Three early
  // ones in a row: the tracker is wrong, and restarts from them.
  const auto s = seed_room<double>();
  const double c = speed_of_sound(20.0);
  const Vec2<double> p{4.0, 2.0};
  const auto exact = s.readings({0, 1}, p.x, p.y);
  LocalizerOptions<double> options;
  options.silent_beacon_cycles = 0;  // beacons 2 and 3 are silent on purpose
  for (const double shift_m : {0.043, -0.043}) {
    Localizer<double> loc(s.deployment, options);
    double t = 0.0;
    Fix<double> settled;
    for (int k = 0; k < 10; ++k, t += 0.03) settled = run(loc, exact, t);
    ASSERT_TRUE(settled.usable());
    auto shifted = exact;
    shifted[0].tof_us += shift_m / c * 1e6;
    const int run_length = shift_m > 0 ? 4 : 2;
    for (int k = 0; k < run_length; ++k, t += 0.03) {
      EXPECT_EQ(run(loc, shifted, t).reading_status[0], ReadingStatus::kOffTrack) << shift_m;
    }
    const auto next = run(loc, shift_m > 0 ? exact : shifted, t);
    EXPECT_EQ(next.reading_status[0], ReadingStatus::kUsed) << shift_m;
    ASSERT_TRUE(next.usable());
    // Late: back on the exact range. Early: restarted on the shifted one.
    const Vec2<double> b0 = s.deployment.beacon(0).position_m;
    const double off = norm(next.position - b0) - norm(p - b0);
    EXPECT_NEAR(off, shift_m > 0 ? 0.0 : shift_m, 0.005) << shift_m;
  }
}

TEST(Localizer, EarlyReadingsThatPassDoNotEndARunOfEarlyRejections) {
  // Nothing arrives early: once the tracker is too long, the readings the gate still lets
  // through are early too, and they say the same as the rejected ones. Rejected (60 mm early)
  // and passed (30 mm early) readings in turn: the third rejection restarts the tracker.
  const auto s = seed_room<double>();
  const double c = speed_of_sound(20.0);
  const Vec2<double> p{4.0, 2.0};
  const auto exact = s.readings({0, 1}, p.x, p.y);
  Localizer<double> loc(s.deployment, LocalizerOptions<double>());
  double t = 0.0;
  for (int k = 0; k < 10; ++k, t += 0.03) run(loc, exact, t);
  const ReadingStatus expected[5] = {ReadingStatus::kOffTrack, ReadingStatus::kUsed, ReadingStatus::kOffTrack,
                                     ReadingStatus::kUsed, ReadingStatus::kUsed};
  for (int k = 0; k < 5; ++k, t += 0.03) {
    auto r = exact;
    r[0].tof_us -= (k % 2 == 0 ? 0.060 : 0.030) / c * 1e6;
    EXPECT_EQ(run(loc, r, t).reading_status[0], expected[k]) << "reading " << k;
  }
}

TEST(Localizer, OneGatedEchoDoesNotOutvoteTheLastFix) {
  // Beacon 2 answers with an echo 0.5 m long, gated against the last fix; beacon 1 is lost
  // and beacon 0 alone gives no fix. One gated reading is an echo, not the whole track gone
  // wrong: the last fix stays, past reset_after_rejected_cycles (5) and the outvote's 3.
  const auto s = seed_room<double>();
  const double c = speed_of_sound(20.0);
  Localizer<double> loc(s.deployment, at_once<double>());
  const Vec2<double> p{4.0, 2.0};
  ASSERT_TRUE(run(loc, s.readings({0, 1, 2}, p.x, p.y), 0.0).usable());
  auto echo = s.readings({0, 2}, p.x, p.y);
  echo[1].tof_us += 0.5 / c * 1e6;
  for (int k = 1; k <= 8; ++k) {
    const auto fix = run(loc, echo, 0.03 * k);
    EXPECT_EQ(fix.reading_status[1], ReadingStatus::kGated);
    EXPECT_FALSE(fix.usable());
  }
  EXPECT_TRUE(loc.has_fix());
  // Two echoes against two good readings are no majority either.
  Localizer<double> four(s.deployment, at_once<double>());
  ASSERT_TRUE(run(four, s.readings({0, 1, 2, 3}, p.x, p.y), 0.0).usable());
  auto two = s.readings({0, 1, 2, 3}, p.x, p.y);
  two[2].tof_us += 0.5 / c * 1e6;
  two[3].tof_us += 0.7 / c * 1e6;
  for (int k = 1; k <= 8; ++k) {
    const auto fix = run(four, two, 0.03 * k);
    EXPECT_EQ(fix.reading_status[3], ReadingStatus::kGated);
    EXPECT_TRUE(fix.usable());
    EXPECT_NEAR(fix.position.x, p.x, 1e-6);
  }
}

TEST(Localizer, ABeaconThatShouldHearTheFixButIsSilentContradictsIt) {
  // Beacons 0 and 1 answer, 2 and 3 (which hear the whole room) do not: a lost reply is
  // chance, five fixes in a row are not, and the fix is contradicted (a direct beacon and an
  // echo, or a mirror image followed, would look like this). A reply from each ends it; a
  // beacon silent for silent_beacon_give_up fixes is taken for off and counts no more.
  const auto s = seed_room<double>();
  LocalizerOptions<double> o = at_once<double>();
  o.silent_beacon_give_up = 40;
  Localizer<double> loc(s.deployment, o);
  const auto two = s.readings({0, 1}, 5.0, 2.0), four = s.readings({0, 1, 2, 3}, 5.0, 2.0);
  double t = 0;
  for (int k = 0; k < 4; ++k, t += 0.03) EXPECT_EQ(run(loc, two, t).status, FixStatus::kOk) << k;
  for (int k = 4; k < 39; ++k, t += 0.03) EXPECT_EQ(run(loc, two, t).status, FixStatus::kContradicted) << k;
  // Given up; a contradicted two-beacon solution stays so for fix_expiry_s all the same.
  int until_ok = 0;
  for (; until_ok < 100 && run(loc, two, t).status != FixStatus::kOk; ++until_ok) t += 0.03;
  t += 0.03;
  EXPECT_LE(until_ok, o.fix_expiry_s / 0.03 + 1);
  EXPECT_EQ(run(loc, two, t).status, FixStatus::kOk);
  t += 0.03;
  EXPECT_EQ(run(loc, four, t).status, FixStatus::kOk);
  t += 0.03;
  for (int k = 0; k < 4; ++k, t += 0.03) EXPECT_EQ(run(loc, two, t).status, FixStatus::kOk) << "answered, " << k;
  EXPECT_EQ(run(loc, two, t).status, FixStatus::kContradicted);
  // Off (0): silence says nothing.
  o.silent_beacon_cycles = 0;
  Localizer<double> off(s.deployment, o);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(run(off, two, 0.03 * k).status, FixStatus::kOk) << k;
}

TEST(Localizer, AReadingShorterThanTheFixAllowsContradictsIt) {
  // Nothing arrives before the direct path. Two beacons keep agreeing with the last fix (as
  // an echo's solution would), a third is much shorter than that fix allows: the fix is
  // contradicted at once, and after reset_after_outvoted_cycles the last fix is forgotten.
  // For fix_expiry_s the same two beacons' solution stays contradicted.
  const auto s = seed_room<double>();
  const double c = speed_of_sound(20.0);
  const LocalizerOptions<double> options = at_once<double>();
  Localizer<double> loc(s.deployment, options);
  const Vec2<double> p{4.0, 2.0};
  ASSERT_TRUE(run(loc, s.readings({0, 1}, p.x, p.y), 0.0).usable());
  auto r = s.readings({0, 1, 2}, p.x, p.y);
  r[2].tof_us -= 0.5 / c * 1e6;
  double t = 0.0;
  for (int k = 0; k < options.reset_after_outvoted_cycles; ++k) {
    t += 0.03;
    const auto fix = run(loc, r, t);
    EXPECT_EQ(fix.reading_status[2], ReadingStatus::kGated);
    EXPECT_EQ(fix.status, FixStatus::kContradicted);
    EXPECT_FALSE(fix.usable());
  }
  EXPECT_FALSE(loc.has_fix());
  // The third beacon's reply lost: the same two still say the same, still not believed.
  EXPECT_EQ(run(loc, s.readings({1, 0}, p.x, p.y), t + 0.03).status, FixStatus::kContradicted);
  // Until fix_expiry_s has gone by without a contradiction.
  EXPECT_EQ(run(loc, s.readings({0, 1}, p.x, p.y), t + 0.03 + 1.1 * options.fix_expiry_s).status, FixStatus::kOk);
}

TEST(Localizer, TwoSetsOfEchoesThatExplainTheReadingsEquallyAreAmbiguous) {
  // The seed room with a tall slab in front of each short wall. Beacons 0 and 1 (left wall)
  // time the robot at P = (7, 2.25); beacons 2 and 3 (right wall) time Q = (3, 2.25), which
  // the slabs hide from the other pair. P's layout explains 2 and 3 as echoes (longer, and
  // they cannot hear P), Q's explains 0 and 1 so: without a last fix nothing says which.
  auto s = seed_room<double>();
  const Vec2<double> left[4] = {{2.2, 1.2}, {2.6, 1.2}, {2.6, 3.3}, {2.2, 3.3}};
  const Vec2<double> right[4] = {{7.4, 1.2}, {7.8, 1.2}, {7.8, 3.3}, {7.4, 3.3}};
  ASSERT_TRUE(s.deployment.add_obstacle_with(
      4, [&](int i) { return left[i]; }, 2.5));
  ASSERT_TRUE(s.deployment.add_obstacle_with(
      4, [&](int i) { return right[i]; }, 2.5));
  ASSERT_TRUE(s.deployment.hears(0, {7.0, 2.25}) && !s.deployment.hears(0, {3.0, 2.25}));
  ASSERT_TRUE(s.deployment.hears(2, {3.0, 2.25}) && !s.deployment.hears(2, {7.0, 2.25}));
  auto r = s.readings({0, 1}, 7.0, 2.25);
  for (const auto& q : s.readings({2, 3}, 3.0, 2.25)) r.push_back(q);
  Localizer<double> loc(s.deployment, at_once<double>());
  const auto fix = run(loc, r);
  EXPECT_EQ(fix.status, FixStatus::kAmbiguous);
  EXPECT_FALSE(fix.usable());
  ASSERT_TRUE(fix.has_alternative);
  // Both places on offer.
  const bool p_first = std::abs(fix.position.x - 7.0) < 1e-6;
  EXPECT_NEAR(fix.position.x, p_first ? 7.0 : 3.0, 1e-6);
  // The rival layout comes from the other pair, whose apothems nothing projected (no fix to
  // project them from, and it is not refined as the fix is): exact to a few millimetres.
  EXPECT_NEAR(fix.alternative.x, p_first ? 3.0 : 7.0, 5e-3);
  // A recent last fix at P settles it.
  Localizer<double> tracked(s.deployment, at_once<double>());
  ASSERT_TRUE(run(tracked, s.readings({0, 1}, 7.0, 2.25), 0.0).usable());
  const auto decided = run(tracked, r, 0.03);
  EXPECT_TRUE(decided.usable());
  EXPECT_NEAR(decided.position.x, 7.0, 1e-6);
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

// --- Echoes of the previous burst (the seed's confirmation cycle, §11.1.2) ---

// The flight of a wall bounce of unfolded horizontal length `unfolded` that left `since_s`
// before the burst it is timed in, as the core's model has it (apothems off each end).
template <class T, class L>
double echo_tof_us(const Bench<T, L>& bench, int beacon, double unfolded, double since_s) {
  const auto& d = bench.deployment;
  const double a = double(d.ring.mean_apothem()) + double(d.receivers.apothem());
  const double dh = double(d.beacon(beacon).z_m) - double(d.emitter_z_m);
  const double c = speed_of_sound(bench.temperature_c);
  return (std::hypot(unfolded - a, dh) - c * since_s) / c * 1e6 + double(d.beacon(beacon).latency_us);
}

template <class T, class L>
std::vector<double> bounces(const Deployment<T, L>& d, int beacon, Vec2<T> p) {
  std::vector<double> out;
  d.for_each_bounce(beacon, p, [&](T u) { out.push_back(double(u)); });
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Deployment, ForEachBounceGivesTheImageSourcesOfTheWallsABeaconHears) {
  // 6 × 4 m, the beacon in the corner at the origin facing the room, the robot at (4, 2):
  // the far wall mirrors it to (8, 2), the top wall to (4, 6); the beacon's own two walls
  // mirror nothing it can hear.
  Bench<double> bench;
  bench.add_room(0, 0, 6, 4);
  bench.add({0, 0, 45});
  EXPECT_EQ(bounces(bench.deployment, 0, {4, 2}), (std::vector<double>{std::hypot(4, 6), std::hypot(8, 2)}));
  // Out of range (9 m slant): the far wall's image of a robot at (2, 2) is 10.2 m away.
  EXPECT_EQ(bounces(bench.deployment, 0, {2, 2}), (std::vector<double>{std::hypot(2, 6)}));
  // A doorway where the far wall's bounce would be: no bounce there.
  ASSERT_TRUE(bench.deployment.add_opening({6, 1}, {6, 2}));
  EXPECT_EQ(bounces(bench.deployment, 0, {4, 2}), (std::vector<double>{std::hypot(4, 6)}));
  // A closet against the top wall (another room's walls, y 3.2-4) across that bounce's legs:
  // it is gone, and the closet's own wall mirrors the robot to (4, 4.4) instead.
  const Vec2<double> closet[4] = {{1.5, 3.2}, {3.5, 3.2}, {3.5, 4}, {1.5, 4}};
  ASSERT_TRUE(bench.deployment.add_room(closet, 4));
  const auto behind = bounces(bench.deployment, 0, {4, 2});
  ASSERT_EQ(behind.size(), 1u);
  EXPECT_NEAR(behind[0], std::hypot(4, 4.4), 1e-12);
}

TEST(Localizer, TheQuietDelayLetsNoBounceBeatADirectPath) {
  Bench<double> bench;
  bench.add_room(0, 0, 6, 4);
  bench.add({0, 0, 45});
  bench.add({6, 0, 135});
  const Vec2<double> p{3, 2.5};
  const double latest = 0.030, ready = 0.008;
  Localizer<double> loc(bench.deployment, at_once<double>());
  Fix<double> fix;
  EXPECT_DOUBLE_EQ(loc.quiet_delay_s(ready, latest, 20.0), latest);  // no fix yet: the echo wait
  for (double t : {0.0, 0.030}) {
    const auto r = bench.readings({0, 1}, p.x, p.y);
    loc.update({t, r.data(), 2}, &fix);
    ASSERT_TRUE(fix.usable());
  }
  const double c = speed_of_sound(20.0);
  const double a = bench.deployment.ring.mean_apothem() + bench.deployment.receivers.apothem();
  // Whether, bursting `delay` after the last burst, a bounce of it or of the one before
  // reaches a beacon between the sync and its direct path.
  auto beaten = [&](double delay) {
    for (int b = 0; b < 2; ++b) {
      const double direct = std::hypot(norm(p - bench.deployment.beacon(b).position_m) - a, 0.25) / c;
      for (double u : bounces(bench.deployment, b, p)) {
        for (double since : {0.0, 0.030}) {
          const double arrival = std::hypot(u - a, 0.25) / c - since - delay;
          if (arrival > 0 && arrival < direct) return true;
        }
      }
    }
    return false;
  };
  ASSERT_TRUE(beaten(ready));  // bursting as soon as the replies are in would be beaten
  const double quiet = loc.quiet_delay_s(ready, latest, 20.0);
  EXPECT_GT(quiet, ready);
  EXPECT_LT(quiet, latest);  // and yet sooner than the echo wait, here
  EXPECT_FALSE(beaten(quiet));
  EXPECT_DOUBLE_EQ(loc.quiet_delay_s(0.040, latest, 20.0), 0.040);  // replies later than the wait
}

TEST(Localizer, AnEchoOfThePreviousBurstIsToldByItsFlightSinceThatBurst) {
  // Beacon 3 times, cycle after cycle, the same 11 m bounce of the burst before; the cycles
  // are of different lengths (a random wait after the replies), so the reading jumps as a
  // range and holds still as that bounce's flight.
  const auto bench = seed_room<double>();
  const Vec2<double> p{4, 2};
  const double gaps[] = {0.015, 0.019, 0.012, 0.017, 0.021, 0.014, 0.018, 0.013, 0.016, 0.020};
  for (bool check : {true, false}) {
    LocalizerOptions<double> o;
    o.previous_burst_echoes = check;
    Localizer<double> loc(bench.deployment, o);
    Fix<double> fix;
    double t = 0.0;
    int echoes = 0, usable = 0;
    for (int k = 0; k < 10; ++k) {
      auto r = bench.readings({0, 1, 2}, p.x, p.y);
      r.push_back({3, echo_tof_us(bench, 3, 11.0, k == 0 ? 0.5 : gaps[k - 1]), 20.0});
      loc.update({t, r.data(), 4}, &fix);
      for (int i = 0; i < 3; ++i) EXPECT_NE(fix.reading_status[i], ReadingStatus::kEcho) << k;
      echoes += fix.reading_status[3] == ReadingStatus::kEcho;
      if (fix.usable()) {
        ++usable;
        EXPECT_LT(norm(fix.position - p), 1e-3) << k;
      }
      t += gaps[k];
    }
    if (check) {
      EXPECT_EQ(echoes, 8);  // all but the first two: one reading alone cannot be judged
      EXPECT_GE(usable, 7);
    } else {
      EXPECT_EQ(echoes, 0);
    }
  }
}

TEST(Localizer, AShortReadingWhereABounceOfThePreviousBurstArrivesIsAnEcho) {
  // Cycles of one length (the echo-frame test cannot tell), beacon 3's reading 0.5 m short of
  // its direct path: where the one wall bounce it hears from p, of the burst before, arrives.
  auto bench = seed_room<double>();
  const Vec2<double> p{4, 2};
  const auto u = bounces(bench.deployment, 3, p);
  ASSERT_EQ(u.size(), 1u);
  const double c = speed_of_sound(20.0);
  const double a = bench.deployment.ring.mean_apothem() + bench.deployment.receivers.apothem();
  const double direct = std::hypot(norm(p - bench.deployment.beacon(3).position_m) - a, 0.25);
  const double gap = (std::hypot(u[0] - a, 0.25) - (direct - 0.5)) / c;
  Localizer<double> loc(bench.deployment, LocalizerOptions<double>{});
  Fix<double> fix;
  double t = 0.0;
  for (int k = 0; k < 8; ++k, t += gap) {
    const auto r = bench.readings({0, 1, 2, 3}, p.x, p.y);
    loc.update({t, r.data(), 4}, &fix);
  }
  ASSERT_TRUE(fix.usable());
  // The bounce's arrival: an echo, which says nothing against the fix.
  auto r = bench.readings({0, 1, 2}, p.x, p.y);
  r.push_back({3, echo_tof_us(bench, 3, u[0], gap), 20.0});
  loc.update({t, r.data(), 4}, &fix);
  t += gap;
  EXPECT_EQ(fix.reading_status[3], ReadingStatus::kEcho);
  EXPECT_TRUE(fix.usable());
  // 0.3 m shorter still, where no bounce arrives: nothing arrives before the direct path, so
  // the fix is wrong.
  r.back().tof_us = echo_tof_us(bench, 3, u[0] - 0.3, gap);
  loc.update({t, r.data(), 4}, &fix);
  EXPECT_EQ(fix.reading_status[3], ReadingStatus::kGated);
  EXPECT_EQ(fix.status, FixStatus::kContradicted);
}

TEST(Localizer, ATrackStartsOnlyFromThreeReadingsThatAgree) {
  // Beacon 0 comes into reach at the third cycle, and its second reading is a metre short
  // (an echo of an earlier burst); the median of three would start its track right, but three
  // readings that disagree say nothing about the next.
  const auto bench = seed_room<double>();
  for (double agree : {7.0, 0.0}) {
    LocalizerOptions<double> o;
    o.track_agree_sigmas = agree;
    Localizer<double> loc(bench.deployment, o);
    Fix<double> fix;
    std::vector<ReadingStatus> status;
    for (int k = 0; k < 7; ++k) {
      auto r = bench.readings(k < 2 ? std::vector<int>{1} : std::vector<int>{1, 0}, 4, 2);
      if (k == 3) r[1].tof_us -= 1.0 / speed_of_sound(20.0) * 1e6;
      loc.update({0.03 * k, r.data(), static_cast<int>(r.size())}, &fix);
      status.push_back(k < 2 ? ReadingStatus::kUsed : fix.reading_status[1]);
    }
    EXPECT_EQ(status[2], ReadingStatus::kUntracked);
    EXPECT_EQ(status[3], ReadingStatus::kUntracked);
    if (agree > 0) {
      EXPECT_EQ(status[4], ReadingStatus::kUntracked);
      EXPECT_EQ(status[5], ReadingStatus::kUntracked);
      EXPECT_EQ(status[6], ReadingStatus::kUsed);
    } else {
      EXPECT_EQ(status[4], ReadingStatus::kUsed);
    }
  }
}

}  // namespace
}  // namespace sappo::core
