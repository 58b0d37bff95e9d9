// Generated floor plans for scaling tests and benchmarks: grids of rooms joined by doors, and
// rooms far apart. Header-only JSON so tests, benchmarks and the generator tool share them.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace sappo::buildings {

// `rooms` square rooms of `size_m` in rows of `cols` (row-major, the last row may be short),
// each joined to its east and north neighbours by an open 0.9 m door in the middle of the
// shared wall. 200 rooms in rows of 20 is the 20 × 10 building (370 doors).
inline nlohmann::json grid_building(int rooms, int cols = 20, double size_m = 3.0) {
  nlohmann::json doc{
      {"format", "sappo-floorplan"}, {"version", 1}, {"name", "grid of " + std::to_string(rooms) + " rooms"}};
  nlohmann::json list = nlohmann::json::array(), doors = nlohmann::json::array();
  auto id = [](int k) { return "r" + std::to_string(k); };
  for (int k = 0; k < rooms; ++k) {
    const int c = k % cols, r = k / cols;
    const double x = c * size_m, y = r * size_m;
    list.push_back({{"id", id(k)},
                    {"name", "Hall " + std::to_string(k + 1)},
                    {"polygon", {{x, y}, {x + size_m, y}, {x + size_m, y + size_m}, {x, y + size_m}}}});
    const double mid = size_m / 2.0;
    if (c + 1 < cols && k + 1 < rooms) {
      doors.push_back({{"id", "d" + std::to_string(k) + "e"},
                       {"rooms", {id(k), id(k + 1)}},
                       {"segment", {{x + size_m, y + mid - 0.45}, {x + size_m, y + mid + 0.45}}}});
    }
    if (k + cols < rooms) {
      doors.push_back({{"id", "d" + std::to_string(k) + "n"},
                       {"rooms", {id(k), id(k + cols)}},
                       {"segment", {{x + mid - 0.45, y + size_m}, {x + mid + 0.45, y + size_m}}}});
    }
  }
  doc["rooms"] = list;
  if (!doors.empty()) doc["openings"] = doors;
  return doc;
}

// A normal 4 × 3 m room at the origin and a 1 m room at (far_m, far_m): the house's bounding
// box is huge, its rooms are not.
inline nlohmann::json far_apart(double far_m) {
  return {{"format", "sappo-floorplan"},
          {"version", 1},
          {"name", "far apart"},
          {"rooms",
           {{{"id", "near"}, {"polygon", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}}},
            {{"id", "far"},
             {"polygon", {{far_m, far_m}, {far_m + 1, far_m}, {far_m + 1, far_m + 1}, {far_m, far_m + 1}}}}}}};
}

// A room of `vertices` vertices: a 10 × 6 m rectangle whose south wall is a fine zigzag
// (teeth 1 cm deep), so every vertex is a real corner.
inline nlohmann::json many_vertices(int vertices) {
  nlohmann::json poly = nlohmann::json::array();
  const int teeth = std::max(1, (vertices - 2) / 2);
  const double w = 10.0 / teeth;
  for (int t = 0; t < teeth; ++t) {
    poly.push_back({t * w, 0.0});
    poly.push_back({(t + 0.5) * w, 0.01});
  }
  poly.push_back({10.0, 0.0});
  poly.push_back({10.0, 6.0});
  poly.push_back({0.0, 6.0});
  return {{"format", "sappo-floorplan"},
          {"version", 1},
          {"name", "many vertices"},
          {"rooms", {{{"id", "zigzag"}, {"polygon", poly}}}}};
}

}  // namespace sappo::buildings
