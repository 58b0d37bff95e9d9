#include "beacon_ids.hpp"

#include <string>

namespace sappo::planner::detail {

std::vector<coverage::Beacon> assign_beacon_ids(std::vector<RoomPlan>& rooms) {
  std::vector<coverage::Beacon> beacons;
  int next_id = 1;
  for (auto& rp : rooms) {
    for (auto& b : rp.beacons) {
      b.id = "B" + std::to_string(next_id++);
      beacons.push_back(b);
    }
  }
  return beacons;
}

}  // namespace sappo::planner::detail
