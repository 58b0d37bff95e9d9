// The two-beacon mirror lock (issue 34) on logs this test writes itself, independently of
// `sappo simulate`: in every room that holds exactly two beacons, of the example house with
// its example beacons and of a budget plan, a lawn-mower drive (lanes 0.37 m apart, along x
// and along y) crosses the line of the room's two beacons back and forth. Each burst is heard
// by those two beacons only, where the test's own hearing check (SPEC §3: range, arc, both
// cones, line of sight inside the room) says they hear it, at the exact centre-to-centre
// flight (point transducers) with 25 µs Gaussian jitter. Where the roots meet on the beacons'
// line they swap, and a core that kept the side it had would carry the mirror root out as
// `ok`; no usable fix may be more than kGross_m off, under any filter, in double or float.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gross_support.hpp"
#include "sappo/coverage/coverage.hpp"
#include "sappo/coverage/scene.hpp"
#include "random.hpp"

namespace sappo::test {
namespace {

namespace vf = verification;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kBurst_s = 0.03;
constexpr double kSpeed_mps = 0.3;
constexpr double kLane_m = 0.37;
constexpr double kJitter_us = 25.0;

struct Rect {
  double x0, y0, x1, y1;
};

// A rectilinear room cut into rectangles at each vertex's x: in each slab between two such x,
// the room's inside at the slab's middle (pairs of its horizontal edges' y).
std::vector<Rect> slabs(const std::vector<geometry::Vec2>& polygon) {
  std::vector<double> xs;
  for (const auto& v : polygon) xs.push_back(v.x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), xs.end());
  std::vector<Rect> out;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double mid = 0.5 * (xs[i] + xs[i + 1]);
    std::vector<double> ys;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const auto& a = polygon[k];
      const auto& b = polygon[(k + 1) % polygon.size()];
      if (std::abs(a.y - b.y) < 1e-9 && std::min(a.x, b.x) < mid && std::max(a.x, b.x) > mid) ys.push_back(a.y);
    }
    std::sort(ys.begin(), ys.end());
    for (std::size_t k = 0; k + 1 < ys.size(); k += 2) out.push_back({xs[i], ys[k], xs[i + 1], ys[k + 1]});
  }
  return out;
}

bool rectilinear(const std::vector<geometry::Vec2>& polygon) {
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const auto& a = polygon[k];
    const auto& b = polygon[(k + 1) % polygon.size()];
    if (std::abs(a.x - b.x) > 1e-9 && std::abs(a.y - b.y) > 1e-9) return false;
  }
  return true;
}

bool inside(const std::vector<geometry::Vec2>& polygon, double x, double y) {
  bool in = false;
  for (std::size_t k = 0, j = polygon.size() - 1; k < polygon.size(); j = k++) {
    const auto& a = polygon[k];
    const auto& b = polygon[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double segment_distance(double px, double py, const geometry::Vec2& a, const geometry::Vec2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((px - a.x) * dx + (py - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(px - a.x - t * dx, py - a.y - t * dy);
}

// Whether the robot's centre may be at (x, y) as far as the room's furniture goes: `margin`
// clear of every piece in its way (reaching below its emitter ring).
bool clear_of_furniture(const geometry::Room& room, const geometry::SystemParams& sys, double margin, double x,
                        double y) {
  for (const geometry::Obstacle& o : room.obstacles) {
    if (!o.in_the_robots_way(sys.emitter_height_m)) continue;
    if (inside(o.polygon, x, y)) return false;
    for (std::size_t k = 0; k < o.polygon.size(); ++k) {
      if (segment_distance(x, y, o.polygon[k], o.polygon[(k + 1) % o.polygon.size()]) < margin) return false;
    }
  }
  return true;
}

// The lawn-mower over a rectangle less `margin` all round: lanes kLane_m apart, along x or y,
// sharp corners, one burst every kBurst_s at kSpeed_mps. Where furniture is in the way the
// robot drives round it unheard: no pose there, the time going on as if it had driven the lane.
std::vector<vf::PathPoint> lawn_mower(const Rect& r, const geometry::Room& room, const geometry::SystemParams& sys,
                                      double margin, bool along_x) {
  const double x0 = r.x0 + margin, x1 = r.x1 - margin, y0 = r.y0 + margin, y1 = r.y1 - margin;
  std::vector<std::pair<double, double>> corners;
  bool forward = true;
  if (along_x) {
    for (double y = y0; y <= y1 + 1e-9; y += kLane_m, forward = !forward) {
      corners.push_back({forward ? x0 : x1, y});
      corners.push_back({forward ? x1 : x0, y});
    }
  } else {
    for (double x = x0; x <= x1 + 1e-9; x += kLane_m, forward = !forward) {
      corners.push_back({x, forward ? y0 : y1});
      corners.push_back({x, forward ? y1 : y0});
    }
  }
  std::vector<vf::PathPoint> out;
  long burst = 0;
  for (std::size_t i = 1; i < corners.size(); ++i) {
    const auto [ax, ay] = corners[i - 1];
    const auto [bx, by] = corners[i];
    const double length = std::hypot(bx - ax, by - ay);
    const double heading = std::atan2(by - ay, bx - ax) / kDeg;
    for (double s = 0.0; s < length; s += kSpeed_mps * kBurst_s, ++burst) {
      // The time as a log holds it, to the centisecond: the same double as read back.
      const double t = std::round(static_cast<double>(burst) * kBurst_s * 100.0) / 100.0;
      const double x = ax + (bx - ax) * s / length, y = ay + (by - ay) * s / length;
      if (clear_of_furniture(room, sys, margin, x, y)) out.push_back({t, x, y, heading});
    }
  }
  return out;
}

// SPEC §3's "b hears p", from the definition, inside one room: the slant within range, the
// bearing within the arc, both cones, and the straight path inside the room's polygon and
// clear of its furniture (the ray's height going from the beacon's to the emitter's).
bool hears(const geometry::Beacon& b, const geometry::SystemParams& sys, const geometry::Room& room, double x,
           double y) {
  if (!hears_in_the_open(b, sys, x, y)) return false;
  const double d = std::hypot(x - b.x, y - b.y);
  for (double s = 0.01; s < d; s += 0.01) {
    const double px = b.x + (x - b.x) * s / d, py = b.y + (y - b.y) * s / d;
    if (!inside(room.polygon, px, py)) return false;
    const double ray_z = b.z + (sys.emitter_height_m - b.z) * s / d;
    for (const geometry::Obstacle& o : room.obstacles) {
      if (ray_z >= o.base_m && ray_z <= o.height_m && inside(o.polygon, px, py)) return false;
    }
  }
  return true;
}

struct DriveLog {
  std::vector<vf::LogRow> rows;
  std::vector<vf::PathPoint> truth;
  int two_heard = 0;  // bursts both beacons heard
};

// One burst per pose; a reading from each of the two beacons that hears it: the slant at the
// speed of sound of dry air at 20 °C (SPEC §2), with Gaussian jitter.
DriveLog write_log(const geometry::PlanFile& plan, const std::vector<int>& pair, const geometry::Room& room,
                   const std::vector<vf::PathPoint>& poses, std::uint64_t seed) {
  DriveLog log;
  log.truth = poses;
  PortableRandom rng(seed);
  const auto& sys = plan.floorplan.system;
  const double c = 331.3 * std::sqrt(1.0 + 20.0 / 273.15);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const vf::PathPoint& p = poses[k];
    int heard = 0;
    for (const int b : pair) {
      const geometry::Beacon& beacon = plan.beacons[static_cast<std::size_t>(b)];
      if (!hears(beacon, sys, room, p.x, p.y)) continue;
      const double dh = beacon.z - sys.emitter_height_m;
      const double slant =
          std::sqrt((p.x - beacon.x) * (p.x - beacon.x) + (p.y - beacon.y) * (p.y - beacon.y) + dh * dh);
      log.rows.push_back(
          {static_cast<long long>(k), p.t_s, "R1", b, slant / c * 1e6 + rng.normal(0.0, kJitter_us), 20.0});
      ++heard;
    }
    log.two_heard += heard == 2;
  }
  return log;
}

// The log and the truth as files (docs/spec.md §11).
std::string log_csv(const geometry::PlanFile& plan, const DriveLog& log) {
  std::string out = std::string(vf::kLogHeader) + "\n";
  char buf[160];
  for (const vf::LogRow& r : log.rows) {
    std::snprintf(buf, sizeof buf, "%lld,%.2f,R1,%s,%.17g,20\n", r.cycle, r.t_s,
                  plan.beacons[static_cast<std::size_t>(r.beacon)].id.c_str(), r.tof_us);
    out += buf;
  }
  return out;
}
std::string truth_csv(const DriveLog& log) {
  std::string out = std::string(vf::kPathHeader) + "\n";
  char buf[160];
  for (const vf::PathPoint& p : log.truth) {
    std::snprintf(buf, sizeof buf, "%.2f,%.17g,%.17g,%.17g\n", p.t_s, p.x, p.y, p.heading_deg);
    out += buf;
  }
  return out;
}

// With SAPPO_MIRROR_LOGS=DIR, the plan, the log and the truth as DIR/NAME.*, for a replay
// through `sappo verify` (docs/verify.md gives the figures so measured).
void keep_log(const std::string& name, const geometry::PlanFile& plan, const DriveLog& log) {
  const char* dir = std::getenv("SAPPO_MIRROR_LOGS");
  if (!dir) return;
  const std::string stem = std::string(dir) + "/" + name;
  write_file(stem + ".plan.json", geometry::plan_to_json(plan));
  write_file(stem + ".csv", log_csv(plan, log));
  write_file(stem + ".truth.csv", truth_csv(log));
}

// The layout with point transducers, so that a flight is centre to centre, as the log has it.
geometry::PlanFile point_transducers(geometry::PlanFile plan) {
  plan.floorplan.system.ring_side_m = 0.0;
  plan.floorplan.system.beacon_side_m = 0.0;
  return plan;
}

// One drive: its log replayed under every filter, in double and float; the gross errors fail
// the test. Returns the usable fixes of the double replay without a filter at the poses where
// `localizable` says the pair localizes the robot.
long replay_drive(const geometry::PlanFile& plan, const DriveLog& log, const std::vector<bool>& localizable,
                  const std::string& what) {
  auto truth_at = [&log](const CycleFix& f) { return log.truth[static_cast<std::size_t>(f.cycle)]; };
  long usable = 0;
  for (const bool robot : {false, true}) {
    for (const core::RangeFilter filter : every_filter()) {
      const std::vector<CycleFix> out =
          robot ? replay_float(plan, log.rows, filter) : replay_double(plan, log.rows, filter);
      const Gross g = gross_errors(out, truth_at);
      if (!robot && filter == core::RangeFilter::kNone) {
        for (const CycleFix& f : out) usable += f.usable && localizable[static_cast<std::size_t>(f.cycle)];
      }
      EXPECT_EQ(g.gross, 0) << what << ", filter " << firmware_config::filter_name(filter)
                            << (robot ? ", float" : ", double") << ": " << g.gross << " of " << g.fixes
                            << " usable fixes gross; the worst " << g.worst;
    }
  }
  return usable;
}

class MirrorLock : public ::testing::TestWithParam<const char*> {};

// Every pair of beacons mounted in one room (the only two of a two-beacon room, or two of a
// room's three), heard alone: the two-beacon floor a plan with fewer beacons has more of.
TEST_P(MirrorLock, DrivesAcrossTheLineOfEveryPairOfARoomsBeaconsGiveNoFixOnTheMirrorRoot) {
  const geometry::PlanFile plan = point_transducers(layout(GetParam()));
  ASSERT_FALSE(plan.beacons.empty());
  const double margin = plan.floorplan.system.robot_radius_m + 0.05;
  int pairs = 0, crossing = 0;
  long usable = 0, two_localizable = 0;
  std::uint64_t seed = 34;
  const coverage::Scene scene(plan.floorplan);
  for (const geometry::Room& room : plan.floorplan.rooms) {
    std::vector<int> mounted;
    for (std::size_t b = 0; b < plan.beacons.size(); ++b) {
      if (plan.beacons[b].room == room.id) mounted.push_back(static_cast<int>(b));
    }
    if (mounted.size() < 2) continue;
    ASSERT_TRUE(rectilinear(room.polygon)) << room.id;
    for (std::size_t i = 0; i < mounted.size(); ++i) {
      for (std::size_t j = i + 1; j < mounted.size(); ++j) {
        // The house with these two beacons alone: what the robot hears, all there is.
        geometry::PlanFile duo = plan;
        duo.beacons = {plan.beacons[static_cast<std::size_t>(mounted[i])],
                       plan.beacons[static_cast<std::size_t>(mounted[j])]};
        const geometry::Beacon& a = duo.beacons[0];
        const geometry::Beacon& b = duo.beacons[1];
        ++pairs;
        for (const Rect& slab : slabs(room.polygon)) {
          for (const bool along_x : {true, false}) {
            const std::vector<vf::PathPoint> poses = lawn_mower(slab, room, plan.floorplan.system, margin, along_x);
            if (poses.empty()) continue;
            // Whether this drive crosses the beacons' line: their cross product changes sign.
            auto side = [&](const vf::PathPoint& p) {
              return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) > 0;
            };
            crossing +=
                std::any_of(poses.begin(), poses.end(), [&](const auto& p) { return side(p) != side(poses[0]); });
            const DriveLog log = write_log(duo, {0, 1}, room, poses, ++seed);
            const std::string what =
                room.id + ", " + a.id + " and " + b.id + (along_x ? ", lanes along x" : ", lanes along y");
            // Where the plan's own definition (SPEC §3, the point evaluation) localizes the robot
            // with the two: not ambiguous there, so a core that withheld those fixes would fail.
            std::vector<bool> localizable(poses.size());
            for (std::size_t k = 0; k < poses.size(); ++k) {
              localizable[k] = coverage::coverage_at(scene, duo.beacons, {poses[k].x, poses[k].y}).localizable;
              two_localizable += localizable[k];
            }
            const std::string name = room.id + "-" + a.id + "-" + b.id + (along_x ? "-x" : "-y");
            keep_log(GetParam() + std::string("-") + name, duo, log);
            usable += replay_drive(duo, log, localizable, what);
            // The same drive heard by the pair alone in the whole house, its other beacons
            // switched off, as the issue found it: the robot's tables hold every beacon.
            DriveLog in_house = log;
            for (vf::LogRow& r : in_house.rows) r.beacon = r.beacon == 0 ? mounted[i] : mounted[j];
            replay_drive(plan, in_house, std::vector<bool>(poses.size(), false),
                         what + ", the house's other beacons off");
            keep_log(GetParam() + std::string("-house-") + name, plan, in_house);
          }
        }
      }
    }
  }
  std::printf(
      "[ mirror   ] %s: %d pairs, %d drives crossing their line; where the pair localizes the robot, %ld "
      "bursts, %ld usable fixes (filter none, double)\n",
      GetParam(), pairs, crossing, two_localizable, usable);
  EXPECT_GE(pairs, 5);
  EXPECT_GE(crossing, 4);
  // Not by refusing fixes: where the plan says two beacons localize the robot, they do.
  EXPECT_GE(usable, 0.9 * static_cast<double>(two_localizable)) << usable << " of " << two_localizable;
}

INSTANTIATE_TEST_SUITE_P(Layouts, MirrorLock, ::testing::Values("example", "budget"),
                         [](const ::testing::TestParamInfo<const char*>& p) { return std::string(p.param); });

}  // namespace
}  // namespace sappo::test
