// `sappo plan` as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>

#include "sappo/geometry/plan_file.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

TEST(PlanCli, BuiltInHouseProducesTheFullOutputDirectory) {
  const std::string dir = temp_dir("plan") + "/out";
  const RunResult r = run_sappo({"plan", "-o", dir, "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"plan.json", "report.md", "beacons.json", "maps/house_count.png", "maps/house_count.json",
                        "maps/house_error.png", "maps/house_3d.png", "maps/room_living.png", "maps/room_hall.json",
                        "firmware/sappo_deployment.h", "firmware/beacon_B1.h", "firmware/sappo/core/localizer.hpp"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
  const auto plan = geometry::load_plan(dir + "/plan.json");
  ASSERT_TRUE(plan.ok()) << plan.error->str();
  EXPECT_TRUE(plan.warnings.empty());
  EXPECT_EQ(plan.value->floorplan.name, "Example house");
  const std::string report = read_file(dir + "/report.md");
  for (const auto& b : plan.value->beacons) EXPECT_NE(report.find("**" + b.id + "**"), std::string::npos) << b.id;
  for (const char* section : {"## Rooms", "## Mounting list", "## Bill of materials", "## Power", "## Update rate",
                              "## Crossing the doorways", "## Two beacons per room?"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  // The beacons file is a valid sappo-beacons document for the same house.
  const RunResult cov =
      run_sappo({"coverage", example_path("house.json"), "--beacons", dir + "/beacons.json", "--json"});
  EXPECT_EQ(cov.exit_code, 0) << cov.err;
  fs::remove_all(fs::path(dir).parent_path());
}

struct BadPlan {
  const char* name;
  std::vector<std::string> args;
  const char* message;
};

class PlanFlags : public ::testing::TestWithParam<BadPlan> {};

TEST_P(PlanFlags, ExitTwoAndWriteNothing) {
  const std::string dir = temp_dir("plan-bad");
  const std::string out = dir + "/out";
  std::vector<std::string> args{"plan"};
  for (const auto& a : GetParam().args) {
    std::string s = a;
    if (s == "{out}") s = out;
    if (s == "{file}") {
      s = dir + "/a-file";
      write_file(s, "not a directory");
    }
    args.push_back(s);
  }
  const RunResult r = run_sappo(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Rules, PlanFlags,
    ::testing::Values(
        BadPlan{"no_output", {}, "--out is required"},
        BadPlan{"target_above_one", {"-o", "{out}", "--target", "1.5"}, "--target: must be in (0, 1]"},
        BadPlan{"target_zero", {"-o", "{out}", "--target", "0"}, "--target: must be in (0, 1]"},
        BadPlan{"no_beacons", {"-o", "{out}", "--max-per-room", "0"}, "--max-per-room"},
        BadPlan{"arc_all_round", {"-o", "{out}", "--arcs", "360"}, "--arcs"},
        BadPlan{"arc_not_a_number", {"-o", "{out}", "--arcs", "90,wide"}, "--arcs: 'wide'"},
        BadPlan{"threads_zero", {"-o", "{out}", "--threads", "0"}, "--threads"},
        BadPlan{"battery_zero", {"-o", "{out}", "--battery-mah", "0"}, "--battery-mah"},
        BadPlan{"output_is_a_file", {"-o", "{file}"}, "is not a directory"},
        BadPlan{"unknown_floorplan", {"missing.json", "-o", "{out}"}, "missing.json: (file): cannot be read"},
        BadPlan{"cover_unknown", {"-o", "{out}", "--cover", "hallways"}, "--cover: must be area or routes"},
        BadPlan{"budget_one", {"-o", "{out}", "--budget", "1"}, "--budget: must be in 2..10000"},
        BadPlan{"keep_missing", {"-o", "{out}", "--keep", "gone.json"}, "gone.json: (file): cannot be read"},
        BadPlan{"keep_a_text", {"-o", "{out}", "--keep", "{file}"}, "malformed JSON"}),
    [](const ::testing::TestParamInfo<BadPlan>& param) { return std::string(param.param.name); });

// The whole-house plan as a user runs it: the files, the fields a later command reads back, the
// robot's wake lists following `serves`, and a station off the robot's floor refused.
TEST(PlanCli, AWholeHousePlanWritesItsCurveServingAndWakeLists) {
  const std::string dir = temp_dir("plan-house") + "/out";
  const RunResult r = run_sappo({"plan", "--house", "-o", dir, "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("beacons for the whole house"), std::string::npos) << r.err;
  for (const char* f : {"maps/house_curve.png", "maps/house_curve.json", "plan.json", "report.md"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
  const auto doc = nlohmann::json::parse(read_file(dir + "/plan.json"));
  EXPECT_EQ(doc["settings"]["house"], true);
  EXPECT_EQ(doc["house"]["mode"], "house");
  EXPECT_EQ(doc["house_curve"].back()["beacons"], doc["beacons"].size());
  EXPECT_TRUE(doc["coverage"]["house"]["left_out"].empty());
  const std::string report = read_file(dir + "/report.md");
  for (const char* section : {"## Which beacons serve which rooms", "## Beacons against localizable floor"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  // Every battery beacon is in the wake list of every room it serves.
  const std::string robot = read_file(dir + "/firmware/sappo_deployment.h");
  const auto plan = geometry::load_plan(dir + "/plan.json");
  ASSERT_TRUE(plan.ok()) << plan.error->str();
  std::size_t wakes = 0;
  for (const auto& b : plan.value->beacons) {
    EXPECT_FALSE(b.serves.empty()) << b.id;
    if (b.power == geometry::Power::battery) wakes += b.serves.size();
  }
  const auto at = robot.find("SAPPO_DEPLOYMENT_WAKE_IDS");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(std::stoul(robot.substr(robot.find_first_of("0123456789", at + 25))), wakes);
  fs::remove_all(fs::path(dir).parent_path());
}

TEST(PlanCli, AStationTheRobotCannotReachIsRefusedWithRoutes) {
  const std::string dir = temp_dir("plan-station");
  nlohmann::json house = nlohmann::json::parse(read_file(example_path("house.json")));
  house["stations"] = {{{"id", "dock"}, {"room", "living"}, {"point", {0.05, 2.0}}}};
  write_file(dir + "/house.json", house.dump());
  const RunResult r = run_sappo({"plan", dir + "/house.json", "--cover", "routes", "-o", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(dir + "/house.json: stations[0].point: station 'dock' is not on the floor"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
  const RunResult c = run_sappo(
      {"coverage", dir + "/house.json", "--beacons", example_path("house.beacons.json"), "--cover", "routes"});
  EXPECT_EQ(c.exit_code, 2) << c.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
