// Reading pictures back in the render tests: PNG decoding, the top view's sidecar transform,
// and the small scenes they draw.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <png.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sappo/render/maps.hpp"
#include "support.hpp"

namespace sappo::test {

// Whether pixel PX lies within MARGIN pixels of a label's box.
inline bool in_any_label(const render::RenderedMap& map, std::pair<int, int> px, int margin) {
  for (const auto& b : map.labels) {
    if (px.first >= b.x0 - margin && px.first < b.x1 + margin && px.second >= b.y0 - margin &&
        px.second < b.y1 + margin) {
      return true;
    }
  }
  return false;
}

// A scene with its beacons' exact coverage and its 2 cm grid, as the maps take them.
struct Case {
  coverage::Scene scene;
  std::vector<Beacon> beacons;
  coverage::ExactCoverage exact;
  coverage::CoverageGrid grid;

  Case(FloorPlan plan, std::vector<Beacon> b)
      : scene(std::move(plan)),
        beacons(std::move(b)),
        exact(coverage::exact_coverage(scene, beacons)),
        grid(coverage::coverage_grid(scene, beacons, exact.beacon_regions, 0.02)) {}

  int k(geometry::Vec2 p) const {
    int n = 0;
    for (const auto& b : beacons) n += scene.hears(b, p) ? 1 : 0;
    return n;
  }
};

// A 6 × 4 m room with two corner beacons on its south wall, facing the diagonals.
inline const Case& two_beacon_room() {
  static const Case c = [] {
    const auto plan =
        plan_from_json({{"format", "sappo-floorplan"},
                        {"version", 1},
                        {"name", "Test room"},
                        {"rooms", {{{"id", "box"}, {"name", "Box"}, {"polygon", {{0, 0}, {6, 0}, {6, 4}, {0, 4}}}}}}});
    auto beacons = beacons_from_json({{{"id", "A"}, {"room", "box"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}},
                                      {{"id", "B"}, {"room", "box"}, {"x", 6}, {"y", 0}, {"yaw_deg", 135}}},
                                     plan);
    return Case(plan, beacons);
  }();
  return c;
}

struct Picture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  render::Colour at(int c, int r) const {
    const std::size_t i =
        (static_cast<std::size_t>(r) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

inline Picture decode(const std::string& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, png.data(), png.size())) throw std::runtime_error("not a PNG");
  image.format = PNG_FORMAT_RGB;
  Picture p;
  p.width = static_cast<int>(image.width);
  p.height = static_cast<int>(image.height);
  p.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, p.rgb.data(), 0, nullptr)) throw std::runtime_error("bad PNG");
  return p;
}

inline std::string to_text(render::Colour c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

// The sidecar's transform: world (x, y) at column c0 + x·s, row r0 − y·s; the pixel holding a
// point is the one whose square [c, c+1) × [r, r+1) contains it.
struct Transform {
  double s = 0, c0 = 0, r0 = 0;
  explicit Transform(const std::string& sidecar) {
    const auto j = nlohmann::json::parse(sidecar);
    EXPECT_EQ(j.at("y_down"), true);
    s = j.at("px_per_m").get<double>();
    c0 = j.at("origin_px")[0].get<double>();
    r0 = j.at("origin_px")[1].get<double>();
  }
  std::pair<int, int> pixel(geometry::Vec2 p) const {
    return {static_cast<int>(std::floor(c0 + p.x * s)), static_cast<int>(std::floor(r0 - p.y * s))};
  }
};

}  // namespace sappo::test
