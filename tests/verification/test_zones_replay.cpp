// `sappo simulate` and `sappo verify` on a house of radio zones (issue 22): beyond 254 beacons
// the robot holds one zone's table at a time (docs/firmware.md §4.1), and the replay follows it
// as sappo_deployment::Zones<T> does. The house is tests/plans.hpp's grid of 3 × 3 m rooms with
// three beacons each (10 × 10 rooms: 300 beacons), the walk the firmware's zone test drives:
// along the first row of rooms through its doors, then up the last column.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>

#include "plans.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/verification/simulate.hpp"
#include "sappo/verification/verify.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace vf = verification;
namespace fs = std::filesystem;

// The doors of row 0 lie at y 1.05..1.95 on x = 3, 6, ...; those of column c at x 3c+1.05..1.95.
std::vector<vf::PathPoint> border_walk(int cols, int rows, double speed) {
  const double top = 3.0 * cols - 1.5;
  const std::vector<std::pair<double, double>> corners{{0.5, 1.5}, {top, 1.5}, {top, 3.0 * rows - 0.5}};
  std::vector<vf::PathPoint> path;
  double t = 0.0;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const double heading = k + 1 < corners.size() ? std::atan2(corners[k + 1].second - corners[k].second,
                                                               corners[k + 1].first - corners[k].first) *
                                                        180.0 / 3.14159265358979323846
                                                  : 90.0;
    if (k > 0)
      t += std::hypot(corners[k].first - corners[k - 1].first, corners[k].second - corners[k - 1].second) / speed;
    path.push_back({t, corners[k].first, corners[k].second, heading});
  }
  return path;
}

struct Zoned {
  std::vector<int> room_zone;
};
Zoned zones_of(const geometry::PlanFile& plan, int cap) {
  firmware_config::FirmwareOptions fw;
  fw.zone_max_beacons = cap;
  const auto zones = firmware_config::radio_zones(plan, fw);
  EXPECT_TRUE(zones.ok()) << (zones.error ? zones.error->str() : "");
  Zoned z;
  z.room_zone.assign(plan.floorplan.rooms.size(), -1);
  if (!zones.ok()) return z;
  for (std::size_t k = 0; k < zones.value->size(); ++k) {
    for (int r : (*zones.value)[k].rooms) z.room_zone[static_cast<std::size_t>(r)] = static_cast<int>(k);
  }
  return z;
}

// A noiseless log (the core's own flight model) of the walk, replayed as the robot would: the
// robot starts in zone 0 (its first room's), hears only its zone's channel, and every fix is
// the true position, across every zone border the walk crosses; it switches each time.
TEST(ZonesReplay, ANoiselessWalkAcrossZoneBordersFixesExactlyAndSwitchesZones) {
  const auto plan = grid_plan(10, 10);
  ASSERT_EQ(plan.beacons.size(), 300u);
  const Zoned zoned = zones_of(plan, 254);
  const coverage::Scene scene(plan.floorplan);
  vf::Trajectory trajectory;
  trajectory.path = border_walk(10, 10, 0.5);
  // The zones the walk passes through, in order, from the truth's rooms.
  std::vector<int> visited;
  for (double t = 0.0; t <= trajectory.path.back().t_s; t += 0.05) {
    const auto at = vf::path_at(trajectory.path, t);
    // grid_plan's rooms are row by row, 3 m squares.
    const int room = static_cast<int>(std::floor(at.y / 3.0)) * 10 + static_cast<int>(std::floor(at.x / 3.0));
    const int z = zoned.room_zone[static_cast<std::size_t>(room)];
    if (visited.empty() || visited.back() != z) visited.push_back(z);
  }
  ASSERT_GE(visited.size(), 2u) << "the walk must cross a zone border";
  ASSERT_EQ(visited.front(), 0) << "the robot starts in zone 0, where the walk starts";

  const auto sim = vf::simulate(scene, plan, trajectory, vf::SimulationOptions::noiseless());
  ASSERT_TRUE(sim.ok()) << sim.error->str();
  auto replayer = vf::Replayer::make(plan, vf::VerifyOptions{});
  ASSERT_TRUE(replayer.ok()) << replayer.error->str();
  EXPECT_EQ((*replayer.value)->zones(),
            static_cast<std::size_t>(*std::max_element(zoned.room_zone.begin(), zoned.room_zone.end()) + 1));
  const auto& log = sim.value->log;
  std::size_t fixes = 0, cycles = 0, worst_index = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < log.size();) {
    std::size_t j = i;
    while (j < log.size() && log[j].cycle == log[i].cycle) ++j;
    vf::FixRecord fix;
    (*replayer.value)->cycle(&log[i], j - i, &fix);
    ++cycles;
    if (fix.usable()) {
      ++fixes;
      const auto truth = vf::path_at(sim.value->truth, fix.t_s);
      const double error = std::hypot(fix.x - truth.x, fix.y - truth.y);
      if (error > worst) {
        worst = error;
        worst_index = i;
      }
    }
    i = j;
  }
  // One switch at each border the truth crosses (the fix is exact, so it lies where the truth is).
  EXPECT_EQ((*replayer.value)->zone_switches(), visited.size() - 1);
  // The tables hold every beacon that hears their floor: no reading is off the channel.
  EXPECT_EQ((*replayer.value)->unheard(), 0u);
  EXPECT_LT(worst, 1e-3) << "at t " << log[worst_index].t_s;
  std::cout << cycles << " cycles, " << fixes << " usable fixes, worst " << worst << " m, zones visited "
            << visited.size() << ", switches " << (*replayer.value)->zone_switches() << "\n";
  // Bursts without a usable fix: only poor geometry in the doorways (HDOP over the plan's limit),
  // as in the firmware's walk.
  EXPECT_GE(fixes, cycles * 98 / 100) << fixes << " of " << cycles;
}

// The same through the binary, as a user would: simulate writes the log with the plan's ids
// (house-wide, not per zone), verify replays it, prints the zones and the accuracy; with a
// smaller --zone-beacons the house has more zones and the robot switches more often.
TEST(ZonesReplay, SimulateAndVerifyAZonedPlanThroughTheBinary) {
  const std::string dir = temp_dir("zones-cli");
  const auto plan = grid_plan(10, 10);
  write_file(dir + "/plan.json", geometry::plan_to_json(plan));
  std::string path = "t_s,x,y,heading_deg\n";
  for (const auto& p : border_walk(10, 10, 0.5)) {
    path += std::to_string(p.t_s) + "," + std::to_string(p.x) + "," + std::to_string(p.y) + "," +
            std::to_string(p.heading_deg) + "\n";
  }
  write_file(dir + "/walk.csv", path);
  auto r =
      run_sappo({"simulate", dir + "/plan.json", "--path", dir + "/walk.csv", "--noiseless", "-o", dir + "/log.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every beacon that heard the robot is in the log, under its plan id: beyond 254 of them.
  std::set<std::string> ids;
  {
    const std::string log = read_file(dir + "/log.csv");
    std::size_t at = log.find('\n') + 1;
    while (at < log.size()) {
      const std::size_t end = log.find('\n', at);
      std::size_t c = at;
      for (int k = 0; k < 3; ++k) c = log.find(',', c) + 1;
      ids.insert(log.substr(c, log.find(',', c) - c));
      at = end + 1;
    }
  }
  EXPECT_TRUE(ids.count("B300") || ids.count("B298") || ids.count("B299"))
      << "the last room's beacons heard the walk's end";
  int previous_switches = -1;
  for (const char* cap : {"254", "60"}) {
    r = run_sappo({"verify", dir + "/plan.json", "--log", dir + "/log.csv", "--truth", dir + "/log.truth.csv",
                   "--zone-beacons", cap, "-o", dir + "/v" + cap, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("radio_zones")) << r.out;
    const auto& z = j["radio_zones"];
    std::cout << "--zone-beacons " << cap << ": " << z.dump() << ", localizable max error "
              << j["localizable"]["error_m"]["max"] << " m, " << j["fixes"] << " fixes of " << j["cycles"]
              << " cycles\n";
    EXPECT_GE(z["zones"].get<int>(), 2) << cap;
    EXPECT_GE(z["switches"].get<int>(), 1) << cap;
    EXPECT_EQ(z["unheard_readings"].get<int>(), 0) << cap;
    EXPECT_LT(j["localizable"]["error_m"]["max"].get<double>(), 1e-3) << j.dump();
    // Each switch starts a fresh core (a few bursts of its own before a fix): 22 zones at 60.
    EXPECT_GE(j["fixes"].get<double>(), 0.97 * j["cycles"].get<double>()) << j.dump();
    EXPECT_GT(z["switches"].get<int>(), previous_switches) << cap;
    previous_switches = z["switches"].get<int>();
  }
  // A zone size the robot cannot have is refused, as sappo firmware refuses it.
  r = run_sappo({"verify", dir + "/plan.json", "--log", dir + "/log.csv", "--zone-beacons", "1", "-o", dir + "/bad"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--zone-beacons: must be 2..254, got 1"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
