// Beacon ids for a whole house (internal header).
#pragma once

#include <vector>

#include "sappo/planner/planner.hpp"

namespace sappo::planner::detail {

// Names every room's beacons B1, B2, … in room order (the order of the mounting list) and
// returns all of them in that order.
std::vector<coverage::Beacon> assign_beacon_ids(std::vector<RoomPlan>& rooms);

}  // namespace sappo::planner::detail
