// Where `sappo verify` writes when -o is not given: beside the log, never the current directory.
#include <gtest/gtest.h>

#include <filesystem>

#include "plans.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

TEST(VerifyCli, WithoutAnOutputDirectoryItWritesBesideTheLog) {
  const std::string dir = temp_dir("verify-cli");
  const std::string floorplan = example_path("seed_room.json"), beacons = example_path("seed_room.beacons.json");
  auto r = run_sappo({"simulate", floorplan, "--beacons", beacons, "--path", "grid:2", "--bursts", "3", "-o",
                      dir + "/logs/static.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto before = fs::current_path();
  fs::current_path(dir);  // the tool runs from here; nothing may land in it
  r = run_sappo(
      {"verify", floorplan, "--beacons", beacons, "--log", "logs/static.csv", "--truth", "logs/static.truth.csv"});
  fs::current_path(before);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir + "/logs/static.verify/positions.csv"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/logs/static.verify/track.png"));
  EXPECT_FALSE(fs::exists(dir + "/positions.csv"));
  EXPECT_NE(r.err.find("logs/static.verify/positions.csv"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(VerifyCli, APlanTheRobotsHeaderCannotHoldIsBadInputForSimulateAndVerify) {
  // 255 beacons: more than the one-byte radio ids. The plan loads (it is a valid plan), but no
  // robot can run it: exit 2 with the rule, as `sappo firmware` says, not an internal error.
  const std::string dir = temp_dir("verify-cli");
  const std::string plan = dir + "/hall.json";
  write_file(plan, geometry::plan_to_json(crowded_plan(255)));
  write_file(dir + "/path.csv", "t_s,x,y,heading_deg\n0,8.5,8.5,0\n1,8.6,8.5,0\n");
  auto r = run_sappo({"simulate", plan, "--path", dir + "/path.csv", "-o", dir + "/log.csv"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("254"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/log.csv"));
  write_file(dir + "/log.csv", "cycle,t_s,robot,beacon,tof_us,temperature_c\n0,0.0,R1,B0,1000.0,20.0\n");
  r = run_sappo({"verify", plan, "--log", dir + "/log.csv", "-o", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("254"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out/positions.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
