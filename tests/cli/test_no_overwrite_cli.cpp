// No command writes over a file it reads (README "Files the tool writes"): every output,
// sidecars and default names included, is compared with every input by resolved path and by
// inode. Each refusal is exit 2, names both files, and leaves the folder exactly as it was.
#include <gtest/gtest.h>

#include <filesystem>

#include "output_checks.hpp"
#include "plans.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

const char* kPath = "t_s,x,y,heading_deg\n0,2,2,0\n1,3,2,0\n";  // inside the seed room

// Runs `args` (from `cwd` when given) and checks the refusal: exit 2, `output` and `input`
// both named, nothing on stdout, every file under `dir` as before.
void expect_refused(const std::string& dir, const std::vector<std::string>& args, const std::string& output,
                    const std::string& input, const std::string& cwd = "") {
  const Tree before = snapshot(dir);
  const RunResult r = run_sappo_limited(args, RLIM_INFINITY, cwd);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(output + ": would overwrite the input " + input), std::string::npos) << r.err;
  const Tree after = snapshot(dir);
  EXPECT_TRUE(after == before) << "now:\n" << names(after) << "before:\n" << names(before);
}

TEST(NoOverwrite, SimulateOverItsPlan) {
  Inputs in;
  const std::string plan = in.dir + "/plan.json";
  write_file(plan, geometry::plan_to_json(example_plan()));
  expect_refused(in.dir, {"simulate", plan, "--path", "grid:1", "-o", plan}, plan, plan);
  // The beacon file given with a floor plan is an input too.
  expect_refused(in.dir, {"simulate", in.floorplan, "--beacons", in.beacons, "--path", "grid:1", "-o", in.beacons},
                 in.beacons, in.beacons);
}

TEST(NoOverwrite, SimulateOverItsPath) {
  Inputs in;
  const std::string path = in.dir + "/path.csv";
  write_file(path, kPath);
  expect_refused(in.dir, {"simulate", in.floorplan, "--beacons", in.beacons, "--path", path, "-o", path}, path, path);
  // The truth file, named explicitly, may not be the path either.
  expect_refused(in.dir,
                 {"simulate", in.floorplan, "--beacons", in.beacons, "--path", path, "-o", in.dir + "/log.csv",
                  "--truth-out", path},
                 path, path);
}

TEST(NoOverwrite, SimulateAgainOverTheTruthItReads) {
  // Re-simulating a truth file, as the README suggests: t.csv's default truth is t.truth.csv.
  Inputs in;
  const std::string truth = in.dir + "/t.truth.csv";
  write_file(truth, kPath);
  expect_refused(in.dir, {"simulate", in.floorplan, "--beacons", in.beacons, "--path", truth, "-o", in.dir + "/t.csv"},
                 truth, truth);
}

TEST(NoOverwrite, AHardLinkOrASymbolicLinkToAnInputCounts) {
  Inputs in;
  const std::string path = in.dir + "/path.csv";
  write_file(path, kPath);
  fs::create_hard_link(path, in.dir + "/hard.csv");
  fs::create_symlink(path, in.dir + "/soft.csv");
  fs::create_directories(in.dir + "/sub");
  fs::create_directory_symlink(in.dir, in.dir + "/sub/up");  // the same folder under another name
  for (const std::string& alias :
       {in.dir + "/hard.csv", in.dir + "/soft.csv", in.dir + "/sub/up/path.csv", in.dir + "/sub/../path.csv"}) {
    SCOPED_TRACE(alias);
    expect_refused(in.dir, {"simulate", in.floorplan, "--beacons", in.beacons, "--path", path, "-o", alias}, alias,
                   path);
  }
}

TEST(NoOverwrite, PlanIntoTheFolderOfAFloorPlanCalledPlanJson) {
  Inputs in;
  copy_example("seed_room.json", in.dir, "plan.json");
  expect_refused(in.dir, {"plan", "plan.json", "-o", "."}, "plan.json", "plan.json", in.dir);
  // report.md or beacons.json are outputs as well.
  copy_example("seed_room.json", in.dir, "beacons.json");
  fs::create_directories(in.dir + "/out");
  expect_refused(in.dir, {"plan", "../beacons.json", "-o", ".."}, "../beacons.json", "../beacons.json",
                 in.dir + "/out");
}

TEST(NoOverwrite, PlanRefusesAnInputInsideTheFoldersItFills) {
  // maps/ and firmware/ get their file names only after planning: an input inside is refused
  // before the work, whatever its name.
  Inputs in;
  fs::create_directories(in.dir + "/out/maps");
  const std::string floorplan = copy_example("seed_room.json", in.dir + "/out/maps", "house_count.json");
  const Tree before = snapshot(in.dir);
  const RunResult r = run_sappo({"plan", floorplan, "-o", in.dir + "/out"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(in.dir + "/out/maps: this command fills the folder, and the input " + floorplan),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(snapshot(in.dir) == before) << names(snapshot(in.dir));
}

// A log of the seed room and its truth, written by `simulate` into dir.
void simulate_log(const Inputs& in, const std::string& log, const std::string& truth) {
  const RunResult r = run_sappo({"simulate", in.floorplan, "--beacons", in.beacons, "--path", "grid:2", "--bursts", "3",
                                 "-o", log, "--truth-out", truth});
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

TEST(NoOverwrite, VerifyOverTheLogItReplays) {
  Inputs in;
  simulate_log(in, in.dir + "/positions.csv", in.dir + "/truth.csv");
  expect_refused(in.dir, {"verify", "room.json", "--beacons", "room.beacons.json", "--log", "positions.csv", "-o", "."},
                 "./positions.csv", "positions.csv", in.dir);
}

TEST(NoOverwrite, VerifyOverTheTruthItReads) {
  Inputs in;
  fs::create_directories(in.dir + "/v");
  simulate_log(in, in.dir + "/log.csv", in.dir + "/v/track.json");
  const std::string truth = in.dir + "/v/track.json";
  expect_refused(in.dir,
                 {"verify", in.floorplan, "--beacons", in.beacons, "--log", in.dir + "/log.csv", "--truth", truth, "-o",
                  in.dir + "/v"},
                 in.dir + "/v/track.json", truth);
  // Without -o the default folder counts too: LOG.verify/ beside the log.
  fs::create_directories(in.dir + "/log.verify");
  fs::rename(truth, in.dir + "/log.verify/error_cdf.png");
  expect_refused(in.dir,
                 {"verify", in.floorplan, "--beacons", in.beacons, "--log", in.dir + "/log.csv", "--truth",
                  in.dir + "/log.verify/error_cdf.png"},
                 in.dir + "/log.verify/error_cdf.png", in.dir + "/log.verify/error_cdf.png");
}

TEST(NoOverwrite, RenderOverItsFloorPlan) {
  // The floor plan is a JSON file whatever it is called.
  Inputs in;
  const std::string fp = copy_example("seed_room.json", in.dir, "fp.png");
  expect_refused(in.dir, {"render", fp, "--beacons", in.beacons, "-o", fp}, fp, fp);
  // The sidecar beside the picture: b.png's is b.json, the beacon file.
  const std::string b = copy_example("seed_room.beacons.json", in.dir, "b.json");
  expect_refused(in.dir, {"render", in.floorplan, "--beacons", b, "-o", in.dir + "/b.png"}, b, b);
}

TEST(NoOverwrite, FirmwareOverItsPlanIsCaughtWhenTheNamesAreKnown) {
  // The firmware's file names come from the plan; the plan kept under one of them is refused
  // after generation, before anything is written.
  Inputs in;
  fs::create_directories(in.dir + "/out");
  const std::string plan = in.dir + "/out/sappo_deployment.h";
  write_file(plan, geometry::plan_to_json(example_plan()));
  expect_refused(in.dir, {"firmware", plan, "-o", in.dir + "/out"}, plan, plan);
}

}  // namespace
}  // namespace sappo::test
