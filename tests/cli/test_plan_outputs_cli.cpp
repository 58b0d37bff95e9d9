// `sappo plan`'s outputs, all or none, and a plan that was made is not lost (README "Files the
// tool writes"). Each test plans the seed room once or twice: seconds, hence the slow label.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "output_checks.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/geometry/text.hpp"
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

// Two rooms, 4 × 3 m at the origin and 3 × 3 m at (x, y).
std::string far_apart(const std::string& dir, double x, double y) {
  const std::string path = dir + "/far.json";
  const std::string x0 = std::to_string(x), x1 = std::to_string(x + 3.0), y0 = std::to_string(y),
                    y1 = std::to_string(y + 3.0);
  write_file(path, R"({"format": "sappo-floorplan", "version": 1, "name": "Far apart", "rooms": [
    {"id": "here", "polygon": [[0, 0], [4, 0], [4, 3], [0, 3]]},
    {"id": "there", "polygon": [[)" +
                       x0 + ", " + y0 + "], [" + x1 + ", " + y0 + "], [" + x1 + ", " + y1 + "], [" + x0 + ", " + y1 +
                       "]]}]}");
  return path;
}

// The scale a map was drawn at, from its sidecar (SPEC §9: px_per_m).
double drawn_scale(const std::string& sidecar) {
  const auto doc = nlohmann::json::parse(read_file(sidecar));
  return doc.at("px_per_m").get<double>();
}

// PNG width and height from the IHDR chunk.
std::pair<int, int> png_size(const std::string& png) {
  const std::string bytes = read_file(png);
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  return {be32(16), be32(20)};
}

TEST(PlanOutputs, FarApartRoomsGetHouseMapsAtTheScaleThatFits) {
  // 500 m apart: 50 px/m would make a map 25 000 pixels wide. The house maps come at the
  // largest scale that draws (llvmpipe: 16 384 pixels a side, 3 samples per pixel), said on
  // stderr; the room maps keep 100 px/m.
  Inputs in;
  const RunResult r = run_sappo(plan_args(far_apart(in.dir, 500.0, 0.0), in.dir + "/out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double s = drawn_scale(in.dir + "/out/maps/house_count.json");
  EXPECT_LT(s, 50.0);
  EXPECT_GT(s, 5.0);
  const auto [w, h] = png_size(in.dir + "/out/maps/house_count.png");
  EXPECT_LE(w * 3, 16384);
  // Near the largest that fits: the map's width is within a tenth of what can be drawn.
  EXPECT_GT(w * 3, 16384 * 9 / 10) << w;
  EXPECT_EQ(drawn_scale(in.dir + "/out/maps/house_error.json"), s);
  EXPECT_EQ(drawn_scale(in.dir + "/out/maps/room_here.json"), 100.0);
  EXPECT_NE(r.err.find("house_count.png, house_error.png: drawn at " + geometry::fixed(s, 1) + " px/m instead of 50"),
            std::string::npos)
      << r.err;

  // `sappo render` does the same with its default scale, and keeps or refuses one the user set.
  const std::string far = in.dir + "/far.json", beacons = in.dir + "/out/beacons.json";
  const RunResult shrunk = run_sappo({"render", far, "--beacons", beacons, "-o", in.dir + "/top.png"});
  ASSERT_EQ(shrunk.exit_code, 0) << shrunk.err;
  EXPECT_EQ(drawn_scale(in.dir + "/top.json"), s);
  EXPECT_NE(shrunk.err.find("note: drawn at " + geometry::fixed(s, 1) + " px/m instead of 50"), std::string::npos)
      << shrunk.err;
  const Tree before = snapshot(in.dir);
  expect_nothing_written(
      run_sappo({"render", far, "--beacons", beacons, "-o", in.dir + "/big.png", "--px-per-m", "30"}),
      "--px-per-m 30: the house (503 x 3 m) does not fit in a picture at that scale; at most " + geometry::fixed(s, 1) +
          " px/m fits it",
      in.dir, before);
}

TEST(PlanOutputs, RoomsKilometresApartKeepTheirRoomMapsAndThePlan) {
  // 1.2 km apart, not even 5 px/m fits: the house's top views are left out and said so, its
  // 3D view and the room maps drawn, the plan saved with exit 0. An earlier house map in the
  // folder is not this plan's, and the note says so.
  Inputs in;
  fs::create_directories(in.dir + "/out/maps");
  write_file(in.dir + "/out/maps/house_count.png", "from an earlier plan");
  const RunResult r = run_sappo(plan_args(far_apart(in.dir, 1200.0, 1000.0), in.dir + "/out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"plan.json", "report.md", "beacons.json", "firmware/sappo_deployment.h", "maps/house_3d.png",
                        "maps/room_here.png", "maps/room_there.png"}) {
    EXPECT_TRUE(fs::is_regular_file(in.dir + "/out/" + f)) << f;
  }
  EXPECT_FALSE(fs::exists(in.dir + "/out/maps/house_error.png"));
  EXPECT_EQ(read_file(in.dir + "/out/maps/house_count.png"), "from an earlier plan");
  EXPECT_NE(
      r.err.find("house_count.png, house_error.png: left out; 1203 x 1003 m does not fit in a picture even at 5 px/m"),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("/out/maps/house_count.png is from an earlier run, not this plan"), std::string::npos) << r.err;
  EXPECT_TRUE(geometry::load_plan(in.dir + "/out/plan.json").ok());
}

TEST(PlanOutputs, AScaleTheUserSetThatCannotDrawIsRefusedBeforePlanning) {
  Inputs in;
  const std::string far = far_apart(in.dir, 500.0, 0.0);
  const Tree before = snapshot(in.dir);
  auto args = plan_args(far, in.dir + "/out");
  args.insert(args.end(), {"--px-per-m", "30"});
  const RunResult r = run_sappo(args);
  expect_nothing_written(r, "--px-per-m 30: the house (503 x 3 m) does not fit in a picture at that scale; at most ",
                         in.dir, before);
  // Refused before any planning: no room was planned.
  EXPECT_EQ(r.err.find("planned room"), std::string::npos) << r.err;
  // A 15 m hall at 400 px/m: 6 000 pixels and the margins and legend, three samples each, more
  // than 16 384.
  const std::string hall = in.dir + "/hall.json";
  write_file(hall, R"({"format": "sappo-floorplan", "version": 1, "rooms": [
    {"id": "hall", "polygon": [[0, 0], [15, 0], [15, 2], [0, 2]]}]})");
  const Tree with_hall = snapshot(in.dir);
  auto rooms = plan_args(hall, in.dir + "/out");
  rooms.insert(rooms.end(), {"--room-px-per-m", "400"});
  expect_nothing_written(run_sappo(rooms),
                         "--room-px-per-m 400: room hall (15 x 2 m) does not fit in a picture at that scale; at most 3",
                         in.dir, with_hall);
  auto range = plan_args(in.floorplan, in.dir + "/out");
  range.insert(range.end(), {"--px-per-m", "2"});
  expect_nothing_written(run_sappo(range), "--px-per-m: must be between 5 and 400", in.dir, with_hall);
}

TEST(PlanOutputs, AScaleTheUserSetIsKept) {
  Inputs in;
  auto args = plan_args(in.floorplan, in.dir + "/out");
  args.insert(args.end(), {"--px-per-m", "20", "--room-px-per-m", "35"});
  const RunResult r = run_sappo(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(drawn_scale(in.dir + "/out/maps/house_count.json"), 20.0);
  EXPECT_EQ(drawn_scale(in.dir + "/out/maps/room_living.json"), 35.0);
  EXPECT_EQ(r.err.find("note:"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sappo::test
