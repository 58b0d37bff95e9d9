// `sappo simulate` and `sappo verify` stream (issue 22): their memory does not follow the
// log's length, and a failure part of the way through still leaves nothing behind.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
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

// A bad row at the end of a log long enough that positions.csv has been written to disk in
// part: exit 2 naming the file and the line, and nothing left (no folder, no staging).
TEST(StreamingCli, ABadRowLateInALongLogLeavesNothing) {
  const std::string dir = temp_dir("stream-late-row");
  auto r = run_sappo(
      {"simulate", kHouse, "--beacons", kBeacons, "--path", "grid:0.5", "--bursts", "40", "-o", dir + "/log.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string log = read_file(dir + "/log.csv");
  std::size_t lines = 0;
  for (char ch : log) lines += ch == '\n';
  // 15 960 cycles: positions.csv passes a megabyte, more than the stream keeps in memory.
  ASSERT_GT(lines, 20000u);
  log += "999999999,2e9,R1,B1,1000,20\n";  // t_s: outside the time range
  write_file(dir + "/bad.csv", log);
  for (const bool with_truth : {false, true}) {
    std::vector<std::string> args{"verify", kHouse, "--beacons", kBeacons, "--log", dir + "/bad.csv", "-o", dir + "/v"};
    if (with_truth) {
      args.push_back("--truth");
      args.push_back(dir + "/log.truth.csv");
    }
    r = run_sappo(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("bad.csv: line " + std::to_string(lines + 1) + ": t_s: must be within"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir + "/v")) << "verify left its output folder";
    EXPECT_TRUE(leftovers(dir).empty()) << leftovers(dir).front();
  }
  // The same with a bad row late in the truth, past the log's end.
  std::string truth = read_file(dir + "/log.truth.csv");
  std::size_t truth_lines = 0;
  for (char ch : truth) truth_lines += ch == '\n';
  truth += "1e9,1,1,0\n";
  truth += "1e12,1,1,0\n";
  write_file(dir + "/bad.truth.csv", truth);
  r = run_sappo({"verify", kHouse, "--beacons", kBeacons, "--log", dir + "/log.csv", "--truth", dir + "/bad.truth.csv",
                 "-o", dir + "/v"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.truth.csv: line " + std::to_string(truth_lines + 2) + ": t_s: must be within"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/v"));
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove_all(dir);
}

// simulate writes as it goes into staged files; a file-size limit (the log of these 8 000
// bursts passes 256 kB) is exit 2 with the reason, and neither file nor folder is left.
TEST(StreamingCli, ASimulationThatCannotBeWrittenLeavesNothing) {
  const std::string dir = temp_dir("stream-fsize");
  const auto m = run_measured(
      {"simulate", kHouse, "--beacons", kBeacons, "--path", "grid:0.5", "--bursts", "20", "-o", dir + "/out/log.csv"},
      256 * 1024);
  EXPECT_EQ(m.exit_code, 2) << m.err;
  EXPECT_NE(m.err.find("cannot be written (File too large); nothing was written"), std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(dir + "/out")) << "simulate left its output folder";
  EXPECT_TRUE(leftovers(dir).empty()) << leftovers(dir).front();
  // Without the limit the same run writes both files (the limit was the cause).
  const auto ok = run_measured(
      {"simulate", kHouse, "--beacons", kBeacons, "--path", "grid:0.5", "--bursts", "20", "-o", dir + "/out/log.csv"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_GT(fs::file_size(dir + "/out/log.csv"), 256u * 1024u);
  EXPECT_TRUE(fs::exists(dir + "/out/log.truth.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
