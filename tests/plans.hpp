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
  plan.floorplan = plan_from_json({{"format", "sappo-floorplan"}, {"version", 1}, {"name", "hall"},
                                   {"rooms", {{{"id", "hall"}, {"polygon", {{0, 0}, {17, 0}, {17, 17}, {0, 17}}}}}}},
                                  "crowded.json");
  nlohmann::json list = nlohmann::json::array();
  for (int i = 0; i < beacons; ++i) {
    list.push_back({{"id", "B" + std::to_string(i)}, {"room", "hall"}, {"x", 1 + i % 16},
                    {"y", 1 + i / 16}, {"yaw_deg", 0}, {"arc_deg", 360}, {"power", "battery"}});
  }
  plan.beacons = beacons_from_json(list, plan.floorplan);
  return plan;
}

// A 5 × 4 m room whose west wall is at x0, one corner beacon. Read at the origin through the
// real loaders, then moved in memory: the readers refuse coordinates beyond ±10 km (docs/spec.md
// §13), so only a plan made in memory reaches the firmware's own checks of its integers.
inline geometry::PlanFile far_plan(double x0) {
  geometry::PlanFile plan;
  plan.floorplan = plan_from_json({{"format", "sappo-floorplan"}, {"version", 1}, {"name", "far"},
                                   {"rooms", {{{"id", "r"}, {"polygon", {{0, 0}, {5, 0}, {5, 4}, {0, 4}}}}}}},
                                  "far.json");
  plan.beacons = beacons_from_json({{{"id", "A"}, {"room", "r"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}}},
                                   plan.floorplan);
  for (auto& v : plan.floorplan.rooms[0].polygon) v.x += x0;
  plan.beacons[0].x += x0;
  return plan;
}

}  // namespace sappo::test
