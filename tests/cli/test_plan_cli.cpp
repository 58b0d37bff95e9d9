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
  for (const char* section : {"## Rooms", "## Mounting list", "## Bill of materials", "## Power",
                              "## Update rate", "## Crossing the doorways", "## Two beacons per room?"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  // The beacons file is a valid sappo-beacons document for the same house.
  const RunResult cov = run_sappo({"coverage", example_path("house.json"), "--beacons", dir + "/beacons.json", "--json"});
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
    ::testing::Values(BadPlan{"no_output", {}, "--out is required"},
                      BadPlan{"target_above_one", {"-o", "{out}", "--target", "1.5"}, "--target: must be in (0, 1]"},
                      BadPlan{"target_zero", {"-o", "{out}", "--target", "0"}, "--target: must be in (0, 1]"},
                      BadPlan{"no_beacons", {"-o", "{out}", "--max-per-room", "0"}, "--max-per-room"},
                      BadPlan{"arc_all_round", {"-o", "{out}", "--arcs", "360"}, "--arcs"},
                      BadPlan{"arc_not_a_number", {"-o", "{out}", "--arcs", "90,wide"}, "--arcs: 'wide'"},
                      BadPlan{"threads_zero", {"-o", "{out}", "--threads", "0"}, "--threads"},
                      BadPlan{"battery_zero", {"-o", "{out}", "--battery-mah", "0"}, "--battery-mah"},
                      BadPlan{"output_is_a_file", {"-o", "{file}"}, "is not a directory"},
                      BadPlan{"unknown_floorplan", {"missing.json", "-o", "{out}"}, "missing.json: (file): cannot be read"}),
    [](const ::testing::TestParamInfo<BadPlan>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace sappo::test
