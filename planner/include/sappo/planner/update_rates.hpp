// The update rates a planned house allows, room by room.
#pragma once

#include <vector>

#include "sappo/planner/planner.hpp"

namespace sappo::planner {

// Update rate a room allows (seed §11.1): waiting out the echo gives a fixed cycle; waiting
// for every beacon's confirmation ends the cycle when the farthest hearing beacon answers.
struct UpdateRate {
  double echo_wait_hz = 0.0;
  double confirm_typical_hz = 0.0;  // median over the room's localizable cells
  double confirm_worst_hz = 0.0;    // the slowest localizable cell
};
using geometry::kReplySlot_ms;  // one nRF24L01 reply with its ACK, as the simulator has it
// One entry per room, from the whole house's beacons.
std::vector<UpdateRate> update_rates(const PlanResult& plan);

}  // namespace sappo::planner
