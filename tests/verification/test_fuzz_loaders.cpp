// A small generator-driven fuzz of every reader a user's file goes through (floor plan, beacons,
// plan, log, path): the valid example files, mutated at random with a fixed range of seeds
// (characters deleted, duplicated or flipped, numbers replaced by extreme values, nesting
// deepened, the text cut short, a BOM or a control character slipped in), read in-process.
// Every outcome must be a value or one Diagnostic naming the file and saying why; an exception
// escaping a loader is what would become the CLI's exit 1, and fails the test.
#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "random.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/verification/logs.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

// What a careless or hostile edit puts where a number was.
const char* const kExtremes[] = {"1e308",
                                 "-1e308",
                                 "-0",
                                 "\"NaN\"",
                                 "nan",
                                 "1e400",
                                 "-1e-320",
                                 "99999999999999999999999",
                                 "-9223372036854775809",
                                 "4294967296",
                                 "0",
                                 "1e9",
                                 "-1",
                                 "\"\"",
                                 "null",
                                 "[]",
                                 "{}",
                                 "true",
                                 "1e12",
                                 "0.0000001"};
// Characters that matter to JSON and CSV, and a few that should never be there.
const char kFlips[] = {'{',  '}',    '[', ']', ',', ':', '"', '\\', '\n',   '\r',  '\t',
                       '\0', '\x1b', '-', '.', 'e', '0', '9', ' ',  '\x7f', '\xff'};

// Positions of the numbers in `text` (a digit or minus starting a run of number characters).
std::vector<std::pair<std::size_t, std::size_t>> numbers_in(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  auto is_num = [](char c) {
    return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+';
  };
  for (std::size_t i = 0; i < text.size();) {
    if ((text[i] >= '0' && text[i] <= '9') || text[i] == '-') {
      std::size_t j = i;
      while (j < text.size() && is_num(text[j])) ++j;
      out.emplace_back(i, j - i);
      i = j;
    } else {
      ++i;
    }
  }
  return out;
}

std::string mutate(std::string text, PortableRandom& rng) {
  // Half the time one edit, so that many mutants stay close to valid and reach the deeper rules.
  const int edits = rng.uniform() < 0.5 ? 1 : rng.integer(2, 4);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = static_cast<std::size_t>(rng.integer(0, static_cast<int>(text.size()) - 1));
    const std::size_t len = std::min<std::size_t>(static_cast<std::size_t>(rng.integer(1, 40)), text.size() - at);
    switch (rng.integer(0, 7)) {
      case 0:  // delete
        text.erase(at, len);
        break;
      case 1:  // duplicate
        text.insert(at, text.substr(at, len));
        break;
      case 2:  // flip one character
        text[at] = kFlips[rng.integer(0, static_cast<int>(sizeof kFlips) - 1)];
        break;
      case 3:
      case 4: {  // a number replaced by an extreme value
        const auto nums = numbers_in(text);
        if (nums.empty()) break;
        const auto [pos, n] = nums[static_cast<std::size_t>(rng.integer(0, static_cast<int>(nums.size()) - 1))];
        text.replace(pos, n, kExtremes[rng.integer(0, static_cast<int>(std::size(kExtremes)) - 1)]);
        break;
      }
      case 5: {  // deeper nesting, around a value or unbalanced
        const int depth = rng.integer(1, 200);
        text.insert(at, std::string(static_cast<std::size_t>(depth), rng.uniform() < 0.5 ? '[' : '{'));
        if (rng.uniform() < 0.5)
          text.insert(std::min(text.size(), at + depth + len), std::string(static_cast<std::size_t>(depth), ']'));
        break;
      }
      case 6:  // cut short
        text.resize(at);
        break;
      case 7:  // a BOM at the start, or a control character anywhere
        if (rng.uniform() < 0.5) {
          text.insert(0, "\xEF\xBB\xBF");
        } else {
          text.insert(at, 1, static_cast<char>(rng.integer(1, 31)));
        }
        break;
    }
  }
  return text;
}

// Runs `load` on `runs` mutations of `valid` (seeds first..first+runs-1); every outcome must be
// a value or a Diagnostic naming `source` with a message, never an exception.
template <class Load>
void fuzz(const std::string& valid, const std::string& source, std::uint64_t first, int runs, Load load) {
  int accepted = 0, refused = 0;
  for (int i = 0; i < runs; ++i) {
    PortableRandom rng(first + static_cast<std::uint64_t>(i));
    const std::string text = mutate(valid, rng);
    try {
      const auto result = load(text);
      if (result.ok()) {
        ++accepted;
        EXPECT_FALSE(result.error.has_value());
      } else {
        ++refused;
        ASSERT_TRUE(result.error.has_value()) << "seed " << first + i;
        EXPECT_EQ(result.error->file, source) << "seed " << first + i;
        EXPECT_FALSE(result.error->message.empty()) << "seed " << first + i;
        EXPECT_FALSE(result.error->path.empty()) << "seed " << first + i;
      }
    } catch (const std::exception& ex) {
      ADD_FAILURE() << source << ", seed " << first + i << ": exception escaped the loader: " << ex.what();
    } catch (...) {
      ADD_FAILURE() << source << ", seed " << first + i << ": a non-standard exception escaped the loader";
    }
  }
  // The mutations must actually reach the rules: some refused, and the corpus is not all junk.
  EXPECT_GT(refused, runs / 4) << source;
  std::cout << source << ": " << accepted << " accepted, " << refused << " refused\n";
}

const std::string& house_text() {
  static const std::string text = read_file(example_path("house.json"));
  return text;
}
const FloorPlan& house() {
  static const FloorPlan plan = example_house();
  return plan;
}
const geometry::PlanFile& plan_file() {
  static const geometry::PlanFile plan = [] {
    geometry::PlanFile p;
    p.floorplan = house();
    p.beacons = example_beacons(house());
    return p;
  }();
  return plan;
}

TEST(FuzzLoaders, FloorPlan) {
  fuzz(house_text(), "house.json", 1000, 3000,
       [](const std::string& t) { return geometry::parse_floorplan(t, "house.json"); });
}

TEST(FuzzLoaders, Beacons) {
  const std::string valid = read_file(example_path("house.beacons.json"));
  fuzz(valid, "beacons.json", 20000, 5000,
       [](const std::string& t) { return geometry::parse_beacons(t, "beacons.json", house()); });
}

TEST(FuzzLoaders, Plan) {
  const std::string valid = geometry::plan_to_json(plan_file());
  fuzz(valid, "plan.json", 30000, 2000, [](const std::string& t) { return geometry::parse_plan(t, "plan.json"); });
}

TEST(FuzzLoaders, Log) {
  std::vector<verification::LogRow> rows;
  for (int cycle = 0; cycle < 30; ++cycle) {
    for (int b = 0; b < 3; ++b) {
      rows.push_back({cycle, 0.03 * cycle, cycle % 2 ? "R1" : "R2", b, 4000.0 + 100.0 * b + cycle, 20.0});
    }
  }
  // Two robots, interleaved by cycle: legal (time and cycle increase per robot).
  const std::string valid = verification::log_to_csv(rows, plan_file());
  ASSERT_TRUE(verification::parse_log(valid, "log.csv", plan_file()).ok());
  fuzz(valid, "log.csv", 40000, 10000,
       [](const std::string& t) { return verification::parse_log(t, "log.csv", plan_file()); });
}

TEST(FuzzLoaders, Path) {
  std::vector<verification::PathPoint> path;
  for (int i = 0; i < 40; ++i) path.push_back({0.1 * i, 2.0 + 0.05 * i, 2.0, 10.0 * i});
  const std::string valid = verification::path_to_csv(path);
  ASSERT_TRUE(verification::parse_path(valid, "path.csv").ok());
  fuzz(valid, "path.csv", 50000, 10000, [](const std::string& t) { return verification::parse_path(t, "path.csv"); });
}

}  // namespace
}  // namespace sappo::test
