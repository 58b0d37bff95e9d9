// The verification pictures read back (docs/render.md "Verification pictures"): a fix's dot has
// the colour of its error, the true path is dark and breaks where the log pauses, the CDF
// crosses 50 % at the median, the sidecars hold what the docs say, no fixes is said so, and
// `sappo verify --truth` writes both pictures beside positions.csv in one atomic write.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "plans.hpp"
#include "pictures.hpp"
#include "sappo/render/verify_maps.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;
using render::Colour;
using render::TrackPoint;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

render::MapRenderer& renderer() {
  static render::MapRenderer r;
  return r;
}

// The robot drives east along y = 1.21 (at 50 px/m the middle of a pixel row, so that the
// line covers that row) at 0.25 m/s, a cycle every 0.1 s; no cycle has a usable fix: tests add
// their own with `fix`.
std::vector<TrackPoint> drive() {
  std::vector<TrackPoint> points;
  for (int i = 0; i <= 160; ++i) {
    TrackPoint p;
    p.t_s = 0.1 * i;
    p.truth_x = 1.0 + 0.025 * i;
    p.truth_y = 1.21;
    p.error_m = kNaN;
    points.push_back(p);
  }
  return points;
}

TrackPoint fix(double t, Vec2 at, double error_m, bool localizable = true, bool settled = true) {
  TrackPoint p;
  p.t_s = t;
  p.x = at.x;
  p.y = at.y;
  p.usable = true;
  p.error_m = error_m;
  p.truth_x = at.x;
  p.truth_y = at.y - error_m;  // not drawn: the truth line comes from the driving cycles
  p.plan_localizable = localizable;
  p.settled = settled;
  return p;
}

bool has_label_starting(const render::RenderedMap& map, const std::string& text) {
  return std::any_of(map.labels.begin(), map.labels.end(), [&](const auto& b) { return b.text.rfind(text, 0) == 0; });
}

int darkest(Colour c) { return std::max({c.r, c.g, c.b}); }

TEST(TrackMap, FixDotHasTheColourItsErrorGivesOnTheScale) {
  const Case& c = two_beacon_room();
  // Four fixes north of the path and of the room's name, well apart; the last beyond the
  // scale's 50 mm.
  const std::vector<std::pair<Vec2, double>> fixes{
      {{1.5, 2.9}, 0.004}, {{2.5, 2.9}, 0.020}, {{3.5, 2.9}, 0.035}, {{4.5, 2.9}, 0.080}};
  auto points = drive();
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    points.push_back(fix(20.0 + static_cast<double>(i), fixes[i].first, fixes[i].second));
  }
  const auto map = render::render_track_map(renderer(), c.scene, c.beacons, c.exact, c.grid, points);
  ASSERT_TRUE(map.ok()) << map.error;
  const Picture pic = decode(map.png);
  const Transform t(map.sidecar_json);
  for (const auto& [at, error] : fixes) {
    const auto px = t.pixel(at);
    ASSERT_FALSE(in_any_label(map, px, 2)) << "a label covers the fix at " << at.x;
    const Colour want = render::track_error_colour(error, 0.05);
    EXPECT_EQ(pic.at(px.first, px.second), want)
        << "fix of " << error * 1000 << " mm: " << to_text(pic.at(px.first, px.second));
  }
  // Beyond the scale: the colour of its end, yellow; the scale's start is dark.
  EXPECT_EQ(render::track_error_colour(0.080, 0.05), render::track_error_colour(0.05, 0.05));
  EXPECT_GT(render::track_error_colour(0.05, 0.05).r, 200);
  EXPECT_LT(darkest(render::track_error_colour(0.0, 0.05)), 0x60);
  EXPECT_TRUE(has_label_starting(map, "\u2265 50"));
}

TEST(TrackMap, TruePathIsADarkLine) {
  const Case& c = two_beacon_room();
  const auto map = render::render_track_map(renderer(), c.scene, c.beacons, c.exact, c.grid, drive());
  ASSERT_TRUE(map.ok()) << map.error;
  const Picture pic = decode(map.png);
  const Transform t(map.sidecar_json);
  int checked = 0;
  for (double x = 1.2; x < 4.9; x += 0.3) {
    const auto [col, row] = t.pixel({x, 1.21});
    if (in_any_label(map, {col, row}, 3)) continue;
    // The line is 1.4 px wide about the middle of this row: the pixel is wholly dark.
    EXPECT_LT(darkest(pic.at(col, row)), 0x30) << "at x = " << x << ": " << to_text(pic.at(col, row));
    // 0.2 m (10 px) beside it: the floor, light.
    const auto [fc, fr] = t.pixel({x, 1.41});
    if (!in_any_label(map, {fc, fr}, 3)) {
      EXPECT_GT(darkest(pic.at(fc, fr)), 0xB0) << "beside x = " << x;
    }
    ++checked;
  }
  EXPECT_GT(checked, 8);
}

TEST(TrackMap, PauseInTheLogBreaksThePathAndStationsGetARing) {
  // Two grid stations 3 m apart, the drive between them not logged (5 s with no cycle).
  const Case& c = two_beacon_room();
  std::vector<TrackPoint> points;
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < 5; ++i) {
      TrackPoint p;
      p.t_s = 10.0 * k + 0.03 * i;
      p.truth_x = k == 0 ? 1.5 : 4.5;
      p.truth_y = 2.5;
      p.error_m = kNaN;
      points.push_back(p);
    }
  }
  const auto map = render::render_track_map(renderer(), c.scene, c.beacons, c.exact, c.grid, points);
  ASSERT_TRUE(map.ok()) << map.error;
  const Picture pic = decode(map.png);
  const Transform t(map.sidecar_json);
  // No line between the stations.
  for (const double x : {2.3, 3.0, 3.7}) {
    const auto [col, row] = t.pixel({x, 2.5});
    if (in_any_label(map, {col, row}, 3)) continue;
    for (int r = row - 1; r <= row + 1; ++r) EXPECT_GT(darkest(pic.at(col, r)), 0xB0) << "at x = " << x;
  }
  // A ring of 5.5 px around each station: dark on it, light inside.
  for (const double x : {1.5, 4.5}) {
    const auto [col, row] = t.pixel({x, 2.5});
    int dark = 255;
    for (int dc = 4; dc <= 7; ++dc) dark = std::min(dark, darkest(pic.at(col + dc, row)));
    EXPECT_LT(dark, 0x90) << "ring at x = " << x;
    EXPECT_GT(darkest(pic.at(col, row)), 0xB0) << "inside the ring at x = " << x;
  }
  EXPECT_TRUE(has_label_starting(map, "where the robot stood still"));
}

TEST(TrackMap, SidecarHoldsTheTransformAndTheStatistics) {
  const Case& c = two_beacon_room();
  auto points = drive();
  // Errors 1, 2, ..., 10 mm: nearest-rank median 5 mm, p99 10 mm.
  for (int i = 1; i <= 10; ++i) points.push_back(fix(30.0 + i, {0.5 + 0.5 * i, 3.0}, 0.001 * i));
  const auto map = render::render_track_map(renderer(), c.scene, c.beacons, c.exact, c.grid, points);
  ASSERT_TRUE(map.ok()) << map.error;
  const auto j = nlohmann::json::parse(map.sidecar_json);
  EXPECT_EQ(j.at("format"), "sappo-map");
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_EQ(j.at("view"), "top");
  EXPECT_EQ(j.at("layer"), "track");
  EXPECT_EQ(j.at("width").get<int>(), map.image.width);
  EXPECT_EQ(j.at("height").get<int>(), map.image.height);
  EXPECT_EQ(j.at("px_per_m").get<double>(), 50.0);
  EXPECT_EQ(j.at("origin_px").size(), 2u);
  EXPECT_EQ(j.at("y_down"), true);
  EXPECT_EQ(j.at("floor"), "count");
  EXPECT_GT(j.at("floor_fade").get<double>(), 0.0);
  EXPECT_EQ(j.at("error_max_mm").get<double>(), 50.0);
  EXPECT_EQ(j.at("cycles").get<std::size_t>(), points.size());
  EXPECT_EQ(j.at("fixes").get<int>(), 10);
  EXPECT_DOUBLE_EQ(j.at("median_mm").get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(j.at("p99_mm").get<double>(), 10.0);
  EXPECT_TRUE(has_label_starting(
      map, "10 usable fixes in " + std::to_string(points.size()) + " cycles: error median 5.0 mm, p99 10.0 mm"));

  // Another scale.
  render::TrackMapOptions options;
  options.error_max_m = 0.02;
  options.px_per_m = 80;
  const auto scaled = render::render_track_map(renderer(), c.scene, c.beacons, c.exact, c.grid, points, options);
  ASSERT_TRUE(scaled.ok()) << scaled.error;
  const auto k = nlohmann::json::parse(scaled.sidecar_json);
  EXPECT_EQ(k.at("error_max_mm").get<double>(), 20.0);
  EXPECT_EQ(k.at("px_per_m").get<double>(), 80.0);
  EXPECT_TRUE(has_label_starting(scaled, "\u2265 20"));
}

TEST(TrackMap, NoUsableFixesIsSaidInThePicture) {
  const Case& c = two_beacon_room();
  const auto map = render::render_track_map(renderer(), c.scene, c.beacons, c.exact, c.grid, drive());
  ASSERT_TRUE(map.ok()) << map.error;
  EXPECT_TRUE(has_label_starting(map, "No usable fixes in the 161 cycles"));
  const auto j = nlohmann::json::parse(map.sidecar_json);
  EXPECT_EQ(j.at("fixes").get<int>(), 0);
  EXPECT_TRUE(j.at("median_mm").is_null());
  EXPECT_TRUE(j.at("p99_mm").is_null());
  // No cycles at all: the floor plan alone.
  const auto empty = render::render_track_map(renderer(), c.scene, c.beacons, c.exact, c.grid, {});
  ASSERT_TRUE(empty.ok()) << empty.error;
  EXPECT_TRUE(has_label_starting(empty, "No usable fixes in the 0 cycles"));
}

// 80 fixes of errors 0.3, 0.7, ..., 31.9 mm (0.4 i − 0.1, clear of the 10 and 20 mm marks); the
// plan localizes the 60 below 24 mm, and the 30 below 12 mm are settled.
std::vector<TrackPoint> spread() {
  std::vector<TrackPoint> points;
  for (int i = 1; i <= 80; ++i) {
    const double e = 0.0004 * i - 0.0001;
    points.push_back(fix(i, {1.0, 1.0}, e, e < 0.024, e < 0.012));
  }
  TrackPoint unusable;
  unusable.error_m = kNaN;
  points.push_back(unusable);
  return points;
}

TEST(ErrorCdf, ImageOfTheAskedSizeCrossingHalfAtTheMedian) {
  render::CdfOptions options;
  options.width = 900;
  options.height = 540;
  const auto plot = render::render_error_cdf(renderer(), spread(), options);
  ASSERT_TRUE(plot.ok()) << plot.error;
  const Picture pic = decode(plot.png);
  EXPECT_EQ(pic.width, 900);
  EXPECT_EQ(pic.height, 540);
  const auto j = nlohmann::json::parse(plot.sidecar_json);
  const auto& all = j.at("curves")[0];
  ASSERT_EQ(all.at("name"), "all");
  const double median_mm = all.at("median_mm").get<double>();
  EXPECT_DOUBLE_EQ(median_mm, 15.9);  // the 40th of 80

  // The plotted points: below 50 % before the median, at or above it from the median on.
  const auto& points = all.at("points");
  ASSERT_GT(points.size(), 100u);
  bool crossed = false;
  for (std::size_t k = 1; k < points.size() && !crossed; ++k) {
    if (points[k][1].get<double>() < 50.0) continue;
    crossed = true;
    EXPECT_GE(points[k][0].get<double>(), median_mm - 1e-9);
    EXPECT_LT(points[k - 1][0].get<double>(), median_mm);
    EXPECT_LT(points[k - 1][1].get<double>(), 50.0);
  }
  EXPECT_TRUE(crossed);

  // In the picture: the curve's colour where (median, 50 %) falls.
  const auto& box = j.at("plot_px");
  const double left = box.at("left"), right = box.at("right"), top = box.at("top"), bottom = box.at("bottom");
  const double x_max = j.at("x_range_mm")[1].get<double>();
  const int col = static_cast<int>(std::floor(left + median_mm / x_max * (right - left)));
  const int row = static_cast<int>(std::floor(bottom - 0.5 * (bottom - top)));
  const Colour want = render::cdf_palette().all;
  int best = 1000;
  for (int dc = -2; dc <= 2; ++dc) {
    for (int dr = -2; dr <= 2; ++dr) {
      const Colour got = pic.at(col + dc, row + dr);
      best = std::min(best, std::abs(got.r - want.r) + std::abs(got.g - want.g) + std::abs(got.b - want.b));
    }
  }
  EXPECT_LT(best, 30) << "no pixel of the curve's colour near (" << col << ", " << row << ")";
  // Three quarters along the error axis and 5 % up, under every curve: the white of the plot.
  const Colour under =
      pic.at(static_cast<int>(left + 0.75 * (right - left)) + 3, static_cast<int>(bottom - 0.05 * (bottom - top)));
  EXPECT_GT(darkest(under), 0xD0) << to_text(under);
}

TEST(ErrorCdf, SidecarHoldsAxesCurvesAndMarks) {
  const auto points = spread();
  const auto plot = render::render_error_cdf(renderer(), points);
  ASSERT_TRUE(plot.ok()) << plot.error;
  const auto j = nlohmann::json::parse(plot.sidecar_json);
  EXPECT_EQ(j.at("format"), "sappo-plot");
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_EQ(j.at("plot"), "error_cdf");
  EXPECT_EQ(j.at("width"), 900);
  EXPECT_EQ(j.at("height"), 540);
  // The localizable p99 is 23.9 mm, its p90 21.5 mm: the axis ends at the round 30 mm above
  // 1.1 × 23.9.
  EXPECT_EQ(j.at("x_range_mm"), nlohmann::json({0.0, 30.0}));
  EXPECT_EQ(j.at("y_range_percent"), nlohmann::json({0.0, 100.0}));
  EXPECT_EQ(j.at("markers_mm"), nlohmann::json({10.0, 20.0}));
  EXPECT_EQ(j.at("cycles").get<std::size_t>(), points.size());
  EXPECT_EQ(j.at("fixes"), 80);
  const auto& box = j.at("plot_px");
  EXPECT_LT(box.at("left").get<int>(), box.at("right").get<int>());
  EXPECT_LT(box.at("top").get<int>(), box.at("bottom").get<int>());
  const auto& curves = j.at("curves");
  ASSERT_EQ(curves.size(), 3u);
  EXPECT_EQ(curves[0].at("name"), "all");
  EXPECT_EQ(curves[1].at("name"), "localizable");
  EXPECT_EQ(curves[2].at("name"), "settled");
  EXPECT_EQ(curves[0].at("fixes"), 80);
  EXPECT_EQ(curves[1].at("fixes"), 60);
  EXPECT_EQ(curves[2].at("fixes"), 30);
  EXPECT_DOUBLE_EQ(curves[0].at("within_10mm_percent").get<double>(), 31.25);  // 25 of 80
  EXPECT_DOUBLE_EQ(curves[0].at("within_20mm_percent").get<double>(), 62.5);
  EXPECT_DOUBLE_EQ(curves[0].at("beyond_range_percent").get<double>(), 6.25);  // 30.3 .. 31.9 mm
  EXPECT_DOUBLE_EQ(curves[1].at("p99_mm").get<double>(), 23.9);
  EXPECT_DOUBLE_EQ(curves[2].at("p99_mm").get<double>(), 11.9);
  EXPECT_DOUBLE_EQ(curves[2].at("median_mm").get<double>(), 5.9);
  for (const auto& curve : curves) {
    EXPECT_EQ(curve.at("colour").get<std::string>().size(), 7u);
    const auto& p = curve.at("points");
    EXPECT_EQ(p.front(), nlohmann::json({0.0, 0.0}));
    EXPECT_DOUBLE_EQ(p.back()[0].get<double>(), 30.0);
    EXPECT_DOUBLE_EQ(p.back()[1].get<double>(), curve.at("name") == "all" ? 93.75 : 100.0);
  }

  // A fixed axis: the curves run to its end, and what lies beyond is counted.
  render::CdfOptions options;
  options.error_max_m = 0.025;
  const auto fixed = render::render_error_cdf(renderer(), points, options);
  ASSERT_TRUE(fixed.ok()) << fixed.error;
  const auto k = nlohmann::json::parse(fixed.sidecar_json);
  EXPECT_EQ(k.at("x_range_mm"), nlohmann::json({0.0, 25.0}));
  EXPECT_DOUBLE_EQ(k.at("curves")[0].at("beyond_range_percent").get<double>(), 22.5);  // 25.1 .. 31.9 mm
  EXPECT_DOUBLE_EQ(k.at("curves")[0].at("points").back()[1].get<double>(), 77.5);
}

TEST(ErrorCdf, NoUsableFixesIsSaidInThePlot) {
  std::vector<TrackPoint> points(3);
  for (auto& p : points) p.error_m = kNaN;
  const auto plot = render::render_error_cdf(renderer(), points);
  ASSERT_TRUE(plot.ok()) << plot.error;
  EXPECT_TRUE(has_label_starting(plot, "No usable fixes: no errors to plot"));
  const auto j = nlohmann::json::parse(plot.sidecar_json);
  EXPECT_EQ(j.at("fixes"), 0);
  EXPECT_EQ(j.at("x_range_mm"), nlohmann::json({0.0, 25.0}));
  for (const auto& curve : j.at("curves")) {
    EXPECT_EQ(curve.at("fixes"), 0);
    EXPECT_TRUE(curve.at("points").empty());
    EXPECT_FALSE(curve.contains("median_mm"));
  }
}

TEST(VerifyMaps, FourFilesOnOneRendererTheSameBytesEveryTime) {
  const Case& c = two_beacon_room();
  auto points = drive();
  for (int i = 1; i <= 10; ++i) points.push_back(fix(30.0 + i, {0.5 + 0.5 * i, 3.0}, 0.004 * i));
  const auto maps = render::render_verify_maps(c.scene, c.beacons, c.exact, c.grid, points);
  ASSERT_TRUE(maps.ok()) << maps.error;
  std::vector<std::string> names;
  for (const auto& f : maps.files) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"track.png", "track.json", "error_cdf.png", "error_cdf.json"}));
  EXPECT_EQ(decode(maps.files[0].bytes).width, nlohmann::json::parse(maps.files[1].bytes).at("width").get<int>());
  EXPECT_EQ(decode(maps.files[2].bytes).width, nlohmann::json::parse(maps.files[3].bytes).at("width").get<int>());
  EXPECT_NE(nlohmann::json::parse(maps.files[3].bytes).at("curves")[0].at("label").get<std::string>(), "");
  const auto again = render::render_verify_maps(c.scene, c.beacons, c.exact, c.grid, points);
  ASSERT_TRUE(again.ok()) << again.error;
  for (std::size_t i = 0; i < maps.files.size(); ++i) {
    EXPECT_TRUE(maps.files[i].bytes == again.files[i].bytes) << maps.files[i].name;
  }
}

TEST(VerifyMaps, MissingFontsAndBadOptionsFailWithNoFiles) {
  const Case& c = two_beacon_room();
  render::VerifyMapOptions options;
  options.font_dir = "/nonexistent-fonts";
  const auto maps = render::render_verify_maps(c.scene, c.beacons, c.exact, c.grid, drive(), options);
  EXPECT_EQ(maps.failure, render::RenderedMap::Failure::font);
  EXPECT_NE(maps.error.find("/nonexistent-fonts/DejaVuSans.ttf"), std::string::npos) << maps.error;
  EXPECT_TRUE(maps.files.empty());

  geometry::FieldError error;
  render::TrackMapOptions track;
  track.px_per_m = 1;
  EXPECT_FALSE(track.IsValid(&error));
  EXPECT_EQ(error.field, "px_per_m") << error.str();
  track = {};
  track.error_max_m = 0.0;
  EXPECT_FALSE(track.IsValid(&error));
  EXPECT_EQ(error.field, "error_max_m") << error.str();
  render::CdfOptions cdf;
  cdf.width = 100;
  EXPECT_FALSE(cdf.IsValid(&error));
  EXPECT_EQ(error.field, "width, height") << error.str();
  cdf = {};
  cdf.error_max_m = -1;
  EXPECT_FALSE(cdf.IsValid(&error));
  const auto plot = render::render_error_cdf(renderer(), {}, cdf);
  EXPECT_EQ(plot.failure, render::RenderedMap::Failure::options);
  EXPECT_TRUE(plot.png.empty());
}

// The CLI: a plan, a simulated log and its truth in a fresh directory.
struct SimulatedLog {
  std::string dir = temp_dir("verify_maps");
  std::string plan = dir + "/plan.json";
  std::string log = dir + "/log.csv";
  SimulatedLog() {
    write_file(plan, geometry::plan_to_json(example_plan()));
    const auto r = run_sappo({"simulate", plan, "--path", "grid:1.0", "--bursts", "3", "-o", log});
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  std::vector<std::string> files(const std::string& out) const {
    std::vector<std::string> names;
    if (!fs::exists(out)) return names;
    for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST(VerifyCli, WithTheTruthWritesTrackAndCdfBesidePositions) {
  SimulatedLog run;
  const std::string out = run.dir + "/out";
  const auto r = run_sappo({"verify", run.plan, "--log", run.log, "--truth", run.dir + "/log.truth.csv", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(run.files(out),
            (std::vector<std::string>{"error_cdf.json", "error_cdf.png", "positions.csv", "track.json", "track.png"}));
  EXPECT_NE(
      r.err.find("sappo verify: wrote " + out + "/positions.csv, " + out + "/track.png, " + out + "/error_cdf.png\n"),
      std::string::npos)
      << r.err;
  const auto track = nlohmann::json::parse(read_file(out + "/track.json"));
  EXPECT_EQ(decode(read_file(out + "/track.png")).width, track.at("width").get<int>());
  EXPECT_EQ(track.at("layer"), "track");
  const auto cdf = nlohmann::json::parse(read_file(out + "/error_cdf.json"));
  EXPECT_EQ(decode(read_file(out + "/error_cdf.png")).height, cdf.at("height").get<int>());
  // The pictures count the fixes positions.csv has an error for (error_m, its 12th field).
  std::istringstream csv(read_file(out + "/positions.csv"));
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.find("robot,cycle,t_s,status,x,y,hdop,used,room,truth_x,truth_y,error_m,"), 0u) << line;
  std::size_t with_error = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    with_error += fields.size() > 11 && !fields[11].empty();
  }
  EXPECT_GT(with_error, 0u);
  EXPECT_EQ(track.at("fixes").get<std::size_t>(), with_error);
  EXPECT_EQ(cdf.at("fixes").get<std::size_t>(), with_error);
}

TEST(VerifyCli, WithoutTheTruthOnlyPositions) {
  SimulatedLog run;
  const std::string out = run.dir + "/out";
  const auto r = run_sappo({"verify", run.plan, "--log", run.log, "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(run.files(out), std::vector<std::string>{"positions.csv"});
  EXPECT_NE(r.err.find("sappo verify: wrote " + out + "/positions.csv\n"), std::string::npos) << r.err;
}

TEST(VerifyCli, PicturesThatCannotBeDrawnWriteNothing) {
  SimulatedLog run;
  const std::string out = run.dir + "/out";
  const auto r = run_sappo(
      {"verify", run.plan, "--log", run.log, "--truth", run.dir + "/log.truth.csv", "-o", out, "--font-dir", run.dir});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("track.png: font " + run.dir + "/DejaVuSans.ttf cannot be read"), std::string::npos) << r.err;
  EXPECT_TRUE(run.files(out).empty());
  EXPECT_TRUE(r.out.empty()) << r.out;  // no statistics either: the command failed
}

}  // namespace
}  // namespace sappo::test
