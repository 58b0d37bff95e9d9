// The doorway crossing analysis: how well a robot is localized while it passes from one room
// to the next, which no single room's plan looks at.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "sappo/coverage/coverage.hpp"
#include "sappo/geometry/floorplan.hpp"

namespace sappo::planner {

// What the robot meets crossing an open doorway: samples along the line through the middle
// of the passage, from 0.6 m inside one room to 0.6 m inside the other.
struct DoorwayCrossing {
  std::string id;
  std::array<std::string, 2> rooms;
  std::size_t samples = 0;  // navigable samples on the crossing
  double localizable_share = 0.0;
  int min_heard = 0;
  int max_heard = 0;
  double worst_hdop = 0.0;  // over localizable samples
};

// One crossing per open doorway of `plan`, in its order, sampled on the house's `grid`.
std::vector<DoorwayCrossing> doorway_crossings(const geometry::FloorPlan& plan, const coverage::CoverageGrid& grid);

}  // namespace sappo::planner
