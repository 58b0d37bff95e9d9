// Where `sappo verify` writes when -o is not given: beside the log, never the current directory.
#include <gtest/gtest.h>

#include <filesystem>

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
  r = run_sappo({"verify", floorplan, "--beacons", beacons, "--log", "logs/static.csv", "--truth",
                 "logs/static.truth.csv"});
  fs::current_path(before);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir + "/logs/static.verify/positions.csv"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/logs/static.verify/track.png"));
  EXPECT_FALSE(fs::exists(dir + "/positions.csv"));
  EXPECT_NE(r.err.find("logs/static.verify/positions.csv"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
