#include "sappo/geometry/walls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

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

// The least distance between two segments: 0 where they cross, else from an end of one to the
// other.
double segment_distance(const Segment& p, const Segment& q) {
  auto side = [](Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); };
  const double d1 = side(p.a, p.b, q.a), d2 = side(p.a, p.b, q.b), d3 = side(q.a, q.b, p.a), d4 = side(q.a, q.b, p.b);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
    return 0.0;
  return std::min({distance_to_segment(q.a, p), distance_to_segment(q.b, p), distance_to_segment(p.a, q),
                   distance_to_segment(p.b, q)});
}

// Vertices bucketed in square cells, for the vertices within kWeld_m of a point or a segment.
// A cell of 0.25 m holds a handful of a room's corners; a wall visits its length's worth.
class VertexGrid {
 public:
  void add(Vec2 p, std::size_t v) { cells_[key(cell(p.x), cell(p.y))].push_back(v); }

  // Every vertex in the cells around p: a superset of those within kWeld_m (≪ the cell).
  template <class F>
  void near_point(Vec2 p, F&& f) const {
    const std::int64_t i = cell(p.x), j = cell(p.y);
    for (std::int64_t di = -1; di <= 1; ++di) {
      for (std::int64_t dj = -1; dj <= 1; ++dj) visit(i + di, j + dj, f);
    }
  }

  // Every vertex in the cells around the samples of s a cell apart: any point within a cell
  // of s lies in one of them, so a superset of the vertices within kWeld_m of s (repeats
  // possible).
  template <class F>
  void near_segment(const Segment& s, F&& f) const {
    const double len = distance(s.a, s.b);
    const auto steps = static_cast<std::int64_t>(std::ceil(len / kCell_m));
    std::int64_t last_i = 0, last_j = 0;
    for (std::int64_t k = 0; k <= steps; ++k) {
      const double t = steps == 0 ? 0.0 : static_cast<double>(k) / static_cast<double>(steps);
      const std::int64_t i = cell(s.a.x + t * (s.b.x - s.a.x)), j = cell(s.a.y + t * (s.b.y - s.a.y));
      if (k > 0 && i == last_i && j == last_j) continue;
      last_i = i, last_j = j;
      for (std::int64_t di = -1; di <= 1; ++di) {
        for (std::int64_t dj = -1; dj <= 1; ++dj) visit(i + di, j + dj, f);
      }
    }
  }

 private:
  static constexpr double kCell_m = 0.25;
  // Coordinates are within ±10 km (limits.hpp): cell indices within ±40 000, 32 bits each.
  static std::int64_t cell(double x) { return static_cast<std::int64_t>(std::floor(x / kCell_m)); }
  static std::int64_t key(std::int64_t i, std::int64_t j) { return (i << 32) ^ (j & 0xffffffff); }
  template <class F>
  void visit(std::int64_t i, std::int64_t j, F& f) const {
    const auto it = cells_.find(key(i, j));
    if (it == cells_.end()) return;
    for (const std::size_t v : it->second) f(v);
  }
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

Segment opening_far_side(const Opening& o, const Room& first) {
  if (o.wall_thickness_m <= 0.0) return o.segment;
  const Vec2 d = o.segment.b - o.segment.a;
  Vec2 n = (1.0 / norm(d)) * Vec2{d.y, -d.x};
  const Vec2 mid = 0.5 * (o.segment.a + o.segment.b);
  if (point_in_ring(first.polygon, mid + 1e-3 * n) && distance_to_ring_boundary(first.polygon, mid + 1e-3 * n) > 1e-4) {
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
  // Weld endpoints: each point joins the first vertex within kWeld_m. Then split every wall at
  // the vertices lying on it. Both look only at the vertices in the grid cells near the point or
  // along the wall, so that a house of many walls (a round room drawn with 2 000, rooms by the
  // hundred) costs time in proportion to its walls and their length, not to their square.
  VertexGrid grid;
  std::vector<Vec2> vertices;
  auto vertex_of = [&](Vec2 p) {
    std::size_t first = vertices.size();
    grid.near_point(p, [&](std::size_t v) {
      if (v < first && distance(vertices[v], p) <= kWeld_m) first = v;
    });
    if (first < vertices.size()) return first;
    vertices.push_back(p);
    grid.add(p, vertices.size() - 1);
    return vertices.size() - 1;
  };
  std::vector<std::pair<std::size_t, std::size_t>> ends;
  for (const auto& w : all) ends.emplace_back(vertex_of(w.a), vertex_of(w.b));
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  std::vector<std::size_t> candidates;
  for (const auto& [a, b] : ends) {
    if (a == b) continue;
    const Segment s{vertices[a], vertices[b]};
    const Vec2 d = s.b - s.a;
    const double len2 = dot(d, d);
    std::vector<std::pair<double, std::size_t>> cuts{{0.0, a}, {1.0, b}};
    candidates.clear();
    grid.near_segment(s, [&](std::size_t v) { candidates.push_back(v); });
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (const std::size_t v : candidates) {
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
    // The floor at least `radius` from every wall. Built as the room shrunk by the radius, with
    // the strips along its open openings added back where no wall is near, rather than as the
    // room less a rounded strip around each wall: those strips overlap their neighbours, and a
    // room of n walls made Clipper find O(n²) crossings (2 000 walls: 8.5 s, against 0.3 s).
    // The two agree: the shrunk room is the floor at least `radius` from the whole boundary; the
    // rest is within `radius` of an opening, where only walls within twice the radius of that
    // opening can come nearer than `radius` (tests/geometry: NavigableRegion.*).
    const auto walls = room_walls(plan, index);
    std::vector<Segment> gaps;
    for (const auto& o : plan.openings) {
      if (o.closed || (o.rooms[0] != room.id && o.rooms[1] != room.id)) continue;
      gaps.push_back(o.rooms[0] == room.id ? o.segment : opening_far_side(o, room_of(plan, o.rooms[0])));
    }
    Region floor = region.offset(-radius);
    if (!gaps.empty()) {
      std::vector<Segment> near;
      for (const auto& w : walls) {
        const bool close = std::any_of(gaps.begin(), gaps.end(), [&](const Segment& g) {
          return segment_distance(w, g) < 2.0 * radius + kWeld_m;
        });
        if (close) near.push_back(w);
      }
      const Region doorways = difference(intersection(region, Region::around_segments(gaps, radius)),
                                         Region::around_segments(near, radius));
      floor = union_of(floor, doorways);
    }
    region = std::move(floor);
  }
  for (const auto& o : room.obstacles) {
    if (!o.in_the_robots_way(plan.system.emitter_height_m)) continue;
    Region footprint = Region::from_ring(o.polygon);
    blocked.push_back(radius > 0.0 ? footprint.offset(radius) : footprint);
  }
  if (blocked.empty()) return region;
  return difference(region, Region::union_all(blocked));
}

}  // namespace sappo::geometry
