// The robot's circulation routes (SPEC §18, `--cover routes`): per room, the shortest paths on
// its navigable floor between its ends (the open doorways the robot fits through, its
// stations, its centre), and the corridor those routes sweep.
#pragma once

#include "sappo/geometry/result.hpp"

#include <string>
#include <vector>

#include "sappo/coverage/scene.hpp"

namespace sappo::coverage {

struct RouteEnd {
  std::string name;  // the opening's id, the station's id, or "centre"
  Vec2 point;
};

struct CirculationRoute {
  std::string id;    // a route the floor plan gives: its id; automatic routes have none
  std::string from;  // ends by name (a given route: "start" and "end")
  std::string to;
  std::vector<Vec2> points;
  double length_m = 0.0;
};

struct RoomRoutes {
  std::vector<RouteEnd> ends;
  std::vector<CirculationRoute> routes;
  bool given = false;  // the floor plan's own routes
  Region corridor;     // the routes swept by route_half_width_m, on the navigable floor
  double corridor_m2 = 0.0;
};

// Below this many metres a point counts as on the navigable floor (a station, an end).
inline constexpr double kRouteTolerance_m = 0.001;
// The routes keep this far inside the navigable floor, where the visibility graph's arcs are
// coarse: they stay on the floor, within a few millimetres of the shortest path's length.
inline constexpr double kRouteInset_m = 0.01;

// Every room's routes, in floor plan order. A station off its room's navigable floor is an
// error naming `stations[i].point`.
geometry::Result<std::vector<RoomRoutes>> circulation_routes(const Scene& scene);

// The point of the largest connected part of a region whose distance to that part's boundary
// is largest (the pole of inaccessibility), found to within `precision_m`; with that distance.
struct Pole {
  Vec2 point;
  double clearance_m = 0.0;
};
Pole pole_of_inaccessibility(const Region& region, double precision_m = 0.001);

}  // namespace sappo::coverage
