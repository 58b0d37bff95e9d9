// `sappo firmware` through the real binary: what it writes, and exit 2 with nothing written for
// every input it must refuse.
#include <gtest/gtest.h>

#include <filesystem>

#include "plans.hpp"
#include "support.hpp"
#include "sappo/firmware_config/firmware.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;
using geometry::PlanFile;

std::string write_plan(const std::string& dir, const PlanFile& plan, const std::string& name = "plan.json") {
  const std::string path = dir + "/" + name;
  write_file(path, geometry::plan_to_json(plan));
  return path;
}

// How many headers the core has: sappo firmware writes each.
int core_headers() { return static_cast<int>(firmware_config::core_header_files().size()); }

int count_files(const std::string& dir) {
  if (!fs::exists(dir)) return 0;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(FirmwareCli, WritesBeaconHeadersTheRobotHeaderAndTheCore) {
  const std::string dir = temp_dir("fw-cli");
  const std::string plan = write_plan(dir, example_plan());
  const auto r = run_sappo({"firmware", plan, "-o", dir + "/out"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("13 beacon headers"), std::string::npos) << r.out;
  for (const char* f :
       {"beacon_L1.h", "beacon_S2.h", "sappo_deployment.h", "sappo/core/localizer.hpp", "sappo/core/core.hpp"}) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/out/" + f)) << f;
  }
  EXPECT_EQ(count_files(dir + "/out"), 13 + 1 + core_headers());
  EXPECT_NE(read_file(dir + "/out/beacon_L1.h").find("Plan: \"" + plan + "\""), std::string::npos);
  // No temporary files left behind, and running again gives the same bytes.
  const std::string first = read_file(dir + "/out/sappo_deployment.h");
  ASSERT_EQ(run_sappo({"firmware", plan, "-o", dir + "/out"}).exit_code, 0);
  EXPECT_EQ(read_file(dir + "/out/sappo_deployment.h"), first);
  EXPECT_EQ(count_files(dir + "/out"), 13 + 1 + core_headers());
  fs::remove_all(dir);
}

TEST(FirmwareCli, TakesAFloorPlanAndBeaconsBeforeThePlannerExists) {
  const std::string dir = temp_dir("fw-cli");
  const auto r = run_sappo({"firmware", example_path("seed_room.json"), "--beacons",
                            example_path("seed_room.beacons.json"), "-o", dir + "/out", "--channel", "80"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string b1 = read_file(dir + "/out/beacon_B1.h");
  EXPECT_NE(b1.find("#define SAPPO_NRF_CHANNEL        80U"), std::string::npos);
  EXPECT_EQ(count_files(dir + "/out"), 2 + 1 + core_headers());
  fs::remove_all(dir);
}

// Every refusal: exit 2, one message naming the file and the place, nothing on stdout,
// nothing written.
void expect_refused(const std::vector<std::string>& args, const std::string& out_dir, const std::string& message_part) {
  const auto r = run_sappo(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(message_part), std::string::npos) << r.err;
  EXPECT_EQ(count_files(out_dir), 0) << "something was written to " << out_dir;
}

// Beyond one radio id space: zones (docs/firmware.md §4.1). --zone-beacons caps a zone lower,
// so the 13-beacon example house shows it; a plan of zones is not one simulate can replay.
TEST(FirmwareCli, SplitsAHouseIntoRadioZonesBeyondTheCap) {
  const std::string dir = temp_dir("fw-cli");
  const std::string plan = write_plan(dir, example_plan());
  auto r = run_sappo({"firmware", plan, "-o", dir + "/out", "--zone-beacons", "10"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 13 beacon headers in 2 radio zones (channels "), std::string::npos) << r.out;
  EXPECT_EQ(count_files(dir + "/out"), 13 + 1 + core_headers());
  EXPECT_NE(read_file(dir + "/out/sappo_deployment.h").find("#define SAPPO_ZONES "), std::string::npos);
  expect_refused({"firmware", plan, "-o", dir + "/bad", "--zone-beacons", "1"}, dir + "/bad",
                 "--zone-beacons: must be 2..254, got 1");
  expect_refused({"firmware", plan, "-o", dir + "/bad", "--zone-beacons", "255"}, dir + "/bad", "must be 2..254");
  // 300 beacons: written in zones, and simulated as one house (test_zones_replay replays it).
  const std::string big = write_plan(dir, grid_plan(10, 10), "big.json");
  r = run_sappo({"firmware", big, "-o", dir + "/big"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 300 beacon headers in "), std::string::npos) << r.out;
  r = run_sappo({"simulate", big, "--path", "grid:3", "--bursts", "1", "-o", dir + "/sim/log.csv"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("sappo simulate: 100 bursts, "), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(FirmwareCli, MoreBeaconsThanTheIdSpaceIsRefused) {
  const std::string dir = temp_dir("fw-cli");
  const PlanFile plan = crowded_plan(255);
  const std::string path = write_plan(dir, plan);
  expect_refused({"firmware", path, "-o", dir + "/out"}, dir + "/out",
                 path + ": beacons[254]: beacon 255 of 255: radio ids are one byte");
  fs::remove_all(dir);
}

TEST(FirmwareCli, PositionsBeyondTheHeadersIntegersAreRefused) {
  const std::string dir = temp_dir("fw-cli");
  const PlanFile plan = far_plan(2147480.0);  // + 5 m passes int32 millimetres
  const std::string path = write_plan(dir, plan);
  // The reader's coordinate range (±10 km) refuses it before the headers' integers could.
  expect_refused({"firmware", path, "-o", dir + "/out"}, dir + "/out",
                 path +
                     ": floorplan.rooms[0].polygon[0][0]: outside the coordinate range: x and y must be within "
                     "±10000 m, got 2.14748e+06");
  fs::remove_all(dir);
}

TEST(FirmwareCli, RefusalsOfAFloorPlanAndBeaconsNameTheFileTheRuleIsAbout) {
  const std::string dir = temp_dir("fw-cli");
  const PlanFile plan = far_plan(2147480.0);
  write_file(dir + "/far.json", geometry::floorplan_to_json(plan.floorplan));
  write_file(dir + "/far.beacons.json", geometry::beacons_to_json(plan.beacons));
  expect_refused({"firmware", dir + "/far.json", "--beacons", dir + "/far.beacons.json", "-o", dir + "/out"},
                 dir + "/out", dir + "/far.json: rooms[0].polygon[0][0]: outside the coordinate range");
  const PlanFile crowded = crowded_plan(255);
  write_file(dir + "/hall.json", geometry::floorplan_to_json(crowded.floorplan));
  write_file(dir + "/hall.beacons.json", geometry::beacons_to_json(crowded.beacons));
  expect_refused({"firmware", dir + "/hall.json", "--beacons", dir + "/hall.beacons.json", "-o", dir + "/out"},
                 dir + "/out", dir + "/hall.beacons.json: beacons[254]: beacon 255 of 255");
  fs::remove_all(dir);
}

TEST(FirmwareCli, UnreadableOrInvalidPlansAreRefused) {
  const std::string dir = temp_dir("fw-cli");
  expect_refused({"firmware", dir + "/missing.json", "-o", dir + "/out"}, dir + "/out",
                 dir + "/missing.json: (file): cannot be read");
  write_file(dir + "/bad.json", "{\"format\": \"sappo-plan\", \"version\": 1,");
  expect_refused({"firmware", dir + "/bad.json", "-o", dir + "/out"}, dir + "/out", dir + "/bad.json: ");
  // A floor plan is not a plan.
  expect_refused({"firmware", example_path("seed_room.json"), "-o", dir + "/out"}, dir + "/out", "seed_room.json");
  const std::string plan = write_plan(dir, example_plan());
  expect_refused({"firmware", plan, "-o", dir + "/out", "--channel", "126"}, dir + "/out", "--channel: must be 0..125");
  expect_refused({"firmware", plan, "-o", dir + "/out", "--filter", "lowpass"}, dir + "/out",
                 "--filter: must be none, ma, median, ema, kalman, track or motion, got 'lowpass'");
  expect_refused({"firmware", plan, "-o", dir + "/out", "--filter", "motion", "--motion-max-sigma", "-0.01"},
                 dir + "/out", "--motion-max-sigma: must be in [0, 1] m");
  expect_refused({"firmware", plan, "-o", dir + "/out", "--filter", "motion", "--motion-late-share", "0.7"},
                 dir + "/out", "--motion-late-share: must be in [0, 0.5], got 0.7");
  expect_refused({"firmware", plan, "-o", dir + "/out", "--cycle", "confirm"}, dir + "/out",
                 "--cycle: must be echo or quiet, got 'confirm'");
  fs::remove_all(dir);
}

TEST(FirmwareCli, UnwritableOutputDirectoryIsRefused) {
  const std::string dir = temp_dir("fw-cli");
  const std::string plan = write_plan(dir, example_plan());
  write_file(dir + "/file", "not a directory");
  expect_refused({"firmware", plan, "-o", dir + "/file/out"}, dir + "/file/out",
                 dir + "/file/out: cannot create the output directory");
  // sappo/core/ cannot be made where a file named sappo already is: nothing else appears.
  fs::create_directories(dir + "/out");
  write_file(dir + "/out/sappo", "in the way");
  const auto r = run_sappo({"firmware", plan, "-o", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_files(dir + "/out"), 1);  // only the obstacle
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
