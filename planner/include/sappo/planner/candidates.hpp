// Where a room's beacons may go (docs/spec.md §8): the mountable wall stretches and corners of
// the room, parameterised continuously so an optimiser can move a beacon along the walls and
// turn it within what keeps its arc facing into the room.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sappo/geometry/floorplan.hpp"

namespace sappo::planner {

using geometry::Beacon;
using geometry::FloorPlan;
using geometry::Segment;
using geometry::Vec2;

// A mountable place: a straight stretch of wall, or a corner (a single point).
struct MountSite {
  enum class Kind { stretch, corner } kind = Kind::stretch;
  Segment span;             // the stretch (a == b for a corner)
  std::size_t edge = 0;     // room polygon edge the stretch lies on (for a corner: the edge leaving it)
  double yaw_lo_deg = 0.0;  // allowed yaw interval for the arc, counter-clockwise
  double yaw_hi_deg = 0.0;
  double param_length = 0.0;  // share of the parameter line [0, 1) the site takes, in metres
};

struct CandidateSpace {
  std::size_t room = 0;
  double arc_deg = 90.0;
  double height_m = 1.70;
  std::vector<MountSite> sites;
  double total_length = 0.0;

  bool empty() const { return sites.empty(); }
  // The beacon at (u, v) ∈ [0, 1]²: u walks along every site in turn, v turns the beacon
  // through the site's allowed yaws.
  Beacon beacon_at(double u, double v, const FloorPlan& plan) const;
  // Inverse of beacon_at for a site's point: u at the start of site `index` plus `along` metres.
  double u_of(std::size_t index, double along) const;
};

// Wall length a corner takes on the parameter line: enough for an optimiser to land on it.
inline constexpr double kCornerParamLength_m = 0.4;
// How far beacons stay from openings, no-mount stretches and tall furniture against the wall.
inline constexpr double kMountClearance_m = 0.05;
// Furniture closer than this to a wall stands against it.
inline constexpr double kAgainstWall_m = 0.05;

// The candidate space of one room for beacons of the given arc at the system's beacon height.
CandidateSpace candidate_space(const FloorPlan& plan, std::size_t room, double arc_deg);

// The part of a candidate space within the plan's cable reach of an outlet: where a beacon
// can be mains-powered.
CandidateSpace within_cable_reach(const CandidateSpace& space, const FloorPlan& plan);

// Where a point on a room's wall is, in words an installer can follow:
// "north wall, 2.35 m from the west corner" or "north-west corner".
std::string describe_wall_position(const FloorPlan& plan, std::size_t room, Vec2 p);
// Compass name of a direction (degrees counter-clockwise from east): "N", "NE", ... 16 points.
std::string compass_point(double bearing_deg, double north_deg = 90.0);

}  // namespace sappo::planner
