// Plans the firmware tests share: the example house, a hall with too many beacons for the id
// space, a room too far from the origin for the headers' integers.
#pragma once

#include <string>

#include "sappo/geometry/plan_file.hpp"
#include "support.hpp"

namespace sappo::test {

inline geometry::PlanFile example_plan() {
  geometry::PlanFile plan;
  plan.floorplan = example_house();
  plan.beacons = example_beacons(plan.floorplan);
  plan.floorplan.source = "plan.json";
  plan.tool_version = "0.1.0";
  return plan;
}

// A 17 × 17 m hall with `beacons` 360° beacons on a 1 m grid, through the real loaders.
inline geometry::PlanFile crowded_plan(int beacons) {
  geometry::PlanFile plan;
  plan.floorplan = plan_from_json({{"format", "sappo-floorplan"},
                                   {"version", 1},
                                   {"name", "hall"},
                                   {"rooms", {{{"id", "hall"}, {"polygon", {{0, 0}, {17, 0}, {17, 17}, {0, 17}}}}}}},
                                  "crowded.json");
  nlohmann::json list = nlohmann::json::array();
  for (int i = 0; i < beacons; ++i) {
    list.push_back({{"id", "B" + std::to_string(i)},
                    {"room", "hall"},
                    {"x", 1 + i % 16},
                    {"y", 1 + i / 16},
                    {"yaw_deg", 0},
                    {"arc_deg", 360},
                    {"power", "battery"}});
  }
  plan.beacons = beacons_from_json(list, plan.floorplan);
  return plan;
}

// A 5 × 4 m room whose west wall is at x0, one corner beacon. Read at the origin through the
// real loaders, then moved in memory: the readers refuse coordinates beyond ±10 km (docs/spec.md
// §13), so only a plan made in memory reaches the firmware's own checks of its integers.
inline geometry::PlanFile far_plan(double x0) {
  geometry::PlanFile plan;
  plan.floorplan = plan_from_json({{"format", "sappo-floorplan"},
                                   {"version", 1},
                                   {"name", "far"},
                                   {"rooms", {{{"id", "r"}, {"polygon", {{0, 0}, {5, 0}, {5, 4}, {0, 4}}}}}}},
                                  "far.json");
  plan.beacons = beacons_from_json({{{"id", "A"}, {"room", "r"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}}}, plan.floorplan);
  for (auto& v : plan.floorplan.rooms[0].polygon) v.x += x0;
  plan.beacons[0].x += x0;
  return plan;
}

// A `cols` × `rows` grid of 3 × 3 m rooms "r<col>_<row>", a 0.9 m door in the middle of every
// wall between two of them, and three beacons per room "B<n>" on its south, east and north
// walls, facing in (180° arcs): the large building of issue 22 without planning it. Rooms are
// numbered row by row; beacons 3 per room in that order. Every beacon runs on batteries.
inline geometry::PlanFile grid_plan(int cols, int rows) {
  nlohmann::json rooms = nlohmann::json::array(), openings = nlohmann::json::array();
  nlohmann::json beacons = nlohmann::json::array();
  auto name = [](int c, int r) { return "r" + std::to_string(c) + "_" + std::to_string(r); };
  int n = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = 3.0 * c, y = 3.0 * r;
      rooms.push_back({{"id", name(c, r)}, {"polygon", {{x, y}, {x + 3, y}, {x + 3, y + 3}, {x, y + 3}}}});
      if (c + 1 < cols) {
        openings.push_back({{"id", "e" + name(c, r)},
                            {"rooms", {name(c, r), name(c + 1, r)}},
                            {"segment", {{x + 3, y + 1.05}, {x + 3, y + 1.95}}}});
      }
      if (r + 1 < rows) {
        openings.push_back({{"id", "n" + name(c, r)},
                            {"rooms", {name(c, r), name(c, r + 1)}},
                            {"segment", {{x + 1.05, y + 3}, {x + 1.95, y + 3}}}});
      }
      const double at[3][3] = {{x + 0.6, y, 90}, {x + 3, y + 2.4, 180}, {x + 2.4, y + 3, 270}};
      for (const auto& b : at) {
        beacons.push_back({{"id", "B" + std::to_string(++n)},
                           {"room", name(c, r)},
                           {"x", b[0]},
                           {"y", b[1]},
                           {"yaw_deg", b[2]},
                           {"arc_deg", 180},
                           {"power", "battery"}});
      }
    }
  }
  geometry::PlanFile plan;
  plan.floorplan = plan_from_json(
      {{"format", "sappo-floorplan"}, {"version", 1}, {"name", "grid"}, {"rooms", rooms}, {"openings", openings}},
      "grid.json");
  plan.beacons = beacons_from_json(beacons, plan.floorplan);
  plan.floorplan.source = "grid.json";
  return plan;
}

}  // namespace sappo::test
