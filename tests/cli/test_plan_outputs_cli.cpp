// `sappo plan`'s outputs, all or none, and a plan that was made is not lost (README "Files the
// tool writes"). Each test plans the seed room once or twice: seconds, hence the slow label.
#include <gtest/gtest.h>

#include <filesystem>

#include "output_checks.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

// What the tests plan: coarse settings, since what is written does not depend on them.
std::vector<std::string> plan_args(const std::string& floorplan, const std::string& out) {
  return {"plan", floorplan, "-o", out, "--max-per-room", "3", "--search-cell", "0.3"};
}

TEST(PlanOutputs, PlanUnderAFileSizeLimitKeepsTheEarlierPlanAndShowsTheNewOne) {
  Inputs in;
  fs::create_directories(in.dir + "/out/maps");
  write_file(in.dir + "/out/plan.json", "an earlier plan");
  write_file(in.dir + "/out/maps/house_count.png", "an earlier map");
  const Tree before = snapshot(in.dir);
  const RunResult r = run_sappo_limited(plan_args(in.floorplan, in.dir + "/out"), 4096);
  expect_nothing_written(r, "cannot be written (File too large); nothing was written", in.dir, before);
  // The plan's summary is on stderr all the same, and the message says it was not saved.
  EXPECT_NE(r.err.find("house: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the plan summarised above is not saved"), std::string::npos) << r.err;
  // A new folder is not left behind empty either.
  const Tree again = snapshot(in.dir);
  expect_nothing_written(run_sappo_limited(plan_args(in.floorplan, in.dir + "/new/out"), 4096), "File too large",
                         in.dir, again);
}

TEST(PlanOutputs, PlanWithADirectoryInTheWayOfOneMapWritesNothing) {
  Inputs in;
  fs::create_directories(in.dir + "/out/maps/house_3d.png");
  const Tree before = snapshot(in.dir);
  expect_nothing_written(run_sappo(plan_args(in.floorplan, in.dir + "/out")),
                         in.dir + "/out/maps/house_3d.png: is a directory", in.dir, before);
}

TEST(PlanOutputs, APlanWhoseMapsCannotBeDrawnIsStillSaved) {
  // Two rooms a kilometre apart plan in a second each (the grid is kept room by room), but the
  // house map at 50 px/m would be 50 000 pixels wide and is refused: plan.json, report.md,
  // beacons.json and firmware/ are written, maps/ is not, and the message says which and why.
  Inputs in;
  const std::string far = in.dir + "/far.json";
  write_file(far, R"({"format": "sappo-floorplan", "version": 1, "name": "Far apart", "rooms": [
    {"id": "here", "polygon": [[0, 0], [4, 0], [4, 3], [0, 3]]},
    {"id": "there", "polygon": [[1000, 1000], [1004, 1000], [1004, 1003], [1000, 1003]]}]})");
  fs::create_directories(in.dir + "/out/maps");
  write_file(in.dir + "/out/maps/house_count.png", "from an earlier plan");
  const RunResult r = run_sappo(plan_args(far, in.dir + "/out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(in.dir + "/out: wrote plan.json, report.md, beacons.json and firmware/; not written: maps/ ("),
            std::string::npos)
      << r.err;
  for (const char* f : {"plan.json", "report.md", "beacons.json", "firmware/sappo_deployment.h"}) {
    EXPECT_TRUE(fs::is_regular_file(in.dir + "/out/" + f)) << f;
  }
  // The earlier map is not touched, and the message says it is not this plan's.
  EXPECT_EQ(read_file(in.dir + "/out/maps/house_count.png"), "from an earlier plan");
  EXPECT_NE(r.err.find("the files already there are from an earlier run"), std::string::npos) << r.err;
  const auto plan = geometry::load_plan(in.dir + "/out/plan.json");
  EXPECT_TRUE(plan.ok()) << plan.error->str();
}

}  // namespace
}  // namespace sappo::test
