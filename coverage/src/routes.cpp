// Circulation routes (SPEC §18): shortest paths on a room's navigable floor, by a visibility
// graph over the reflex corners of the floor kRouteInset_m inside its edges (a shortest path in
// a polygon bends only at reflex corners), and the pole of inaccessibility by the quadtree of
// polylabel (Mapbox, 2016).
#include "sappo/coverage/routes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "sappo/geometry/text.hpp"
#include "sappo/geometry/walls.hpp"

namespace sappo::coverage {
namespace {

using geometry::Polygon;
using geometry::Ring;

// The inset floor's edges simplified to within this (Douglas-Peucker): the arcs round furniture
// become a few chords, fewer corners to route by, and the inset keeps the chords on the floor.
constexpr double kRouteSimplify_m = 0.003;

double polygon_area(const Polygon& p) {
  double a = geometry::signed_area(p.outer);
  for (const auto& h : p.holes) a += geometry::signed_area(h);  // holes are clockwise
  return a;
}

bool strictly_inside(const Ring& ring, Vec2 p) {
  return geometry::point_in_ring(ring, p) && geometry::distance_to_ring_boundary(ring, p) > 1e-9;
}

bool inside(const Polygon& poly, Vec2 p) {
  if (!geometry::point_in_ring(poly.outer, p)) return false;
  for (const auto& h : poly.holes) {
    if (strictly_inside(h, p)) return false;
  }
  return true;
}

double boundary_distance(const Polygon& poly, Vec2 p) {
  double d = geometry::distance_to_ring_boundary(poly.outer, p);
  for (const auto& h : poly.holes) d = std::min(d, geometry::distance_to_ring_boundary(h, p));
  return d;
}

// Signed: positive inside.
double signed_distance(const Polygon& poly, Vec2 p) {
  const double d = boundary_distance(poly, p);
  return inside(poly, p) ? d : -d;
}

Vec2 nearest_on_boundary(const Polygon& poly, Vec2 p) {
  Vec2 best = p;
  double d = std::numeric_limits<double>::infinity();
  auto scan = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 q = geometry::closest_point_on_segment(p, {ring[i], ring[(i + 1) % ring.size()]});
      if (geometry::distance(p, q) < d) {
        d = geometry::distance(p, q);
        best = q;
      }
    }
  };
  scan(poly.outer);
  for (const auto& h : poly.holes) scan(h);
  return best;
}

double orient(Vec2 a, Vec2 b, Vec2 c) { return geometry::cross(b - a, c - a); }

bool crosses_properly(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  const double eps = 1e-12;
  return ((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) && ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps));
}

// Douglas-Peucker on a polyline's points [first, last]: marks the ones to keep.
void simplify_span(const Ring& ring, std::size_t first, std::size_t last, double tolerance, std::vector<char>& keep) {
  if (last <= first + 1) return;
  double worst = -1.0;
  std::size_t at = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = geometry::distance_to_segment(ring[i], {ring[first], ring[last % ring.size()]});
    if (d > worst) {
      worst = d;
      at = i;
    }
  }
  if (worst <= tolerance) return;
  keep[at] = 1;
  simplify_span(ring, first, at, tolerance, keep);
  simplify_span(ring, at, last, tolerance, keep);
}

// A closed ring simplified to within `tolerance`: split at its first vertex and the one
// farthest from it, each half simplified on its own.
Ring simplified(const Ring& ring, double tolerance) {
  const std::size_t n = ring.size();
  if (n < 8) return ring;
  std::size_t far = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (geometry::distance(ring[i], ring[0]) > geometry::distance(ring[far], ring[0])) far = i;
  }
  std::vector<char> keep(n + 1, 0);
  keep[0] = keep[far] = 1;
  simplify_span(ring, 0, far, tolerance, keep);
  Ring closed = ring;
  closed.push_back(ring[0]);
  simplify_span(closed, far, n, tolerance, keep);
  Ring out;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) out.push_back(ring[i]);
  }
  return out.size() >= 3 ? out : ring;
}

geometry::MultiPolygon simplified(geometry::MultiPolygon parts, double tolerance) {
  for (auto& p : parts) {
    p.outer = simplified(p.outer, tolerance);
    for (auto& h : p.holes) h = simplified(h, tolerance);
  }
  return parts;
}

// The floor a route may take: polygons whose edges it must not cross, with a point test.
struct Floor {
  std::vector<Polygon> parts;

  bool sees(Vec2 a, Vec2 b) const {
    for (const auto& poly : parts) {
      auto crossed = [&](const Ring& ring) {
        for (std::size_t i = 0; i < ring.size(); ++i) {
          if (crosses_properly(a, b, ring[i], ring[(i + 1) % ring.size()])) return true;
        }
        return false;
      };
      if (crossed(poly.outer)) return false;
      for (const auto& h : poly.holes) {
        if (crossed(h)) return false;
      }
    }
    // Touching a corner is no crossing: samples along the way tell whether it runs on the floor.
    for (const double t : {0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875}) {
      const Vec2 p = a + t * (b - a);
      if (std::none_of(parts.begin(), parts.end(), [&](const Polygon& poly) { return inside(poly, p); })) return false;
    }
    return true;
  }

  // Corners where a shortest path may bend: reflex with the floor on their left.
  std::vector<Vec2> corners() const {
    std::vector<Vec2> out;
    auto scan = [&](const Ring& ring) {
      const std::size_t n = ring.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 prev = ring[(i + n - 1) % n], v = ring[i], next = ring[(i + 1) % n];
        if (geometry::cross(v - prev, next - v) < 0) out.push_back(v);
      }
    };
    for (const auto& poly : parts) {
      scan(poly.outer);
      for (const auto& h : poly.holes) scan(h);
    }
    return out;
  }

  // The point of the floor nearest p (p itself when on it).
  Vec2 snap(Vec2 p) const {
    if (std::any_of(parts.begin(), parts.end(), [&](const Polygon& poly) { return inside(poly, p); })) return p;
    Vec2 best = p;
    double d = std::numeric_limits<double>::infinity();
    for (const auto& poly : parts) {
      const Vec2 q = nearest_on_boundary(poly, p);
      if (geometry::distance(p, q) < d) {
        d = geometry::distance(p, q);
        best = q;
      }
    }
    return best;
  }
};

// Shortest paths from end `from` to every end, on the floor; empty where none.
std::vector<std::vector<Vec2>> shortest_paths(const Floor& floor, const std::vector<Vec2>& ends, std::size_t from) {
  std::vector<Vec2> nodes;
  for (const Vec2 e : ends) nodes.push_back(floor.snap(e));
  const std::size_t n_ends = nodes.size();
  for (const Vec2 c : floor.corners()) nodes.push_back(c);
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> prev(n, n);
  std::vector<char> done(n, 0);
  dist[from] = 0.0;
  for (std::size_t step = 0; step < n; ++step) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && std::isfinite(dist[i]) && (u == n || dist[i] < dist[u])) u = i;
    }
    if (u == n) break;
    done[u] = 1;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double w = geometry::distance(nodes[u], nodes[v]);
      if (dist[u] + w >= dist[v] || !floor.sees(nodes[u], nodes[v])) continue;
      dist[v] = dist[u] + w;
      prev[v] = u;
    }
  }
  std::vector<std::vector<Vec2>> out(n_ends);
  for (std::size_t e = 0; e < n_ends; ++e) {
    if (!std::isfinite(dist[e])) continue;
    std::vector<Vec2> path;
    for (std::size_t v = e; v != n; v = prev[v]) path.push_back(nodes[v]);
    std::reverse(path.begin(), path.end());
    // From the end itself (on the navigable floor's edge) to where the inset floor begins.
    if (geometry::distance(ends[from], path.front()) > 1e-9) path.insert(path.begin(), ends[from]);
    if (geometry::distance(ends[e], path.back()) > 1e-9) path.push_back(ends[e]);
    out[e] = std::move(path);
  }
  return out;
}

double length_of(const std::vector<Vec2>& points) {
  double l = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) l += geometry::distance(points[i - 1], points[i]);
  return l;
}

// The room's ends: open doorways the robot fits through (midpoints on the room's side),
// stations, and the centre of the largest part of its floor when there is another end.
geometry::Result<std::vector<RouteEnd>> room_ends(const Scene& scene, std::size_t r, const Region& nav) {
  const auto& plan = scene.plan();
  const auto& room = plan.rooms[r];
  std::vector<RouteEnd> ends;
  auto near_floor = [&](Vec2 p, double within) {
    if (nav.contains(p)) return true;
    for (const auto& poly : nav.polygons()) {
      if (boundary_distance(poly, p) <= within) return true;
    }
    return false;
  };
  for (const auto& o : plan.openings) {
    if (o.closed || (o.rooms[0] != room.id && o.rooms[1] != room.id)) continue;
    if (o.segment.length() < 2.0 * plan.system.robot_radius_m - 1e-9) continue;
    const auto& first = plan.rooms[static_cast<std::size_t>(plan.room_index(o.rooms[0]))];
    const geometry::Segment side = o.rooms[0] == room.id ? o.segment : geometry::opening_far_side(o, first);
    const Vec2 mid = 0.5 * (side.a + side.b);
    // A doorway furniture stands in front of is no way in (the robot's centre cannot reach it).
    if (near_floor(mid, 0.05)) ends.push_back({o.id, mid});
  }
  for (std::size_t s = 0; s < plan.stations.size(); ++s) {
    const auto& st = plan.stations[s];
    if (st.room != room.id) continue;
    if (!near_floor(st.point, kRouteTolerance_m)) {
      return geometry::Result<std::vector<RouteEnd>>::failure(
          {plan.source, "stations[" + std::to_string(s) + "].point",
           "station '" + st.id + "' is not on the floor the robot's centre can reach in room '" + room.id +
               "' (it keeps robot_radius_m " + geometry::fixed(plan.system.robot_radius_m, 2) +
               " m from walls and furniture): move it there"});
    }
    ends.push_back({st.id, st.point});
  }
  if (!ends.empty() && !nav.empty()) ends.push_back({"centre", pole_of_inaccessibility(nav).point});
  return geometry::Result<std::vector<RouteEnd>>::success(std::move(ends));
}

// The part of the floor holding p, or none.
std::optional<std::size_t> part_of(const geometry::MultiPolygon& parts, Vec2 p) {
  std::optional<std::size_t> best;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const double here = inside(parts[i], p) ? 0.0 : boundary_distance(parts[i], p);
    if (here < d) {
      d = here;
      best = i;
    }
  }
  if (d > 0.05) return std::nullopt;
  return best;
}

void automatic_routes(const Region& nav, RoomRoutes& out) {
  const geometry::MultiPolygon parts = nav.polygons();
  std::vector<std::optional<std::size_t>> part(out.ends.size());
  for (std::size_t e = 0; e < out.ends.size(); ++e) part[e] = part_of(parts, out.ends[e].point);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    std::vector<std::size_t> members;
    for (std::size_t e = 0; e < out.ends.size(); ++e) {
      if (part[e] == p) members.push_back(e);
    }
    if (members.size() < 2) continue;
    std::vector<Vec2> points;
    for (const auto e : members) points.push_back(out.ends[e].point);
    const Region whole = Region::from_polygon(parts[p]);
    Floor inset{simplified(whole.offset(-kRouteInset_m).polygons(), kRouteSimplify_m)};
    Floor exact{{parts[p]}};
    for (std::size_t i = 0; i < members.size(); ++i) {
      auto paths = shortest_paths(inset, points, i);
      std::vector<std::vector<Vec2>> fallback;
      for (std::size_t j = i + 1; j < members.size(); ++j) {
        // A passage narrower than twice the inset closes on the inset floor: the floor itself.
        if (paths[j].empty()) {
          if (fallback.empty()) fallback = shortest_paths(exact, points, i);
          paths[j] = fallback[j];
        }
        if (paths[j].empty()) continue;
        CirculationRoute route;
        route.from = out.ends[members[i]].name;
        route.to = out.ends[members[j]].name;
        route.length_m = length_of(paths[j]);
        route.points = std::move(paths[j]);
        out.routes.push_back(std::move(route));
      }
    }
  }
}

}  // namespace

Pole pole_of_inaccessibility(const Region& region, double precision_m) {
  const geometry::MultiPolygon parts = region.polygons();
  if (parts.empty()) return {};
  const Polygon* largest = &parts[0];
  for (const auto& p : parts) {
    if (polygon_area(p) > polygon_area(*largest)) largest = &p;
  }
  const Polygon& poly = *largest;
  const geometry::Box box = geometry::bounds_of(poly.outer);
  struct Cell {
    Vec2 c;
    double h;  // half its side
    double d;  // signed distance at its centre
    double max() const { return d + h * std::sqrt(2.0); }
  };
  auto cell = [&](Vec2 c, double h) { return Cell{c, h, signed_distance(poly, c)}; };
  auto worse = [](const Cell& a, const Cell& b) { return a.max() < b.max(); };
  std::priority_queue<Cell, std::vector<Cell>, decltype(worse)> queue(worse);
  const double side = std::min(box.max.x - box.min.x, box.max.y - box.min.y);
  const double h = side / 2.0;
  if (!(h > 0.0)) return {box.min, 0.0};
  for (double x = box.min.x; x < box.max.x; x += side) {
    for (double y = box.min.y; y < box.max.y; y += side) queue.push(cell({x + h, y + h}, h));
  }
  // The first guess: the centroid of the outer ring's vertices, if inside, else the best cell.
  Vec2 centroid{0.0, 0.0};
  for (const Vec2 v : poly.outer) centroid = centroid + v;
  centroid = (1.0 / static_cast<double>(poly.outer.size())) * centroid;
  Cell best = cell(centroid, 0.0);
  while (!queue.empty()) {
    const Cell c = queue.top();
    queue.pop();
    if (c.d > best.d || (c.d == best.d && std::tie(c.c.x, c.c.y) < std::tie(best.c.x, best.c.y))) best = c;
    if (c.max() - best.d <= precision_m) continue;
    const double q = c.h / 2.0;
    for (const Vec2 o : {Vec2{-q, -q}, Vec2{q, -q}, Vec2{-q, q}, Vec2{q, q}}) queue.push(cell(c.c + o, q));
  }
  if (best.d < 0.0) return {nearest_on_boundary(poly, best.c), 0.0};
  return {best.c, best.d};
}

geometry::Result<std::vector<RoomRoutes>> circulation_routes(const Scene& scene) {
  const auto& plan = scene.plan();
  std::vector<RoomRoutes> out(plan.rooms.size());
  const double half_width = plan.system.route_half_width_m;
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const Region& nav = scene.navigable(r);
    RoomRoutes& room = out[r];
    bool given = false;
    for (const auto& g : plan.routes) {
      if (g.room != plan.rooms[r].id) continue;
      given = true;
      room.routes.push_back({g.id, "start", "end", g.points, length_of(g.points)});
    }
    room.given = given;
    if (!given) {
      auto ends = room_ends(scene, r, nav);
      if (!ends.ok()) return geometry::Result<std::vector<RoomRoutes>>::failure(*ends.error);
      room.ends = std::move(*ends.value);
      automatic_routes(nav, room);
    }
    std::vector<geometry::Segment> segments;
    for (const auto& route : room.routes) {
      for (std::size_t i = 1; i < route.points.size(); ++i) segments.push_back({route.points[i - 1], route.points[i]});
    }
    room.corridor = intersection(Region::around_segments(segments, half_width), nav);
    room.corridor_m2 = room.corridor.area();
  }
  return geometry::Result<std::vector<RoomRoutes>>::success(std::move(out));
}

}  // namespace sappo::coverage
