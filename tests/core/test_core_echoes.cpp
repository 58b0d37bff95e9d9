// The Localizer and echoes: readings that contradict a fix, ambiguous sets of echoes, and the
// echoes of the previous burst in the confirmation cycle (the seed's §11.1.2).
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
