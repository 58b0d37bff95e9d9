// A command's outputs appear all together or not at all (README "Files the tool writes"):
// when one cannot be written (a directory in its way, a file where a folder must be, a write
// that fails like on a full disk, a rename refused mid-way) the run exits 2 with the reason
// from errno, and every file under the test's folder is byte for byte as before: no output, no
// empty folder, no temporary folder, the previous files back.
#include <gtest/gtest.h>

#include <filesystem>

#include "output_checks.hpp"
#include "plans.hpp"
#include "sappo/firmware_config/firmware.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

std::size_t file_size(const std::string& path) { return static_cast<std::size_t>(fs::file_size(path)); }

TEST(AllOrNone, SimulateUnderAFileSizeLimitWritesNeitherTheTruthNorTheLog) {
  Inputs in;
  const std::vector<std::string> args{"simulate", in.floorplan, "--beacons", in.beacons, "--path",
                                      "grid:1",   "--bursts",   "2",         "-o",       in.dir + "/logs/run.csv"};
  ASSERT_EQ(run_sappo(args).exit_code, 0);
  const std::size_t log = file_size(in.dir + "/logs/run.csv"), truth = file_size(in.dir + "/logs/run.truth.csv");
  ASSERT_GT(log, truth + 1);
  fs::remove_all(in.dir + "/logs");
  // The truth fits under the limit, the log does not: logs/ must not appear at all.
  const Tree before = snapshot(in.dir);
  expect_nothing_written(run_sappo_limited(args, truth + 1),
                         in.dir + "/logs/run.csv: cannot be written (File too large)", in.dir, before);
  // The same with an earlier log in place: it stays as it was.
  fs::create_directories(in.dir + "/logs");
  write_file(in.dir + "/logs/run.csv", "an earlier log\n");
  write_file(in.dir + "/logs/run.truth.csv", "an earlier truth\n");
  const Tree earlier = snapshot(in.dir);
  expect_nothing_written(run_sappo_limited(args, truth + 1), "File too large", in.dir, earlier);
  // The truth in a folder of its own, staged there: that folder does not appear either.
  std::vector<std::string> apart = args;
  apart.back() = in.dir + "/new/run.csv";
  apart.insert(apart.end(), {"--truth-out", in.dir + "/truths/run.truth.csv"});
  expect_nothing_written(run_sappo_limited(apart, truth + 1),
                         in.dir + "/new/run.csv: cannot be written (File too large)", in.dir, earlier);
}

TEST(AllOrNone, SimulateChecksTheLogsFolderBeforeWritingTheTruth) {
  Inputs in;
  write_file(in.dir + "/file", "a file where the log's folder should be");
  const Tree before = snapshot(in.dir);
  expect_nothing_written(run_sappo({"simulate", in.floorplan, "--beacons", in.beacons, "--path", "grid:1", "-o",
                                    in.dir + "/file/run.csv", "--truth-out", in.dir + "/t/run.truth.csv"}),
                         in.dir + "/file is not a directory", in.dir, before);
}

TEST(AllOrNone, PlanWithAFileWhereItsFirmwareFolderGoesIsRefusedBeforePlanning) {
  Inputs in;
  fs::create_directories(in.dir + "/out");
  write_file(in.dir + "/out/firmware", "in the way");
  const Tree before = snapshot(in.dir);
  expect_nothing_written(run_sappo({"plan", in.floorplan, "-o", in.dir + "/out"}),
                         in.dir + "/out/firmware: exists and is not a directory", in.dir, before);
}

TEST(AllOrNone, FirmwareRolledBackWhenARenameFailsMidWay) {
  // An immutable file (chattr +i, honoured even for root) refuses to be replaced: the failure
  // comes after the files before it in the write order were put in place. They must be taken
  // back: new ones removed, replaced ones restored.
  Inputs in;
  const std::string plan = in.dir + "/plan.json";
  write_file(plan, geometry::plan_to_json(example_plan()));
  const auto files = firmware_config::generate_firmware(example_plan(), {});
  ASSERT_TRUE(files.ok());
  const std::string last = in.dir + "/out/" + files.value->back().first;
  fs::create_directories(fs::path(last).parent_path());
  write_file(last, "an earlier header");
  if (std::system(("chattr +i '" + last + "' 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "chattr +i is not available here (filesystem or capability)";
  }
  struct Unlock {
    std::string path;
    ~Unlock() { (void)std::system(("chattr -i '" + path + "'").c_str()); }
  } unlock{last};
  // Every other file new: each must be removed again.
  Tree before = snapshot(in.dir);
  expect_nothing_written(run_sappo({"firmware", plan, "-o", in.dir + "/out"}),
                         ": cannot be put in place (Operation not permitted); nothing was written", in.dir, before);
  // Every other file from an earlier run: each must be restored.
  fs::create_directories(in.dir + "/other");
  ASSERT_EQ(run_sappo({"firmware", plan, "-o", in.dir + "/other", "--channel", "90"}).exit_code, 0);
  for (const auto& [name, text] : *files.value) {
    const std::string to = in.dir + "/out/" + name;
    if (to == last) continue;
    fs::create_directories(fs::path(to).parent_path());
    fs::copy_file(in.dir + "/other/" + name, to);
  }
  before = snapshot(in.dir);
  expect_nothing_written(run_sappo({"firmware", plan, "-o", in.dir + "/out"}), "(Operation not permitted)", in.dir,
                         before);
}

TEST(AllOrNone, FirmwareReplacesAnEarlierRunAndLeavesNoTemporaryFolder) {
  Inputs in;
  const std::string plan = in.dir + "/plan.json";
  write_file(plan, geometry::plan_to_json(example_plan()));
  ASSERT_EQ(run_sappo({"firmware", plan, "-o", in.dir + "/out", "--channel", "90"}).exit_code, 0);
  const Tree first = snapshot(in.dir + "/out");
  ASSERT_EQ(run_sappo({"firmware", plan, "-o", in.dir + "/out", "--channel", "91"}).exit_code, 0);
  const Tree second = snapshot(in.dir + "/out");
  ASSERT_EQ(names(second), names(first));  // the same files, none extra (no .sappo-staging-*)
  EXPECT_NE(second.at("sappo_deployment.h"), first.at("sappo_deployment.h"));
}

TEST(AllOrNone, ReadOnlyFoldersAreRefusedWithTheSystemsReason) {
  // As an ordinary user (nobody, when the tests run as root, which ignores permissions): an
  // output folder in a read-only one, and a read-only subfolder the firmware's core goes into
  // while the rest could be written.
  Inputs in;
  const std::string plan = in.dir + "/plan.json";
  write_file(plan, geometry::plan_to_json(example_plan()));
  fs::create_directories(in.dir + "/ro");
  fs::create_directories(in.dir + "/out/sappo/core");
  for (const char* d : {"/ro", "/out/sappo/core"}) {
    fs::permissions(in.dir + d, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                    fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  }
  fs::permissions(in.dir + "/out", fs::perms::all);
  fs::permissions(in.dir + "/out/sappo", fs::perms::all);
  const uid_t nobody = 65534;
  // A copy of the tool nobody can run, beside the files (the build tree may be under /root).
  const std::string tool = in.dir + "/bin/sappo";
  fs::create_directories(in.dir + "/bin");
  fs::copy_file(SAPPO_BINARY, tool);
  fs::permissions(tool, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                            fs::perms::others_exec);
  const Tree before = snapshot(in.dir);
  expect_nothing_written(
      run_sappo_limited({"firmware", plan, "-o", in.dir + "/ro/out"}, RLIM_INFINITY, "", nobody, tool),
      in.dir + "/ro/out: cannot create the output directory: directory " + in.dir +
          "/ro is not writable (Permission denied)",
      in.dir, before);
  expect_nothing_written(run_sappo_limited({"firmware", plan, "-o", in.dir + "/out"}, RLIM_INFINITY, "", nobody, tool),
                         "/out/sappo/core is not writable (Permission denied)", in.dir, before);
}

TEST(AllOrNone, VerifyUnderAFileSizeLimitCreatesNoFolder) {
  Inputs in;
  ASSERT_EQ(run_sappo({"simulate", in.floorplan, "--beacons", in.beacons, "--path", "grid:2", "--bursts", "3", "-o",
                       in.dir + "/log.csv"})
                .exit_code,
            0);
  const Tree before = snapshot(in.dir);
  expect_nothing_written(
      run_sappo_limited({"verify", in.floorplan, "--beacons", in.beacons, "--log", in.dir + "/log.csv", "--truth",
                         in.dir + "/log.truth.csv", "-o", in.dir + "/v"},
                        2048),
      "cannot be written (File too large)", in.dir, before);
}

TEST(AllOrNone, RenderWithADirectoryInTheWayOfItsSidecarWritesNoPicture) {
  Inputs in;
  fs::create_directories(in.dir + "/out/map.json");
  const Tree before = snapshot(in.dir);
  expect_nothing_written(run_sappo({"render", in.floorplan, "--beacons", in.beacons, "-o", in.dir + "/out/map.png"}),
                         in.dir + "/out/map.json: is a directory", in.dir, before);
  fs::remove(in.dir + "/out/map.json");
  const Tree empty = snapshot(in.dir);
  expect_nothing_written(
      run_sappo_limited({"render", in.floorplan, "--beacons", in.beacons, "-o", in.dir + "/out/map.png"}, 4096),
      "File too large", in.dir, empty);
}

}  // namespace
}  // namespace sappo::test
