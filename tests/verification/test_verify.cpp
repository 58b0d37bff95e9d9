// `sappo simulate` and `sappo verify` through the real binary, on the example house with its
// example beacons (two per room, one of them battery-powered): the figures the issue asks of
// the localization core, a log written by another program, and the logs it must refuse.
//
// The statistics are over the fixes whose true position the plan calls localizable; the seeds
// are fixed, so each figure is one deterministic measurement, compared with its target.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "random.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/verification/simulate.hpp"
#include "verify_support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST_F(Verify, NoiselessLogGivesEveryLocalizableFixWithinAMillimetre) {
  const json r = simulate_and_verify("noiseless", {"--path", "grid:0.5", "--bursts", "3", "--noiseless"});
  const json& loc = r["localizable"];
  // The plan localizes most of the house; each of its stations gave its three fixes.
  EXPECT_GT(loc["fixes"].get<int>(), 500);
  EXPECT_LE(loc["error_m"]["max"].get<double>(), 1e-3);
  EXPECT_DOUBLE_EQ(loc["within_1cm"].get<double>(), 1.0);
}

TEST_F(Verify, JitterOnlyRmseIsWithinTenPercentOfTheCramerRaoBound) {
  // No outliers, reflections or losses; the real transducer geometry stays on.
  const json r =
      simulate_and_verify("jitter", {"--path", "grid:0.5", "--outliers", "0", "--losses", "0", "--no-reflections"});
  const json& loc = r["localizable"];
  ASSERT_GT(loc["fixes"].get<int>(), 3000);
  EXPECT_LE(ratio(loc), 1.1) << loc.dump();
  // An estimator cannot beat the bound by much: a ratio far below 1 would mean the bound is wrong.
  EXPECT_GE(ratio(loc), 0.9) << loc.dump();
}

TEST_F(Verify, SeedDefaultsAtStaticPointsWithAFilterSettleIntoTheMillimetres) {
  // 20 bursts at each point of a 0.5 m grid, every effect on, a slow Kalman filter per beacon.
  const json r = simulate_and_verify("static", {"--path", "grid:0.5"}, {"--filter", "kalman", "--kalman-q", "1e-6"});
  const json& settled = r["settled"];
  // Once the filters have warmed up (about half of each station's fixes):
  ASSERT_GT(settled["fixes"].get<double>(), 0.4 * r["localizable"]["fixes"].get<double>());
  EXPECT_LE(settled["error_m"]["p50"].get<double>(), 0.005) << settled.dump();
  EXPECT_LE(settled["error_m"]["p99"].get<double>(), 0.020) << settled.dump();
  EXPECT_GE(settled["within_2cm"].get<double>(), 0.99);
  // Every fix, the first bursts after the robot is put down included: the filter still halves
  // the unfiltered median (about 9.5 mm).
  EXPECT_LE(r["localizable"]["error_m"]["p50"].get<double>(), 0.0065);
}

// A five-minute walk no tuning has seen (seed 5101, picked before it was run; tuning used
// seeds 1-412), for the tests that compare one log under several settings. Each figure below
// is a statistic of its thousands of fixes; the bounds stand off what seven such walks
// (seeds 5101-5107) give by their spread, except where a target sets them.
const std::string kFreshShortWalkSeed = "5101";

TEST_F(Verify, SeedDefaultsAlongAWalkCostLittleOverJitterAlone) {
  // The same random walk at 0.3 m/s (same seed), with every effect and with jitter only.
  const std::vector<std::string> walk = {"--path", "walk:0.3", "--duration", "300", "--seed", kFreshShortWalkSeed};
  std::vector<std::string> jitter_only = walk;
  jitter_only.insert(jitter_only.end(), {"--outliers", "0", "--losses", "0", "--no-reflections"});
  const json all = simulate_and_verify("walk", walk);
  const json jitter = simulate_and_verify("walk-jitter", jitter_only);
  const json& a = all["localizable"];
  const json& j = jitter["localizable"];
  ASSERT_GT(a["fixes"].get<int>(), 3000);
  // 1.04-1.09 on the seven walks.
  EXPECT_LE(a["error_m"]["p50"].get<double>(), 1.3 * j["error_m"]["p50"].get<double>());
  // Late detections and echoes are caught: no gross error. (Not the 5 cm for every
  // fix: jitter alone, unfiltered, reaches 44-67 mm on these walks; see docs/verify.md.)
  // p99 31-43 mm, the worst fix 56-71 mm.
  EXPECT_LE(a["error_m"]["p99"].get<double>(), 0.05) << a.dump();
  EXPECT_LE(a["error_m"]["max"].get<double>(), 0.08) << a.dump();
  // The same log through the track filter (each beacon's range from the gate's alpha-beta
  // tracker): a third less error (a median 0.60-0.66 of none's), and no lag to pay for it.
  // p99 20-30 mm (mean 25, sd 3.6: the bound is three spreads up), the worst fix 37-60 mm
  // (the bound: no echo's solution, as on the ten-minute walks below).
  const json tracked = verify("walk", {"--filter", "track"});
  const json& t = tracked["localizable"];
  EXPECT_LE(t["error_m"]["p50"].get<double>(), 0.8 * a["error_m"]["p50"].get<double>()) << t.dump();
  EXPECT_LE(t["error_m"]["p99"].get<double>(), 0.035) << t.dump();
  EXPECT_LE(t["error_m"]["max"].get<double>(), 0.075) << t.dump();
  // And through the motion filter (one constant-velocity Kalman filter of the position fed
  // every range): less error again (p99 0.68-0.85 of the track filter's), most where two
  // beacons alone fix the robot, and the 5 cm (the worst fix 25-32 mm).
  const json moved = verify("walk", {"--filter", "motion"});
  const json& m = moved["localizable"];
  // The tentative first fixes, and the few the filter itself calls uncertain (1σ > 1.15 cm,
  // most of them while a beacon's new track counts for less): 82-99 % of the track filter's,
  // fewest on walks that spend long where two beacons alone fix the robot.
  EXPECT_GE(m["fixes"].get<int>(), 0.8 * t["fixes"].get<int>());
  EXPECT_LE(m["error_m"]["p50"].get<double>(), t["error_m"]["p50"].get<double>()) << m.dump();
  EXPECT_LE(m["error_m"]["p99"].get<double>(), 0.9 * t["error_m"]["p99"].get<double>()) << m.dump();
  EXPECT_LE(m["error_m"]["max"].get<double>(), 0.05) << m.dump();
  // --motion-max-sigma 0 withholds nothing, neither for the fix's own 1σ nor its prediction's.
  const json all_fixes = verify("walk", {"--filter", "motion", "--motion-max-sigma", "0"});
  EXPECT_GT(all_fixes["localizable"]["fixes"].get<int>(), m["fixes"].get<int>());
}

// Ten-minute walks no tuning has seen: the motion filter's settings were chosen on example
// house seeds 1-412 and planned layout seeds 1-138 (docs/verify.md), and these twelve were
// picked once, before any of them was run. A walk that never goes where the plan localizes
// (a few in a hundred: a robot that stays in the bath) has nothing to count.
const std::vector<std::string> kFreshWalkSeeds = {"5001", "5002", "5003", "5004", "5005", "5006",
                                                  "5007", "5008", "5009", "5010", "5011", "5012"};

// From a verify run's positions.csv: the cycles whose true position the plan localizes, the
// usable fixes among them, and the worst of those (for the failure message).
struct WhereTheFixesAre {
  int localizable_cycles = 0;
  int usable = 0;
  double worst_m = -1.0;
  std::string worst;
};

WhereTheFixesAre where_the_fixes_are(const std::string& positions_csv) {
  WhereTheFixesAre w;
  std::istringstream lines(read_file(positions_csv));
  std::string line;
  std::getline(lines,
               line);  // robot,cycle,t_s,status,x,y,hdop,used,room,truth_x,truth_y,error_m,plan_localizable,settled
  while (std::getline(lines, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    if (f.size() < 13 || f[12] != "1") continue;
    ++w.localizable_cycles;
    if (f[3] != "ok" && f[3] != "not_converged") continue;
    ++w.usable;
    const double e = std::stod(f[11]);
    if (e > w.worst_m) {
      w.worst_m = e;
      w.worst = "t " + f[2] + " s, fix (" + f[4] + ", " + f[5] + "), truth (" + f[9] + ", " + f[10] + "), room " +
                f[8] + ", " + f[7] + " beacons, HDOP " + f[6];
    }
  }
  return w;
}

TEST_F(Verify, FreshWalksKeepEveryFixWithinFiveCentimetres) {
  // The target along a walk: no fix more than 5 cm off where the plan localizes, on
  // every walk; and the motion filter's accuracy and availability there, as statistics over
  // the walks. Across walks a walk's p99 spreads by about 1.2 mm and its median by 0.3 mm
  // (docs/verify.md: over 532 walks p99 16.0-23.8 mm, mean 19.4; median 5.5-7.1 mm, mean 6.2;
  // 83.6 % of the cycles give a usable fix), so the means' bounds stand several spreads off.
  int walks = 0, localizable_cycles = 0, usable = 0;
  double p99_sum = 0.0, p50_sum = 0.0;
  for (const std::string& seed : kFreshWalkSeeds) {
    const std::string name = "fresh-" + seed;
    const json r =
        simulate_and_verify(name, {"--path", "walk:0.3", "--duration", "600", "--seed", seed}, {"--filter", "motion"});
    const json& l = r["localizable"];
    if (l["fixes"].get<int>() == 0) continue;
    const WhereTheFixesAre w = where_the_fixes_are(path(name + "-out/positions.csv"));
    EXPECT_LE(l["error_m"]["max"].get<double>(), 0.05) << "seed " << seed << ": " << w.worst << "; " << l.dump();
    EXPECT_LE(l["error_m"]["p99"].get<double>(), 0.025) << "seed " << seed << " " << l.dump();
    ++walks;
    p99_sum += l["error_m"]["p99"].get<double>();
    p50_sum += l["error_m"]["p50"].get<double>();
    localizable_cycles += w.localizable_cycles;
    usable += w.usable;
  }
  ASSERT_GE(walks, 10);
  EXPECT_LE(p99_sum / walks, 0.021);
  EXPECT_LE(p50_sum / walks, 0.007);
  // The limit on a fix's 1σ buys the target with fixes withheld: not with most of them.
  EXPECT_GE(static_cast<double>(usable) / localizable_cycles, 0.80) << usable << " of " << localizable_cycles;
}

TEST_F(Verify, FreshWalksNeverLockOntoAnEchosSolution) {
  // The same ten-minute walks through the house, where two beacons per room and echoes
  // through the doors make two-beacon solutions that fit the readings metres from the robot:
  // the core must not follow one (before it checked that a lone root is heard and that no
  // reading left out is shorter than the fix allows, walks had fixes metres off for seconds).
  // Through the track filter, which does not smooth a gross error away: on these walks the
  // worst fix is 40-69 mm, the p99 20-26 mm (docs/verify.md).
  int walks = 0;
  for (const std::string& seed : kFreshWalkSeeds) {
    const std::string name = "echo-" + seed;
    const json r =
        simulate_and_verify(name, {"--path", "walk:0.3", "--duration", "600", "--seed", seed}, {"--filter", "track"});
    const json& l = r["localizable"];
    if (l["fixes"].get<int>() == 0) continue;
    ++walks;
    const WhereTheFixesAre w = where_the_fixes_are(path(name + "-out/positions.csv"));
    EXPECT_LE(l["error_m"]["max"].get<double>(), 0.075) << "seed " << seed << ": " << w.worst << "; " << l.dump();
    EXPECT_LE(l["error_m"]["p99"].get<double>(), 0.03) << "seed " << seed << " " << l.dump();
  }
  EXPECT_GE(walks, 10);
}

TEST(RandomWalk, DrivesLikeARobotBrakingAndTurningOnTheSpotAtWalls) {
  // walk:V: never faster than V, speeding up and braking at no more than 0.5 m/s², turning
  // only on the spot at 90°/s or while driving (the wander), never through a wall, and it
  // gets around: it stops at walls and drives off again.
  const geometry::PlanFile p = example_plan();
  const coverage::Scene scene(p.floorplan);
  const auto walk = verification::random_walk(scene, 0.3, 300.0, 3);
  ASSERT_GT(walk.path.size(), 2900u);
  double distance = 0.0, previous_speed = 0.0;
  int stops = 0;
  for (std::size_t i = 1; i < walk.path.size(); ++i) {
    const auto& a = walk.path[i - 1];
    const auto& b = walk.path[i];
    const double dt = b.t_s - a.t_s;
    const double step = std::hypot(b.x - a.x, b.y - a.y);
    const double speed = step / dt;
    EXPECT_LE(speed, 0.3 + 1e-9) << "at " << b.t_s;
    EXPECT_LE(std::abs(speed - previous_speed), 0.5 * dt + 1e-9)
        << "at " << b.t_s << " " << speed << " " << previous_speed;
    EXPECT_FALSE(scene.wall_between({a.x, a.y}, {b.x, b.y}, 0.0)) << "at " << b.t_s;
    const double turn = std::abs(std::remainder(b.heading_deg - a.heading_deg, 360.0));
    if (step < 1e-12) {
      EXPECT_LE(turn, 90.0 * dt + 1e-6) << "at " << b.t_s << " " << turn << " " << previous_speed;
    }
    stops += previous_speed > 0.0 && step < 1e-12;
    distance += step;
    previous_speed = speed;
  }
  EXPECT_GT(distance, 50.0);
  EXPECT_GT(stops, 10);
}

// A 6 × 3 m room, one beacon on its west wall at (0, 1) looking east, the robot at (5, 1)
// behind a tall pillar: only wall bounces reach it, the south wall's (image (5, −1), 5.39 m)
// and the north wall's (image (5, 5), 6.40 m). Furniture on a bounce's leg blocks it as it blocks
// a direct path, by the same height rule: a tall box on the south bounce's first leg leaves the
// north one; the same box lower than the emitter does not.
std::vector<double> bounce_flights_m(double box_height_m) {
  nlohmann::json room = {
      {"id", "r"},
      {"polygon", {{0, 0}, {6, 0}, {6, 3}, {0, 3}}},
      {"obstacles",
       {{{"name", "pillar"}, {"polygon", {{2.3, 0.8}, {2.7, 0.8}, {2.7, 1.2}, {2.3, 1.2}}}, {"height_m", 3.0}},
        {{"name", "box"},
         {"polygon", {{1.15, 0.3}, {1.35, 0.3}, {1.35, 0.7}, {1.15, 0.7}}},
         {"height_m", box_height_m}}}}};
  geometry::PlanFile plan;
  plan.floorplan = plan_from_json(
      {{"format", "sappo-floorplan"}, {"version", 1}, {"name", "bounce"}, {"rooms", {room}}}, "bounce.json");
  plan.beacons = beacons_from_json({{{"id", "A"}, {"room", "r"}, {"x", 0}, {"y", 1}, {"yaw_deg", 0}}}, plan.floorplan);
  const coverage::Scene scene(plan.floorplan);
  verification::SimulationOptions o = verification::SimulationOptions::noiseless();
  o.reflections = true;
  verification::Trajectory path;
  path.path = {{0.0, 5.0, 1.0, 180.0}};
  path.stations = true;
  path.bursts_per_station = 1;
  EXPECT_FALSE(scene.hears(plan.beacons[0], {5.0, 1.0}));
  std::vector<double> out;
  const auto simulated = verification::simulate(scene, plan, path, o);
  EXPECT_TRUE(simulated.ok()) << simulated.error->str();
  if (!simulated.ok()) return {};
  for (const auto& row : simulated.value->log) {
    out.push_back(row.tof_us * 1e-6 * 343.4);
  }
  return out;
}

TEST(Simulate, FurnitureOnAReflectionsLegBlocksItLikeADirectPath) {
  const auto low = bounce_flights_m(0.5), tall = bounce_flights_m(1.8);
  ASSERT_EQ(low.size(), 1u);
  ASSERT_EQ(tall.size(), 1u);
  // Each flight is its unfolded path less the robot's and the beacon's apothems (0.19 m).
  EXPECT_NEAR(low[0], std::hypot(5.0, 2.0) - 0.19, 0.01);   // the south bounce
  EXPECT_NEAR(tall[0], std::hypot(5.0, 4.0) - 0.19, 0.01);  // the north one
}

TEST_F(Verify, SimulateIsReproducibleBySeed) {
  for (const char* seed : {"7", "7", "8"}) {
    const auto r = run_sappo(
        {"simulate", plan(), "--path", "grid:1.0", "--bursts", "2", "--seed", seed, "-o",
         path(std::string("seed") + seed + "-" + std::to_string(fs::exists(path("seed7-0.csv"))) + ".csv"), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string a = read_file(path("seed7-0.csv")), b = read_file(path("seed7-1.csv"));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, read_file(path("seed8-1.csv")));
  EXPECT_EQ(read_file(path("seed7-0.truth.csv")), read_file(path("seed7-1.truth.csv")));
  EXPECT_EQ(a.rfind("cycle,t_s,robot,beacon,tof_us,temperature_c\n", 0), 0u);
}

TEST_F(Verify, AWalksTruthThroughADoorwayIsAPathSimulateAccepts) {
  // Seed 195's walk crosses the wall between the living room and the kitchen in its first minute.
  auto r = run_sappo({"simulate", plan(), "--path", "walk:0.3", "--duration", "60", "--seed", "195", "-o",
                      path("door.csv"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const coverage::Scene scene(example_plan().floorplan);
  const auto truth = verification::load_path(path("door.truth.csv"));
  ASSERT_TRUE(truth.ok()) << truth.error->str();
  int in_doorway = 0;
  for (const auto& at : *truth.value) {
    bool in_room = false;
    for (std::size_t k = 0; k < scene.room_count(); ++k)
      in_room = in_room || scene.room_region(k).contains({at.x, at.y});
    in_doorway += in_room ? 0 : 1;
  }
  EXPECT_GT(in_doorway, 0);
  const auto off = verification::first_off_floor(scene, *truth.value);
  EXPECT_FALSE(off.has_value()) << (off ? off->why : "");
  r = run_sappo({"simulate", plan(), "--path", path("door.truth.csv"), "-o", path("door-again.csv"), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // A point in the wall beside the door is still refused.
  write_file(path("in-wall.csv"), "t_s,x,y,heading_deg\n0,7.55,1.0,0\n");
  r = run_sappo({"simulate", plan(), "--path", path("in-wall.csv"), "-o", path("in-wall-log.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("line 2: (7.550, 1.000) is outside every room and open doorway"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("in-wall-log.csv")));
  // So is one on the sofa (furniture lower than the emitter blocks no signal, but no robot
  // stands inside it), on the line where it comes.
  write_file(path("on-sofa.csv"), "t_s,x,y,heading_deg\n0,2.0,2.0,0\n1,2.0,1.0,0\n");
  r = run_sappo({"simulate", plan(), "--path", path("on-sofa.csv"), "-o", path("on-sofa-log.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find(
          "on-sofa.csv: line 3: (2.000, 1.000) is inside obstacle 'sofa' of room 'living': no robot can be there"),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("on-sofa-log.csv")));
}

TEST_F(Verify, BurstsIntoThePreviousBurstsEchoesAreWarnedOf) {
  // Under the confirmation cycle the next burst goes as soon as the last beacon has answered,
  // so an echo of the previous one can come first: verify says so. Not for the echo wait, nor
  // for the quiet cycle, which holds each burst until the echoes the walls make have passed.
  for (const char* cycle : {"confirm", "echo", "quiet"}) {
    const std::string name = std::string("cycle-") + cycle;
    auto r = run_sappo({"simulate", plan(), "--path", "walk:0.3", "--duration", "20", "--cycle", cycle, "-o",
                        path(name + ".csv"), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const bool confirm = std::string(cycle) == "confirm";
    r = run_sappo({"verify", plan(), "--log", path(name + ".csv"), "-o", path(name + "-text")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find("Warning: ") != std::string::npos, confirm) << cycle << r.out;
    r = run_sappo({"verify", plan(), "--log", path(name + ".csv"), "--json", "-o", path(name + "-json")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["echo_overlap"].get<bool>(), confirm) << cycle;
    EXPECT_EQ(j["min_cycle_ms"].get<double>(), 30.0);
    const double into = j["bursts_into_echoes"].get<double>();
    if (confirm) {
      EXPECT_LT(j["median_cycle_ms"].get<double>(), 20.0);
      EXPECT_GT(into, 0.5);
      EXPECT_NE(r.err.find("sappo verify: Warning: "), std::string::npos) << r.err;
    } else {
      EXPECT_LT(into, 0.01) << cycle;
      EXPECT_EQ(r.err.find("Warning"), std::string::npos) << r.err;
      // Replayed through a range filter the robot did not run, its fixes lag a little: still
      // no warning.
      r = run_sappo(
          {"verify", plan(), "--log", path(name + ".csv"), "--json", "--filter", "ma", "-o", path(name + "-ma")});
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_FALSE(json::parse(r.out)["echo_overlap"].get<bool>()) << cycle;
      if (std::string(cycle) == "echo")
        EXPECT_NEAR(j["median_cycle_ms"].get<double>(), 30.0, 1e-3);
      else
        EXPECT_LT(j["median_cycle_ms"].get<double>(), 28.0);
    }
  }
}

TEST_F(Verify, TheQuietCycleBurstsSoonerThanTheEchoWaitAndKeepsEveryFixWithinFiveCentimetres) {
  // The seed's confirmation cycle with the robot's core holding each burst until no wall
  // bounce of the last ones can beat a beacon's direct path: more fixes a second than the
  // 30 ms echo wait, on the same walk, and none of them further off (docs/verify.md).
  // On the fresh five-minute walk; on seeds 5101-5107 the quiet cycle's worst fix is 24-35
  // mm, its median 0.85-0.95 of the echo wait's, 1.3-2.6 times as many fixes, bursts 20-25 ms
  // apart at the median.
  const std::vector<std::string> walk = {"--path", "walk:0.3", "--duration", "300", "--seed", kFreshShortWalkSeed};
  std::vector<std::string> quiet_walk = walk;
  quiet_walk.insert(quiet_walk.end(), {"--cycle", "quiet"});
  const json quiet = simulate_and_verify("quiet-walk", quiet_walk, {"--filter", "motion"});
  const json echo = simulate_and_verify("echo-walk", walk, {"--filter", "motion"});
  const auto& q = quiet["localizable"];
  ASSERT_GT(q["fixes"].get<int>(), 0) << quiet.dump();
  EXPECT_LE(q["error_m"]["max"].get<double>(), 0.05) << quiet.dump();
  EXPECT_LE(q["error_m"]["p50"].get<double>(), 1.3 * echo["localizable"]["error_m"]["p50"].get<double>());
  EXPECT_GT(quiet["fixes"].get<double>(), 1.2 * echo["fixes"].get<double>()) << quiet.dump() << echo.dump();
  EXPECT_LT(quiet["median_cycle_ms"].get<double>(), 28.0);
  EXPECT_FALSE(quiet["echo_overlap"].get<bool>());
  // A random wait after the replies belongs to the confirmation cycles; the echo wait refuses it.
  const auto r = run_sappo(
      {"simulate", plan(), "--path", "walk:0.3", "--duration", "5", "--dither-ms", "5", "-o", path("dither-echo.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--dither-ms: applies to --cycle confirm or quiet"), std::string::npos) << r.err;
}

TEST_F(Verify, AFloorPlanWithBeaconsPlacedByHandWorksLikeTheirPlan) {
  // The example house with its example beacons is what the fixture's plan holds: the same
  // log from either, and verify takes either too.
  const std::string house = example_path("house.json"), beacons = example_path("house.beacons.json");
  auto r = run_sappo({"simulate", house, "--beacons", beacons, "--path", "grid:1.0", "--bursts", "2", "-o",
                      path("byhand.csv"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_sappo({"simulate", plan(), "--path", "grid:1.0", "--bursts", "2", "-o", path("byplan.csv"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(path("byhand.csv")), read_file(path("byplan.csv")));
  const auto a = run_sappo({"verify", house, "--beacons", beacons, "--log", path("byhand.csv"), "--truth",
                            path("byhand.truth.csv"), "--json", "-o", path("byhand-out")});
  const auto b = run_sappo({"verify", plan(), "--log", path("byplan.csv"), "--truth", path("byplan.truth.csv"),
                            "--json", "-o", path("byplan-out")});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  // A plan given as the floor plan is refused, naming the rule.
  r = run_sappo({"verify", plan(), "--beacons", beacons, "--log", path("byhand.csv"), "-o", path("refused")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("must be \"sappo-floorplan\""), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;  // not the plan's keys, one by one
  EXPECT_FALSE(fs::exists(path("refused")));
}

TEST_F(Verify, JsonHasTheSpecKeysAndPositionsHaveTheirColumns) {
  const json r = simulate_and_verify("keys", {"--path", "grid:0.5", "--bursts", "1"});
  for (const char* key : {"fixes", "cycles", "error_m", "within_1cm", "within_2cm", "rmse_m", "crlb_rmse_m",
                          "localizable", "settled", "rooms", "statuses"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  for (const char* key : {"mean", "p50", "p90", "p99", "max"}) EXPECT_TRUE(r["error_m"].contains(key)) << key;
  ASSERT_EQ(r["rooms"].size(), 6u);
  EXPECT_EQ(r["rooms"][0]["id"], "living");
  const std::string csv = read_file(path("keys-out/positions.csv"));
  EXPECT_EQ(
      csv.rfind("robot,cycle,t_s,status,x,y,hdop,used,room,truth_x,truth_y,error_m,plan_localizable,settled\n", 0), 0u);
  // One row per cycle, each with the header's 14 fields.
  std::istringstream lines(csv);
  std::string line;
  int rows = -1;
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 13) << line;
    ++rows;
  }
  EXPECT_EQ(rows, r["cycles"].get<int>());
}

TEST_F(Verify, WithoutTruthItReplaysAndSaysThereIsNothingToCompare) {
  ASSERT_EQ(
      run_sappo({"simulate", plan(), "--path", "grid:1.0", "--bursts", "2", "-o", path("nt.csv"), "--quiet"}).exit_code,
      0);
  const std::string out = path("nt-out");
  fs::create_directories(out);
  const auto r = run_sappo({"verify", plan(), "--log", path("nt.csv"), "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("No truth given"), std::string::npos) << r.out;
  const std::string csv = read_file(out + "/positions.csv");
  EXPECT_NE(csv.find(",ok,"), std::string::npos);
}

}  // namespace
}  // namespace sappo::test
