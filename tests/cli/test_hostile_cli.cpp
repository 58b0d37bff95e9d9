// Hostile and extreme input as a careless or malicious user gives it (issue 22): files that are
// not files, files too large or too deep, numbers past their ranges, work past its limits,
// names that would break lines, logs of two robots. Each gets exit 2 and one message naming the
// place, the limit and the value, fast; legal input (a BOM, interleaved robots) just works.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/types.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

const std::string kHouse = example_path("house.json");
const std::string kBeacons = example_path("house.beacons.json");

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void expect_refused(const RunResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, part)) << "expected '" << part << "' in: " << r.err;
}

// A simulated log of the example house (grid stations, 1 m apart) for robot `robot`.
std::string simulate_log(const std::string& dir, const std::string& robot, const std::string& name) {
  const std::string log = dir + "/" + name;
  const RunResult r = run_sappo({"--quiet", "simulate", kHouse, "--beacons", kBeacons, "--path", "grid:2", "--bursts",
                                 "3", "--robot", robot, "-o", log});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return log;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(NotARegularFile, DevicesDirectoriesAndFifosAreRefusedAtOnce) {
  const std::string dir = temp_dir("hostile-files");
  const std::string fifo = dir + "/fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto started = std::chrono::steady_clock::now();
  expect_refused(run_sappo({"coverage", "/dev/zero", "--beacons", kBeacons}),
                 "/dev/zero: (file): not a regular file (a character device)");
  expect_refused(run_sappo({"coverage", kHouse, "--beacons", "/dev/urandom"}),
                 "/dev/urandom: (file): not a regular file");
  expect_refused(run_sappo({"coverage", dir, "--beacons", kBeacons}),
                 dir + ": (file): not a regular file (a directory)");
  // A FIFO without a writer: opened without waiting, refused for what it is.
  expect_refused(run_sappo({"coverage", fifo, "--beacons", kBeacons}),
                 "fifo.json: (file): not a regular file (a FIFO)");
  expect_refused(run_sappo({"verify", kHouse, "--beacons", kBeacons, "--log", "/dev/zero", "-o", dir + "/v"}),
                 "/dev/zero: (file): not a regular file");
  expect_refused(run_sappo({"simulate", kHouse, "--beacons", kBeacons, "--path", fifo, "-o", dir + "/log.csv"}),
                 "not a regular file (a FIFO)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 5.0);
  fs::remove_all(dir);
}

TEST(Limits, AFileLargerThanTheLimitIsRefusedBeforeItIsRead) {
  const std::string dir = temp_dir("hostile-size");
  const std::string big = dir + "/big.json";
  write_file(big, "{");
  fs::resize_file(big, (64u << 20) + 1);  // sparse: nothing is written
  expect_refused(run_sappo({"coverage", big, "--beacons", kBeacons}), "more than the limit of 64 MiB");
  fs::remove_all(dir);
}

TEST(Limits, DeepNestingIsRefusedFastWithItsPlace) {
  const std::string dir = temp_dir("hostile-deep");
  write_file(dir + "/deep.json", std::string(100000, '['));
  write_file(dir + "/unclosed.json", std::string(1000000, '{'));
  const auto started = std::chrono::steady_clock::now();
  expect_refused(run_sappo({"coverage", dir + "/deep.json", "--beacons", kBeacons}),
                 "deep.json: line 1, column 65: nested deeper than the limit of 64 levels");
  expect_refused(run_sappo({"coverage", dir + "/unclosed.json", "--beacons", kBeacons}),
                 "nested deeper than the limit");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 3.0);
  fs::remove_all(dir);
}

TEST(Limits, TooManyJsonValuesAreRefusedBeforeTheyAreBuilt) {
  const std::string dir = temp_dir("hostile-values");
  // A million vertices in one room, three million values: 6 MB, under the size limit.
  std::string text = R"({"format": "sappo-floorplan", "version": 1, "rooms": [{"id": "a", "polygon": [)";
  for (int i = 0; i < 1000000; ++i) text += "[0,0],";
  text += "[0,0]]}]}";
  write_file(dir + "/many.json", text);
  const auto started = std::chrono::steady_clock::now();
  expect_refused(run_sappo({"coverage", dir + "/many.json", "--beacons", kBeacons}), "many.json: line 1, column ");
  expect_refused(run_sappo({"coverage", dir + "/many.json", "--beacons", kBeacons}),
                 ": the document holds more than the limit of 2000000 values");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 3.0);
  fs::remove_all(dir);
}

TEST(Limits, AGridOfTooManyCellsIsRefusedBeforeItIsMade) {
  const std::string dir = temp_dir("hostile-grid");
  write_file(dir + "/hall.json", R"({"format": "sappo-floorplan", "version": 1,
    "rooms": [{"id": "hall", "polygon": [[0, 0], [400, 0], [400, 400], [0, 400]]}]})");
  write_file(dir + "/b.json", R"({"format": "sappo-beacons", "version": 1,
    "beacons": [{"id": "B1", "room": "hall", "x": 0, "y": 0, "yaw_deg": 45}]})");
  expect_refused(
      run_sappo({"coverage", dir + "/hall.json", "--beacons", dir + "/b.json", "--cell", "0.001"}),
      "--cell 0.001: the grid of 0.1 cm cells over the rooms has 160000800001 cells, more than the limit of 50000000");
  // The seed room drawn in millimetres: the message says what is likely wrong.
  write_file(dir + "/mm.json", R"({"format": "sappo-floorplan", "version": 1,
    "rooms": [{"id": "seed", "polygon": [[0, 0], [10000, 0], [10000, 4500], [0, 4500]]}]})");
  write_file(dir + "/mmb.json", R"({"format": "sappo-beacons", "version": 1,
    "beacons": [{"id": "B1", "room": "seed", "x": 0, "y": 0, "yaw_deg": 45}]})");
  expect_refused(
      run_sappo({"plan", dir + "/mm.json", "-o", dir + "/out"}),
      "mm.json: the grid of 2 cm cells over the rooms has 112500725001 cells, more than the limit of 50000000; "
      "room 'seed' spans 1e+04 m: are the coordinates in metres?");
  expect_refused(run_sappo({"coverage", dir + "/mm.json", "--beacons", dir + "/mmb.json"}),
                 "are the coordinates in metres?");
  fs::remove_all(dir);
}

TEST(Simulate, APlanWithoutBeaconsIsBadInput) {
  const std::string dir = temp_dir("hostile-empty");
  write_file(dir + "/none.json", R"({"format": "sappo-beacons", "version": 1, "beacons": []})");
  expect_refused(
      run_sappo({"simulate", kHouse, "--beacons", dir + "/none.json", "--path", "grid:1", "-o", dir + "/l.csv"}),
      "the plan has no beacons");
  write_file(dir + "/l.csv", "cycle,t_s,robot,beacon,tof_us,temperature_c\n");
  expect_refused(
      run_sappo({"verify", kHouse, "--beacons", dir + "/none.json", "--log", dir + "/l.csv", "-o", dir + "/v"}),
      "the plan has no beacons");
  EXPECT_FALSE(fs::exists(dir + "/v"));
  fs::remove_all(dir);
}

// --noiseless turns every effect off: a flag for one of them beside it would be dropped unsaid.
TEST(Simulate, NoiselessBesideAnEffectFlagIsRefused) {
  const std::string dir = temp_dir("hostile-noiseless");
  for (const std::vector<std::string>& effect :
       {std::vector<std::string>{"--jitter-us", "40"}, {"--outliers", "0.1"}, {"--no-reflections"}}) {
    std::vector<std::string> args{"simulate", kHouse,        "--beacons", kBeacons,      "--path",
                                  "grid:1",   "--noiseless", "-o",        dir + "/l.csv"};
    args.insert(args.end(), effect.begin(), effect.end());
    expect_refused(run_sappo(args), "--noiseless: turns every effect off, so " + effect[0] + " would be ignored");
    EXPECT_FALSE(fs::exists(dir + "/l.csv"));
  }
  fs::remove_all(dir);
}

TEST(Simulate, PathsPastTheirRangesAreRefusedWithTheLine) {
  const std::string dir = temp_dir("hostile-path");
  struct Case {
    std::string rows;
    std::string message;
  };
  const Case cases[] = {
      {"0,2,2,0\n1000000,2.1,2,0\n",
       "line 3: the path spans 1e+06 s from its first row, more than the limit of 86400 s"},
      {"0,2,2,1e308\n10,2.1,2,0\n", "line 2: heading_deg: must be within ±1e+06 ° (the heading range), got 1e+308"},
      {"0,2,2,0\n10,2.1,2,nan\n", "line 3: heading_deg: must be finite"},
      {"0,1e308,2,0\n", "line 2: x: must be within ±10000 m (the coordinate range), got 1e+308"},
      {"-1e300,2,2,0\n", "line 2: t_s: must be within ±1e+09 s"},
  };
  for (const auto& c : cases) {
    write_file(dir + "/p.csv", "t_s,x,y,heading_deg\n" + c.rows);
    expect_refused(
        run_sappo({"simulate", kHouse, "--beacons", kBeacons, "--path", dir + "/p.csv", "-o", dir + "/l.csv"}),
        "p.csv: " + c.message);
    EXPECT_FALSE(fs::exists(dir + "/l.csv"));
  }
  fs::remove_all(dir);
}

TEST(Csv, AByteOrderMarkIsAccepted) {
  const std::string dir = temp_dir("hostile-bom");
  write_file(dir + "/p.csv", "\xEF\xBB\xBFt_s,x,y,heading_deg\n0,2,2,0\n1,2.2,2,0\n");
  RunResult r =
      run_sappo({"--quiet", "simulate", kHouse, "--beacons", kBeacons, "--path", dir + "/p.csv", "-o", dir + "/l.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  write_file(dir + "/bom.csv", "\xEF\xBB\xBF" + read_file(dir + "/l.csv"));
  r = run_sappo(
      {"--quiet", "verify", kHouse, "--beacons", kBeacons, "--log", dir + "/bom.csv", "-o", dir + "/v", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Every reading read: the same fixes as without the mark.
  const RunResult plain = run_sappo(
      {"--quiet", "verify", kHouse, "--beacons", kBeacons, "--log", dir + "/l.csv", "-o", dir + "/w", "--json"});
  EXPECT_EQ(r.out, plain.out);
  EXPECT_EQ(read_file(dir + "/v/positions.csv"), read_file(dir + "/w/positions.csv"));
  fs::remove_all(dir);
}

TEST(Logs, TwoRobotsInOneLogAreReplayedEachOnItsOwn) {
  const std::string dir = temp_dir("hostile-robots");
  const auto one = lines_of(read_file(simulate_log(dir, "R1", "r1.csv")));
  const auto two = lines_of(read_file(simulate_log(dir, "R2", "r2.csv")));
  ASSERT_GT(one.size(), 10u);
  // Appended (as `simulate --robot R2` and `cat` make it) and merged by time, stably.
  std::string appended = one[0] + "\n";
  for (std::size_t i = 1; i < one.size(); ++i) appended += one[i] + "\n";
  for (std::size_t i = 1; i < two.size(); ++i) appended += two[i] + "\n";
  write_file(dir + "/appended.csv", appended);
  std::vector<std::pair<double, std::string>> rows;
  for (const auto* log : {&one, &two}) {
    for (std::size_t i = 1; i < log->size(); ++i) {
      const std::string& row = (*log)[i];
      const auto a = row.find(','), b = row.find(',', a + 1);
      rows.emplace_back(std::stod(row.substr(a + 1, b - a - 1)), row);
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::string merged = one[0] + "\n";
  for (const auto& [t, row] : rows) merged += row + "\n";
  write_file(dir + "/merged.csv", merged);
  for (const std::string name : {"appended", "merged"}) {
    const RunResult r = run_sappo({"--quiet", "verify", kHouse, "--beacons", kBeacons, "--log",
                                   dir + "/" + name + ".csv", "-o", dir + "/" + name});
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const std::string positions = read_file(dir + "/" + name + "/positions.csv");
    EXPECT_TRUE(contains(positions, "\nR1,")) << name;
    EXPECT_TRUE(contains(positions, "\nR2,")) << name;
  }
  // Both robots' positions are the same whichever way the log was put together.
  auto sorted_lines = [&](const std::string& name) {
    auto l = lines_of(read_file(dir + "/" + name + "/positions.csv"));
    std::sort(l.begin(), l.end());
    return l;
  };
  EXPECT_EQ(sorted_lines("appended"), sorted_lines("merged"));
  // With --truth (one robot's path) a log of two robots cannot be compared.
  expect_refused(run_sappo({"verify", kHouse, "--beacons", kBeacons, "--log", dir + "/merged.csv", "--truth",
                            dir + "/r1.truth.csv", "-o", dir + "/t"}),
                 "merged.csv: the log holds robots R1 and R2");
  fs::remove_all(dir);
}

TEST(Logs, OneRobotsOrderIsStillChecked) {
  const std::string dir = temp_dir("hostile-order");
  const std::string header = "cycle,t_s,robot,beacon,tof_us,temperature_c\n";
  struct Case {
    std::string rows;
    std::string message;
  };
  const Case cases[] = {
      {"0,1.0,R1,L1,5000,20\n0,1.0,R2,L1,5000,20\n1,0.5,R1,L1,5000,20\n", "line 4: t_s of robot 'R1' goes backwards"},
      {"0,1.0,R1,L1,5000,20\n1,1.0,R2,L1,5000,20\n0,1.0,R2,L2,5000,20\n", "line 4: cycle of robot 'R2' goes backwards"},
      {"0,1.0,R1,L1,5000,20\n0,1.0,R2,L1,5000,20\n0,1.0,R1,L2,5000,20\n",
       "line 4: cycle 0 of robot 'R1' is split by other rows"},
      {"0,1.0,R\x1b[2J,L1,5000,20\n", "line 2: robot: must not contain control characters"},
  };
  for (const auto& c : cases) {
    write_file(dir + "/l.csv", header + c.rows);
    expect_refused(run_sappo({"verify", kHouse, "--beacons", kBeacons, "--log", dir + "/l.csv", "-o", dir + "/v"}),
                   "l.csv: " + c.message);
  }
  fs::remove_all(dir);
}

TEST(Logs, ATruthCoveringPartOfTheLogIsAWarning) {
  const std::string dir = temp_dir("hostile-truth");
  const std::string log = simulate_log(dir, "R1", "l.csv");
  const auto truth = lines_of(read_file(dir + "/l.truth.csv"));
  ASSERT_GT(truth.size(), 4u);
  write_file(dir + "/short.csv", truth[0] + "\n" + truth[1] + "\n" + truth[2] + "\n");
  const RunResult r = run_sappo({"verify", kHouse, "--beacons", kBeacons, "--log", log, "--truth", dir + "/short.csv",
                                 "-o", dir + "/v", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "warning: " + dir + "/short.csv covers")) << r.err;
  EXPECT_TRUE(contains(r.err, "readings lie outside it")) << r.err;
  // The whole truth: no warning.
  const RunResult whole = run_sappo({"verify", kHouse, "--beacons", kBeacons, "--log", log, "--truth",
                                     dir + "/l.truth.csv", "-o", dir + "/w", "--json"});
  EXPECT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_FALSE(contains(whole.err, "warning")) << whole.err;
  fs::remove_all(dir);
}

TEST(Plan, WhatLeavesNothingToPlanIsNamed) {
  const std::string dir = temp_dir("hostile-plan");
  nlohmann::json house = nlohmann::json::parse(read_file(kHouse));
  house["system"]["robot_radius_m"] = 4.9;
  write_file(dir + "/wide.json", house.dump());
  expect_refused(run_sappo({"plan", dir + "/wide.json", "-o", dir + "/out"}),
                 "wide.json: system.robot_radius_m 4.9 m leaves no floor the robot can reach in any room");
  house = nlohmann::json::parse(read_file(kHouse));
  for (auto& room : house["rooms"]) room["outdoor"] = true;
  write_file(dir + "/terrace.json", house.dump());
  expect_refused(run_sappo({"plan", dir + "/terrace.json", "-o", dir + "/out"}),
                 "every room is marked outdoor and --include-outdoor is not given");
  EXPECT_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
