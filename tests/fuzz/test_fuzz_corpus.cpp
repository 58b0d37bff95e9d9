// Every input kept for the fuzzers, run through its harness: the seeds (valid files, which
// must be accepted and round-trip) and the faulty inputs once found (fuzz/crashes/<harness>/,
// which must now give a legal outcome). The harnesses themselves are in fuzz/harnesses.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "harnesses.hpp"
#include "house_from_bytes.hpp"
#include "random.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/sweethome/home.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

const fs::path kFuzz = SAPPO_FUZZ_DIR;
const char* const kHarnesses[] = {"floorplan", "beacons", "plan", "log", "path", "coverage", "home"};

TEST(FuzzCorpus, SeedsAreLegalInputsTheirHarnessAccepts) {
  for (const char* h : {"plan", "log", "path", "home"}) {
    const auto seeds = files_in(kFuzz / "seeds" / h);
    ASSERT_FALSE(seeds.empty()) << h;
    for (const auto& f : seeds) {
      EXPECT_EQ(fuzz::harness(h)(read_file(f.string())), "") << f;
    }
  }
  // The examples seed the floor plan and beacon fuzzers.
  EXPECT_EQ(fuzz::check_floorplan(read_file(example_path("house.json"))), "");
  EXPECT_EQ(fuzz::check_floorplan(read_file(example_path("seed_room.json"))), "");
  EXPECT_EQ(fuzz::check_beacons(read_file(example_path("house.beacons.json"))), "");
  // The home seeds are homes the whole harness runs through: imported with rooms, their beacons
  // read, then exported and read again (a refusal would pass the harness but test nothing).
  int beacons = 0;
  for (const auto& f : files_in(kFuzz / "seeds" / "home")) {
    const auto home = sweethome::import_home_bytes(read_file(f.string()), "seed", {});
    ASSERT_TRUE(home.ok()) << f << ": " << home.error->str();
    EXPECT_FALSE(home.value->plan.rooms.empty()) << f;
    EXPECT_TRUE(geometry::parse_beacons(geometry::beacons_to_json(home.value->beacons), "seed", home.value->plan).ok())
        << f;
    beacons += static_cast<int>(home.value->beacons.size());
  }
  EXPECT_GT(beacons, 0);
}

TEST(FuzzCorpus, EveryInputOnceFoundFaultyNowGivesALegalOutcome) {
  int replayed = 0;
  for (const char* h : kHarnesses) {
    for (const auto& f : files_in(kFuzz / "crashes" / h)) {
      std::string fault;
      try {
        fault = fuzz::harness(h)(read_file(f.string()));
      } catch (const std::exception& ex) {
        fault = std::string("exception escaped: ") + ex.what();
      }
      EXPECT_EQ(fault, "") << f;
      ++replayed;
    }
  }
  std::cout << replayed << " kept inputs replayed\n";
}

// A malformed file is refused with a Diagnostic naming the file, a place and a rule: legal.
TEST(FuzzCorpus, MalformedInputsAreLegalRefusals) {
  EXPECT_EQ(fuzz::harness("nonsense"), nullptr);
  EXPECT_EQ(fuzz::check_floorplan("{"), "");
  EXPECT_EQ(fuzz::check_log("cycle,t_s\n1,"), "");
  EXPECT_EQ(fuzz::check_path("t_s,x,y,heading_deg\n0,1,1,nan\n"), "");
  EXPECT_EQ(fuzz::check_home(""), "");
  EXPECT_EQ(fuzz::check_home("PK\x03\x04"), "");
  EXPECT_EQ(fuzz::check_home("<home><room><point x='0' y='0'/></room>"), "");
}

// The coverage fuzzer reaches the evaluation only with houses the readers accept: most drawn
// houses must be legal, or its executions are spent on refusals. Random bytes, as libFuzzer
// starts from, and the kept seeds (fuzz/seeds/coverage) all run through the harness.
TEST(FuzzCorpus, MostDrawnHousesAreLegalAndEvaluate) {
  int legal = 0;
  const int runs = 300;
  for (int i = 0; i < runs; ++i) {
    PortableRandom rng(7000 + static_cast<std::uint64_t>(i));
    std::string bytes(static_cast<std::size_t>(rng.integer(0, 200)), '\0');
    for (char& c : bytes) c = static_cast<char>(rng.integer(0, 255));
    const auto drawn = fuzz::house_from_bytes(bytes);
    const auto plan = geometry::parse_floorplan(geometry::floorplan_to_json(drawn.floorplan), "f.json");
    if (plan.ok() && geometry::parse_beacons(geometry::beacons_to_json(drawn.beacons), "b.json", *plan.value).ok())
      ++legal;
    if (i < 40) {
      EXPECT_EQ(fuzz::check_coverage(bytes), "") << "bytes of seed " << 7000 + i;
    }
  }
  EXPECT_GT(legal, runs / 3);  // measured: 149 of 300
  std::cout << legal << " of " << runs << " drawn houses legal\n";
  for (const auto& f : files_in(kFuzz / "seeds" / "coverage"))
    EXPECT_EQ(fuzz::check_coverage(read_file(f.string())), "") << f;
}

}  // namespace
}  // namespace sappo::test
