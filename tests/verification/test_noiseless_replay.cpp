// A noiseless log replayed exactly (issue 19): a log this test writes itself, independently of
// `sappo simulate` (its own paths, its own hearing test from SPEC §3, its own flight times),
// for a robot driving through the seed's test room (10 × 4.5 m) with the four beacons the
// planner places there and point transducers (ring_side_m = beacon_side_m = 0: a flight is
// centre to centre). Every fix from exact readings must be exact: nothing the core does to
// late detections, echoes or a starting range track may move a reading that is none of those.
//
// Through the library (verification::replay, as `sappo verify` replays; and the core in
// float, as the robot runs it) and once through the binary, as a user would.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sappo/core/core.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/verification/logs.hpp"
#include "sappo/verification/verify.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "gross_support.hpp"
#include "random.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fc = firmware_config;
namespace vf = verification;
namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kBurst_s = 0.03;  // one burst per 30 ms (min_cycle_ms)
constexpr double kSpeed_mps = 0.3;
constexpr double kRoomX = 10.0, kRoomY = 4.5;
constexpr double kRadius = 0.2;  // robot_radius_m: the centre keeps this far off the walls

// The seed room as `sappo plan examples/seed_room.json` plans it (with point transducers the
// planner places the same four beacons), through the real loaders.
geometry::PlanFile seed_room_plan() {
  geometry::PlanFile plan;
  plan.floorplan = plan_from_json(
      {{"format", "sappo-floorplan"},
       {"version", 1},
       {"name", "Seed test room"},
       {"rooms", {{{"id", "living"}, {"polygon", {{0, 0}, {kRoomX, 0}, {kRoomX, kRoomY}, {0, kRoomY}}}}}},
       {"system", {{"ring_side_m", 0}, {"beacon_side_m", 0}}}},
      "seed_room.json");
  plan.beacons = beacons_from_json({{{"id", "B1"}, {"room", "living"}, {"x", 0.0}, {"y", 0.0}, {"yaw_deg", 45.0}},
                                    {{"id", "B2"}, {"room", "living"}, {"x", 1.623}, {"y", 4.5}, {"yaw_deg", 310.9}},
                                    {{"id", "B3"}, {"room", "living"}, {"x", 8.329}, {"y", 0.0}, {"yaw_deg", 130.2}},
                                    {{"id", "B4"}, {"room", "living"}, {"x", 10.0}, {"y", 4.5}, {"yaw_deg", 225.0}}},
                                   plan.floorplan);
  plan.floorplan.source = "plan.json";
  plan.tool_version = "0.1.0";
  return plan;
}

struct Pose {
  double x = 0, y = 0, heading_rad = 0;
  double from_turn_s = 0;  // time to the nearest change of heading (the lawn-mower's corners)
};

// The lawn-mower: passes 0.5 m apart (along x or along y), the centre 0.2 m off the walls,
// at a constant speed with sharp corners; one pose per burst.
std::vector<Pose> lawn_mower(bool along_x) {
  std::vector<std::pair<double, double>> corners;
  const double lo = kRadius, hi_x = kRoomX - kRadius, hi_y = kRoomY - kRadius;
  bool forward = true;
  if (along_x) {
    for (double y = lo; y <= hi_y + 1e-9; y += 0.5, forward = !forward) {
      corners.push_back({forward ? lo : hi_x, y});
      corners.push_back({forward ? hi_x : lo, y});
    }
  } else {
    for (double x = lo; x <= hi_x + 1e-9; x += 0.5, forward = !forward) {
      corners.push_back({x, forward ? lo : hi_y});
      corners.push_back({x, forward ? hi_y : lo});
    }
  }
  std::vector<double> at{0.0};  // arc length at each corner
  for (std::size_t i = 1; i < corners.size(); ++i) {
    at.push_back(at.back() +
                 std::hypot(corners[i].first - corners[i - 1].first, corners[i].second - corners[i - 1].second));
  }
  std::vector<Pose> out;
  std::size_t seg = 1;
  for (long k = 0; kSpeed_mps * kBurst_s * static_cast<double>(k) <= at.back(); ++k) {
    const double s = kSpeed_mps * kBurst_s * static_cast<double>(k);
    while (seg + 1 < corners.size() && at[seg] < s) ++seg;
    const auto& [ax, ay] = corners[seg - 1];
    const auto& [bx, by] = corners[seg];
    const double f = (s - at[seg - 1]) / (at[seg] - at[seg - 1]);
    Pose p{ax + f * (bx - ax), ay + f * (by - ay), std::atan2(by - ay, bx - ax)};
    // The path's start counts as a corner too: the motion filter starts there, taking the
    // robot for standing still.
    p.from_turn_s = std::min(s - at[seg - 1], at[seg] - s) / kSpeed_mps;
    out.push_back(p);
  }
  return out;
}

// A smooth random drive at constant speed: the turn rate wanders (uniform steps from
// PortableRandom, so that the path is the same with every standard library), up to
// 0.8 rad/s, and turns hard (1.5 rad/s) towards the middle when 0.8 m ahead leaves the room
// less 0.25 m. Always turning: a constant-velocity filter lags it (the motion filter's test).
std::vector<Pose> smooth_walk(std::uint64_t seed, double seconds) {
  PortableRandom rng(seed);
  auto uniform = [&rng] { return rng.uniform(); };
  double x = 3.0 + 4.0 * uniform(), y = 1.5 + 1.5 * uniform(), heading = 2.0 * kPi * uniform(), turn = 0.0;
  std::vector<Pose> out;
  for (long k = 0; kBurst_s * static_cast<double>(k) <= seconds; ++k) {
    out.push_back({x, y, heading, 0.0});
    turn = std::clamp(turn + 0.2 * (uniform() - 0.5), -0.8, 0.8);
    const double ahead_x = x + 0.8 * std::cos(heading), ahead_y = y + 0.8 * std::sin(heading);
    const double m = kRadius + 0.25;
    if (ahead_x < m || ahead_x > kRoomX - m || ahead_y < m || ahead_y > kRoomY - m) {
      const double to_middle = std::atan2(kRoomY / 2 - y, kRoomX / 2 - x);
      turn = std::remainder(to_middle - heading, 2.0 * kPi) > 0 ? 1.5 : -1.5;
    }
    heading += turn * kBurst_s;
    x += kSpeed_mps * kBurst_s * std::cos(heading);
    y += kSpeed_mps * kBurst_s * std::sin(heading);
  }
  return out;
}

// SPEC §3, "beacon b hears p", from the definition: slant range, the arc (inclusive), both
// vertical cones. Line of sight is always clear here: one empty convex room, every beacon on
// its boundary.
bool hears(const geometry::Beacon& b, const geometry::SystemParams& sys, double x, double y) {
  return hears_in_the_open(b, sys, x, y);
}

struct NoiselessLog {
  std::vector<vf::LogRow> rows;
  std::vector<Pose> poses;  // by burst (= cycle number)
  std::string csv, truth_csv;
  int two_heard = 0;  // bursts that at least two beacons heard: where a fix can be
};

// One burst per pose, one reading per beacon that hears the robot: the centre-to-centre slant
// at the speed of sound of dry air at 20 °C (SPEC §2), written with 17 digits (exact in double).
NoiselessLog write_log(const geometry::PlanFile& plan, const std::vector<Pose>& poses) {
  NoiselessLog log;
  log.poses = poses;
  const auto& sys = plan.floorplan.system;
  const double c = 331.3 * std::sqrt(1.0 + 20.0 / 273.15);
  std::ostringstream csv, truth;
  csv << vf::kLogHeader << '\n';
  truth << vf::kPathHeader << '\n';
  char buf[256];
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Pose& p = poses[k];
    char t_text[32];
    std::snprintf(t_text, sizeof t_text, "%.2f", kBurst_s * static_cast<double>(k));
    const double t_s = std::strtod(t_text, nullptr);
    std::snprintf(buf, sizeof buf, "%s,%.17g,%.17g,%.17g\n", t_text, p.x, p.y, p.heading_rad / kDeg);
    truth << buf;
    int heard = 0;
    for (std::size_t b = 0; b < plan.beacons.size(); ++b) {
      const geometry::Beacon& beacon = plan.beacons[b];
      if (!hears(beacon, sys, p.x, p.y)) continue;
      const double dh = beacon.z - sys.emitter_height_m;
      const double slant =
          std::sqrt((p.x - beacon.x) * (p.x - beacon.x) + (p.y - beacon.y) * (p.y - beacon.y) + dh * dh);
      const double tof_us = slant / c * 1e6;
      std::snprintf(buf, sizeof buf, "%zu,%s,R1,%s,%.17g,20\n", k, t_text, beacon.id.c_str(), tof_us);
      csv << buf;
      log.rows.push_back(
          {static_cast<long long>(k), t_s, "R1", static_cast<int>(b), tof_us, 20.0});  // as the row reads back
      ++heard;
    }
    log.two_heard += heard >= 2;
  }
  log.csv = csv.str();
  log.truth_csv = truth.str();
  return log;
}

// A replay's verdict against the truth: usable fixes, the largest error among them, and the
// largest among those a constant-velocity filter has had `settle_s` to follow (from_turn_s).
struct Outcome {
  int usable = 0, cycles = 0, over_1mm = 0;
  double max_error = 0, max_error_settled = 0;
  std::string worst;
};

struct Judge {
  const NoiselessLog& log;
  double settle_s;
  Outcome out;
  void operator()(long long cycle, bool usable, double x, double y) {
    ++out.cycles;
    if (!usable) return;
    ++out.usable;
    const Pose& p = log.poses[static_cast<std::size_t>(cycle)];
    const double e = std::hypot(x - p.x, y - p.y);
    out.over_1mm += e > 1e-3;
    if (e > out.max_error) {
      out.max_error = e;
      char buf[160];
      std::snprintf(buf, sizeof buf, "cycle %lld at (%.3f, %.3f): %.3f mm off", cycle, p.x, p.y, e * 1e3);
      out.worst = buf;
    }
    if (p.from_turn_s >= settle_s) out.max_error_settled = std::max(out.max_error_settled, e);
  }
};

Outcome replay_double(const geometry::PlanFile& plan, const NoiselessLog& log, core::RangeFilter filter,
                      double settle_s = 0) {
  vf::VerifyOptions options;
  options.filter = filter;
  Judge judge{log, settle_s, {}};
  const auto replayed = vf::replay(plan, log.rows, options);
  EXPECT_TRUE(replayed.ok()) << replayed.error->str();
  if (!replayed.ok()) return {};
  for (const vf::FixRecord& f : *replayed.value) judge(f.cycle, f.usable(), f.x, f.y);
  return judge.out;
}

// The robot's core: float, its deployment filled from the plan's values (one room, no openings
// or obstacles here), the plan's options.
Outcome replay_float(const geometry::PlanFile& plan, const NoiselessLog& log, core::RangeFilter filter,
                     double settle_s = 0) {
  using Limits = core::DefaultLimits;
  const auto& sys = plan.floorplan.system;
  auto deployment = std::make_unique<core::Deployment<float, Limits>>();
  deployment->emitter_z_m = static_cast<float>(sys.emitter_height_m);
  deployment->emitter_cone_rad = static_cast<float>(sys.emitter_cone_deg * kDeg);
  deployment->emitter_tilt_rad = static_cast<float>(sys.emitter_tilt_deg * kDeg);
  deployment->robot_radius_m = static_cast<float>(sys.robot_radius_m);
  deployment->ring.sides = sys.ring_sides;
  deployment->ring.side_m = static_cast<float>(sys.ring_side_m);
  deployment->receivers.side_m = static_cast<float>(sys.beacon_side_m);
  const auto& polygon = plan.floorplan.rooms.at(0).polygon;
  EXPECT_TRUE(deployment->add_room_with(static_cast<int>(polygon.size()), [&](int i) {
    const auto& v = polygon[static_cast<std::size_t>(i)];
    return core::Vec2<float>{static_cast<float>(v.x), static_cast<float>(v.y)};
  }));
  for (std::size_t i = 0; i < plan.beacons.size(); ++i) {
    const geometry::Beacon& b = plan.beacons[i];
    core::BeaconSite<float> site;
    site.id = static_cast<std::uint8_t>(i + 1);
    site.position_m = {static_cast<float>(b.x), static_cast<float>(b.y)};
    site.z_m = static_cast<float>(b.z);
    site.yaw_rad = static_cast<float>(b.yaw_deg * kDeg);
    site.arc_rad = static_cast<float>(b.arc_deg * kDeg);
    site.transducers = b.transducer_count();
    site.range_m = static_cast<float>(b.range_m);
    site.cone_rad = static_cast<float>(b.cone_deg * kDeg);
    site.tilt_rad = static_cast<float>(b.tilt_deg * kDeg);
    site.room = 0;
    EXPECT_TRUE(deployment->add_beacon(site));
  }
  auto localizer = std::make_unique<core::Localizer<float, Limits>>(*deployment, robot_options(plan, filter));
  core::Fix<float, Limits> fix;
  Judge judge{log, settle_s, {}};
  std::vector<core::Reading<float>> readings;
  for (std::size_t i = 0; i < log.rows.size();) {
    readings.clear();
    std::size_t j = i;
    for (; j < log.rows.size() && log.rows[j].cycle == log.rows[i].cycle; ++j) {
      readings.push_back({log.rows[j].beacon, static_cast<float>(log.rows[j].tof_us), 20.0f});
    }
    localizer->update({static_cast<float>(log.rows[i].t_s), readings.data(), static_cast<int>(readings.size())}, &fix);
    judge(log.rows[i].cycle, fix.usable(), static_cast<double>(fix.position.x), static_cast<double>(fix.position.y));
    i = j;
  }
  return judge.out;
}

std::string describe(const Outcome& o) {
  return std::to_string(o.usable) + " usable of " + std::to_string(o.cycles) + " cycles, " +
         std::to_string(o.over_1mm) + " more than 1 mm off; worst " + o.worst;
}

struct Drive {
  const char* name;
  std::vector<Pose> (*poses)();
};
void PrintTo(const Drive& d, std::ostream* os) { *os << d.name; }

class NoiselessReplay : public ::testing::TestWithParam<Drive> {};

TEST_P(NoiselessReplay, EveryUsableFixIsWithinAMillimetre) {
  const geometry::PlanFile plan = seed_room_plan();
  const NoiselessLog log = write_log(plan, GetParam().poses());
  for (const Pose& p : log.poses) {
    ASSERT_TRUE(p.x >= kRadius - 1e-9 && p.x <= kRoomX - kRadius + 1e-9 && p.y >= kRadius - 1e-9 &&
                p.y <= kRoomY - kRadius + 1e-9)
        << "the path leaves the navigable region at (" << p.x << ", " << p.y << ")";
  }
  ASSERT_GT(log.two_heard, 9000);
  // The default (no filter), in the tool's double and the robot's float: exact readings, exact
  // fixes. (Float: a 10 m coordinate holds 1 µm; the fixes come within 0.01 mm.)
  for (const bool robot : {false, true}) {
    SCOPED_TRACE(robot ? "float" : "double");
    const Outcome o =
        robot ? replay_float(plan, log, core::RangeFilter::kNone) : replay_double(plan, log, core::RangeFilter::kNone);
    EXPECT_LE(o.max_error, 1e-3) << describe(o);
    // Not by withholding: nearly every burst that two beacons hear gives a usable fix (the
    // rest have two beacons nearly in line with the robot, kPoorGeometry).
    EXPECT_GE(o.usable, static_cast<int>(0.98 * log.two_heard))
        << describe(o) << "; " << log.two_heard << " heard by two";
  }
}

// The motion filter (--filter motion) averages positions with a constant-velocity model: on a
// straight drive at constant speed it is exact too, once it has followed the robot for a few
// seconds; into a corner, or a curve, it lags, as any such filter must (it cannot tell a turn
// from noise at once). Measured: 20.4 mm off at the lawn-mower's sharp corners (the heading
// turns 90° between two bursts), 3.6 mm on the smooth walks (3.2 mm in their curves, up to
// 0.45 m/s² sideways, and 3.6 mm two fixes after the filter's start, which takes the robot
// for standing still); 5 s or more from a corner, 0.01 mm.
TEST_P(NoiselessReplay, TheMotionFilterIsExactOnStraightDrivesAndLagsTurnsBoundedly) {
  const geometry::PlanFile plan = seed_room_plan();
  const NoiselessLog log = write_log(plan, GetParam().poses());
  // The lawn-mower drives straight between its corners; the smooth walks always turn.
  const bool lawn = std::any_of(log.poses.begin(), log.poses.end(), [](const Pose& p) { return p.from_turn_s > 5.0; });
  for (const bool robot : {false, true}) {
    SCOPED_TRACE(robot ? "float" : "double");
    const double settle_s = 5.0;
    const Outcome o = robot ? replay_float(plan, log, core::RangeFilter::kMotion, settle_s)
                            : replay_double(plan, log, core::RangeFilter::kMotion, settle_s);
    if (lawn) {
      EXPECT_LE(o.max_error_settled, 1e-3) << describe(o);
    }
    EXPECT_LE(o.max_error, lawn ? 0.025 : 0.005) << describe(o);
    EXPECT_GE(o.usable, static_cast<int>(0.97 * log.two_heard))
        << describe(o) << "; " << log.two_heard << " heard by two";
  }
}

INSTANTIATE_TEST_SUITE_P(Drives, NoiselessReplay,
                         ::testing::Values(Drive{"LawnMowerAlongX", [] { return lawn_mower(true); }},
                                           Drive{"LawnMowerAlongY", [] { return lawn_mower(false); }},
                                           Drive{"SmoothWalkSeed1", [] { return smooth_walk(1, 300.0); }},
                                           Drive{"SmoothWalkSeed2", [] { return smooth_walk(2, 300.0); }}),
                         [](const ::testing::TestParamInfo<Drive>& p) { return std::string(p.param.name); });

// As the user replays such a log: `sappo verify --filter none` on the files, every fix within
// 1 mm, the same fixes as the library's replay.
TEST(NoiselessReplayCli, SappoVerifyGivesEveryFixWithinAMillimetre) {
  const std::string dir = temp_dir("noiseless-replay");
  const geometry::PlanFile plan = seed_room_plan();
  const NoiselessLog log = write_log(plan, lawn_mower(false));
  write_file(dir + "/plan.json", geometry::plan_to_json(plan));
  write_file(dir + "/log.csv", log.csv);
  write_file(dir + "/truth.csv", log.truth_csv);
  fs::create_directories(dir + "/out");
  const auto r = run_sappo({"verify", dir + "/plan.json", "--log", dir + "/log.csv", "--truth", dir + "/truth.csv",
                            "--filter", "none", "--json", "-o", dir + "/out"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["fixes"].get<int>(), replay_double(plan, log, core::RangeFilter::kNone).usable);
  EXPECT_GT(j["fixes"].get<int>(), 9000);
  EXPECT_LE(j["error_m"]["max"].get<double>(), 1e-3) << j.dump();
  EXPECT_DOUBLE_EQ(j["within_1cm"].get<double>(), 1.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
