// The memory of `sappo simulate` and `sappo verify` does not follow the log's length (issue 22).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "measured.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

const std::string kHouse = example_path("house.json");
const std::string kBeacons = example_path("house.beacons.json");

// 399 stations on the example house at 0.5 m: --bursts 50 makes 19 950 bursts, 500 ten times
// as many. Before streaming every row, fix and truth point was held (1 M bursts took 483 MB, a
// few hundred bytes a burst): 200 k bursts would add some 90 MB. Now the runs differ by the
// percentile bins and the pictures' sample (at most 2^18 cycles) only.
TEST(StreamingCli, TenTimesTheBurstsTakeAboutTheSameMemory) {
  const std::string dir = temp_dir("stream-memory");
  Measured runs[2][3];
  const char* bursts[2] = {"50", "500"};
  for (int k = 0; k < 2; ++k) {
    const std::string sub = dir + "/" + bursts[k];
    fs::create_directories(sub);
    runs[k][0] = run_measured({"simulate", kHouse, "--beacons", kBeacons, "--path", "grid:0.5", "--bursts", bursts[k],
                               "-o", sub + "/log.csv"});
    ASSERT_EQ(runs[k][0].exit_code, 0) << runs[k][0].err;
    runs[k][1] =
        run_measured({"verify", kHouse, "--beacons", kBeacons, "--log", sub + "/log.csv", "-o", sub + "/v", "--json"});
    ASSERT_EQ(runs[k][1].exit_code, 0) << runs[k][1].err;
    runs[k][2] = run_measured({"verify", kHouse, "--beacons", kBeacons, "--log", sub + "/log.csv", "--truth",
                               sub + "/log.truth.csv", "-o", sub + "/vt", "--json"});
    ASSERT_EQ(runs[k][2].exit_code, 0) << runs[k][2].err;
    // Every cycle was written: a header and one row per burst.
    std::ifstream positions(sub + "/vt/positions.csv");
    std::size_t lines = 0;
    for (std::string line; std::getline(positions, line);) ++lines;
    EXPECT_GE(lines, (k == 0 ? 19950u : 199500u) * 98 / 100) << "positions.csv of --bursts " << bursts[k];
  }
  const char* names[3] = {"simulate", "verify", "verify --truth"};
  for (int c = 0; c < 3; ++c) {
    std::cout << names[c] << ": " << runs[0][c].peak_kb << " kB in " << runs[0][c].seconds << " s at 19 950 bursts, "
              << runs[1][c].peak_kb << " kB in " << runs[1][c].seconds << " s at 199 500\n";
    // Within a fifth and 4 MB (allocator slack) of the small run's.
    EXPECT_LE(runs[1][c].peak_kb, runs[0][c].peak_kb * 6 / 5 + 4096) << names[c];
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
