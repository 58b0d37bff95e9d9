// The bill of materials section of report.md (internal header).
#pragma once

#include <ostream>

#include "sappo/planner/planner.hpp"

namespace sappo::planner::detail {

// Writes the section: what the beacons and the robot are made of, priced by part.
// `mains_total` beacons are mains-powered, the others run on batteries.
void write_bill_of_materials(std::ostream& md, const PlanResult& plan, int mains_total);

}  // namespace sappo::planner::detail
