// The Localizer's motion filter: two-beacon fixes held, float against double, a robot backing
// off, early readings in a turn, its own uncertainty, bounces and fresh tracks.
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

}  // namespace
}  // namespace sappo::core
