// The planner against the seed's claims, against brute force, and for its promises:
// deterministic, valid placements, minimal counts.
#include <gtest/gtest.h>

#include <bit>
#include <functional>
#include <iostream>

#include "sappo/planner/candidates.hpp"
#include "sappo/planner/planner.hpp"
#include "sappo/planner/report.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using nlohmann::json;
using planner::PlannerOptions;

json one_room(json polygon, json obstacles = json::array()) {
  return {{"format", "sappo-floorplan"},
          {"version", 1},
          {"rooms", {{{"id", "r"}, {"polygon", std::move(polygon)}, {"obstacles", std::move(obstacles)}}}}};
}

TEST(Planner, SeedRoomSimplifiedTwoBeaconsCoverAtLeastTheSeedsArea) {
  // Seed §6.2: two beacons cover 37.4 m² of the 10 × 4.5 m room (simplified model).
  const FloorPlan room = plan_from_text(read_file(example_path("seed_room.json")));
  PlannerOptions options;
  options.simplified = true;
  options.max_per_room = 2;
  const auto result = planner::plan_house(room, options);
  ASSERT_EQ(result.beacons.size(), 2u);
  EXPECT_GE(result.house.rooms[0].covered_m2[1], 37.4);
  EXPECT_DOUBLE_EQ(result.floorplan.system.emitter_height_m, result.floorplan.system.beacon_height_m);
}

TEST(Planner, SeedRoomDefaultModelNeedsMoreThanTwo) {
  const FloorPlan room = plan_from_text(read_file(example_path("seed_room.json")));
  const coverage::Scene scene(room);
  const auto rp = planner::plan_room(scene, 0, PlannerOptions{});
  EXPECT_TRUE(rp.target_met);
  EXPECT_GT(rp.beacons.size(), 2u);
  EXPECT_LT(rp.best_with_one_fewer, 0.95);
  EXPECT_LT(rp.best_by_count.at(1), 0.95);  // two beacons: the seed's rule of thumb
  EXPECT_GE(rp.fraction, 0.95);
}

// Brute force over a discretised candidate set: every 0.25 m along the mountable walls and
// every corner, each at the lowest, middle and highest allowed yaw.
struct BruteForce {
  std::vector<double> best_by_count;  // final-grid share, index k
};

BruteForce brute_force(const coverage::Scene& scene, std::size_t room, int max_k, const PlannerOptions& options) {
  const auto& plan = scene.plan();
  const auto space = planner::candidate_space(plan, room, 90.0);
  std::vector<coverage::Beacon> candidates;
  for (std::size_t i = 0; i < space.sites.size(); ++i) {
    const auto& site = space.sites[i];
    const int steps = site.kind == planner::MountSite::Kind::corner
                          ? 0
                          : static_cast<int>(std::floor(site.param_length / 0.25 + 1e-9));
    for (int s = 0; s <= steps; ++s) {
      for (double v : {0.0, 0.5, 1.0}) {
        if (site.yaw_hi_deg == site.yaw_lo_deg && v != 0.0) continue;
        auto b = space.beacon_at(space.u_of(i, 0.25 * s + 1e-9), v, plan);
        b.id = "C" + std::to_string(candidates.size());
        candidates.push_back(b);
      }
    }
  }
  planner::RoomEvaluator evaluator(scene, room, options.search_cell_m, planner::Criterion::localizable);
  std::vector<std::vector<std::uint64_t>> heard;
  for (const auto& c : candidates) heard.push_back(evaluator.heard_cells(c));
  const double cells = static_cast<double>(evaluator.navigable_cells());
  BruteForce out;
  out.best_by_count = {0.0, 0.0};
  for (int k = 2; k <= max_k; ++k) {
    // Keep the best few on the search grid, decide on the final grid as the planner does.
    // Exhaustive, with an admissible bound: a layout localizes no more cells than two or
    // more of its beacons hear, so layouts whose bound is below the kept ones are skipped.
    std::vector<std::pair<double, std::vector<std::size_t>>> top;
    std::vector<std::size_t> pick(static_cast<std::size_t>(k));
    const std::size_t words = heard.empty() ? 0 : heard[0].size();
    std::function<void(std::size_t, std::size_t)> rec = [&](std::size_t depth, std::size_t from) {
      if (depth == pick.size()) {
        for (std::size_t a = 0; a < pick.size(); ++a) {
          for (std::size_t b = 0; b < a; ++b) {
            if (geometry::distance(candidates[pick[a]].position(), candidates[pick[b]].position()) < 0.25) return;
          }
        }
        std::size_t two_or_more = 0;
        for (std::size_t w = 0; w < words; ++w) {
          std::uint64_t once = 0, twice = 0;
          for (auto i : pick) {
            twice |= once & heard[i][w];
            once |= heard[i][w];
          }
          two_or_more += static_cast<std::size_t>(std::popcount(twice));
        }
        if (top.size() == 6 && static_cast<double>(two_or_more) / cells <= top.back().first) return;
        std::vector<coverage::Beacon> set;
        for (auto i : pick) set.push_back(candidates[i]);
        const double f = evaluator.score(set).fraction;
        top.emplace_back(f, pick);
        std::sort(top.begin(), top.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
        if (top.size() > 6) top.pop_back();
        return;
      }
      for (std::size_t i = from; i < candidates.size(); ++i) {
        pick[depth] = i;
        rec(depth + 1, i + 1);
      }
    };
    rec(0, 0);
    double best = 0.0;
    for (const auto& [f, p] : top) {
      std::vector<coverage::Beacon> set;
      for (auto i : p) set.push_back(candidates[i]);
      best = std::max(best, planner::check_room(scene, room, set, options).fraction);
    }
    out.best_by_count.push_back(best);
  }
  return out;
}

class AgainstBruteForce : public ::testing::TestWithParam<std::pair<const char*, json>> {};

TEST_P(AgainstBruteForce, NeverMoreBeaconsNeverMuchWorse) {
  const FloorPlan plan = plan_from_json(GetParam().second);
  const coverage::Scene scene(plan);
  const PlannerOptions options;
  const auto rp = planner::plan_room(scene, 0, options);
  ASSERT_TRUE(rp.target_met) << GetParam().first;
  const int k = static_cast<int>(rp.beacons.size());
  const auto brute = brute_force(scene, 0, k, options);
  // The brute force may not reach the target with fewer beacons than the planner used...
  for (int fewer = 2; fewer < k; ++fewer) {
    EXPECT_LT(brute.best_by_count[static_cast<std::size_t>(fewer)], options.target)
        << "brute force reaches the target with " << fewer << " beacons";
  }
  std::cout << "[" << GetParam().first << "] planner: " << k << " beacons, " << rp.fraction
            << "; brute force by count:";
  for (double f : brute.best_by_count) std::cout << " " << f;
  std::cout << "\n";
  // ...and with the planner's count, the planner is never worse by more than 0.01.
  EXPECT_GE(rp.fraction, brute.best_by_count[static_cast<std::size_t>(k)] - 0.01);
  for (const auto& b : rp.beacons) EXPECT_FALSE(geometry::check_beacon_placement(plan, b).has_value());
}

INSTANTIATE_TEST_SUITE_P(
    SmallRooms, AgainstBruteForce,
    ::testing::Values(
        std::pair<const char*, json>{"rectangle", one_room({{0, 0}, {4, 0}, {4, 3}, {0, 3}})},
        std::pair<const char*, json>{"l_shaped", one_room({{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}})},
        std::pair<const char*, json>{
            "pillar", one_room({{0, 0}, {4, 0}, {4, 3}, {0, 3}},
                               {{{"name", "pillar"}, {"polygon", {{1.5, 1.3}, {1.8, 1.3}, {1.8, 1.6}, {1.5, 1.6}}}}})}),
    [](const ::testing::TestParamInfo<std::pair<const char*, json>>& param) { return std::string(param.param.first); });

FloorPlan two_rooms() {
  return plan_from_json(
      {{"format", "sappo-floorplan"},
       {"version", 1},
       {"rooms",
        {{{"id", "a"}, {"polygon", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}}},
         {{"id", "b"},
          {"polygon", {{4, 0}, {7, 0}, {7, 3}, {4, 3}}},
          {"obstacles", {{{"name", "shelf"}, {"polygon", {{6.6, 0}, {7, 0}, {7, 1}, {6.6, 1}}}, {"height_m", 2.0}}}}}}},
       {"openings", {{{"id", "door"}, {"rooms", {"a", "b"}}, {"segment", {{4, 1}, {4, 2}}}}}},
       {"outlets", {{0, 1.5}, {7, 2.5}}}});
}

TEST(Planner, SameSeedSamePlanWhateverTheThreads) {
  const FloorPlan plan = two_rooms();
  PlannerOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = planner::plan_house(plan, one), b = planner::plan_house(plan, two);
  const auto ja = geometry::plan_to_json(planner::plan_file(a, "p.json", "test"));
  const auto jb = geometry::plan_to_json(planner::plan_file(b, "p.json", "test"));
  EXPECT_EQ(ja, jb);
  const auto again = planner::plan_outputs(planner::plan_house(plan, one), "p.json", "test", {});
  EXPECT_EQ(again.plan_json, ja);
}

TEST(Planner, EveryBeaconPassesTheBeaconFileRules) {
  const FloorPlan plan = two_rooms();
  const auto result = planner::plan_house(plan, PlannerOptions{});
  ASSERT_FALSE(result.beacons.empty());
  for (const auto& b : result.beacons) {
    EXPECT_FALSE(geometry::check_beacon_placement(plan, b).has_value()) << b.id;
    EXPECT_EQ(b.power, geometry::power_for(plan, b.position())) << b.id;
  }
  // The written plan reads back through the plan loader, which applies the same rules.
  const auto text = geometry::plan_to_json(planner::plan_file(result, "p.json", "test"));
  const auto loaded = geometry::parse_plan(text, "plan.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error->str();
  EXPECT_TRUE(loaded.warnings.empty());
  ASSERT_EQ(result.doorways.size(), 1u);
  EXPECT_GT(result.doorways[0].samples, 10u);
}

TEST(Planner, ARoomThatCannotReachTheTargetSaysSoAndGivesItsBest) {
  // A 12 m corridor 1.2 m wide with at most two beacons.
  const FloorPlan plan = plan_from_json(one_room({{0, 0}, {12, 0}, {12, 1.2}, {0, 1.2}}));
  PlannerOptions options;
  options.max_per_room = 2;
  const auto result = planner::plan_house(plan, options);
  EXPECT_FALSE(result.rooms[0].target_met);
  EXPECT_EQ(result.rooms[0].beacons.size(), 2u);
  const auto outputs = planner::plan_outputs(result, "p.json", "test", {});
  EXPECT_NE(outputs.report_md.find("do not reach the target"), std::string::npos);
  EXPECT_NE(outputs.plan_json.find("\"target_met\": false"), std::string::npos);
}

TEST(Planner, BatteryLifeFollowsTheSeedsFigures) {
  const planner::PowerModel power;
  // Seed §10.4.1: 0.03 mA in power-down alone gives a 2000 mAh pack more than 7 years.
  EXPECT_GT(power.battery_mAh / power.power_down_mA / 24.0 / 365.0, 7.0);
  // With the 5 s / 100 ms listening schedule: the seed's "more than four months".
  EXPECT_GT(power.life_days(4, 0.0), 120.0);
  EXPECT_LT(power.life_days(4, 30.0), power.life_days(4, 0.0));
}

TEST(Planner, AnOutdoorRoomIsPlannedOnlyWhenAsked) {
  json doc = one_room({{0, 0}, {4, 0}, {4, 3}, {0, 3}});
  doc["rooms"].push_back({{"id", "terrace"}, {"polygon", {{4, 0}, {7, 0}, {7, 3}, {4, 3}}}, {"outdoor", true}});
  const FloorPlan plan = plan_from_json(doc);
  const auto skipped = planner::plan_house(plan, PlannerOptions{});
  ASSERT_EQ(skipped.rooms.size(), 2u);
  EXPECT_GE(skipped.rooms[0].beacons.size(), 2u);
  EXPECT_TRUE(skipped.rooms[1].beacons.empty());
  EXPECT_NE(skipped.rooms[1].note.find("outdoor"), std::string::npos);
  // The plan's share is over the room it plans (SPEC §18); every_room still counts the terrace.
  ASSERT_EQ(skipped.house.left_out, std::vector<std::string>{"terrace"});
  const auto& room = skipped.house.rooms[0];
  EXPECT_DOUBLE_EQ(skipped.house.house.navigable_m2, room.navigable_m2);
  EXPECT_DOUBLE_EQ(skipped.house.house.localizable_fraction, room.localizable_m2 / room.navigable_m2);
  EXPECT_GT(skipped.house.house.localizable_fraction, skipped.house.every_room.localizable_fraction);
  PlannerOptions with;
  with.include_outdoor = true;
  const auto planned = planner::plan_house(plan, with);
  EXPECT_GE(planned.rooms[1].beacons.size(), 2u);
  EXPECT_TRUE(planned.house.left_out.empty());
  EXPECT_DOUBLE_EQ(planned.house.house.localizable_fraction, planned.house.every_room.localizable_fraction);
}

}  // namespace
}  // namespace sappo::test
