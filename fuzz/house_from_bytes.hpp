// A small house drawn from fuzz bytes, for the coverage harness: whatever the bytes, a floor
// plan and beacons near enough to legal that most pass the readers, odd enough (near-collinear
// corners, sub-millimetre edges, reflex corners, hanging furniture, doors at a wall's end) to
// reach the geometry's corners. Legal or not is the readers' verdict, not this file's.
#pragma once

#include <string_view>
#include <vector>

#include "sappo/geometry/floorplan.hpp"

namespace sappo::fuzz {

struct DrawnHouse {
  geometry::FloorPlan floorplan;
  std::vector<geometry::Beacon> beacons;
};

DrawnHouse house_from_bytes(std::string_view bytes);

}  // namespace sappo::fuzz
