// The Localizer's gates and range tracks: outliers gated, the gate widening with time, the
// range filters, and the trackers' start and restart around late and early readings.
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

}  // namespace
}  // namespace sappo::core
