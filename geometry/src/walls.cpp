#include "sappo/geometry/walls.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sappo::geometry {
namespace {

// An opening cuts a wall edge where it runs along it: parallel and within this distance.
constexpr double kAlong_m = 0.01;

const Room& room_of(const FloorPlan& plan, const std::string& id) {
  return plan.rooms[static_cast<std::size_t>(plan.room_index(id))];
}

// The interval [t0, t1] (metres along the edge from e.a) that `cut` removes from `edge`,
// or an empty interval when the cut does not run along the edge.
std::pair<double, double> cut_interval(const Segment& edge, const Segment& cut) {
  const Vec2 d = edge.b - edge.a;
  const double len = norm(d);
  const Vec2 u = (1.0 / len) * d;
  // Both ends within kAlong_m of the edge's line: an opening drawn to the millimetre on a
  // slanted wall is not parallel to it to 1e-6, and must still cut it.
  if (std::abs(cross(u, cut.a - edge.a)) > kAlong_m || std::abs(cross(u, cut.b - edge.a)) > kAlong_m) {
    return {1.0, 0.0};
  }
  double t0 = dot(cut.a - edge.a, u), t1 = dot(cut.b - edge.a, u);
  if (t0 > t1) std::swap(t0, t1);
  return {std::max(t0, 0.0), std::min(t1, len)};
}

}  // namespace

Segment opening_far_side(const Opening& o, const Room& first) {
  if (o.wall_thickness_m <= 0.0) return o.segment;
  const Vec2 d = o.segment.b - o.segment.a;
  Vec2 n = (1.0 / norm(d)) * Vec2{d.y, -d.x};
  const Vec2 mid = 0.5 * (o.segment.a + o.segment.b);
  if (point_in_ring(first.polygon, mid + 1e-3 * n) &&
      distance_to_ring_boundary(first.polygon, mid + 1e-3 * n) > 1e-4) {
    n = -1.0 * n;
  }
  return {o.segment.a + o.wall_thickness_m * n, o.segment.b + o.wall_thickness_m * n};
}

std::vector<Segment> room_walls(const FloorPlan& plan, std::size_t index) {
  const Room& room = plan.rooms[index];
  // Where open openings cut this room's boundary: their segment on the first room, their
  // passage's far side on the second.
  std::vector<Segment> cuts;
  std::vector<Segment> jambs;
  for (const auto& o : plan.openings) {
    if (o.closed) continue;
    const bool first = o.rooms[0] == room.id;
    const bool second = o.rooms[1] == room.id;
    if (!first && !second) continue;
    const Segment far = opening_far_side(o, room_of(plan, o.rooms[0]));
    cuts.push_back(first ? o.segment : far);
    if (o.wall_thickness_m > 0.0) {
      jambs.push_back({o.segment.a, far.a});
      jambs.push_back({o.segment.b, far.b});
    }
  }
  std::vector<Segment> walls;
  const Ring& ring = room.polygon;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Segment edge{ring[i], ring[(i + 1) % n]};
    const double len = edge.length();
    std::vector<std::pair<double, double>> removed;
    for (const auto& c : cuts) {
      auto iv = cut_interval(edge, c);
      if (iv.second - iv.first > 1e-9) removed.push_back(iv);
    }
    std::sort(removed.begin(), removed.end());
    const Vec2 u = (1.0 / len) * (edge.b - edge.a);
    auto at = [&](double t) { return t <= 0.0 ? edge.a : t >= len ? edge.b : edge.a + t * u; };
    double from = 0.0;
    for (const auto& [t0, t1] : removed) {
      if (t0 > from + 1e-9) walls.push_back({at(from), at(t0)});
      from = std::max(from, t1);
    }
    if (len > from + 1e-9) walls.push_back({at(from), at(len)});
  }
  walls.insert(walls.end(), jambs.begin(), jambs.end());
  return walls;
}

std::vector<Segment> house_walls(const FloorPlan& plan) {
  std::vector<Segment> all;
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    auto w = room_walls(plan, i);
    all.insert(all.end(), w.begin(), w.end());
  }
  // Weld endpoints: each point joins the first vertex within kWeld_m (walls number in the
  // hundreds, so the quadratic search costs nothing next to what follows).
  std::vector<Vec2> vertices;
  auto vertex_of = [&](Vec2 p) {
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      if (distance(vertices[v], p) <= kWeld_m) return v;
    }
    vertices.push_back(p);
    return vertices.size() - 1;
  };
  std::vector<std::pair<std::size_t, std::size_t>> ends;
  for (const auto& w : all) ends.emplace_back(vertex_of(w.a), vertex_of(w.b));
  // Split every wall at the vertices lying on it, then keep each piece once.
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  for (const auto& [a, b] : ends) {
    if (a == b) continue;
    const Segment s{vertices[a], vertices[b]};
    const Vec2 d = s.b - s.a;
    const double len2 = dot(d, d);
    std::vector<std::pair<double, std::size_t>> cuts{{0.0, a}, {1.0, b}};
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      if (v == a || v == b) continue;
      const double t = dot(vertices[v] - s.a, d) / len2;
      if (t <= 0.0 || t >= 1.0) continue;
      if (distance_to_segment(vertices[v], s) <= kWeld_m) cuts.emplace_back(t, v);
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const auto u = cuts[k].second, v = cuts[k + 1].second;
      if (u != v) pieces.emplace_back(std::min(u, v), std::max(u, v));
    }
  }
  std::sort(pieces.begin(), pieces.end());
  pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());
  std::vector<Segment> walls;
  walls.reserve(pieces.size());
  for (const auto& [u, v] : pieces) walls.push_back({vertices[u], vertices[v]});
  return walls;
}

Region navigable_region(const FloorPlan& plan, std::size_t index) {
  const Room& room = plan.rooms[index];
  const double radius = plan.system.robot_radius_m;
  Region region = Region::from_ring(room.polygon);
  std::vector<Region> blocked;
  if (radius > 0.0) {
    const auto walls = room_walls(plan, index);
    blocked.push_back(Region::around_segments(walls, radius));
  }
  for (const auto& o : room.obstacles) {
    if (!o.in_the_robots_way(plan.system.emitter_height_m)) continue;
    Region footprint = Region::from_ring(o.polygon);
    blocked.push_back(radius > 0.0 ? footprint.offset(radius) : footprint);
  }
  return difference(region, Region::union_all(blocked));
}

}  // namespace sappo::geometry
