// Walls and the navigable region (SPEC §3).
#pragma once

#include <cstddef>
#include <vector>

#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/region.hpp"

namespace sappo::geometry {

// The passage of an open or closed opening: its segment on the first room's boundary swept
// along that room's outward normal by wall_thickness_m (the far side lies on the second room).
Segment opening_far_side(const Opening& opening, const Room& first_room);

// Walls of one room as the robot meets them: its boundary except where an open opening's
// passage cuts it, plus the jambs of its open openings through thick walls.
std::vector<Segment> room_walls(const FloorPlan& plan, std::size_t room);

// Every wall of the house that sound cannot cross, as a clean planar graph: endpoints closer
// than kWeld_m are one vertex, a wall is split wherever another wall's vertex lies within
// kWeld_m of it, and the pieces of a wall shared by two rooms appear once. Two rooms' copies
// of a shared wall need not coincide: after rotating a house they are a micrometre apart, and
// rooms drawn to the centimetre or rounded to the millimetre (a robot header, an imported home)
// leave them a fraction of a millimetre apart; unwelded, they would bound slivers that no
// beacon on either copy could see out of.
std::vector<Segment> house_walls(const FloorPlan& plan);
inline constexpr double kWeld_m = 1e-3;

// Where the robot's centre can be: the room at distance ≥ robot_radius_m from its walls and
// from every obstacle footprint (open openings stay passable).
Region navigable_region(const FloorPlan& plan, std::size_t room);

}  // namespace sappo::geometry
